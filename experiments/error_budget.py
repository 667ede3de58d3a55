"""Where the tracking error of the tuned antsmc_ndo lies on the randomized preset: docs/error_budget.md.

On the validation seeds 20_000..20_019 (the seeds levers are chosen on; the test seeds stay
untouched), every controller every 1 ms tick on PipeRobot-v0, 10 s episodes:

- by time: each window's share of the episode's mean squared error, and the RMSE the episode
  would have if its first 0.5 s tracked as well as the rest (the most a controller could gain
  by the start alone);
- by source: antsmc_ndo's RMSE with one source of error taken out of the preset at a time;
- the mean error over the first 0.5 s, as a figure beside the page;
- where each agent's gain lies: its squared error and torque variation up to a cut, antsmc_ndo's
  after it (an estimate: the states differ at the cut), against antsmc_ndo's whole episode.

Run as

    python -m experiments.error_budget [--controllers antsmc_ndo,residual_ppo,residual_sac] [--seeds 20]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.episodes import episode_rows
from evaluation.plots import pyplot, save_figure
from experiments.protocol import AGENT_VALIDATION_SEED, DOCS
from pipe_robot_env.presets import scenario_from_dict

WINDOWS = ((0.0, 0.15), (0.15, 0.5), (0.5, None))
START = 0.5  # [s] the start the bound replaces
CUTS = (0.15, 0.5, 1.0)  # [s] where the splice hands over to antsmc_ndo
_NONE = 0.0
_NO_MISMATCH = {"low": 0.0, "high": 0.0, "kind": "relative"}
SOURCES: dict[str, dict[str, Any]] = {
    "all disturbances": {"disturbances": {
        "constant_x": _NONE, "constant_theta": _NONE, "step_x": _NONE, "step_theta": _NONE, "sine_x": _NONE,
        "sine_theta": _NONE, "impact_rate": _NONE, "cable_base": _NONE, "cable_gain": _NONE, "seam_force": _NONE}},
    "fluid impacts": {"disturbances": {"impact_rate": _NONE}},
    "pipe seams": {"disturbances": {"seam_force": _NONE}},
    "initial error": {"initial_error_x": _NONE, "initial_error_theta": _NONE},
    "actuator lag": {"actuators": {"time_constant": _NONE}},
    "sensor noise": {"sensors": {"noise_x": _NONE, "noise_theta": _NONE}},
    "parameter mismatch": {"plant": {"m_body": _NO_MISMATCH, "m_arm": _NO_MISMATCH, "inertia_arm": _NO_MISMATCH,
                                     "l_com": _NO_MISMATCH, "inclination_error": _NONE}},
    "friction (all of it)": {"friction": {"model": "none"}},
}


def error_summary(rows: list[dict], traces: Any) -> tuple[np.ndarray, np.ndarray, int]:
    """(ticks, 2) mean squared error over the episodes, the tick times [s], and the failures."""
    return np.nanmean(traces.error ** 2, axis=1), traces.time, sum(bool(r["failed"]) for r in rows)


def squared_error(controller: str, scenario: Any, seeds: list[int]) -> tuple[np.ndarray, np.ndarray, int]:
    return error_summary(*episode_rows(controller, scenario, seeds))


def rmse_cells(mse: np.ndarray) -> str:
    rmse = np.sqrt(mse.mean(axis=0))
    return f"{rmse[0] * 1e3:.3f} | {rmse[1] * 1e3:.2f}"


def time_table(errors: dict[str, tuple[np.ndarray, np.ndarray, int]]) -> list[str]:
    heads = [f"{lo:g}-{'end' if hi is None else f'{hi:g}'} s" for lo, hi in WINDOWS]
    lines = ["| controller | RMSE x [mm] | RMSE θ [mrad] | " + " | ".join(f"MSE share {h} (x / θ)" for h in heads)
             + f" | RMSE with the first {START:g} s as the rest (x / θ) | failed |",
             "|---|---|---|" + "---|" * len(WINDOWS) + "---|---|"]
    for name, (mse, time, failed) in errors.items():
        total = mse.sum(axis=0)
        shares = []
        for lo, hi in WINDOWS:
            inside = (time > lo) & (time <= (np.inf if hi is None else hi))
            share = mse[inside].sum(axis=0) / total
            shares.append(f"{share[0]:.0%} / {share[1]:.0%}")
        rest = mse[time > START].mean(axis=0)
        bound = np.sqrt(rest) / np.sqrt(mse.mean(axis=0)) - 1.0
        lines.append(f"| {name} | {rmse_cells(mse)} | " + " | ".join(shares)
                     + f" | {bound[0]:+.0%} / {bound[1]:+.0%} | {failed} |")
    return lines


def source_table(seeds: list[int]) -> list[str]:
    base, _, failed = squared_error("antsmc_ndo", "randomized", seeds)
    reference = np.sqrt(base.mean(axis=0))
    lines = ["| taken out | RMSE x [mm] | RMSE θ [mrad] | change x / θ | failed |", "|---|---|---|---|---|",
             f"| nothing (randomized) | {rmse_cells(base)} | | {failed} |"]
    for name, override in SOURCES.items():
        mse, _, failed = squared_error("antsmc_ndo", scenario_from_dict({"base": "randomized", **override}), seeds)
        change = np.sqrt(mse.mean(axis=0)) / reference - 1.0
        lines.append(f"| {name} | {rmse_cells(mse)} | {change[0]:+.0%} / {change[1]:+.0%} | {failed} |")
    return lines


def signals(traces: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tick times [s], squared errors (ticks, N, 2) and torque variation over tau_max (ticks, N, 2)."""
    variation = np.abs(np.diff(traces.tau, axis=0, prepend=traces.tau[:1])) / np.array(traces.tau_max)
    return traces.time, traces.error ** 2, variation


