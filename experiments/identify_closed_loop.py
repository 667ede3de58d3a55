"""The loop closed: antsmc_ndo tuned on an identified scenario against antsmc_ndo tuned on the
true plant, both judged on held-out episodes of the true plant.

One plant of the identification's validation (``identify_validation.plant_scenario``) is the
"real robot". It is recorded (six 10 s excitation logs) and identified with its arm mass given,
``--base randomized`` supplying the task: references, disturbances, lag range, encoder noise.
Three studies of ``evaluation.tuning.tune`` follow, at the same budget:

- on the identified scenario, where the controller's nominal model is the identified one and
  the plant is drawn from the identified ranges with the identified friction law;
- on the true plant, the controller's nominal model the identified one: what tuning on the
  robot itself gives, the same controller;
- on the true plant with its true values as the nominal model.

Each is deployed where it belongs, on the true plant with its own nominal model, over
``--held-out`` episodes from ``IDENTIFICATION_HELD_OUT_SEED`` on, and the first is compared with
the other two (ratios of mean nRMSE). So are antsmc_ndo at fixed gains (the recording's,
``experiments.protocol.IDENTIFICATION_GAINS``) and the shipped residual agent (``AGENT``, its
base's gains fixed in its policy), each deployed with either model: what the identified model
alone costs a controller that is not retuned. Each true-plant study's objective is also taken
at the identified study's gains: a study that scores better there is short of its optimum.

Several ``--plant`` indices repeat this per plant, into one table and one figure. A ratio's
95% interval is a paired bootstrap over the held-out episodes (both controllers meet the same
ones).

    python -m experiments.identify_closed_loop --plant 0 1 --trials 16 --out docs/identify_closed_loop.md

``--work DIR`` keeps each plant's logs, identified scenario and three studies in ``DIR/plantK``, so
that a stopped run resumes where it stopped (900 trials take about two and a half hours of one
core per plant); without it they live in a temporary folder.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.episodes import episode_rows
from evaluation.identify import identify
from evaluation.plots import pyplot, save_figure
from evaluation.record import record
from evaluation.results import write_text_atomic
from evaluation.tuning import CHATTER_WEIGHT, score, tune
from experiments import identify_validation
from experiments.protocol import IDENTIFICATION_GAINS, data_file
from pipe_robot_env.config import Range
from pipe_robot_env.params import RobotParams
from pipe_robot_env.presets import get_preset, load_scenario
from pipe_robot_env.protocol import (
    IDENTIFICATION_HELD_OUT_SEED,
    IDENTIFICATION_LOG_SEED,
    TUNING_HOLDOUT_SEEDS,
    TUNING_SEEDS,
)
from pipe_robot_env.scenario import NominalParams, PlantConfig, Scenario

RUNG = "antsmc_ndo"
AGENT = "residual_ppo"
"""The residual agent deployed on the true plant, its base given either model."""
TARGET = 0.05
"""The loop is closed when tuning on the identified scenario is within 5% of tuning on the truth."""
BOOTSTRAP = 2000
SAME_MODEL = "true plant, identified model"
STUDIES = {"identified": "identified", SAME_MODEL: "true_plant_identified_model", "true plant": "true_plant"}
"""Each study's folder: tuned on the identified scenario, on the true plant with the identified
model, on the true plant with the true values."""
LABELS = {"identified": "identified", SAME_MODEL: "identified", "true plant": "true values",
          "fixed gains, identified model": "identified",
          "fixed gains, true values": "true values", f"{AGENT}, identified model": "identified",
          f"{AGENT}, true values": "true values"}
"""Each result's label and the nominal model its controller is given."""


def task_on_plant(truth: dict[str, float], recording: Scenario, nominal: NominalParams) -> Scenario:
    """``randomized``'s task (references, disturbances, noise) on the one true plant, the
    controller given ``nominal``."""
    base = get_preset("randomized")
    robot = nominal.robot

    def fixed(name: str) -> Range:
        u = truth[name] / float(getattr(robot, name)) - 1.0
        return Range.relative(u, u)

    plant = PlantConfig(m_body=fixed("m_body"), m_arm=fixed("m_arm"), inertia_arm=fixed("inertia_arm"),
                        l_com=fixed("l_com"), inclination=Range.fixed(truth["inclination"]),
                        inclination_error=recording.plant.inclination_error)
    return base.replace(name="true_plant", nominal=nominal, plant=plant, friction=recording.friction,
                        actuators=recording.actuators)


