"""From ``results.jsonl`` to ``summary.csv`` and ``report.md``."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.metrics import ERROR_SCALE, MEASURED
from evaluation.results import group, read_results, write_atomic
from evaluation.stats import CVAR_LEVEL, cvar, paired, summarize
from evaluation.suites import ERROR_BOUND, STRESS_AXES

METRICS = ("nrmse", "rmse_x", "rmse_theta", "max_err_x", "max_err_theta", "iae_x", "iae_theta", "itae_x", "itae_theta",
           "settling_x", "settling_theta", "energy", "chattering", "saturation", "ndo_rmse_x", "ndo_rmse_theta")
# what the report's tables show: metric, scale, header
COLUMNS = (("rmse_x", 1e3, "RMSE x [mm]"), ("rmse_theta", 1e3, "RMSE θ [mrad]"), ("max_err_x", 1e3, "max x [mm]"),
           ("max_err_theta", 1e3, "max θ [mrad]"), ("settling_x", 1.0, "settle x [s]"), ("energy", 1.0, "energy [s]"),
           ("chattering", 1.0, "chatter [1/s]"), ("saturation", 100.0, "sat. [%]"))
COMPARED = ("rmse_x", "rmse_theta", "chattering")
CVAR_METRIC = f"nrmse_cvar{round(100 * CVAR_LEVEL)}"
"""summary.csv's row of the worst tail: CVaR of the normalized RMSE over the episodes."""


def _values(rows: list[dict[str, Any]], key: str) -> list[float]:
    return [float("nan") if r.get(key) is None else float(r[key]) for r in rows]


def write_summary(rows: list[dict[str, Any]], path: Path) -> None:
    def write(tmp: Path) -> None:
        with tmp.open("w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["scenario", "controller", "episodes", "failures", "metric", "n", "mean", "std", "median",
                             "ci_low", "ci_high"])
            for (scenario, controller), items in group(rows).items():
                fails = sum(r["failed"] for r in items)
                for key in METRICS:
                    if all(r.get(key) is None for r in items):
                        continue
                    s = summarize(_values(items, key))
                    writer.writerow([scenario, controller, len(items), fails, key, s["n"], s["mean"], s["std"],
                                     s["median"], s["ci_low"], s["ci_high"]])
                writer.writerow([scenario, controller, len(items), fails, CVAR_METRIC, len(items),
                                 cvar(_values(items, "nrmse")), "", "", "", ""])
                # compute time: one measurement per job, its spread over the timed ticks
                first = items[0]
                if all(k in first for k in MEASURED):
                    writer.writerow([scenario, controller, len(items), fails, "compute_us_per_tick", 1,
                                     first["compute_us_mean"], "", first["compute_us_per_tick"],
                                     first["compute_us_p10"], first["compute_us_p90"]])

    write_atomic(path, write)


def _fmt(x: float) -> str:
    return "–" if not np.isfinite(x) else f"{x:.3g}"


def robustness_margins(rows: list[dict[str, Any]]) -> dict[str, dict[str, float | None]]:
    """Per stress axis and controller: the first severity (in sweep order) at which the controller
    fails an episode or its mean RMSE leaves ``ERROR_BOUND``; None if it holds the whole sweep."""
    margins: dict[str, dict[str, float | None]] = {}
    for axis, (_, values, _) in STRESS_AXES.items():
        axis_rows = [r for r in rows if r.get("axis") == axis]
        if not axis_rows:
            continue
        margins[axis] = {}
        for controller in sorted({r["controller"] for r in axis_rows}):
            first = None
            for value in values:
                at = [r for r in axis_rows if r["controller"] == controller and r["severity"] == value]
                if not at:
                    continue
                failed = any(r["failed"] for r in at)
                over = (np.mean(_values(at, "rmse_x")) > ERROR_BOUND[0]
                        or np.mean(_values(at, "rmse_theta")) > ERROR_BOUND[1])
                if failed or over:
                    first = value
                    break
            margins[axis][controller] = first
    return margins


