"""Speed of the classical controllers of the Numba kernel: one env per tick, and batched at N = 1024
(the MPC rungs' compute per tick is benchmarks/bench_mpc.py's).

Targets: antsmc_ndo costs at most 20 us per control tick for one env, and processes
at least 1e6 env-ticks per second batched (N = 1024): far inside the 1 ms budget of a 1 kHz loop.

    python benchmarks/bench_controllers.py [--quick]
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
from timing import per_call  # noqa: E402

from baselines import make_controller  # noqa: E402
from baselines.controllers import kernel_rungs  # noqa: E402


def observations(n: int) -> np.ndarray:
    """Real observations of the randomized preset (one tick in), so the laws take typical paths."""
    env = gym.make_vec("PipeRobot-v0", num_envs=n, vectorization_mode="vector_entry_point", scenario="randomized",
                       decision_period=1)
    obs, _ = env.reset(seed=0)
    obs, *_ = env.step(np.zeros((n, 2), np.float32))
    return obs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    args = parser.parse_args()
    repeats, calls = (2, 300) if args.quick else (7, 3000)
    one, batch = observations(1), observations(1024)
    print("| controller | one env, predict() per tick | N=1024, predict() per tick | env-ticks/s at N=1024 |")
    print("|---|---|---|---|")
    for name in kernel_rungs():
        single = make_controller(name, "randomized")
        batched = make_controller(name, "randomized", num_envs=1024)
        row = one[0]
        t_one = per_call(lambda: single.predict(row), calls, repeats)  # noqa: B023
        t_batch = per_call(lambda: batched.predict(batch), max(calls // 30, 5), repeats)  # noqa: B023
        print(f"| {name} | {t_one * 1e6:.1f} us | {t_batch * 1e3:.2f} ms | {1024 / t_batch:.3g} |")
    print("targets for antsmc_ndo: <= 20 us per tick for one env, >= 1e6 env-ticks/s at N=1024")


if __name__ == "__main__":
    main()
