"""Calibration of the ranges ``pipe-robot identify`` writes, on plants apart from the validation's.

The bootstrap over logs sees the scatter between logs, not the fit's bias (the static friction
law against the plant's LuGre friction, the filter at reversals), so its ranges alone hold the
truth far less often than their 95%. This draws its own plants from ``randomized``
(``IDENTIFICATION_CALIBRATION_PLANT_SEED``, logs from ``IDENTIFICATION_CALIBRATION_LOG_SEED``),
records and identifies them exactly as experiments/identify_validation.py does, and sets per
parameter a floor: each end of its range at least that far from the value (relative to the
value; the inclination's in rad). The floor is the smallest one whose ranges hold the truth on
``--coverage`` of these plants, the bootstrap's own range counting where it already holds it.
It writes the floors to ``evaluation/identify_calibration.json`` (read by ``identify``) and a
table; the rows as JSON go to experiments/results/:

    python -m experiments.identify_calibration --plants 60 --out docs/identify_calibration.md

The validation's plants are never seen here; their coverage is the test of these floors.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.identify import ABSOLUTE_FLOORS, CALIBRATION_FILE, floored_range
from evaluation.results import write_text_atomic
from experiments.identify_validation import PARAMETERS, show_width, validate_plant
from experiments.protocol import data_file
from pipe_robot_env.protocol import IDENTIFICATION_CALIBRATION_LOG_SEED, IDENTIFICATION_CALIBRATION_PLANT_SEED


def needed_floor(name: str, entry: dict[str, Any]) -> float:
    """The least floor whose range holds the truth: none if the bootstrap's range holds it."""
    if entry["covered_bootstrap"]:
        return 0.0
    scale = 1.0 if name in ABSOLUTE_FLOORS else abs(entry["value"])
    return abs(entry["value"] - entry["true"]) / scale


def floors(rows: list[dict[str, Any]], coverage: float) -> dict[str, float]:
    """Per parameter the smallest floor under which at least ``coverage`` of the rows' ranges hold the truth."""
    needed = {name: np.sort([needed_floor(name, r[name]) for r in rows]) for name in PARAMETERS}
    k = math.ceil(coverage * len(rows) - 1e-9)  # the k-th smallest need is met by k rows
    return {name: float(values[k - 1]) for name, values in needed.items()}


def calibrated(name: str, entry: dict[str, Any], floor: dict[str, float]) -> tuple[float, float]:
    """The row's bootstrap range with the floors applied (as ``Identification.interval`` does)."""
    low, high = entry["range_bootstrap"]
    return floored_range(name, entry["value"], low, high, floor)


def table(rows: list[dict[str, Any]], floor: dict[str, float]) -> str:
    """Markdown: per parameter the bias, the floor, the coverage and mean width before and after."""
    lines = ["| parameter | mean error (bias) | 95th pct. abs. error | floor | range holds truth: bootstrap / "
             "calibrated | mean range width: bootstrap / calibrated |", "|---|---|---|---|---|---|"]
    for name in PARAMETERS:
        errors = np.array([r[name]["error"] for r in rows])
        inclination = name in ABSOLUTE_FLOORS
        show = (lambda v: f"{math.degrees(v):.3g} deg") if inclination else (lambda v: f"{100 * v:.2f}%")
        ranges = [calibrated(name, r[name], floor) for r in rows]
        scale = [1.0 if inclination else r[name]["true"] for r in rows]
        covered = np.mean([lo <= r[name]["true"] <= hi for r, (lo, hi) in zip(rows, ranges, strict=True)])
        width = np.mean([(hi - lo) / s for (lo, hi), s in zip(ranges, scale, strict=True)])
        before = np.mean([r[name]["covered_bootstrap"] for r in rows])
        width_before = np.mean([r[name]["width_bootstrap"] for r in rows])
        lines.append(f"| {name} | {show(float(np.mean(errors)))} | {show(float(np.quantile(np.abs(errors), 0.95)))} | "
                     f"{show(floor[name])} | {before:.0%} / {covered:.0%} | {show_width(name, float(width_before))} / "
                     f"{show_width(name, float(width))} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--plants", type=int, default=60, help="calibration plants drawn from randomized (default 60)")
    parser.add_argument("--logs", type=int, default=6, help="logs per plant, as the validation's (default 6)")
    parser.add_argument("--seconds", type=float, default=10.0, help="length of each log [s] (default 10)")
    parser.add_argument("--bootstrap", type=int, default=100, help="bootstrap resamples (default 100)")
    parser.add_argument("--coverage", type=float, default=0.95,
                        help="share of the calibration plants each parameter's range must hold (default 0.95)")
    parser.add_argument("--out", default=None, help="markdown table to write (default: print only)")
    args = parser.parse_args(argv)
    if not 0.0 < args.coverage <= 1.0:
        parser.error(f"--coverage must be in (0, 1], got {args.coverage:g}")
    if args.plants * args.logs > 1000:
        parser.error(f"--plants x --logs must be at most 1000 (the log seed block), got {args.plants * args.logs}")
    rows = []
    tic = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        for i in range(args.plants):
            rows.append(validate_plant(i, args.logs, args.seconds, args.bootstrap, Path(folder),
                                       plant_seed=IDENTIFICATION_CALIBRATION_PLANT_SEED,
                                       log_seed=IDENTIFICATION_CALIBRATION_LOG_SEED))
            print(f"plant {i}: " + ", ".join(f"{n} {100 * rows[-1][n]['error']:+.2f}%" for n in PARAMETERS),
                  file=sys.stderr)
    floor = floors(rows, args.coverage)
    last = IDENTIFICATION_CALIBRATION_PLANT_SEED + args.plants - 1
    provenance = (f"{args.plants} plants from `randomized` (seeds {IDENTIFICATION_CALIBRATION_PLANT_SEED}-{last}, "
                  f"logs from seed {IDENTIFICATION_CALIBRATION_LOG_SEED}), {args.logs} logs of {args.seconds:g} s each "
                  "(antsmc_ndo at the identification's gains on the excitation reference, default encoders), "
                  f"{args.bootstrap} bootstrap resamples; "
                  f"floors for {args.coverage:.0%} coverage")
    command = (f"python -m experiments.identify_calibration --plants {args.plants} --logs {args.logs} "
               f"--seconds {args.seconds:g} --bootstrap {args.bootstrap} --coverage {args.coverage:g}"
               + (f" --out {args.out}" if args.out else ""))
    text = (f"# Identification: the ranges' floors\n\nGenerated by `{command}`. "
            f"{provenance}; {time.perf_counter() - tic:.0f} s.\n\n{table(rows, floor)}\n\nThe calibrated coverage "
            f"here is at least {args.coverage:.0%} by construction; the validation's plants test it.\n")
    print(text)
    if args.out:
        write_text_atomic(CALIBRATION_FILE, json.dumps(
            {"about": "Floors of the ranges pipe-robot identify writes: each end at least floor x |value| from the "
                      "value (the inclination's in rad); written by python -m experiments.identify_calibration.",
             "calibration": provenance, "floors": floor}, indent=1) + "\n")
        write_text_atomic(Path(args.out), text)
        write_text_atomic(data_file(args.out), json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
