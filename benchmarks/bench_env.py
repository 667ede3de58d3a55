"""Speed of PipeRobot-v0 against Gymnasium's Pendulum-v1 and SyncVectorEnv, in one process.

Targets: a single step() with LuGre friction and all disturbances on (the
``randomized`` preset) costs at most 2x a Pendulum-v1 step; the native vector env reaches
5e5 env-steps/s at N = 1024 on one core and 20x SyncVectorEnv of the same id.
A step here is one control tick (``decision_period=1``) unless said otherwise.

    python benchmarks/bench_env.py [--quick]
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable

# one core, as the target says; must be set before NumPy loads its BLAS
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
from timing import per_call  # noqa: E402

import pipe_robot_env  # noqa: E402, F401


def single_stepper(env: gym.Env, action: np.ndarray) -> Callable[[], object]:
    env.reset(seed=0)

    def step() -> object:
        result = env.step(action)
        if result[2] or result[3]:
            env.reset()
        return result

    step()
    return step


def vector_stepper(env: gym.vector.VectorEnv, n: int) -> Callable[[], object]:
    env.reset(seed=0)
    actions = np.zeros((n, 2), np.float32)
    env.step(actions)
    return lambda: env.step(actions)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    parser.add_argument("--num-envs", type=int, default=1024)
    args = parser.parse_args()
    repeats, calls = (2, 500) if args.quick else (7, 4000)
    n = args.num_envs

    pendulum = single_stepper(gym.make("Pendulum-v1"), np.zeros(1, np.float32))
    ours_tick = single_stepper(gym.make("PipeRobot-v0", scenario="randomized", decision_period=1),
                               np.zeros(2, np.float32))
    ours_default = single_stepper(gym.make("PipeRobot-v0", scenario="randomized"), np.zeros(2, np.float32))
    t_pendulum = per_call(pendulum, calls, repeats)
    t_tick = per_call(ours_tick, calls, repeats)
    t_default = per_call(ours_default, calls, repeats)

    native = vector_stepper(gym.make_vec("PipeRobot-v0", num_envs=n, vectorization_mode="vector_entry_point",
                                         scenario="randomized", decision_period=1), n)
    sync = vector_stepper(gym.make_vec("PipeRobot-v0", num_envs=n, vectorization_mode="sync",
                                       scenario="randomized", decision_period=1), n)
    t_native = per_call(native, max(calls // 200, 5), repeats)
    t_sync = per_call(sync, max(calls // 1000, 2), repeats)

    print("| measurement (randomized preset: LuGre + all disturbances) | time per call | figure |")
    print("|---|---|---|")
    print(f"| Pendulum-v1 step (gym.make) | {t_pendulum * 1e6:.1f} us | 1.00x |")
    print(f"| PipeRobot-v0 step, 1 control tick (10 substeps) | {t_tick * 1e6:.1f} us | "
          f"{t_tick / t_pendulum:.2f}x Pendulum (target <= 2x) |")
    print(f"| PipeRobot-v0 step, default decision period (10 ticks) | {t_default * 1e6:.1f} us | "
          f"{t_default / t_pendulum:.2f}x Pendulum |")
    print(f"| native vector env, N={n}, 1 tick | {t_native * 1e3:.2f} ms | "
          f"{n / t_native:.3g} env-steps/s (target >= 5e5) |")
    print(f"| SyncVectorEnv, N={n}, 1 tick | {t_sync * 1e3:.1f} ms | {n / t_sync:.3g} env-steps/s; "
          f"native is {t_sync / t_native:.1f}x (target >= 20x) |")


if __name__ == "__main__":
    main()