@dataclass(frozen=True)
class Standing:
    """One controller on one scenario, as the verdicts weigh it."""

    nrmse: float
    """Mean normalized RMSE over the episodes (failures scored at the envelope)."""
    tail: float
    """CVaR of the normalized RMSE: the mean of the worst ``CVAR_LEVEL`` of the episodes."""
    chattering: float
    failures: int
    episodes: int


def standings(rows: list[dict[str, Any]]) -> dict[str, dict[str, Standing]]:
    """Scenario -> controller -> its standing, in the order the rows name them."""
    out: dict[str, dict[str, Standing]] = {}
    for (scenario, controller), items in group(rows).items():
        nrmse = _values(items, "nrmse")
        out.setdefault(scenario, {})[controller] = Standing(
            float(np.mean(nrmse)), cvar(nrmse), float(np.nanmean(_values(items, "chattering"))),
            sum(bool(r["failed"]) for r in items), len(items))
    return out


def winner(per: dict[str, Standing], key: str) -> str | None:
    """The controller of least ``key`` among those that fail no episode; None when every one fails some."""
    clean = {c: getattr(s, key) for c, s in per.items() if s.failures == 0}
    return min(clean, key=clean.__getitem__) if clean else None


def verdicts(rows: list[dict[str, Any]]) -> list[str]:
    """One line per scenario: who tracks best on average and in the worst tail, among the
    controllers that fail no episode; a scenario where every controller fails some episodes
    crowns no one."""
    tail = f"CVaR{round(100 * CVAR_LEVEL)}"
    lines = ["## Verdicts", "",
             f"Among the controllers that fail no episode: the lowest mean normalized RMSE, and the lowest {tail} "
             f"(the mean of the worst {CVAR_LEVEL:.0%} of the episodes: the worst case a user should expect).", ""]
    per_scenario = standings(rows)
    for scenario, per in per_scenario.items():
        best, safest = winner(per, "nrmse"), winner(per, "tail")
        if best is None or safest is None:
            fewest = min(per, key=lambda c: per[c].failures)
            lines.append(f"- **{scenario}**: every controller fails some episodes (fewest: {fewest}, "
                         f"{per[fewest].failures}/{per[fewest].episodes}): no winner.")
            continue
        failing = [c for c, s in per.items() if s.failures]
        text = f"- **{scenario}**: best on average {best} (nRMSE {per[best].nrmse:.3g})"
        text += (f", also in the worst tail ({tail} {per[best].tail:.3g})" if safest == best else
                 f"; in the worst tail {safest} ({tail} {per[safest].tail:.3g}, against {per[best].tail:.3g})")
        lines.append(text + (f"; {', '.join(failing)} fail{'s' if len(failing) == 1 else ''} episodes."
                             if failing else "."))
    return lines + sweep_verdicts(per_scenario) + [""]


def sweep_verdicts(per_scenario: dict[str, dict[str, Standing]]) -> list[str]:
    """For each sweep (scenarios named ``FAMILY/LEVEL``, three levels or more, as ``standings``
    gives them): whose mean nRMSE varies least and most across the levels (its worst level
    over its best), among the controllers that fail no episode at any level."""
    families: dict[str, list[str]] = {}
    for scenario in per_scenario:
        if "/" in scenario:
            families.setdefault(scenario.rsplit("/", 1)[0], []).append(scenario)
    lines = []
    for family, levels in families.items():
        clean = [c for c in per_scenario[levels[0]]
                 if all(c in per_scenario[lv] and per_scenario[lv][c].failures == 0 for lv in levels)]
        if len(levels) < 3 or len(clean) < 2:
            continue
        spread = {c: [per_scenario[lv][c].nrmse for lv in levels] for c in clean}
        ratio = {c: max(v) / min(v) for c, v in spread.items()}
        least, most = (f"{c} (nRMSE {min(spread[c]):.3g} to {max(spread[c]):.3g}, {ratio[c]:.1f}x)"
                       for c in (min(ratio, key=ratio.__getitem__), max(ratio, key=ratio.__getitem__)))
        lines.append(f"- **{family}** (levels {levels[0].rsplit('/', 1)[1]} to {levels[-1].rsplit('/', 1)[1]}): "
                     f"the least sensitive {least}, the most {most}, among the {len(clean)} controllers "
                     "that complete every level.")
    return ([""] + lines) if lines else []


