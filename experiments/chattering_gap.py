"""Why the test seeds read more chattering than validation: an agent's chattering change
against antsmc_ndo, per episode, by antsmc_ndo's own chattering in that episode, on the 200
validation seeds and on the 50 test seeds of docs/learned.md. The goal's figure is the mean of
per-episode ratios, in which an episode where antsmc_ndo hardly chatters weighs as much as a
noisy one; pooled (total over total) it reads differently. The table of docs/levers.md ("The
recipes on 200 validation seeds").

    python -m experiments.chattering_gap [AGENT]   # AGENT: residual_ppo (default) or a run folder
    python -m experiments.chattering_gap --test-seeds 200   # also the first 200 test seeds
"""

from __future__ import annotations

import argparse

import numpy as np

from evaluation.episodes import check_controllers, episode_rows
from experiments.protocol import AGENT_TEST_SEED, AGENT_VALIDATION_SEED

BINS = (0.0, 2.5, 3.5, 5.0, np.inf)  # antsmc_ndo's chattering in the episode [1/s]
RANGES = list(zip(BINS[:-1], BINS[1:], strict=True))
SETS = {"validation (200)": (AGENT_VALIDATION_SEED, 200), "test (50)": (AGENT_TEST_SEED, 50)}
"""The seed sets compared: first seed and count (``--test-seeds`` adds a larger test set)."""


def chattering(controller: str, seeds: list[int]) -> np.ndarray:
    return np.array([r["chattering"] for r in episode_rows(controller, "randomized", seeds)[0]])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("agent", nargs="?", default="residual_ppo", help="a registry name or a run folder")
    parser.add_argument("--test-seeds", type=int, default=None,
                        help="also this many test seeds from 10000 (the goal's set is the first 50)")
    args = parser.parse_args()
    sets = dict(SETS)
    if args.test_seeds is not None:
        if args.test_seeds < 1:
            parser.error(f"--test-seeds must be >= 1, got {args.test_seeds}")
        sets[f"test ({args.test_seeds})"] = (AGENT_TEST_SEED, args.test_seeds)
    try:
        check_controllers([args.agent])
    except ValueError as error:
        parser.error(str(error))
    bins = [f"{lo:g}-{hi:g}/s" if np.isfinite(hi) else f">= {lo:g}/s" for lo, hi in RANGES]
    print("episodes (their share) and mean ratio, by antsmc_ndo's chattering in the episode")
    print("| seeds | mean of ratios | pooled | " + " | ".join(bins) + " |")
    print("|---" * (3 + len(bins)) + "|")
    for name, (first, count) in sets.items():
        seeds = list(range(first, first + count))
        base, mine = chattering("antsmc_ndo", seeds), chattering(args.agent, seeds)
        ratio = mine / base - 1.0
        cells = []
        for lo, hi in RANGES:
            inside = (base >= lo) & (base < hi)
            cells.append(f"{inside.sum()} ({inside.mean():.0%}), {ratio[inside].mean():+.1%}" if inside.any() else "0")
        print(f"| {name} | {ratio.mean():+.1%} | {mine.sum() / base.sum() - 1.0:+.1%} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
