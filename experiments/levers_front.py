"""The residual levers' trade-off: every lever run's RMSE change against its chattering change,
both against antsmc_ndo on the validation seeds, beside the goal (20% less RMSE on both joints,
no more chattering). Reads experiments/levers/levers.csv (the measurements of docs/levers.md, each made
with ``python -m experiments.select_residual RUN``) and writes docs/figures/levers.png.

    python -m experiments.levers_front [--table experiments/levers/levers.csv]
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

from evaluation.plots import legend_once, pyplot, save_figure
from experiments.protocol import FIGURES, GOAL, LEVERS

X_RANGE, Y_RANGE = (-20.0, 120.0), (-40.0, 20.0)  # chattering and RMSE changes shown [%]
KINDS = (("ensemble of", "$E$"), ("use_sde=True", "H"), ("--boundary-layer-range", ">"), ("--base-gains", "<"),
         ("--full-state", "*"), ("--estimator observer", "p"), ("(first denominator)", "d"),
         ("--chattering-ratio-weight", "P"), ("--estimator-bandwidth", "h"),
         ("--residual-variation-weight", "v"),
         ("--residual-cutoff", "s"), ("CAPS", "^"), ("--smoothness-weight", "D"),
         ("--reward-scale", "D"), ("defaults", "o"))


ENSEMBLE = KINDS[0][1]


def kind(lever: str) -> tuple[str, str]:
    """The lever's kind, for the legend, and its marker."""
    for prefix, marker in KINDS:
        if lever.startswith(prefix) or prefix in lever:
            name = {"--reward-scale": "reward shape", "--smoothness-weight": "reward shape",
                    "--residual-cutoff": "low-pass residual",
                    "--residual-variation-weight": "low-pass + residual variation",
                    "--full-state": "oracle: observes the true state (not deployable)",
                    "--chattering-ratio-weight": "low-pass + chattering ratio",
                    "(first denominator)": "low-pass + chattering ratio, first (gameable) denominator",
                    "--estimator observer": "low-pass + observer twin estimator (with ratio or CAPS)",
                    "--estimator-bandwidth": "low-pass + alpha-beta estimator",
                    "--base-gains": "twin recipe on other base gains (--base-gains)",
                    "--boundary-layer-range": "twin recipe, the agent also scales the boundary layers",
                    "use_sde=True": "twin recipe with gSDE exploration",
                    "ensemble of": "a recipe's five runs as one ensemble (pipe-robot ensemble)"}.get(prefix,
                                                                                                          prefix)
            return name, marker
    return "other (TV, budget, period, episodes)", "X"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--table", type=Path, default=LEVERS / "levers.csv")
    args = parser.parse_args()
    with args.table.open() as f:
        rows = list(csv.DictReader(f))
    groups = list(dict.fromkeys((r["algo"], float(r["residual_scale"])) for r in rows))
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(14.5, 5.2), sharey=True)
    for ax, joint, label in zip(axes, ("rmse_x", "rmse_theta"), ("RMSE x", "RMSE θ"), strict=True):
        ax.fill_between([X_RANGE[0], 0.0], Y_RANGE[0], GOAL["rmse_x"], color="tab:green", alpha=0.2, label="the goal")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.axvline(0.0, color="k", lw=0.8)
        for algo, scale in groups:
            ax.scatter([], [], color=f"C{groups.index((algo, scale))}", marker="s",
                       label=f"{algo.upper()}, residual scale {scale:g}")
        for name, marker in dict(kind(r["lever"]) for r in rows).items():
            ax.scatter([], [], color="grey", marker=marker, label=name)
        for r in rows:
            color = f"C{groups.index((r['algo'], float(r['residual_scale'])))}"
            ax.scatter(float(r["chattering"]) * 100, float(r[joint]) * 100, color=color,
                       marker=kind(r["lever"])[1], s=90 if kind(r["lever"])[1] == ENSEMBLE else 40, alpha=0.85,
                       edgecolor="k", linewidth=0.4)
        ax.set_xscale("symlog", linthresh=10.0)
        ax.set_xlabel("chattering change against antsmc_ndo [%] (symlog)")
        ax.set_ylabel(f"{label} change against antsmc_ndo [%]")
        ax.set_ylim(*Y_RANGE)
        ax.set_xlim(*X_RANGE)
        beyond = sum(not (X_RANGE[0] <= float(r["chattering"]) * 100 <= X_RANGE[1]
                          and Y_RANGE[0] <= float(r[joint]) * 100 <= Y_RANGE[1]) for r in rows)
        if beyond:
            ax.set_title(f"{beyond} of {len(rows)} runs lie beyond the axes (levers.csv)", fontsize=9)
        ax.grid(alpha=0.3)
    legend_once(axes[0], axes[1], fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle("Residual levers on validation seeds 20000-20019: accuracy against chattering (lower left is better)")
    out = save_figure(fig, FIGURES / "levers.png")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
