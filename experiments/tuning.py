"""Tune every rung under one budget and write docs/TUNING.md and docs/figures/pareto.png.

Runs (or resumes: finished studies are only read) ``pipe-robot tune`` for each rung of the
ladder on the randomized preset's validation seeds: a single-objective study (the shipped
gains) and a two-objective one (the RMSE-chattering front). ``--check-trials`` runs the second
search (CMA-ES on seeds neither search saw) against the gains installed. ``--kept`` runs nothing:
it reads the studies kept in ``--out`` and reports a second search or a front not kept yet as
such. ``--install`` installs the tuned gains into ``baselines/tuned/``, where ``make_controller``
finds them (``python -m experiments.release gains`` alone does that step).

    python -m experiments.tuning [--trials 300] [--pareto-trials 100] [--check-trials 150] [--out results/tuning]
        [--install] [--kept]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from baselines.gains import TUNED_DIR, default_gains
from evaluation.plots import pyplot, save_figure
from evaluation.tuning import (
    CHATTER_WEIGHT,
    DECADES,
    EDGE_FRACTION,
    GAMMA_RANGE,
    MAX_WIDENINGS,
    PLACED_GAINS,
    RUNG_COORDINATES,
    WIDEN_DECADES,
    ZETA_RANGE,
    episode_objectives,
    evaluate_episodes,
    last_third_improvement,
    plot_fronts,
    score,
    study_best,
    tune,
)
from experiments.protocol import DOCS, FIGURES, RESULTS
from experiments.release import install_gains
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.protocol import CROSS_CHECK_SEARCH_SEEDS, CROSS_CHECK_SEEDS, TUNING_TRIALS

CONVERGED = 0.01
"""A study converged when its last third of trials improved its best by less than this fraction."""
BEATEN = 0.05
"""The second search fails the tuning where it beats a shipped rung by more than this fraction."""
CHANGE_LEVEL = 0.9
"""The confidence of the interval given beside the second search's change."""


def kept(folder: Path, trials: int) -> dict | None:
    """The summary of the study kept in ``folder`` (as ``tune`` returned it) when it has at least
    ``trials`` trials, else None."""
    path = folder / "summary.json"
    if not path.exists():
        return None
    summary = json.loads(path.read_text())
    return summary if summary["trials"] >= trials else None


def coverage(a: list[dict], b: list[dict]) -> float:
    """The fraction of front b's points that some point of front a weakly dominates."""
    pa = np.array([[p["nrmse"], p["chattering"]] for p in a])
    return float(np.mean([bool(((pa <= (q["nrmse"], q["chattering"])).all(axis=1)).any()) for q in b]))


def _edge(name: str, binding: dict[str, str]) -> str:
    """A mark on a tuned gain that sits at an edge of its final range."""
    return f" (at the {binding[name]} edge)" if name in binding else ""


def objectives(folders: dict[str, Path]) -> dict[str, NDArray[np.float64]]:
    """Each study's objective per trial, in trial order (its trials.csv), read once for the page."""
    return {rung: np.genfromtxt(folder / "trials.csv", delimiter=",", names=True, ndmin=1)["objective"]
            for rung, folder in folders.items()}


