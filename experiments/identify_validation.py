"""Validation of ``pipe-robot identify`` on the env as the real robot.

Draws plants from the ``randomized`` preset (masses, inertia, centre of mass, inclination,
inclination error, LuGre friction scale, actuator lag), records on each, with the default
encoders (noise 1e-5 m and rad, no quantization) and no external disturbance (an
identification run on a bench or a quiet pipe), ``--logs`` episodes of the ``excitation``
reference under antsmc_ndo built on the nominal model (at the fixed
``experiments.protocol.IDENTIFICATION_GAINS``), identifies them with the arm's mass given
(weighed: the dynamics cannot separate it from the centre of mass and the inertia), and writes a
table of the errors per parameter and of how often the reported ranges hold the true values:
the calibrated ranges ``identify`` writes, and the bootstrap's alone (their floors come from
other plants, experiments/identify_calibration.py).

    python -m experiments.identify_validation --plants 20 --out docs/identify_validation.md

Targets: masses within 2%; arm inertia, centre of mass and Coulomb levels within 5%; true
values inside the ranges in at least 90% of cases.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.identify import CALIBRATION_FILE, identify_logs
from evaluation.record import record
from evaluation.results import write_text_atomic
from experiments.protocol import IDENTIFICATION_GAINS, data_file
from pipe_robot_env.config import Range
from pipe_robot_env.core import BatchCore
from pipe_robot_env.presets import get_preset
from pipe_robot_env.protocol import IDENTIFICATION_LOG_SEED, IDENTIFICATION_PLANT_SEED
from pipe_robot_env.robot_log import read_log
from pipe_robot_env.scenario import DisturbanceConfig, PlantConfig, Scenario, SensorConfig

TOLERANCES = {"m_body": 0.02, "l_com": 0.05, "inertia_arm": 0.05, "coulomb[0]": 0.05, "coulomb[1]": 0.05}
"""Relative error targets (m_arm is given, so its error is zero by construction)."""
INCLINATION_TOLERANCE = math.radians(0.5)
"""Absolute target on the inclination [rad] (the issue names none: half a degree)."""
PARAMETERS = ("m_body", "l_com", "inertia_arm", "inclination", "coulomb[0]", "coulomb[1]", "viscous[0]",
              "viscous[1]")
KINDS = ("_bootstrap", "")
"""The row keys' suffixes of the bootstrap's ranges alone and of the calibrated ones."""


def plant_scenario(index: int, plant_seed: int = IDENTIFICATION_PLANT_SEED) -> tuple[Scenario, dict[str, float]]:
    """Plant ``index`` of the block from ``plant_seed``: one draw of ``randomized`` made the only
    plant of a scenario (excitation reference, default encoders, no disturbance), and its true values."""
    base = get_preset("randomized")
    core = BatchCore(base, 1)
    drawn = core.reset_env(0, np.random.default_rng(plant_seed + index))
    p = dict(zip(("m_body", "m_arm", "inertia_arm", "l_com", "inclination", "gravity"), drawn["params"], strict=True))
    nominal = base.nominal.robot
    fixed = {name: Range.relative(p[name] / float(getattr(nominal, name)) - 1.0,
                                  p[name] / float(getattr(nominal, name)) - 1.0)
             for name in ("m_body", "m_arm", "inertia_arm", "l_com")}
    error = drawn["inclination_told"] - p["inclination"]
    plant = PlantConfig(**fixed, inclination=Range.fixed(p["inclination"]), inclination_error=Range.fixed(error))
    scale = drawn["friction_scale"]
    friction = dataclasses.replace(base.friction, scale=Range.relative(scale - 1.0, scale - 1.0))
    actuators = dataclasses.replace(base.actuators, time_constant=Range.fixed(drawn["actuator_lag"]))
    sc = base.replace(name=f"plant_{index}", plant=plant, friction=friction, disturbances=DisturbanceConfig(),
                      sensors=SensorConfig(), actuators=actuators,
                      reference=dataclasses.replace(base.reference, kind="excitation"),
                      initial_error_x=Range.fixed(0.0), initial_error_theta=Range.fixed(0.0))
    truth = {k: float(p[k]) for k in ("m_body", "m_arm", "inertia_arm", "l_com", "inclination")}
    for j in range(2):
        truth[f"coulomb[{j}]"] = scale * base.friction.coulomb[j]
        truth[f"viscous[{j}]"] = scale * base.friction.viscous[j]
    return sc, truth


def validate_plant(index: int, logs: int, seconds: float, bootstrap: int, folder: Path,
                   plant_seed: int = IDENTIFICATION_PLANT_SEED,
                   log_seed: int = IDENTIFICATION_LOG_SEED) -> dict[str, Any]:
    """Record, identify and compare one plant: per parameter the estimate, the truth, the
    relative (inclination: absolute) error, and the calibrated range and the bootstrap's alone,
    each with whether it holds the truth and its width (relative to the truth; inclination: rad)."""
    sc, truth = plant_scenario(index, plant_seed)
    seeds = [log_seed + logs * index + k for k in range(logs)]
    written = record("antsmc_ndo", sc, seeds, folder / f"plant_{index}", episode_time=seconds,
                     gains=str(IDENTIFICATION_GAINS))
    ident = identify_logs([read_log(w["path"]) for w in written], arm_mass=truth["m_arm"], bootstrap=bootstrap)
    row: dict[str, Any] = {"plant": index, "model": ident.fit.model, "failed_logs": sum(w["failed"] for w in written),
                           "inclination_deg": math.degrees(truth["inclination"])}
    for name in PARAMETERS:
        value, true = ident.values[name], truth[name]
        scale = 1.0 if name == "inclination" else true
        row[name] = {"value": value, "true": true, "error": (value - true) / scale}
        for key, calibrated in (("", True), ("_bootstrap", False)):
            lo, hi = ident.interval(name, calibrated=calibrated)
            row[name] |= {f"range{key}": [lo, hi], f"covered{key}": bool(lo <= true <= hi),
                          f"width{key}": (hi - lo) / scale}
    return row


def show_width(name: str, width: float) -> str:
    """A range's width: in degrees for the inclination, in percent of the truth otherwise."""
    return f"{math.degrees(width):.3g} deg" if name == "inclination" else f"{100 * width:.3g}%"


