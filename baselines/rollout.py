"""Closed-loop episodes of a batched policy on the native vector env, with per-tick traces.

The policy is anything with SB3's ``predict``; it runs every control tick
(``decision_period=1``). Episodes of N seeds run as one batch; an env that terminates early
keeps its trace up to the failure (the rest is NaN) and is counted as failed.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from numpy.typing import NDArray

from pipe_robot_env.scenario import Scenario, resolve_scenario


@dataclass
class Traces:
    """Per-tick traces of a batch, shape (ticks, N, 2) unless said; NaN after a failure."""

    time: NDArray[np.float64]
    """(ticks,) [s]."""
    q: NDArray[np.float64]
    q_ref: NDArray[np.float64]
    tau: NDArray[np.float64]
    """Applied torque, after the actuator."""
    tau_command: NDArray[np.float64]
    """The controller's torque before saturation (when it exposes ``signals``; else tau)."""
    disturbance: NDArray[np.float64]
    """The true lumped disturbance d the env reports."""
    d_hat: NDArray[np.float64]
    """The controller's disturbance estimate (zero without one)."""
    k_hat: NDArray[np.float64]
    failed: NDArray[np.bool_]
    """(N,)."""
    seeds: list[int]
    compute_seconds: float
    """Wall time spent in the policy's ``predict`` over the whole batch."""

    @property
    def error(self) -> NDArray[np.float64]:
        return self.q - self.q_ref


def run_episodes(policy: Any, scenario: Scenario | str, seeds: list[int],
                 episode_time: float | None = None) -> Traces:
    """One episode per seed, all in one batch of the native vector env."""
    sc = resolve_scenario(scenario).replace(decision_period=1)
    if episode_time is not None:
        sc = sc.replace(episode_time=episode_time)
    n = len(seeds)
    env = gym.make_vec("PipeRobot-v0", num_envs=n, vectorization_mode="vector_entry_point", scenario=sc,
                       autoreset_mode=AutoresetMode.SAME_STEP)
    obs, _ = env.reset(seed=list(seeds))
    ticks = sc.episode_ticks
    shape = (ticks, n, 2)
    q, q_ref, tau, tau_cmd, dist, d_hat, k_hat = (np.full(shape, np.nan) for _ in range(7))
    alive = np.ones(n, dtype=bool)
    failed = np.zeros(n, dtype=bool)
    start = np.ones(n, dtype=bool)
    signals = hasattr(policy, "signals")
    compute = 0.0
    for k in range(ticks):
        tic = time.perf_counter()
        action, _ = policy.predict(obs, episode_start=start, deterministic=True)
        compute += time.perf_counter() - tic
        start[:] = False
        obs, _, terminated, truncated, info = env.step(action)
        rows = np.flatnonzero(alive)
        step = info["final_info"] if (terminated | truncated).any() else info
        for array, key in ((q, "q"), (q_ref, "q_ref"), (tau, "tau_applied"), (dist, "disturbance")):
            source = step[key] if key in step else info[key]
            array[k, rows] = source[rows]
        if signals:
            sig = policy.signals
            tau_cmd[k, rows], d_hat[k, rows], k_hat[k, rows] = sig["tau"][rows], sig["d_hat"][rows], sig["k_hat"][rows]
        else:
            tau_cmd[k, rows] = tau[k, rows]
        failed |= terminated & alive
        alive &= ~(terminated | truncated)
    env.close()
    times = sc.control_dt * np.arange(1, ticks + 1)
    return Traces(times, q, q_ref, tau, tau_cmd, dist, d_hat, k_hat, failed, list(seeds), compute)
