"""Regenerate docs/worst/: every controller's worst case on the randomized preset at one budget,
beside as many random episodes, and the cross-check: does controller A's worst case break B?

    python -m experiments.worst_case [--budget 294] [--controllers pid,antsmc_ndo] [--workers 2]
    python -m experiments.worst_case --update residual_ppo,pure_ppo   # after retraining those agents

The searches run as ``pipe-robot falsify NAMES --budget B --out results/worst`` does (and resume
from it); the page and the figures go to docs/worst/, the cases to experiments/results/worst/.
``--update`` searches only the controllers it names, keeps every other one's record from
experiments/results/worst/, and replays the
whole cross-check; the page says when each controller's search ran.
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import shutil
import time
from pathlib import Path

import numpy as np

from agents.registry import all_controllers
from evaluation.episodes import episode_rows
from evaluation.falsify import Search, cost, falsify_all
from evaluation.plots import pyplot, save_figure
from experiments.protocol import DOCS, RESULTS, WORST_CASE_SEED
from pipe_robot_env.presets import load_scenario

TARGET = DOCS / "worst"
CASES = RESULTS / "worst"
"""Each controller's worst case (NAME.yaml, a scenario) and its search's record (NAME.json)."""
SCENARIO = "randomized"
SHOWN = (("plant.inclination", "inclination [deg]", 180 / math.pi), ("plant.m_body", "body mass [%]", 100),
         ("friction.scale", "friction [%]", 100), ("disturbances.constant_x", "constant force [N]", 1),
         ("disturbances.step_x", "force step [N]", 1), ("disturbances.impact_x", "impact peak [N]", 1),
         ("actuators.time_constant", "lag [ms]", 1000), ("reference.kind", "reference", None),
         ("reference.frequency_theta", "arm freq. [Hz]", 1))
"""The worst case's parameters the page's table shows (path, heading, factor); the YAML has them all."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--budget", type=int, default=294, help="episodes per search (default 294: 21 generations)")
    parser.add_argument("--controllers", default=None, help="comma-separated (default: the whole registry)")
    parser.add_argument("--workers", type=int, default=None, help="worker processes (default: the cores)")
    parser.add_argument("--out", default="results/worst", help="where the searches write (default results/worst)")
    parser.add_argument("--update", default=None,
                        help="comma-separated: search only these again and keep the others' records")
    args = parser.parse_args()
    names = list(all_controllers()) if args.controllers is None else args.controllers.split(",")
    searched = names if args.update is None else args.update.split(",")
    kept = [] if args.update is None else [n for n in names if n not in searched]
    record = {n: CASES / f"{n}.json" for n in kept}
    unknown = [n for n in searched if n not in names] + [n for n in kept if not record[n].is_file()]
    if unknown:
        parser.error(f"--update: no record to keep or controller to search for {', '.join(unknown)} "
                     f"(records: {CASES}; controllers: {', '.join(names)})")
    records = {n: json.loads(path.read_text()) for n, path in record.items()}
    if any(r["episodes"] != args.budget // r["popsize"] * r["popsize"] for r in records.values()):
        parser.error(f"--update: the kept records ran another budget than --budget {args.budget}")
    start = time.perf_counter()
    searches = [Search(name, SCENARIO, args.budget, str(Path(args.out) / name), seed=WORST_CASE_SEED)
                for name in searched]
    found = {s["controller"]: {**s, "searched_on": str(datetime.date.today())}
             for s in falsify_all(searches, workers=args.workers)}
    if args.update is None:  # a full regeneration keeps nothing of the last one
        for folder in (TARGET, CASES):
            if folder.exists():
                shutil.rmtree(folder)
    CASES.mkdir(parents=True, exist_ok=True)
    (TARGET / "figures").mkdir(parents=True, exist_ok=True)
    for name, s in found.items():
        shutil.copyfile(Path(s["out"]) / "worst.yaml", CASES / f"{name}.yaml")
        shutil.copyfile(Path(s["out"]) / "progress.png", TARGET / "figures" / f"progress_{name}.png")
        (CASES / f"{name}.json").write_text(json.dumps(s, indent=1))
    summaries = [found[n] if n in found else records[n] for n in names]
    cross = {a: {b: _replay(b, CASES / f"{a}.yaml") for b in names} for a in names}
    seconds = time.perf_counter() - start
    _bars(summaries, TARGET / "figures" / "worst_vs_random.png")
    page = _page(summaries, cross, args.budget, seconds)
    (TARGET / "README.md").write_text(page)
    print(f"wrote {TARGET / 'README.md'} ({seconds:.0f} s)")


def _replay(controller: str, case: Path) -> dict:
    row = episode_rows(controller, load_scenario(case), [WORST_CASE_SEED])[0][0]
    return {"cost": cost(row, load_scenario(case).episode_time), "failed": row["failed"]}


def _cell(value: float, failed: bool) -> str:
    return f"✗ {value:.0f}" if failed else f"{value:.3g}"


def _page(summaries: list[dict], cross: dict, budget: int, seconds: float) -> str:
    names = [s["controller"] for s in summaries]
    s0 = summaries[0]
    searching = sum(s["search"]["seconds"] + s["random"]["seconds"] for s in summaries)
    lines = [
        "# Worst cases: each controller against its own falsification search",
        "",
        f"Generated by `python -m experiments.worst_case --budget {budget}` ({datetime.date.today()}), which runs "
        f"`pipe-robot falsify {','.join(names)} --scenario {SCENARIO} --budget {budget} --out results/worst`: "
        f"{searching:.0f} s of episodes for the searches (the records' wall times, summed over resumed runs), then "
        f"{seconds:.0f} s for the run that wrote this page (the searches it ran, each resumed search's check of its "
        "record, and the cross-check). "
        "The table's last column says when each search ran: a controller changed since (new weights or gains) is "
        "searched again by `--update NAME`, which keeps the other records.",
        "",
        f"Each search is CMA-ES over the {s0['dimensions']} random quantities of the `{SCENARIO}` preset (population "
        f"{s0['popsize']}, {s0['generations']} generations: {s0['episodes']} episodes of 10 s, "
        f"episode seed {WORST_CASE_SEED}). "
        f"The baseline is as many plain random episodes of the preset (seeds 1-{s0['episodes']}). The cost is the "
        "episode's nRMSE (1 = 1 mm and 5 mrad RMSE); a failed episode (✗) scores its error at the envelope, 225, "
        "plus the fraction of the horizon it lost. Every controller gets the same budget and the same episode seed.",
        "",
        "| controller | worst cost, search | worst cost, random | search / random | search's worst: RMSE x [mm]"
        " / θ [mrad] | wall time search / random [s] | searched on |",
        "|---|---|---|---|---|---|---|",
    ]
    for s in summaries:
        w, r = s["search"], s["random"]
        rmse = "failed at {:.2f} s ({})".format(w["failure_time"], w["termination_reason"]) if w["failed"] else \
            f"{1000 * w['rmse_x']:.2f} / {1000 * w['rmse_theta']:.1f}"
        lines.append(f"| {s['controller']} | {_cell(w['cost'], w['failed'])} | {_cell(r['cost'], r['failed'])} | "
                     f"{w['cost'] / r['cost']:.2f} | {rmse} | {w['seconds']:.0f} / {r['seconds']:.0f} | "
                     f"{s['searched_on']} |")
    lines += ["", "![worst case found by the search and by random episodes](figures/worst_vs_random.png)", "",
              "## The worst cases", "",
              "Some of the parameters of each search's worst case (all of them are pinned in "
              "`experiments/results/worst/NAME.yaml`):", "",
              "| controller | " + " | ".join(h for _, h, _ in SHOWN) + " |", "|---" * (len(SHOWN) + 1) + "|"]
    for s in summaries:
        p = s["search"]["parameters"]
        cells = [str(p[path]) if factor is None else f"{float(p[path]) * factor:.3g}" if path in p else "-"
                 for path, _, factor in SHOWN]
        lines.append(f"| {s['controller']} | " + " | ".join(cells) + " |")
    lines += ["", "Replay one (the cost is the same, bit for bit):", "", "```bash",
              f"pipe-robot evaluate --scenario experiments/results/worst/{names[0]}.yaml --controllers {names[0]} "
              f"--seeds {WORST_CASE_SEED}-{WORST_CASE_SEED} --out results/replay", "```", "",
              "## Cross-check: does one controller's worst case break another?", "",
              "Row: whose worst case; column: the controller run on it (same episode seed). Cost as above; "
              "the diagonal is each search's own result.", "",
              "| worst case of | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for a in names:
        cells = []
        for b in names:
            c = _cell(cross[a][b]["cost"], cross[a][b]["failed"])
            cells.append(f"**{c}**" if a == b else c)
        lines.append(f"| {a} | " + " | ".join(cells) + " |")
    lines += ["", "## Progress of each search", ""]
    lines += [f"![{n}](figures/progress_{n}.png)" for n in names]
    return "\n".join(lines) + "\n"


def _bars(summaries: list[dict], path: Path) -> None:
    names = [s["controller"] for s in summaries]
    x = np.arange(len(names))
    fig, ax = pyplot().subplots(figsize=(8, 3.8))
    bars = ((-0.2, "search", "CMA-ES search", "C3"), (0.2, "random", "random episodes", "C0"))
    for offset, key, label, color in bars:
        ax.bar(x + offset, [s[key]["cost"] for s in summaries], 0.4, label=label, color=color)
    ax.axhline(225, color="k", ls=":", lw=1, label="failure")
    ax.set_yscale("log")
    ax.set_xticks(x, names, rotation=20)
    ax.set_ylabel("worst cost (nRMSE)")
    ax.set_title(f"worst case of {summaries[0]['episodes']} episodes on {SCENARIO}")
    ax.legend(fontsize=8)
    save_figure(fig, path)


if __name__ == "__main__":
    main()
