"""The loop closed: antsmc_ndo tuned on an identified scenario against antsmc_ndo tuned on the
true plant, both judged on held-out episodes of the true plant.

One plant of the identification's validation (``identify_validation.plant_scenario``) is the
"real robot". It is recorded (six 10 s excitation logs) and identified with its arm mass given,
``--base randomized`` supplying the task: references, disturbances, lag range, encoder noise.
Two controllers are then tuned with ``evaluation.tuning.tune`` at the same small budget:

- on the identified scenario, where the controller's nominal model is the identified one and
  the plant is drawn from the identified ranges;
- on the true plant with its true values as the nominal model (the best the identification
  could hope to give).

Each is deployed where it belongs, on the true plant with its own nominal model, over
``--held-out`` episodes from ``IDENTIFICATION_HELD_OUT_SEED`` on. The mean nRMSE of the two is
reported, with their ratio.

    python -m experiments.identify_closed_loop --plant 0 --trials 16 --out docs/identify_closed_loop.md

``--work DIR`` keeps the logs, the identified scenario and the two studies in DIR, so that a
stopped run resumes where it stopped (a long budget takes hours); without it they live in a
temporary folder.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.episodes import episode_rows
from evaluation.identify import identify
from evaluation.record import record
from evaluation.results import write_text_atomic
from evaluation.tuning import tune
from experiments import identify_validation
from experiments.protocol import data_file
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plant", type=int, default=0, help="the validation's plant index (default 0)")
    parser.add_argument("--trials", type=int, default=16, help="tuning budget: trials per study (default 16)")
    parser.add_argument("--tune-seeds", type=int, default=6, help="episodes per trial (default 6)")
    parser.add_argument("--tune-seconds", type=float, default=5.0, help="episode length while tuning (default 5)")
    parser.add_argument("--held-out", type=int, default=20, help="held-out true-plant episodes (default 20)")
    parser.add_argument("--out", default=None, help="markdown to write (default: print only)")
    parser.add_argument("--work", type=Path, default=None,
                        help="keep the logs and studies here, and resume from them (default: a temporary folder)")
    args = parser.parse_args(argv)
    tic = time.perf_counter()
    recording, truth = identify_validation.plant_scenario(args.plant)
    seeds = tuple(TUNING_SEEDS[: args.tune_seeds])
    holdout = tuple(TUNING_HOLDOUT_SEEDS[: args.tune_seeds])
    held_out = list(range(IDENTIFICATION_HELD_OUT_SEED, IDENTIFICATION_HELD_OUT_SEED + args.held_out))
    work = tempfile.TemporaryDirectory() if args.work is None else contextlib.nullcontext(str(args.work))
    with work as tmp:
        folder = Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        identified_path = folder / "identified.yaml"
        if not identified_path.is_file():  # a resumed run identifies once
            logs = record(RUNG, recording, [IDENTIFICATION_LOG_SEED + 6 * args.plant + k for k in range(6)],
                          folder / "logs")
            identify([w["path"] for w in logs], identified_path, arm_mass=truth["m_arm"], base="randomized",
                     figure=False)
        identified = load_scenario(identified_path)
        true_nominal = NominalParams(
            robot=RobotParams(**{k: truth[k] for k in ("m_body", "m_arm", "inertia_arm", "l_com", "inclination")}),
            coulomb=(truth["coulomb[0]"], truth["coulomb[1]"]), viscous=(truth["viscous[0]"], truth["viscous[1]"]))
        oracle = task_on_plant(truth, recording, true_nominal)
        deployed = task_on_plant(truth, recording, identified.nominal)
        results: dict[str, Any] = {}
        for label, scenario, judged_on in (("identified", identified, deployed), ("true plant", oracle, oracle)):
            short = scenario.replace(episode_time=args.tune_seconds)
            tune(RUNG, short, folder / label.replace(" ", "_"), trials=args.trials, seeds=seeds, holdout=holdout,
                 progress=False)
            gains = str(folder / label.replace(" ", "_") / "gains.yaml")
            rows, _ = episode_rows(RUNG, judged_on, held_out, gains=gains)
            results[label] = {"nrmse": float(np.mean([r["nrmse"] for r in rows])),
                              "failures": int(sum(r["failed"] for r in rows))}
        for label, scenario in (("shipped gains, identified model", deployed), ("shipped gains, true values", oracle)):
            shipped, _ = episode_rows(RUNG, scenario, held_out)
            results[label] = {"nrmse": float(np.mean([r["nrmse"] for r in shipped])),
                              "failures": int(sum(r["failed"] for r in shipped))}
    ratio = results["identified"]["nrmse"] / results["true plant"]["nrmse"]
    lines = [f"Plant {args.plant} of the validation; {RUNG} tuned with `evaluation.tuning.tune`, {args.trials} trials "
             f"of {args.tune_seeds} episodes of {args.tune_seconds:g} s each (seeds {seeds[0]}-{seeds[-1]}); judged on "
             f"{args.held_out} held-out 10 s episodes of the true plant (seeds {held_out[0]}-{held_out[-1]}), "
             f"`randomized`'s references and disturbances; {time.perf_counter() - tic:.0f} s.", "",
             "| tuned on | controller's model | mean nRMSE on the true plant | failures |", "|---|---|---|---|"]
    models = {"identified": "identified", "true plant": "true values", "shipped gains, identified model": "identified",
              "shipped gains, true values": "true values"}
    for label, r in results.items():
        lines.append(f"| {label} | {models[label]} | {r['nrmse']:.4f} | {r['failures']} |")
    lines += ["", f"Tuned on the identified scenario / tuned on the true plant: {ratio:.3f} "
                  f"({100 * (ratio - 1):+.1f}%; target within 5%)."]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        write_text_atomic(Path(args.out), text)
        write_text_atomic(data_file(args.out), json.dumps(results, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
