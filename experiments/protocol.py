"""The experiments' protocol: the seed blocks they use (defined once, in
:mod:`pipe_robot_env.protocol`), the goal a learned agent is held to, the tolerances of
choosing and keeping runs, and where the experiments read and write.
"""

from __future__ import annotations

from pathlib import Path

from pipe_robot_env.protocol import AGENT_TEST_SEED, AGENT_VALIDATION_SEED, BENCHMARK_SEED, LADDER_SEED

__all__ = ["AGENT_TEST_SEED", "AGENT_VALIDATION_SEED", "BENCHMARK_SEED", "CHATTER_TOLERANCE", "CURVE_TARGET",
           "DOCS", "EXPORT_TOLERANCE", "FIGURES", "GOAL", "IDENTIFICATION_GAINS", "LADDER_SEED", "LEVERS", "RUNS",
           "WORST_CASE_SEED"]

GOAL = {"rmse_x": -20.0, "rmse_theta": -20.0, "chattering": 0.0}
"""The goal of a residual agent against antsmc_ndo, paired on the same episodes: the mean
relative change [%] of each joint's RMSE at most -20% and of chattering at most 0%."""
CURVE_TARGET = 0.8
"""The learning curves' target: a validation nRMSE of at most this fraction of antsmc_ndo's."""
CHATTER_TOLERANCE = 0.10
"""Choosing among runs on validation seeds: only runs chattering at most this much more than
antsmc_ndo (relative), with no failed episode, are candidates."""
EXPORT_TOLERANCE = 0.01
"""How far a checkpoint exported for a length may lie from it: within one rollout of PPO's."""
WORST_CASE_SEED = BENCHMARK_SEED
"""The episode seed of the worst-case searches (``pipe-robot falsify``'s default)."""

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
"""The documentation: the generated pages the experiments write."""
FIGURES = DOCS / "figures"
"""The figures of the pages."""
RESULTS = Path(__file__).resolve().parent / "results"
"""The data behind the generated pages and figures (per-plant records, the tables a figure is
drawn from): docs/ holds the pages alone."""


def data_file(page: str | Path, suffix: str = ".json") -> Path:
    """Where the data behind ``page`` (a generated page or figure) is kept: ``RESULTS``, under
    the page's name."""
    return RESULTS / Path(page).with_suffix(suffix).name
RUNS = Path(__file__).resolve().parent / "runs"
"""The kept training runs, weights only, one folder per family with its registry.yaml."""
LEVERS = Path(__file__).resolve().parent / "levers"
"""Fixed inputs: the residual levers' base-gain files (``--base-gains``) and table, and the
identification's recording gains."""
IDENTIFICATION_GAINS = LEVERS / "antsmc_ndo_identification.yaml"
"""The gains antsmc_ndo records the identification experiments' logs with: fixed, so that a
retuning of the ladder leaves the logs, and the identification's results, as they are."""
