"""What averaging training runs buys: ensembles of one recipe's runs, by size, on validation seeds.

The runs (one recipe, ``GLOB``) are taken in the order of their training seeds and cut into
disjoint ensembles of each size (``pipe-robot ensemble``: the mean of the members' actions); a
size that leaves runs over uses as many whole ensembles as fit. Each ensemble is scored against
antsmc_ndo on the validation seeds 20_000.. (200 unless ``--seeds`` says otherwise; the test seeds
are never read), as experiments.select_residual scores a run: the mean relative change of RMSE x,
RMSE theta and chattering. Prints one row per size (mean, and the range over its ensembles) and
draws docs/figures/ensembles.png.

    python -m experiments.ensembles 'experiments/runs/residual_ppo_phi1.25/seed_*' [--sizes 1 2 3 5 10 25] [--seeds 200]
"""

from __future__ import annotations

import argparse
import glob
import tempfile
from pathlib import Path

import numpy as np

from agents.train import run_config
from agents.weights import combine_policies
from evaluation.episodes import episode_rows
from evaluation.plots import pyplot, save_figure
from evaluation.sweep import is_finished
from experiments.protocol import FIGURES, GOAL
from experiments.select_residual import add_validation_seeds, relative_changes, validation_seeds

METRICS = (("rmse_x", "RMSE x"), ("rmse_theta", "RMSE θ"), ("chattering", "chattering"))
"""The residual agent's goal against antsmc_ndo [%]: each change at most this."""


def runs_by_seed(parser: argparse.ArgumentParser, pattern: str) -> dict[int, Path]:
    """{training seed: run folder} of the finished runs of ``pattern``, in seed order; fewer than
    two, an unfinished run or two runs of one seed are usage errors."""
    runs = [Path(p) for p in glob.glob(pattern)]
    if len(runs) < 2:
        parser.error(f"{pattern!r} must name at least two run folders")
    for run in runs:
        if not (run / "config.yaml").is_file() or not is_finished(run):
            parser.error(f"{run}: not a finished run of pipe-robot train (config.yaml and the weights-only policy)")
    seeds = {run: run_config(run).seed for run in runs}
    if len(set(seeds.values())) < len(runs):
        parser.error(f"{pattern!r} holds two runs of one training seed; give one recipe's runs")
    return {seeds[run]: run for run in sorted(runs, key=seeds.__getitem__)}


def changes(folder: Path, seeds: list[int], base: list[dict]) -> dict[str, float]:
    """The run's (or ensemble's) mean relative change against antsmc_ndo [%], and its failures."""
    rows = episode_rows(str(folder), "randomized", seeds)[0]
    out = {key: 100.0 * change for key, change in relative_changes(rows, base).items()}
    out["failed"] = float(sum(r["failed"] for r in rows))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", help="a glob of one recipe's run folders (each with its policy.yaml)")
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 2, 3, 5, 10, 25])
    parser.add_argument("--out", type=Path, default=FIGURES / "ensembles.png")
    add_validation_seeds(parser)
    parser.set_defaults(seeds=200)
    args = parser.parse_args()
    seeds = validation_seeds(parser, args.seeds)
    by_seed = runs_by_seed(parser, args.runs)
    runs = list(by_seed.values())
    if any(size < 1 or size > len(runs) for size in args.sizes):
        parser.error(f"--sizes must each be in [1, {len(runs)}] (the runs given), got {args.sizes}")
    base = episode_rows("antsmc_ndo", "randomized", seeds)[0]
    results: dict[int, list[dict[str, float]]] = {}
    print(f"{len(runs)} runs, seeds {list(by_seed)}, {len(seeds)} validation episodes")
    print("| members | ensembles | " + " | ".join(f"{label} [%]" for _, label in METRICS) + " | failed |")
    print("|---|---|" + "---|" * (len(METRICS) + 1))
    with tempfile.TemporaryDirectory() as tmp:
        for size in sorted(set(args.sizes)):
            results[size] = []
            for k in range(len(runs) // size):
                members = runs[k * size:(k + 1) * size]
                folder = members[0] if size == 1 else combine_policies(members, Path(tmp) / f"{size}_{k}").parent
                results[size].append(changes(folder, seeds, base))
            cells = []
            for key, _ in METRICS:
                values = [r[key] for r in results[size]]
                spread = f" ({min(values):+.1f} to {max(values):+.1f})" if len(values) > 1 else ""
                cells.append(f"{np.mean(values):+.1f}{spread}")
            failed = int(sum(r["failed"] for r in results[size]))
            print(f"| {size} | {len(results[size])} | " + " | ".join(cells) + f" | {failed} |", flush=True)
    plt = pyplot()
    fig, axes = plt.subplots(1, len(METRICS), figsize=(13, 4), sharex=True)
    for ax, (key, label) in zip(axes, METRICS, strict=True):
        for size, rows in results.items():
            ax.scatter([size] * len(rows), [r[key] for r in rows], color="tab:blue", alpha=0.5, s=18)
        ax.plot(list(results), [np.mean([r[key] for r in rows]) for rows in results.values()], color="tab:blue",
                marker="o", label="mean over the ensembles of a size")
        goal = GOAL[key]
        ax.axhline(goal, color="tab:green", ls="--", lw=1, label=f"the goal ({goal:+.0f}% or lower)")
        ax.set_xscale("log")
        ax.minorticks_off()
        ax.set_xticks(list(results), [str(s) for s in results])
        ax.set_xlabel("members per ensemble (1: single runs)")
        ax.set_ylabel(f"{label} against antsmc_ndo [%]")
        ax.legend(fontsize=8)
    fig.suptitle(f"Ensembles of one recipe's runs, disjoint, on validation seeds "
                 f"{seeds[0]}-{seeds[-1]} (randomized preset)")
    print(f"wrote {save_figure(fig, args.out)}")


if __name__ == "__main__":
    main()