def close_loop(plant: int, folder: Path, args: argparse.Namespace) -> dict[str, Any]:
    """Plant ``plant`` recorded, identified, tuned three ways and judged: per label its held-out
    episodes' nRMSE, chattering and failures; per study its convergence; and the ratios."""
    recording, truth = identify_validation.plant_scenario(plant)
    seeds = tuple(TUNING_SEEDS[: args.tune_seeds])
    holdout = tuple(TUNING_HOLDOUT_SEEDS[: args.tune_seeds])
    held_out = list(range(IDENTIFICATION_HELD_OUT_SEED, IDENTIFICATION_HELD_OUT_SEED + args.held_out))
    folder.mkdir(parents=True, exist_ok=True)
    identified_path = folder / "identified.yaml"
    if not identified_path.is_file():  # a resumed run identifies once
        logs = record(RUNG, recording, [IDENTIFICATION_LOG_SEED + 6 * plant + k for k in range(6)], folder / "logs",
                      gains=str(IDENTIFICATION_GAINS))
        identify([w["path"] for w in logs], identified_path, arm_mass=truth["m_arm"], base="randomized",
                 figure=False)
    identified = load_scenario(identified_path)
    true_nominal = NominalParams(
        robot=RobotParams(**{k: truth[k] for k in ("m_body", "m_arm", "inertia_arm", "l_com", "inclination")}),
        coulomb=(truth["coulomb[0]"], truth["coulomb[1]"]), viscous=(truth["viscous[0]"], truth["viscous[1]"]))
    oracle = task_on_plant(truth, recording, true_nominal)
    deployed = task_on_plant(truth, recording, identified.nominal)
    results: dict[str, Any] = {}
    studies: dict[str, Any] = {}

    def judged(rows: list[dict[str, Any]]) -> dict[str, Any]:
        return {"nrmse": [float(r["nrmse"]) for r in rows], "chattering": [float(r["chattering"]) for r in rows],
                "failures": int(sum(r["failed"] for r in rows))}

    for label, scenario, judged_on in (("identified", identified, deployed), (SAME_MODEL, deployed, deployed),
                                       ("true plant", oracle, oracle)):
        summary = tune(RUNG, scenario.replace(episode_time=args.tune_seconds), folder / STUDIES[label],
                       trials=args.trials, seeds=seeds, holdout=holdout, progress=False)
        studies[label] = {k: summary[k] for k in ("trials", "validation", "last_third_improvement", "trial_seconds")}
        results[label] = judged(episode_rows(RUNG, judged_on, held_out,
                                             gains=str(folder / STUDIES[label] / "gains.yaml"))[0])
        if label != "identified":  # a true-plant study that scores better at these gains is short of its optimum
            rows = episode_rows(RUNG, scenario.replace(episode_time=args.tune_seconds), list(seeds),
                                gains=str(folder / STUDIES["identified"] / "gains.yaml"))[0]
            studies[label]["at_identified_gains"] = score(rows)["objective"]
    for label, scenario in (("fixed gains, identified model", deployed), ("fixed gains, true values", oracle)):
        results[label] = judged(episode_rows(RUNG, scenario, held_out, gains=str(IDENTIFICATION_GAINS))[0])
    for label, scenario in ((f"{AGENT}, identified model", deployed), (f"{AGENT}, true values", oracle)):
        results[label] = judged(episode_rows(AGENT, scenario, held_out)[0])

    def ratio(a: str, b: str) -> dict[str, float]:
        return ratio_interval(results[a]["nrmse"], results[b]["nrmse"], seed=plant)

    return {"plant": plant, "seeds": list(seeds), "held_out": held_out, "results": results, "studies": studies,
            "ratios": {"same model": ratio("identified", SAME_MODEL), "true values": ratio("identified", "true plant"),
                       AGENT: ratio(f"{AGENT}, identified model", f"{AGENT}, true values")}}


def ratio_interval(identified: list[float], true_plant: list[float], seed: int) -> dict[str, float]:
    """The ratio of the two mean nRMSEs and its 95% paired-bootstrap interval over the episodes."""
    a, b = np.asarray(identified), np.asarray(true_plant)
    picks = np.random.default_rng(seed).integers(0, len(a), size=(BOOTSTRAP, len(a)))
    ratios = a[picks].mean(axis=1) / b[picks].mean(axis=1)
    low, high = np.quantile(ratios, [0.025, 0.975])
    return {"ratio": float(a.mean() / b.mean()), "ratio_low": float(low), "ratio_high": float(high)}