def gain_table(traces: dict[str, Any], seeds: list[int]) -> list[str]:
    """The splice of each agent in ``traces`` onto antsmc_ndo's (run here if not among them)."""
    base = traces["antsmc_ndo"] if "antsmc_ndo" in traces else episode_rows("antsmc_ndo", "randomized", seeds)[1]
    time, base_error, base_variation = signals(base)

    def rmse(error: np.ndarray) -> np.ndarray:
        return np.sqrt(np.nanmean(error, axis=(0, 1)))

    def chattering(variation: np.ndarray) -> float:
        return float(np.nansum(variation) / (variation.shape[1] * time[-1]))

    heads = [f"agent up to {cut:g} s" for cut in CUTS] + ["whole episode"]
    lines = ["| agent | " + " | ".join(f"{h}: RMSE x / θ / chattering" for h in heads) + " |",
             "|---|" + "---|" * len(heads)]
    for name in (name for name in traces if name != "antsmc_ndo"):
        _, error, variation = signals(traces[name])
        cells = []
        for cut in (*CUTS, np.inf):
            agent_part = (time <= cut)[:, None, None]
            change = rmse(np.where(agent_part, error, base_error)) / rmse(base_error) - 1.0
            more = chattering(np.where(agent_part, variation, base_variation)) / chattering(base_variation) - 1.0
            cells.append(f"{change[0]:+.1%} / {change[1]:+.1%} / {more:+.1%}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def plot(errors: dict[str, tuple[np.ndarray, np.ndarray, int]], out: Path) -> None:
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharex=True)
    for name, (mse, time, _) in errors.items():
        start = time <= START
        for k, (scale, unit) in enumerate(((1e3, "mm"), (1e3, "mrad"))):
            axes[k].plot(time[start], np.sqrt(mse[start, k]) * scale, label=name)
            axes[k].set_ylabel(f"RMS error over the seeds [{unit}]")
    for k, joint in enumerate(("axial x", "arm θ")):
        axes[k].set_title(joint)
        axes[k].set_xlabel("time [s]")
        axes[k].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.suptitle("The first 0.5 s of the randomized validation episodes")
    save_figure(fig, out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--controllers", default="antsmc_ndo,residual_ppo,residual_sac",
                        help="registry names or run folders, comma-separated")
    parser.add_argument("--seeds", type=int, default=20, help="validation episodes (seeds 20000..)")
    parser.add_argument("--out", type=Path, default=DOCS / "error_budget.md")
    args = parser.parse_args()
    if args.seeds < 1:
        parser.error(f"--seeds must be at least 1, got {args.seeds}")
    seeds = list(range(AGENT_VALIDATION_SEED, AGENT_VALIDATION_SEED + args.seeds))
    runs = {name: episode_rows(name, "randomized", seeds) for name in args.controllers.split(",")}
    errors = {name: error_summary(*run) for name, run in runs.items()}
    figure = args.out.parent / "figures" / "error_budget.png"
    plot(errors, figure)
    lines = ["# Where the tracking error lies", "",
             f"Generated by `python -m experiments.error_budget`: validation seeds {seeds[0]}..{seeds[-1]} "
             "of `randomized` "
             "(the seeds levers are chosen on), 10 s episodes, every controller every 1 ms tick. MSE: the squared "
             "tracking error of the true state, averaged over ticks and seeds; RMSE is its root, pooled over the "
             "seeds, so a little above the mean of per-episode RMSEs that the other pages give.", "",
             "## By time", "", *time_table(errors), "",
             f"![the first {START:g} s]({figure.parent.name}/{figure.name})", "",
             "## Where each agent's gain lies", "",
             "The agent's squared error and torque variation up to the cut, antsmc_ndo's after it, against "
             "antsmc_ndo's whole episode (an estimate: the two runs' states differ at the cut). Chattering "
             "is the total variation of τ/τmax per second, as on the other pages.", "",
             *gain_table({name: traces for name, (_, traces) in runs.items()}, seeds), "",
             "## By source (antsmc_ndo)", "",
             "Each row takes one source out of the preset and keeps the rest.",
             "", *source_table(seeds), ""]
    args.out.write_text("\n".join(lines))
    print(f"wrote {args.out} and {figure}")


if __name__ == "__main__":
    main()