def overview(rows: list[dict[str, Any]]) -> list[str]:
    """Scenario x controller: the headline RMSE (x / θ) and the failures, then the worst tail
    and the chattering; the best per scenario among the controllers that fail no episode in bold."""
    groups = group(rows)
    per_scenario = standings(rows)
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    tail = f"CVaR{round(100 * CVAR_LEVEL)}"
    lines = ["## Overview", "",
             "Mean RMSE x [mm] / θ [mrad] over the seeds, with the failed episodes (✗ failed/episodes). A failed "
             "episode scores the envelope bound (250 mm / 1000 mrad) from its failure to the end, so it can never "
             "look better than a completed one. **Bold**: the lowest mean normalized RMSE of the scenario "
             f"(RMSE / ({ERROR_SCALE[0] * 1e3:g} mm, {ERROR_SCALE[1] * 1e3:g} mrad), averaged over the joints) among "
             "the controllers that fail no episode (none where every one fails some).", "",
             "| scenario | " + " | ".join(controllers) + " |", "|---|" + "---|" * len(controllers)]
    for scenario, per in per_scenario.items():
        best = winner(per, "nrmse")
        cells = []
        for c in controllers:
            items = groups.get((scenario, c))
            if not items:
                cells.append("")
                continue
            text = (f"{_fmt(1e3 * np.mean(_values(items, 'rmse_x')))} / "
                    f"{_fmt(1e3 * np.mean(_values(items, 'rmse_theta')))}")
            text = f"**{text}**" if c == best else text
            cells.append(text + (f" ✗ {per[c].failures}/{per[c].episodes}" if per[c].failures else ""))
        lines.append(f"| {scenario} | {' | '.join(cells)} |")
    lines += ["", f"The worst tail and the smoothness: {tail} of the normalized RMSE (the mean of the worst "
              f"{CVAR_LEVEL:.0%} of the episodes) / mean chattering [1/s]. **Bold**: the lowest {tail} among the "
              "controllers that fail no episode.", "",
              "| scenario | " + " | ".join(controllers) + " |", "|---|" + "---|" * len(controllers)]
    for scenario, per in per_scenario.items():
        safest = winner(per, "tail")
        cells = [f"{'**' if c == safest else ''}{_fmt(per[c].tail)}{'**' if c == safest else ''} / "
                 f"{_fmt(per[c].chattering)}" if c in per else "" for c in controllers]
        lines.append(f"| {scenario} | {' | '.join(cells)} |")
    return lines + [""]


def _compute_cell(items: list[dict[str, Any]]) -> str:
    first = items[0]
    if not all(k in first for k in MEASURED):
        return "–"
    return (f"{_fmt(first['compute_us_mean'])} ({_fmt(first['compute_us_per_tick'])} [{_fmt(first['compute_us_p10'])}, "
            f"{_fmt(first['compute_us_p90'])}])")


def _failure_cell(items: list[dict[str, Any]]) -> str:
    failed = [r for r in items if r["failed"]]
    if not failed:
        return f"0/{len(items)}"
    reasons = sorted({r.get("termination_reason") or "failed" for r in failed})
    first = min(r["failure_time"] for r in failed)
    return f"{len(failed)}/{len(items)} ({', '.join(reasons)}; first at {first:.2f} s)"