def plot_convergence(single: dict[str, dict], objective: dict[str, NDArray[np.float64]], path: Path) -> None:
    """Every rung's best objective so far against trials, relative to its final best."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for c, (rung, values) in enumerate(objective.items()):
        best = np.minimum.accumulate(values)
        ax.plot(np.arange(len(best)), best / best[-1], color=f"C{c}", lw=1.3,
                label=f"{rung} (last third: {100 * single[rung]['last_third_improvement']:.2g}%)")
        for at in single[rung]["widened_at"]:
            ax.plot([at], [best[at] / best[-1]], "|", color=f"C{c}", ms=9)
    n = max(s["trials"] for s in single.values())
    ax.axvspan(int(np.ceil(2 * n / 3)) - 1, n, color="0.9", zorder=0, label="the last third")
    ax.set(xlabel="trial", ylabel="best objective so far / final best (log)", yscale="log",
           title="Tuning convergence per rung (ticks: ranges widened)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    save_figure(fig, path, dpi=100)


OVER_GAINS = RESULTS / "tuning_over_gains"
"""The trials (``RUNG.csv``: trial, objective and its parts) of the searches over gains of the
rungs that ship their search over poles, under the same rules, budget and seeds."""
OVER_POLES = RESULTS / "tuning_over_poles"
"""The same of the searches over poles of the model-based rungs that ship their search over
gains (it did no better)."""


def other_coordinates(rungs: list[str]) -> dict[str, NDArray[np.float64]]:
    """The objective per trial of each rung's kept search in the coordinates it does not ship:
    over gains for those searched over poles, over poles for the others that kept one."""
    found = {}
    for rung in rungs:
        path = (OVER_GAINS if rung in PLACED_GAINS else OVER_POLES) / f"{rung}.csv"
        if path.is_file():
            found[rung] = np.genfromtxt(path, delimiter=",", names=True, ndmin=1)["objective"]
    return found


def gains_and_poles(other: dict[str, NDArray[np.float64]], shipped: dict[str, NDArray[np.float64]]
                    ) -> dict[str, tuple[NDArray[np.float64], NDArray[np.float64]]]:
    """Per rung searched both ways: (over gains, over poles), whichever it ships."""
    return {rung: (values, shipped[rung]) if rung in PLACED_GAINS else (shipped[rung], values)
            for rung, values in other.items() if rung in shipped}


def shared_budget(gains: NDArray[np.float64], poles: NDArray[np.float64], trials: int) -> int:
    """The budget at which two searches of a rung compare fairly: ``trials``, or the shorter
    search's length where a search was not resumed that far."""
    return min(trials, len(gains), len(poles))


def over_gains_or_poles(both: dict[str, tuple[NDArray[np.float64], NDArray[np.float64]]],
                        trials: int) -> dict[str, tuple[int, float, float, float, float]]:
    """Per rung searched both ways: the budget they share (``shared_budget``), then (best, last
    third's improvement) over its gains and over its poles, each at that budget."""
    table = {}
    for rung, (gains, poles) in both.items():
        n = shared_budget(gains, poles, trials)
        table[rung] = (n, float(gains[:n].min()), last_third_improvement(gains[:n]),
                       float(poles[:n].min()), last_third_improvement(poles[:n]))
    return table


def plot_over_gains_or_poles(both: dict[str, tuple[NDArray[np.float64], NDArray[np.float64]]], trials: int,
                             path: Path) -> None:
    """The best objective so far against trials, over gains and over poles, per rung."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(both), figsize=(3.2 * len(both), 3.4), squeeze=False)
    for ax, (rung, (gains, poles)) in zip(axes[0], both.items(), strict=True):
        shipped = "poles" if rung in PLACED_GAINS else "gains"
        n = shared_budget(gains, poles, trials)
        for label, values, style in (("over gains", gains, "C3--"), ("over poles", poles, "C0-")):
            ax.plot(np.arange(n), np.minimum.accumulate(values[:n]), style, lw=1.4,
                    label=label + (" (shipped)" if label.endswith(shipped) else ""))
        ax.set(title=f"{rung} ({n} trials each)", xlabel="trial", yscale="log")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("best objective so far (log)")
    fig.suptitle("The same search over gains and over poles (the same budget and seeds)", fontsize=10)
    save_figure(fig, path, dpi=100)


BUDGET_STEP = 300
"""The convergence table's budgets: every multiple of this up to the tuning's budget."""


def best_by_budget(objective: dict[str, NDArray[np.float64]], trials: int) -> dict[str, list[tuple[int, float, float]]]:
    """Per rung, for each budget, the best objective and the last third's improvement that a
    study stopped there had: a resumed study's first trials are that shorter study."""
    budgets = [*range(BUDGET_STEP, trials, BUDGET_STEP), trials]
    return {rung: [(b, float(np.min(values[:b])), last_third_improvement(values[:b])) for b in budgets]
            for rung, values in objective.items()}


def relapses(by_budget: dict[str, list[tuple[int, float, float]]]) -> dict[str, tuple[int, int]]:
    """Per rung that passed the convergence test at a budget and failed it at a larger one, the
    first such pair of budgets."""
    found = {}
    for rung, row in by_budget.items():
        passed = [b for b, _, gain in row if gain < CONVERGED]
        failed = [b for b, _, gain in row if passed and b > passed[0] and gain >= CONVERGED]
        if failed:
            found[rung] = (passed[0], failed[0])
    return found


def _percent(gain: float) -> str:
    """A last third's improvement, bold where it passes the convergence test."""
    return f"**{100 * gain:.2g}%**" if gain < CONVERGED else f"{100 * gain:.2g}%"


