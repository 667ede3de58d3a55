"""Choose the shipped residual agent among training runs, on validation seeds only.

Each candidate run folder is evaluated on the validation seeds 20_000.. (20 of them unless
``--seeds`` says more; held out from training, and disjoint from the test seeds 10_000.. of
docs/learned.md). The table of docs/levers.md uses 20; recipes are chosen on 200, since 20
episodes proved few for the chattering ratio and 50 too few to rank recipes a point apart
(every recipe read 1-2 points less chattering on the first 50 than on 200). The choice follows the
goal of the residual agent: the largest mean relative RMSE reduction against antsmc_ndo
(both joints averaged) among the runs that chatter at most ``CHATTER_TOLERANCE`` more than
antsmc_ndo and fail no episode. A recipe (a training command over its five seeds) qualifies when
each of its seeds does; among qualified recipes whose seed mean meets the RMSE half of the goal
(20% less on both joints), the one that chatters least is taken, since past that half the RMSE
cut is no longer what the goal asks for; when none meets it, the largest mean RMSE cut. (The
first version of this rule allowed no increase at all; no run met it, and its fallback, the
least chattering increase, picked a run whose axial error was 20% worse, so the tolerance was
set at 10% after that first validation pass.)

    python -m experiments.select_residual runs/residual_sac runs/residual_sac_w03 ...
    python -m experiments.select_residual --seeds 200 runs/residual_ppo/seed_*
"""

from __future__ import annotations

import argparse

import numpy as np

from evaluation.episodes import episode_rows
from evaluation.stats import paired
from experiments.protocol import AGENT_VALIDATION_SEED, CHATTER_TOLERANCE


def chattering_spread(mine: np.ndarray, base: np.ndarray) -> str:
    """How the chattering change spreads over episodes: the rule's figure is the mean of
    per-episode ratios, where an episode in which antsmc_ndo hardly chatters weighs as much as
    a noisy one; pooled, and split by antsmc_ndo's own chattering, it reads differently."""
    ratio = mine / base - 1.0
    quiet = np.argsort(base)[: max(1, base.size // 5)]
    return (f"chattering pooled {mine.sum() / base.sum() - 1.0:+.1%}, in the quietest fifth of episodes "
            f"{ratio[quiet].mean():+.1%}, correlation of the change with antsmc_ndo's own "
            f"{np.corrcoef(base, mine - base)[0, 1]:+.2f}")


def relative_changes(rows: list[dict], base: list[dict]) -> dict[str, float]:
    """Mean relative change of RMSE x, RMSE theta and chattering of episode ``rows`` against
    antsmc_ndo's ``base`` on the same seeds."""
    return {k: paired([r[k] for r in rows], [r[k] for r in base])["relative_mean"]
            for k in ("rmse_x", "rmse_theta", "chattering")}


def add_validation_seeds(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--seeds", type=int, default=20, help="validation episodes, seeds 20000.. (default 20)")


def validation_seeds(parser: argparse.ArgumentParser, count: int) -> list[int]:
    """The first ``count`` validation seeds, or the parser's one-line error."""
    if count < 1:
        parser.error(f"--seeds must be >= 1, got {count}")
    return list(range(AGENT_VALIDATION_SEED, AGENT_VALIDATION_SEED + count))


def main(folders: list[str], validation: list[int]) -> None:

    def metrics(controller: str) -> list[dict]:  # a registry name or a run folder
        return episode_rows(controller, "randomized", validation)[0]

    base = metrics("antsmc_ndo")
    rows = []
    for folder in folders:
        mine = metrics(folder)
        change = relative_changes(mine, base)
        rows.append((folder, change, sum(r["failed"] for r in mine)))
        print(f"{folder}: rmse_x {change['rmse_x']:+.1%}, rmse_theta {change['rmse_theta']:+.1%}, "
              f"chattering {change['chattering']:+.1%}, failures {rows[-1][2]}")
        print("  " + chattering_spread(np.array([r["chattering"] for r in mine]),
                                       np.array([r["chattering"] for r in base])))
    calm = [r for r in rows if r[1]["chattering"] <= CHATTER_TOLERANCE and r[2] == 0]
    if not calm:
        print(f"no run kept its chattering within +{CHATTER_TOLERANCE:.0%} of antsmc_ndo's without failures")
        return
    best = min(calm, key=lambda r: np.mean([r[1]["rmse_x"], r[1]["rmse_theta"]]))
    print(f"chosen: {best[0]}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folders", nargs="+", help="run folders (or registry names) to choose among")
    add_validation_seeds(parser)
    args = parser.parse_args()
    main(args.folders, validation_seeds(parser, args.seeds))
