"""How often a sample of held-out seeds meets the residual goal, for the agent as it is.

The goal (experiments.protocol.GOAL against antsmc_ndo) is read on a mean over a few episodes: 50 test
seeds in docs/learned.md. That mean is itself a draw. This scores the agent and antsmc_ndo on a
pool of held-out episodes (the first ``--pool`` validation seeds 20_000.. and as many test seeds
10_000..), resamples ``--sample`` episodes of the pool with replacement ``--draws`` times, and
prints for each pool the mean changes, how often a sample meets each half of the goal and the
whole of it, and the standard error of a sample's mean. Nothing here chooses anything: the test
seeds it reads are the ones docs/learned_test200.md already reports.

    python -m experiments.goal_power [residual_ppo ...] [--pool 200] [--sample 50] [--draws 20000]

Several controllers (shipped agents or run folders) share one scoring of antsmc_ndo per pool.
"""

from __future__ import annotations

import argparse

import numpy as np

from evaluation.episodes import episode_rows
from experiments.protocol import AGENT_TEST_SEED, AGENT_VALIDATION_SEED, GOAL


def per_episode_changes(controller: str, seeds: list[int], base: list[dict]) -> np.ndarray:
    """(episodes, 3) relative changes [%] of RMSE x, RMSE theta and chattering against antsmc_ndo's
    episode rows ``base`` on the same seeds."""
    mine = episode_rows(controller, "randomized", seeds)[0]
    if any(r["failed"] for r in mine):
        raise SystemExit(f"{controller} failed episodes of the pool: the goal is not met on any sample holding them")
    return np.array([[100.0 * (r[k] / b[k] - 1.0) for k in GOAL] for r, b in zip(mine, base, strict=True)])


def report(name: str, changes: np.ndarray, sample: int, draws: int, rng: np.random.Generator) -> str:
    means = changes[rng.integers(0, len(changes), size=(draws, sample))].mean(axis=1)
    meets = means <= np.array(list(GOAL.values()))
    halves = ", ".join(f"{k} {changes[:, j].mean():+.1f}% (s.e. {changes[:, j].std(ddof=1) / np.sqrt(sample):.1f}, "
                       f"met in {meets[:, j].mean():.0%})" for j, k in enumerate(GOAL))
    return f"{name}, {len(changes)} episodes: {halves}; whole goal met in {meets.all(axis=1).mean():.0%} of samples"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("controllers", nargs="*", default=["residual_ppo"], metavar="controller",
                        help="shipped agents or run folders (default residual_ppo)")
    parser.add_argument("--pool", type=int, default=200, help="validation and test seeds each (default 200)")
    parser.add_argument("--sample", type=int, default=50, help="episodes a sample holds (default 50)")
    parser.add_argument("--draws", type=int, default=20_000, help="resampled samples (default 20000)")
    args = parser.parse_args()
    for field in ("pool", "sample", "draws"):
        if getattr(args, field) < 2:
            parser.error(f"--{field} must be >= 2, got {getattr(args, field)}")
    pools = {"validation": list(range(AGENT_VALIDATION_SEED, AGENT_VALIDATION_SEED + args.pool)),
             "test": list(range(AGENT_TEST_SEED, AGENT_TEST_SEED + args.pool))}
    bases = {name: episode_rows("antsmc_ndo", "randomized", seeds)[0] for name, seeds in pools.items()}
    for controller in args.controllers:
        rng = np.random.default_rng(0)
        changes = {name: per_episode_changes(controller, seeds, bases[name]) for name, seeds in pools.items()}
        changes["both"] = np.vstack([changes["validation"], changes["test"]])
        print(f"{controller}, samples of {args.sample} episodes, {args.draws} draws:")
        for name, pool in changes.items():
            print("  " + report(name, pool, args.sample, args.draws, rng))


if __name__ == "__main__":
    main()
