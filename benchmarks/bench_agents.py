"""Speed of the shipped agents as controllers (``LearnedController.predict``, every 1 ms tick),
one env and batched, beside the tuned antsmc_ndo they build on, measured in one run. An
ensemble is also timed with its first member alone (the same controller, the policy cut to one
network): the two rows give the cost of averaging its members.

    python benchmarks/bench_agents.py [--quick]
"""

from __future__ import annotations

import argparse
import dataclasses
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from bench_controllers import observations  # noqa: E402
from timing import per_call  # noqa: E402

from agents.registry import PRETRAINED_DESCRIPTIONS, make_controller  # noqa: E402

BATCH = 256


def tick_costs(controller: object, single: object, one: np.ndarray, batch: np.ndarray, calls: int,
               repeats: int) -> tuple[float, float]:
    """Seconds per predict() tick for one env and for BATCH envs (ticks cycle through decisions)."""
    start_one, start_batch = np.array([True]), np.ones(BATCH, dtype=bool)
    single.predict(one[0], episode_start=start_one)  # type: ignore[attr-defined]
    controller.predict(batch, episode_start=start_batch)  # type: ignore[attr-defined]
    t_one = per_call(lambda: single.predict(one[0]), calls, repeats)  # type: ignore[attr-defined]
    t_batch = per_call(lambda: controller.predict(batch), max(calls // 10, 5), repeats)  # type: ignore[attr-defined]
    return t_one, t_batch


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    args = parser.parse_args()
    repeats, calls = (2, 200) if args.quick else (5, 2000)
    one, batch = observations(1), observations(BATCH)
    print(f"| controller | one env, predict() per tick | N={BATCH}, predict() per tick "
          f"| against antsmc_ndo (N={BATCH}) |")
    print("|---|---|---|---|")
    reference = None
    for name in ("antsmc_ndo", *PRETRAINED_DESCRIPTIONS):
        rows = [(name, make_controller(name, "randomized", BATCH), make_controller(name, "randomized", 1))]
        policy = getattr(rows[0][1], "policy", None)
        if policy is not None and len(policy.networks) > 1:  # an ensemble: also its first member alone
            cut = [make_controller(name, "randomized", n) for n in (BATCH, 1)]
            for controller in cut:
                controller.policy = dataclasses.replace(controller.policy, networks=controller.policy.networks[:1])
            rows.append((f"{name}, its first member alone", *cut))
        for label, batched, single in rows:
            t_one, t_batch = tick_costs(batched, single, one, batch, calls, repeats)
            reference = reference or t_batch
            print(f"| {label} | {t_one * 1e6:.1f} us | {t_batch * 1e3:.2f} ms | {t_batch / reference:.2f}x |")


if __name__ == "__main__":
    main()
