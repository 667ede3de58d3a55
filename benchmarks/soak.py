"""Soak test: millions of random-action steps of the native vector env, counting what must
never happen.

For each preset (``hard`` and ``randomized``) and env id (``PipeRobot-v0``, whose random
torques end episodes within tens of steps at the envelope, and ``PipeRobotResidual-v0``, whose
base controller keeps tracking under random residuals, so that episodes also run to their
truncation): non-finite observations and rewards,
observations outside the observation space, terminations without a reason, and the growth of
resident memory from after the first steps to the end (read from ``/proc/self/statm``).
Exits 1 if any count is non-zero or memory grew by more than ``--max-growth-mb``.

    python benchmarks/soak.py [--quick] [--steps N] [--num-envs N] [--env-ids A,B]

A step is one decision of one env (the default ``decision_period``, 10 control ticks).
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
from collections import Counter

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402

import agents  # noqa: E402, F401  (registers PipeRobotResidual-v0)
from pipe_robot_env import TERMINATION_REASONS  # noqa: E402

PRESETS = ("hard", "randomized")
_PAGE = os.sysconf("SC_PAGE_SIZE")


def rss_mb() -> float:
    """Resident set size now [MB]."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * _PAGE / 2**20


def soak(env_id: str, preset: str, steps: int, num_envs: int, seed: int) -> dict[str, float]:
    env = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point", scenario=preset)
    space = env.single_observation_space
    bound = space.high[0]
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    calls = max(1, steps // num_envs)
    counts: Counter[str] = Counter()
    start_rss = None
    tic = time.perf_counter()
    for k in range(calls):
        if k == min(10, calls - 1):  # after the first steps: buffers and compiled code are in place
            start_rss, tic = rss_mb(), time.perf_counter()
        actions = rng.uniform(-1.5, 1.5, (num_envs, 2)).astype(np.float32)
        obs, rewards, terminated, truncated, info = env.step(actions)
        finite_obs = np.isfinite(obs).all(axis=1)
        counts["non_finite_obs"] += int((~finite_obs).sum())
        counts["non_finite_reward"] += int((~np.isfinite(rewards)).sum())
        counts["obs_outside_space"] += int((finite_obs & (np.abs(obs) > bound).any(axis=1)).sum())
        reasons = info["termination_reason"]
        counts["terminated_without_reason"] += int((terminated & (reasons == 0)).sum())
        counts["reason_without_termination"] += int((~terminated & (reasons != 0)).sum())
        for code in np.flatnonzero(np.bincount(reasons[terminated], minlength=len(TERMINATION_REASONS))):
            counts[f"terminated:{TERMINATION_REASONS[code]}"] += int((reasons[terminated] == code).sum())
        counts["truncated"] += int((truncated & ~terminated).sum())
    seconds = time.perf_counter() - tic
    end_rss = rss_mb()
    env.close()
    return {"steps": calls * num_envs, **counts, "rss_start_mb": start_rss or end_rss, "rss_end_mb": end_rss,
            "rss_growth_mb": end_rss - (start_rss or end_rss), "steps_per_s": (calls - 10) * num_envs / seconds}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="20,000 steps per preset (a CI-sized run)")
    parser.add_argument("--steps", type=int, default=2_000_000, help="env steps per preset (default 2,000,000)")
    parser.add_argument("--num-envs", type=int, default=256)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--env-ids", default="PipeRobot-v0,PipeRobotResidual-v0")
    parser.add_argument("--max-growth-mb", type=float, default=20.0, help="allowed resident memory growth [MB]")
    args = parser.parse_args()
    steps = 20_000 if args.quick else args.steps
    bad = False
    for env_id, preset in [(e, p) for e in args.env_ids.split(",") for p in PRESETS]:
        result = soak(env_id, preset, steps, args.num_envs, args.seed)
        ends = ", ".join(f"{k.split(':')[1]} {v}" for k, v in sorted(result.items()) if k.startswith("terminated:"))
        print(f"{env_id} on {preset}: {result['steps']:,} env steps at {result['steps_per_s']:,.0f}/s; "
              f"truncated {result.get('truncated', 0):,}, terminated: {ends or 'none'}")
        print(f"  non-finite obs {result.get('non_finite_obs', 0)}, non-finite rewards "
              f"{result.get('non_finite_reward', 0)}, obs outside the space {result.get('obs_outside_space', 0)}, "
              f"terminations without a reason {result.get('terminated_without_reason', 0)}, "
              f"reasons without a termination {result.get('reason_without_termination', 0)}")
        print(f"  resident memory {result['rss_start_mb']:.1f} MB -> {result['rss_end_mb']:.1f} MB "
              f"(growth {result['rss_growth_mb']:+.1f} MB)", flush=True)
        bad |= any(result.get(k, 0) for k in ("non_finite_obs", "non_finite_reward", "obs_outside_space",
                                               "terminated_without_reason", "reason_without_termination"))
        bad |= result["rss_growth_mb"] > args.max_growth_mb
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory {peak:.1f} MB; {'FAILED' if bad else 'all clear'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