RATIOS = {"same model": ("C2", "o", f"{RUNG}: tuned on identified / on true plant, same model"),
          "true values": ("C3", "D", f"{RUNG}: tuned on identified / on true plant with true values"),
          AGENT: ("C4", "s", f"{AGENT}: identified model / true values")}
"""The figure's ratios: colour, marker and legend of each."""
NAMES = {"identified": f"{RUNG} tuned on the identified scenario", SAME_MODEL: f"{RUNG} tuned on the true plant",
         "true plant": f"{RUNG} tuned on the true plant", "fixed gains, identified model": f"{RUNG}, fixed gains",
         "fixed gains, true values": f"{RUNG}, fixed gains", f"{AGENT}, identified model": AGENT,
         f"{AGENT}, true values": AGENT}
"""Each result's controller, as the table names it (its model in the next column)."""


def plot(plants: list[dict[str, Any]], out: Path) -> Path:
    """Left, per plant, the held-out mean nRMSE of each result with its episodes' standard error;
    right, the ratios with their intervals, against the target band."""
    plt = pyplot()
    fig, (bars, ratios) = plt.subplots(1, 2, figsize=(5.5 + 2.4 * len(plants), 4.2),
                                       gridspec_kw={"width_ratios": [2, 1]})
    width = 0.84 / len(LABELS)
    where = np.arange(len(plants))
    for k, label in enumerate(LABELS):
        nrmse = [np.asarray(p["results"][label]["nrmse"]) for p in plants]
        errors = [x.std(ddof=1) / np.sqrt(len(x)) for x in nrmse]
        tuned = label in STUDIES
        at = where + (k - (len(LABELS) - 1) / 2) * width
        heights = [x.mean() for x in nrmse]
        for x, height, error, p in zip(at, heights, errors, plants, strict=True):
            bars.text(x, height + error + 0.01, f"{np.mean(p['results'][label]['chattering']):.1f}", ha="center",
                      va="bottom", fontsize=6.5, rotation=90)
        bars.bar(at, heights, width, yerr=errors,
                 capsize=2, color="C2" if label == SAME_MODEL else "C0" if LABELS[label] == "identified" else "C1",
                 alpha=1.0 if tuned else 0.5, hatch=None if tuned else ".." if label.startswith("fixed") else "//",
                 label=f"{NAMES[label]}, {LABELS[label]} model")
    names = [f"plant {p['plant']}" for p in plants]
    bars.set_xticks(where, names)
    bars.set_ylabel("mean nRMSE on the true plant")
    bars.set_title("held-out episodes of the true plant (above each bar: its chattering [1/s])", fontsize=9)
    bars.set_ylim(0, bars.get_ylim()[1] * 1.12)
    bars.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2)
    ratios.axhspan(1 - TARGET, 1 + TARGET, color="0.9", label="target: within 5%")
    ratios.axhline(1.0, color="0.5", lw=0.8)
    ends = []
    for k, (key, (color, marker, legend)) in enumerate(RATIOS.items()):
        r = [p["ratios"][key] for p in plants]
        value = np.array([x["ratio"] for x in r])
        spread = [value - [x["ratio_low"] for x in r], [x["ratio_high"] for x in r] - value]
        ratios.errorbar(where + 0.15 * (k - 1), value, yerr=spread, fmt=marker, capsize=3, color=color, label=legend)
        ends += [x["ratio_low"] for x in r] + [x["ratio_high"] for x in r]
    ratios.set_xticks(where, names)
    ratios.set_xlim(-0.6, len(plants) - 0.4)
    ratios.set_ylim(min(1 - 1.5 * TARGET, min(ends) - 0.02), max(1 + 1.5 * TARGET, max(ends) + 0.02))
    ratios.set_title("ratios of mean nRMSE, 95% intervals", fontsize=10)
    ratios.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.08))
    fig.suptitle("The loop closed: controllers from the identified model against the truth, on the true plant",
                 fontsize=11)
    return save_figure(fig, out)


def _interval(r: dict[str, float]) -> str:
    return f"{r['ratio']:.3f} ({r['ratio_low']:.3f}-{r['ratio_high']:.3f})"


