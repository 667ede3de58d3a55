"""Speed of PipeRobot-v0 against Gymnasium's Pendulum-v1 and SyncVectorEnv, in one process.

Targets (ratios measured in this one process, the reference and ours taking turns over several
rounds, the median ratio reported: whatever slows the computer slows both sides):
- a ``PipeRobot-v0`` step at its default decision period (10 control ticks) costs at most 2x a
  Pendulum-v1 step, and a ``PipeRobotResidual-v0`` step at most 3x;
- the native vector env (N = 1024, one tick per step) runs at least 1.6x faster on two threads
  than on one, reaches 1.2e6 env-ticks/s, and is at least 20x ``SyncVectorEnv`` of the same id.
All on the ``randomized`` preset: LuGre friction and every disturbance on.

The last table puts the kernel against the processor it runs on: floating-point operations per RK4 substep
(counted by hand from ``pipe_robot_env.kernel``), substeps per second on one thread, and the
fraction of one core's peak that makes.

    python benchmarks/bench_env.py [--quick] [--num-envs N] [--write]

``--write`` also puts the tables into docs/speed.md.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numba
import numpy as np
from timing import SPEED_PAGE, interleaved, median_ratio, median_time, per_call, write_section

import agents  # noqa: F401  (registers PipeRobotResidual-v0)

# Per RK4 substep with LuGre friction, from the code (before the compiler's common
# subexpressions): 2 bristle updates (23 each), 4 accelerations (36 each), 3 incremental
# rotations (18 each), the stages' velocities and the update (about 45), the forces (4).
FLOPS_PER_SUBSTEP = 2 * 23 + 4 * 36 + 3 * 18 + 45 + 4
LIBM_CALLS_PER_SUBSTEP = 6  # exp and expm1 per bristle, cos and sin of theta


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


def native(env_id: str, n: int, threads: int, decision_period: int | None = 1) -> Callable[[], object]:
    env = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", scenario="randomized",
                       decision_period=decision_period, num_threads=threads)
    return vector_stepper(env, n)


def core_peak() -> tuple[float, str] | None:
    """(peak double-precision flop/s of one core, how it was found), from /proc/cpuinfo."""
    try:
        info = Path("/proc/cpuinfo").read_text()
    except OSError:
        return None
    mhz = [float(line.split(":")[1]) for line in info.splitlines() if line.startswith("cpu MHz")]
    flags = next((line.split(":")[1].split() for line in info.splitlines() if line.startswith("flags")), [])
    if not mhz:
        return None
    # two fused multiply-add units, each 4 (AVX2) or 8 (AVX-512) doubles wide, 2 flops per FMA
    width, unit = (8, "AVX-512") if "avx512f" in flags else (4, "AVX2") if "avx2" in flags else (2, "SSE2")
    per_cycle = 2 * width * 2 if "fma" in flags or width == 8 else 2 * width
    return mhz[0] * 1e6 * per_cycle, f"{mhz[0] / 1e3:.2f} GHz x {per_cycle} flop/cycle ({unit}, FMA)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    parser.add_argument("--num-envs", type=int, default=1024)
    parser.add_argument("--write", action="store_true", help=f"also write the tables into {SPEED_PAGE.name}")
    args = parser.parse_args()
    repeats, calls = (2, 300) if args.quick else (7, 4000)
    n = args.num_envs
    threads = numba.config.NUMBA_NUM_THREADS

    pendulum = single_stepper(gym.make("Pendulum-v1"), np.zeros(1, np.float32))
    zero = np.zeros(2, np.float32)
    steppers = {
        "tick": single_stepper(gym.make("PipeRobot-v0", scenario="randomized", decision_period=1), zero),
        "default": single_stepper(gym.make("PipeRobot-v0", scenario="randomized"), zero),
        "residual": single_stepper(gym.make("PipeRobotResidual-v0", scenario="randomized"), zero),
    }
    rounds = interleaved({"pendulum": pendulum, **steppers}, dict.fromkeys(["pendulum", *steppers], calls), repeats)
    t_pendulum = median_time(rounds, "pendulum")
    t = {name: median_time(rounds, name) for name in steppers}
    ratio = {name: median_ratio(rounds, name, "pendulum") for name in steppers}

    vector_calls = max(calls // 200, 5)
    t_one = per_call(native("PipeRobot-v0", n, 1), vector_calls, repeats)
    t_all = per_call(native("PipeRobot-v0", n, threads), vector_calls, repeats)
    t_res_one = per_call(native("PipeRobotResidual-v0", n, 1, None), max(vector_calls // 5, 2), repeats)
    t_res_all = per_call(native("PipeRobotResidual-v0", n, threads, None), max(vector_calls // 5, 2), repeats)
    sync = gym.make_vec("PipeRobot-v0", num_envs=n, vectorization_mode="sync", scenario="randomized",
                        decision_period=1)
    t_sync = per_call(vector_stepper(sync, n), max(calls // 1000, 2), repeats)
    # the kernel's own pace: long decisions amortize the step's Python and its per-decision work
    t_ticks = per_call(native("PipeRobot-v0", n, 1, 10), vector_calls, repeats)

    lines: list[str] = []
    lines.append("| measurement (randomized preset: LuGre + all disturbances) | time per call | figure |")
    lines.append("|---|---|---|")
    lines.append(f"| Pendulum-v1 step (gym.make) | {t_pendulum * 1e6:.1f} us | 1.00x (the reference) |")
    lines.append(f"| PipeRobot-v0 step, 1 control tick (10 substeps) | {t['tick'] * 1e6:.1f} us | "
               f"{ratio['tick']:.2f}x Pendulum |")
    lines.append(f"| PipeRobot-v0 step, default decision period (10 ticks) | {t['default'] * 1e6:.1f} us | "
               f"{ratio['default']:.2f}x Pendulum (target <= 2x) |")
    lines.append(f"| PipeRobotResidual-v0 step, default decision period | {t['residual'] * 1e6:.1f} us | "
               f"{ratio['residual']:.2f}x Pendulum (target <= 3x) |")
    lines.append(f"| native vector env, N={n}, 1 tick, 1 thread | {t_one * 1e3:.2f} ms | {n / t_one:.3g} env-ticks/s |")
    lines.append(f"| native vector env, N={n}, 1 tick, {threads} threads | {t_all * 1e3:.2f} ms | {n / t_all:.3g} "
               f"env-ticks/s (target >= 1.2e6); {t_one / t_all:.2f}x one thread (target >= 1.6x on 2) |")
    lines.append(f"| residual native vector env, N={n}, 10 ticks, 1 / {threads} threads | {t_res_one * 1e3:.1f} / "
               f"{t_res_all * 1e3:.1f} ms | {10 * n / t_res_all:.3g} env-ticks/s; {t_res_one / t_res_all:.2f}x |")
    lines.append(f"| SyncVectorEnv, N={n}, 1 tick | {t_sync * 1e3:.1f} ms | {n / t_sync:.3g} env-ticks/s; "
               f"native is {t_sync / t_all:.1f}x (target >= 20x) |")

    substeps = gym.make("PipeRobot-v0", scenario="randomized").unwrapped.scenario.substeps
    per_substep = t_ticks / (n * 10 * substeps)
    rate = FLOPS_PER_SUBSTEP / per_substep
    lines.append("")
    lines.append("| the kernel against one core (N envs x 10 ticks per call, 1 thread) | figure |")
    lines.append("|---|---|")
    lines.append(f"| substeps per control tick | {substeps} |")
    lines.append("| flops per substep (hand count, LuGre) / libm calls | "
                 f"{FLOPS_PER_SUBSTEP} / {LIBM_CALLS_PER_SUBSTEP} |")
    lines.append("| time per substep, incl. the tick's reference, disturbances and reward | "
                 f"{per_substep * 1e9:.0f} ns |")
    lines.append(f"| flop rate | {rate / 1e9:.2f} GFLOP/s |")
    peak = core_peak()
    if peak is not None:
        lines.append(f"| fraction of one core's peak ({peak[1]}) | {rate / peak[0]:.1%} |")

    print("\n".join(lines))
    print(f"(single-env times: the median of {repeats} interleaved rounds of {calls} steps each; "
          "figures: the median of the rounds' ratios)")
    if args.write:
        write_section(SPEED_PAGE, "bench_env", lines)
        print(f"wrote the tables into {SPEED_PAGE}")


if __name__ == "__main__":
    main()
