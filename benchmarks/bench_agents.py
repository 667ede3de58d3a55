"""Speed of the shipped agents as controllers (``LearnedController.predict``, every 1 ms tick),
one env and batched, beside the tuned antsmc_ndo they build on, measured in one run. An
ensemble is also timed with its first member alone (the same controller, the policy cut to one
network): the two rows give the cost of averaging its members.

    python benchmarks/bench_agents.py [--quick] [--write]

The controllers take turns in each round; ``--write`` also puts the table into docs/speed.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from bench_controllers import observations  # noqa: E402
from timing import SPEED_PAGE, interleaved, median_ratio, median_time, write_section  # noqa: E402

from agents.registry import PRETRAINED_DESCRIPTIONS, make_controller  # noqa: E402

BATCH = 256


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer rounds (a smoke run)")
    parser.add_argument("--write", action="store_true", help=f"also write the table into {SPEED_PAGE.name}")
    args = parser.parse_args()
    rounds, calls = (2, 200) if args.quick else (5, 2000)
    one, batch = observations(1), observations(BATCH)
    rows = []
    for name in ("antsmc_ndo", *PRETRAINED_DESCRIPTIONS):
        rows.append((name, make_controller(name, "randomized", BATCH), make_controller(name, "randomized", 1)))
        policy = getattr(rows[-1][1], "policy", None)
        if policy is not None and len(policy.networks) > 1:  # an ensemble: also its first member alone
            cut = [make_controller(name, "randomized", n) for n in (BATCH, 1)]
            for controller in cut:
                controller.policy = dataclasses.replace(controller.policy, networks=controller.policy.networks[:1])
            rows.append((f"{name}, its first member alone", *cut))
    fns, counts = {}, {}
    for label, batched, single in rows:
        single.predict(one[0], episode_start=np.array([True]))  # type: ignore[attr-defined]
        batched.predict(batch, episode_start=np.ones(BATCH, dtype=bool))  # type: ignore[attr-defined]
        fns[f"{label} one"] = functools.partial(single.predict, one[0])  # type: ignore[attr-defined]
        fns[f"{label} batch"] = functools.partial(batched.predict, batch)  # type: ignore[attr-defined]
        counts[f"{label} one"], counts[f"{label} batch"] = calls, max(calls // 10, 5)
    measured = interleaved(fns, counts, rounds)
    lines = [f"| controller | one env, predict() per tick | N={BATCH}, predict() per tick "
             f"| against antsmc_ndo (N={BATCH}) |", "|---|---|---|---|"]
    for label, _, _ in rows:
        lines.append(f"| {label} | {median_time(measured, f'{label} one') * 1e6:.1f} us | "
                     f"{median_time(measured, f'{label} batch') * 1e3:.2f} ms | "
                     f"{median_ratio(measured, f'{label} batch', 'antsmc_ndo batch'):.2f}x |")
    print("\n".join(lines))
    print(f"(the median of {rounds} interleaved rounds; the last column: the median of the rounds' ratios)")
    if args.write:
        write_section(SPEED_PAGE, "bench_agents", lines)
        print(f"wrote the table into {SPEED_PAGE}")

if __name__ == "__main__":
    main()