def table(rows: list[dict[str, Any]]) -> str:
    """Markdown: per parameter the mean and worst error, the share within target, and for the
    bootstrap's ranges and the calibrated ones how often they hold the truth and their mean width."""
    lines = ["| parameter | target | mean abs. error | worst error | within target | range holds truth: bootstrap "
             "/ calibrated | mean range width: bootstrap / calibrated |", "|---|---|---|---|---|---|---|"]
    for name in PARAMETERS:
        errors = np.array([r[name]["error"] for r in rows])
        covered = "{:.0%} / {:.0%}".format(*(np.mean([r[name][f"covered{k}"] for r in rows]) for k in KINDS))
        width = " / ".join(show_width(name, float(np.mean([r[name][f"width{k}"] for r in rows]))) for k in KINDS)
        if name == "inclination":
            target, fmt, limit = f"{math.degrees(INCLINATION_TOLERANCE):g} deg", "{:.3g} deg", INCLINATION_TOLERANCE
            mean, worst = (fmt.format(math.degrees(v)) for v in (np.mean(np.abs(errors)), np.max(np.abs(errors))))
        else:
            limit = TOLERANCES.get(name, math.inf)
            target = f"{100 * limit:g}%" if name in TOLERANCES else "-"
            mean, worst = f"{100 * np.mean(np.abs(errors)):.2f}%", f"{100 * np.max(np.abs(errors)):.2f}%"
        within = f"{np.mean(np.abs(errors) <= limit):.0%}" if math.isfinite(limit) else "-"
        lines.append(f"| {name} | {target} | {mean} | {worst} | {within} | {covered} | {width} |")
    before, after = (np.mean([r[n][f"covered{k}"] for r in rows for n in PARAMETERS]) for k in KINDS)
    lines.append(f"\nOver all {len(PARAMETERS)} parameters and {len(rows)} plants the calibrated range holds the "
                 f"true value in {after:.0%} of cases (the bootstrap's alone: {before:.0%}).")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plants", type=int, default=20, help="plants drawn from randomized (default 20)")
    parser.add_argument("--logs", type=int, default=6, help="logs per plant (default 6)")
    parser.add_argument("--seconds", type=float, default=10.0, help="length of each log [s] (default 10)")
    parser.add_argument("--bootstrap", type=int, default=100, help="bootstrap resamples (default 100)")
    parser.add_argument("--out", default=None, help="markdown table to write (default: print only)")
    args = parser.parse_args(argv)
    rows = []
    tic = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        for i in range(args.plants):
            rows.append(validate_plant(i, args.logs, args.seconds, args.bootstrap, Path(folder)))
            print(f"plant {i}: " + ", ".join(f"{n} {100 * rows[-1][n]['error']:+.2f}%" for n in TOLERANCES),
                  file=sys.stderr)
    calibration = json.loads(CALIBRATION_FILE.read_text())["calibration"]
    command = (f"python -m experiments.identify_validation --plants {args.plants} --logs {args.logs} "
               f"--seconds {args.seconds:g} --bootstrap {args.bootstrap}" + (f" --out {args.out}" if args.out else ""))
    text = ("# Identification: validation on plants of randomized\n\n"
            f"Generated by `{command}`. {args.plants} plants from `randomized`, {args.logs} logs of {args.seconds:g} s "
            "each (antsmc_ndo at the "
            "identification's gains on the excitation reference, default encoders), "
            f"{args.bootstrap} bootstrap resamples; "
            f"{time.perf_counter() - tic:.0f} s. The ranges' floors were calibrated on {calibration}.\n\n"
            f"{table(rows)}\n")
    print(text)
    if args.out:
        write_text_atomic(Path(args.out), text)
        write_text_atomic(data_file(args.out), json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