def page(plants: list[dict[str, Any]], args: argparse.Namespace, figure: Path | None) -> str:
    first = plants[0]
    command = (f"python -m experiments.identify_closed_loop --plant {' '.join(str(p['plant']) for p in plants)} "
               f"--trials {args.trials} --tune-seeds {args.tune_seeds} --tune-seconds {args.tune_seconds:g} "
               f"--held-out {args.held_out}" + (f" --out {args.out}" if args.out else ""))
    lines = ["# Identification: the loop closed", "",
             f"Generated by `{command}` (`--work DIR` keeps the studies and resumes them). "
             f"Plants {', '.join(str(p['plant']) for p in plants)} of the validation; {RUNG} tuned with "
             f"`evaluation.tuning.tune`, {args.trials} trials of {args.tune_seeds} episodes of {args.tune_seconds:g} s "
             f"each (seeds {first['seeds'][0]}-{first['seeds'][-1]}); judged on {args.held_out} held-out 10 s "
             f"episodes of the true plant (seeds {first['held_out'][0]}-{first['held_out'][-1]}), `randomized`'s "
             "references and disturbances.", "",
             "| plant | controller | its nominal model | mean nRMSE on the true plant | chattering [1/s] "
             f"| objective (nRMSE + {CHATTER_WEIGHT:g} s x chattering) | failures |", "|---|---|---|---|---|---|---|"]
    for p in plants:
        for label, r in p["results"].items():
            nrmse, chattering = np.mean(r["nrmse"]), np.mean(r["chattering"])
            lines.append(f"| {p['plant']} | {NAMES[label]} | {LABELS[label]} | {nrmse:.4f} | {chattering:.3g} "
                         f"| {nrmse + CHATTER_WEIGHT * chattering:.3f} | {r['failures']} |")
    lines += ["", "Tuned on the identified scenario against tuned on the true plant, each deployed on the true plant "
                  "(ratios of mean nRMSE, 95% paired-bootstrap intervals over the held-out episodes):", "",
              "| plant | with the same (identified) model | within 5% | against the true values as the model "
              f"| {AGENT}: identified model / true values |", "|---|---|---|---|---|"]
    for p in plants:
        same = p["ratios"]["same model"]
        verdict = "yes" if abs(same["ratio"] - 1) <= TARGET else "no"
        lines.append(f"| {p['plant']} | {_interval(same)} | {verdict} | {_interval(p['ratios']['true values'])} | "
                     f"{_interval(p['ratios'][AGENT])} |")
    lines += ["", "The studies (a true-plant study that scores better at the identified study's gains than at its own "
                  "best is short of its optimum):", "",
              "| plant | study | best validation objective | its objective at the identified study's gains "
              "| last third improved | trial compute [min] |", "|---|---|---|---|---|---|"]
    for p in plants:
        for label, s in p["studies"].items():
            crossed = f"{s['at_identified_gains']:.4f}" if "at_identified_gains" in s else "–"
            lines.append(f"| {p['plant']} | {label} | {s['validation']['objective']:.4f} | {crossed} "
                         f"| {100 * s['last_third_improvement']:.2g}% | {s['trial_seconds'] / 60:.1f} |")
    if figure is not None:
        lines += ["", f"![the loop closed, per plant]({figure.parent.name}/{figure.name})"]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plant", type=int, nargs="+", default=[0],
                        help="the validation's plant indices (default 0)")
    parser.add_argument("--trials", type=int, default=16, help="tuning budget: trials per study (default 16)")
    parser.add_argument("--tune-seeds", type=int, default=6, help="episodes per trial (default 6)")
    parser.add_argument("--tune-seconds", type=float, default=5.0, help="episode length while tuning (default 5)")
    parser.add_argument("--held-out", type=int, default=20, help="held-out true-plant episodes (default 20)")
    parser.add_argument("--out", default=None, help="markdown to write, with its figure (default: print only)")
    parser.add_argument("--work", type=Path, default=None,
                        help="keep each plant's logs and studies in WORK/plantK, and resume from them "
                             "(default: a temporary folder)")
    args = parser.parse_args(argv)
    if len(set(args.plant)) != len(args.plant) or min(args.plant) < 0:
        parser.error(f"--plant takes distinct indices >= 0, got {' '.join(map(str, args.plant))}")
    if args.held_out < 2:
        parser.error(f"--held-out must be >= 2 for the ratio's interval, got {args.held_out}")
    work = tempfile.TemporaryDirectory() if args.work is None else contextlib.nullcontext(str(args.work))
    with work as tmp:
        plants = [close_loop(plant, Path(tmp) / f"plant{plant}", args) for plant in args.plant]
    figure = None if args.out is None else plot(plants, Path(args.out).parent / "figures" / "identify_closed_loop.png")
    text = page(plants, args, figure)
    print(text)
    if args.out:
        write_text_atomic(Path(args.out), text)
        write_text_atomic(data_file(args.out), json.dumps(plants, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