def write_report(rows: list[dict[str, Any]], path: Path, reference: str, title: str, figures: list[str]) -> None:
    groups = group(rows)
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    seeds = sorted({r["seed"] for r in rows})
    lines = [f"# {title}", "", *verdicts(rows),
             f"{len(rows)} episodes: {len(scenarios)} scenarios x {len(controllers)} controllers x {len(seeds)} seeds "
             f"({seeds[0]}..{seeds[-1]}). Every controller acts every 1 ms tick on the true plant; metrics on the "
             "true state over the whole horizon of each episode; a failed episode is scored from its failure on as "
             "if its error sat at the envelope bound and its torques at their limits. Cells: mean [95% bootstrap "
             "interval of the mean]. energy = ∫Σ(τ/τmax)² dt; chatter = total variation of τ/τmax per second "
             "(of the ticks survived); settle = time after which |e_x| stays below 2 mm (– when some episode never "
             "settles); compute = the controller's wall time per env and tick, after a warm-up: the mean over "
             "the ticks of the batch (median [10th, 90th percentile]).", ""]
    lines += overview(rows)
    for scenario in scenarios:
        lines += [f"## {scenario}", "",
                  "| controller | " + " | ".join(c[2] for c in COLUMNS) + " | compute [us/tick] | failures |",
                  "|---|" + "---|" * (len(COLUMNS) + 2)]
        for controller in controllers:
            items = groups.get((scenario, controller))
            if not items:
                continue
            cells = []
            for key, scale, _ in COLUMNS:
                v = [x * scale for x in _values(items, key)]
                if key.startswith("settling") and any(not np.isfinite(x) for x in v):
                    cells.append("–")
                    continue
                s = summarize(v)
                cells.append(f"{_fmt(s['mean'])} [{_fmt(s['ci_low'])}, {_fmt(s['ci_high'])}]")
            lines.append(f"| {controller} | {' | '.join(cells)} | {_compute_cell(items)} | {_failure_cell(items)} |")
        ref_items = groups.get((scenario, reference))
        if ref_items and len(controllers) > 1:
            lines += ["", f"Paired against `{reference}` on the same seeds (relative change of the mean, 95% interval; "
                      "win = lower):", "", "| controller | " + " | ".join(COMPARED) + " |",
                      "|---|" + "---|" * len(COMPARED)]
            by_seed = {r["seed"]: r for r in ref_items}
            for controller in controllers:
                items = groups.get((scenario, controller))
                if controller == reference or not items:
                    continue
                cells = []
                for key in COMPARED:
                    mine = [r for r in items if r["seed"] in by_seed]
                    p = paired(_values(mine, key), [by_seed[r["seed"]].get(key) or float("nan") for r in mine])
                    cells.append(f"{p['relative_mean']:+.0%} [{p['relative_ci_low']:+.0%}, "
                                 f"{p['relative_ci_high']:+.0%}], win {p['win_rate']:.0%}")
                lines.append(f"| {controller} | {' | '.join(cells)} |")
        lines.append("")
    margins = robustness_margins(rows)
    if margins:
        lines += ["## Robustness margins", "",
                  f"The first severity at which a controller fails an episode or its mean RMSE exceeds "
                  f"{ERROR_BOUND[0] * 1e3:g} mm / {ERROR_BOUND[1] * 1e3:g} mrad (— : it holds the whole sweep).", "",
                  "| axis | " + " | ".join(controllers) + " |", "|---|" + "---|" * len(controllers)]
        for axis, per in margins.items():
            cells = ["—" if per.get(c) is None else f"{per[c]:g}" for c in controllers]
            lines.append(f"| {axis}: {STRESS_AXES[axis][0]} | {' | '.join(cells)} |")
        lines.append("")
    if figures:
        lines += ["## Figures", ""] + [f"![{Path(f).stem}]({f})" for f in figures] + [""]
    write_atomic(path, lambda p: p.write_text("\n".join(lines)))


def write_outputs(out: Path, reference: str = "antsmc_ndo", title: str = "Evaluation") -> Path:
    """summary.csv, figures/ and report.md of an evaluation folder, from its results.jsonl."""
    from evaluation.plots import make_figures

    results = out / "results.jsonl"
    if not results.is_file():
        raise ValueError(f"{out} holds no results.jsonl (run pipe-robot evaluate first)")
    rows = read_results(results)
    if not rows:
        raise ValueError(f"{results} is empty")
    write_summary(rows, out / "summary.csv")
    figures = make_figures(out, rows)
    report = out / "report.md"
    write_report(rows, report, reference, title, figures)
    return report