def _gain_cell(value: object) -> str:
    if isinstance(value, list):
        return "(" + ", ".join(f"{v:.3g}" for v in value) + ")"
    return f"{value:.3g}"


def report(single: dict[str, dict], pareto: dict[str, dict], checks: dict[str, dict], trials: int,
           pareto_trials: int, unchecked: tuple[str, ...] = (),
           by_budget: dict[str, list[tuple[int, float, float]]] | None = None,
           coordinates: dict[str, tuple[int, float, float, float, float]] | None = None) -> str:
    first = next(iter(single.values()))
    lines = [
        "# How the shipped gains were chosen: equal-budget tuning",
        "",
        f"Generated by `python -m experiments.tuning --trials {trials} --pareto-trials {pareto_trials} "
        f"--check-trials {next(iter(checks.values()))['trials'] if checks else 0} --install`. Every "
        "rung of the ladder is tuned by `pipe-robot tune` under the same rules:",
        "",
        f"- **Budget**: {trials} trials per rung (Optuna's TPE, multivariate, 20 random trials after the start, "
        "seed 0); each trial is one batch of "
        f"the {first['validation_seeds'][1] - first['validation_seeds'][0] + 1} validation episodes of the "
        f"`randomized` preset (seeds {first['validation_seeds'][0]}..{first['validation_seeds'][1]}, 10 s at 1 kHz), "
        "run through the same evaluation path as the benchmark.",
        "- **Start**: trial 0 is the principled start, the design-rule gains of `baselines/gains.py` (the "
        "procedure below).",
        "- **Coordinates**: the gains the rung reads, except for pid and lqr, searched over the poles their "
        "gains or weights place per joint: a pair's natural frequency omega and damping zeta, and the "
        "integrator's real pole. Their gains scale as powers of omega along one ridge, which a search over them "
        "climbs slowly: over their gains, pid and lqr still improved by 13% and 14% in the last third of 1500 "
        "trials. ctc, mpc and mpc_ndo were searched over their poles too and did no better: they keep their "
        "gains and weights (below, *Over gains or over poles*).",
        f"- **Ranges**: every coordinate, per joint, log-uniform over {DECADES:g} decades each way of its "
        f"start; the terminal exponent uniform in {list(GAMMA_RANGE)}; a pair's damping zeta log-uniform in "
        f"{list(ZETA_RANGE)} (LQR's from 1/sqrt(2), where its weights stay positive for any "
        "integrator pole); the observer's eps at least 2 control "
        "periods and the NDO's L below 0.45 / control period (their explicit Euler limits). A range does not "
        f"decide the result: when the best trial sits within {EDGE_FRACTION:.0%} (in log space) of an edge that "
        f"is not one of those hard limits, that side widens by {WIDEN_DECADES:g} decade (at most {MAX_WIDENINGS} "
        "times) and the search goes on with every trial so far.",
        f"- **Objective**: the mean over the seeds of the normalized RMSE (RMSE / (1 mm, 5 mrad), averaged over the "
        f"joints) plus {CHATTER_WEIGHT:g} s x the mean chattering [1/s]. A failed episode scores the envelope "
        "bound (normalized RMSE 225), so a failure outweighs any accuracy.",
        f"- **Converged**: the last third of the trials improved the best objective by less than {CONVERGED:.0%}.",
        f"- **Held-out check**: the tuned gains, the start and the gains shipped when the rung's study began "
        f"(\"before\": a study resumed to a larger budget keeps them) are evaluated again on seeds "
        f"{first['holdout_seeds'][0]}..{first['holdout_seeds'][1]}, which the search never saw.",
        "",
        "## Results",
        "",
        "| rung | dims | objective: start → tuned (validation) | held-out: before → tuned | tuned normalized RMSE "
        "| tuned chattering [1/s] | failures (val., held-out) | last third improved | ranges widened at trial "
        "| still at an edge | trial compute [min] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for rung, s in single.items():
        v, h, sv, before = s["validation"], s["holdout"], s["start_validation"], s["shipped_holdout"]
        edges = ", ".join(f"{k} ({e})" for k, e in s["binding"].items()) or "none"
        converged = "" if s["last_third_improvement"] < CONVERGED else " (not converged)"
        lines.append(f"| {rung} | {len(s['ranges'])} | {sv['objective']:.3g} → **{v['objective']:.3g}** | "
                     f"{before['objective']:.3g} → **{h['objective']:.3g}** | {v['nrmse']:.3g} (held-out "
                     f"{h['nrmse']:.3g}) | {v['chattering']:.3g} (held-out {h['chattering']:.3g}) | "
                     f"{v['failures']}, {h['failures']} | {100 * s['last_third_improvement']:.2g}%{converged} | "
                     f"{', '.join(map(str, s['widened_at'])) or '–'} | {edges} | {s['trial_seconds'] / 60:.1f} |")
    lines += ["", "Held-out objectives close to the validation ones mean the gains did not overfit the seeds.", "",
              "![The best objective against trials, per rung](figures/tuning_convergence.png)", ""]
    if by_budget:
        budgets = [b for b, _, _ in next(iter(by_budget.values()))]
        lines += ["### Convergence by budget", "",
                  "What a study stopped at each budget had: its best validation objective and how much its last "
                  "third improved it (bold: below 1%). The studies are resumed, so the first N trials of the "
                  "final study are the N-trial study.", "",
                  "| rung | " + " | ".join(f"{b} trials" for b in budgets) + " |", "|---|" + "---|" * len(budgets)]
        for rung, row in by_budget.items():
            cells = [f"{best:.4g}, {_percent(gain)}" for _, best, gain in row]
            lines.append(f"| {rung} | " + " | ".join(cells) + " |")
        relapsed = relapses(by_budget)
        if relapsed:
            lines += ["", "A stall is not convergence: " + "; ".join(
                f"{rung} passed the test at {early} trials and failed it at {late}"
                for rung, (early, late) in relapsed.items()) + ". The test is necessary, not sufficient."]
        lines.append("")
    if coordinates:
        lines += ["### Over gains or over poles", "",
                  "Searched over their gains or weights, pid, lqr and mpc still improved in the last third of "
                  "their trials: the gains move together along a ridge (kp, ki and kd as powers of one "
                  "frequency). The plan was to search each model-based rung over the poles its gains place "
                  "instead, under the same rules, budget and seeds, and to keep its gains if the poles did no "
                  "better. Best validation objective and the last third's improvement, at the budget both "
                  "searches share (bold: below 1%):", "",
                  "| rung | trials | over gains | over poles | ships |", "|---|---|---|---|---|"]
        for rung, (n, g_best, g_gain, p_best, p_gain) in coordinates.items():
            ships = "poles" if rung in PLACED_GAINS else "gains"
            lines.append(f"| {rung} | {n} | {g_best:.4g}, {_percent(g_gain)} | {p_best:.4g}, {_percent(p_gain)} | "
                         f"{ships} |")
        lines += ["", "![Best objective against trials, over gains and over poles](figures/tuning_coordinates.png)",
                  ""]
    if checks:
        lines += ["## The second search", "",
                  f"A different method on seeds the tuning never saw: CMA-ES (the `cma` library) in each rung's "
                  f"initial ranges, mapped to the unit cube in log space, {next(iter(checks.values()))['trials']} "
                  f"evaluations on seeds {CROSS_CHECK_SEARCH_SEEDS[0]}..{CROSS_CHECK_SEARCH_SEEDS[-1]}; its best and "
                  f"the gains shipped now are then compared on seeds {CROSS_CHECK_SEEDS[0]}..{CROSS_CHECK_SEEDS[-1]}, "
                  f"which neither search saw. The tuning passes where the second search beats no rung by more than "
                  f"{BEATEN:.0%}.", "",
                  "Command, per rung: `pipe-robot tune RUNG --method cma --trials "
                  f"{next(iter(checks.values()))['trials']} --seeds {CROSS_CHECK_SEARCH_SEEDS[0]}-"
                  f"{CROSS_CHECK_SEARCH_SEEDS[-1]} --holdout-seeds {CROSS_CHECK_SEEDS[0]}-{CROSS_CHECK_SEEDS[-1]} "
                  "--out results/tuning/RUNG/check` (or all of them: "
                  "`python -m experiments.tuning --check-trials N`).", "",
                  f"They are compared on {len(CROSS_CHECK_SEEDS)} seeds because the objective's mean is driven by "
                  "a rung's worst episodes: one episode near failure moves the mean of 50 by tens of percent. "
                  f"Beside each change, its paired bootstrap {CHANGE_LEVEL:.0%} interval (episodes paired by "
                  "seed).", "",
                  f"| rung | shipped | second search | change | {CHANGE_LEVEL:.0%} interval | verdict |",
                  "|---|---|---|---|---|---|"]
        for rung, c in checks.items():
            change = c["vs_shipped"]
            low, high = c["vs_shipped_interval"]
            verdict = "passes" if change > -BEATEN else f"**fails**: beaten by {-change:.1%}"
            lines.append(f"| {rung} | {c['shipped_holdout']['objective']:.3g} | {c['holdout']['objective']:.3g} | "
                         f"{100 * change:+.1f}% | {100 * low:+.1f}% to {100 * high:+.1f}% | {verdict} |")
        lines += [f"| {rung} | – | – | – | – | not run yet |" for rung in unchecked]
        lines.append("")
    lines += ["## The tuned gains and their ranges", ""]
    for rung, s in single.items():
        lines += [f"### {rung}", "", "| searched | start | range | tuned |", "|---|---|---|---|"]
        for name, (low, high, kind) in s["ranges"].items():
            lines.append(f"| {name} | {_gain_cell(s['start_params'][name])} | [{low:.3g}, {high:.3g}] {kind} | "
                         f"{_gain_cell(s['best_params'][name])}{_edge(name, s['binding'])} |")
        if rung in PLACED_GAINS:
            placed = ", ".join(f"{rung}.{key} = {_gain_cell(v)}" for key, v in s["best"][rung].items())
            lines.append(f"\nThe gains these poles place: {placed}.")
        lines.append("")
    if pareto:
        lines += ["## RMSE against chattering: the fronts", "",
                  f"A two-objective study per rung (multi-objective TPE, {pareto_trials} trials, seed 0; same "
                  "seeds and ranges): normalized RMSE against chattering. Each front starts from the design "
                  "start and, second, from its rung's single-objective optimum: the star, the shipped gains, "
                  "which every front therefore reaches (`pipe-robot tune RUNG --pareto --start-from "
                  "STUDY`). Its other points are what the remaining trials found: with far fewer trials "
                  "than the single objective, a front is under-searched away from its star, and shows the "
                  "trade-off's shape rather than its limit.", "",
                  "![Pareto fronts of the rungs](figures/pareto.png)", "",
                  "Coverage C(row, column): the fraction of the column rung's front that the row rung's front "
                  "weakly dominates (1: the row's front dominates all of it).", "",
                  "| | " + " | ".join(pareto) + " |", "|---|" + "---|" * len(pareto)]
        for a, sa in pareto.items():
            cells = [("–" if a == b else f"{coverage(sa['front'], sb['front']):.2f}") for b, sb in pareto.items()]
            lines.append(f"| {a} | {' | '.join(cells)} |")
        lines.append("")
    lines += ["## The design rules (the start)", "",
              "1. **Closed-loop bandwidth.** Per joint, the surface rate K1 and the reaching rate K place the "
              "linear error dynamics at poles -K1 and -K; the terminal term (K2, exponent g, singularity-free patch "
              "mu) speeds the final convergence.",
              "2. **Observers faster than the loop.** The high-gain observer's double pole sqrt(a2)/eps is several "
              "times the fastest control pole; the disturbance observer's rate L sits between the two.",
              "3. **The rest of the ladder shares these poles.** CTC's kp = K1 K, kd = K1 + K; the PID places "
              "them on the nominal inertia with a slow third integrator pole (`baselines.gains.pid_from_modes`, "
              "the pair -K1, -K as omega = sqrt(K1 K), zeta = (K1 + K) / (2 omega)); LQR's weights place the "
              "same three poles through the return difference identity (`baselines.gains.lqr_weights_from_modes`); "
              "the fixed switching gain of smc, ntsmc and ntsmc_ndo is about twice the design case's M0^-1 d.", ""]
    return "\n".join(lines)


def change_interval(before: NDArray[np.float64], after: NDArray[np.float64],
                    level: float = CHANGE_LEVEL) -> tuple[float, float]:
    """The paired bootstrap interval (percentile, seeded) of the relative change of the mean
    objective from ``before`` to ``after``, their episodes paired by seed."""
    from scipy.stats import bootstrap

    def change(b: NDArray[np.float64], a: NDArray[np.float64], axis: int) -> NDArray[np.float64]:
        return a.mean(axis=axis) / b.mean(axis=axis) - 1

    found = bootstrap((before, after), change, paired=True, vectorized=True, confidence_level=level,
                      n_resamples=5000, method="percentile", rng=np.random.default_rng(0))
    return float(found.confidence_interval.low), float(found.confidence_interval.high)


def with_installed(rung: str, check: dict[str, Any]) -> dict[str, Any]:
    """The second search's summary, compared episode by episode with the gains installed now: a
    check study keeps the gains shipped when it first ran, which a retuning since has replaced."""
    sc = resolve_scenario("randomized")
    installed = evaluate_episodes(rung, None, sc, CROSS_CHECK_SEEDS)
    found = evaluate_episodes(rung, check["best"], sc, CROSS_CHECK_SEEDS)
    before, after = episode_objectives(installed), episode_objectives(found)
    return {**check, "shipped_holdout": score(installed), "holdout": score(found),
            "vs_shipped": float(after.mean() / before.mean() - 1),
            "vs_shipped_interval": change_interval(before, after)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--trials", type=int, default=TUNING_TRIALS)
    parser.add_argument("--pareto-trials", type=int, default=100)
    parser.add_argument("--check-trials", type=int, default=150, help="the second search's budget (0: none)")
    parser.add_argument("--rungs", default=",".join(RUNG_COORDINATES), help="comma-separated (default: every rung)")
    parser.add_argument("--out", type=Path, default=Path("results/tuning"))
    parser.add_argument("--install", action="store_true", help="then install the tuned gains into baselines/tuned/ "
                        "(python -m experiments.release gains)")
    parser.add_argument("--kept", action="store_true", help="run no search: read the kept studies (every rung's "
                        "tuning must be finished; a second search or a front not kept is reported as not run)")
    args = parser.parse_args()
    rungs = [r.strip() for r in args.rungs.split(",")]
    if args.kept:
        short = [r for r in rungs if kept(args.out / r / "single", args.trials) is None]
        if short:
            parser.error(f"--kept: no finished study of {args.trials} trials in {args.out}/RUNG/single for "
                         f"{', '.join(short)}")

    def study(rung: str, kind: str, trials: int, **options: Any) -> dict | None:
        """Run (or resume) a study of ``rung``; with ``--kept``, read it: None when not kept."""
        folder = args.out / rung / kind
        if args.kept:
            return kept(folder, trials)
        return tune(rung, "randomized", folder, trials=trials, progress=False, **options)

    single, pareto, checks, unchecked = {}, {}, {}, []
    for rung in rungs:
        single[rung] = cast(dict, study(rung, "single", args.trials))
        print(f"{rung}: {single[rung]['validation']}")
    if args.install:
        install_gains(args.out, list(single))
        default_gains.cache_clear()  # the checks below compare with the gains installed now
    for rung in rungs:
        if args.check_trials:
            check = study(rung, "check", args.check_trials, seeds=CROSS_CHECK_SEARCH_SEEDS, holdout=CROSS_CHECK_SEEDS,
                          method="cma")
            if check is None:
                unchecked.append(rung)
            else:
                checks[rung] = with_installed(rung, check)
        # each front starts from its rung's single-objective optimum too, so that it reaches it
        if args.pareto_trials and (front := study(rung, "pareto", args.pareto_trials, pareto=True,
                                                  start_from=study_best(args.out / rung / "single"))) is not None:
            pareto[rung] = front
    FIGURES.mkdir(exist_ok=True)
    objective = objectives({r: args.out / r / "single" for r in single})
    plot_convergence(single, objective, FIGURES / "tuning_convergence.png")
    if pareto:
        operating = {r: (s["validation"]["chattering"], s["validation"]["nrmse"]) for r, s in single.items()}
        plot_fronts({r: args.out / r / "pareto" for r in pareto}, operating, FIGURES / "pareto.png")
    by_budget = best_by_budget(objective, args.trials)
    both = gains_and_poles(other_coordinates(list(single)), objective)
    coordinates = over_gains_or_poles(both, args.trials)
    if coordinates:
        plot_over_gains_or_poles(both, args.trials, FIGURES / "tuning_coordinates.png")
    (DOCS / "TUNING.md").write_text(report(single, pareto, checks, args.trials, args.pareto_trials, tuple(unchecked),
                                           by_budget, coordinates))
    print(f"wrote {DOCS / 'TUNING.md'}" + (f" and installed the gains in {TUNED_DIR}" if args.install else ""))


if __name__ == "__main__":
    main()
