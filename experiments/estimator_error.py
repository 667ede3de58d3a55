"""How well the residual env's state estimators follow the true velocity, by bandwidth.

Runs ``PipeRobotResidual-v0`` with a zero residual (the base controller alone) and each
estimator at each bandwidth on a few randomized episodes, and prints the RMS error of the
estimated velocities against the true ones (the oracle's entries of ``full_state``), leaving
out the first half second of each episode, where the estimators start. The base controller's
own high-gain observer is the observer twin at its bandwidth, 1 / (2 pi eps).

    python -m experiments.estimator_error
    python -m experiments.estimator_error --seconds 5 --episodes 10
"""

from __future__ import annotations

import argparse

import gymnasium as gym
import numpy as np

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from agents.residual import ESTIMATE_VELOCITY_SCALES
from baselines import make_controller
from pipe_robot_env import OBS

BANDWIDTHS = {"observer": (3.0, 6.0, 15.0, 25.0, 40.0, 60.0, 100.0), "alpha-beta": (5.0, 10.0, 20.0)}
SKIP = 500
"""Ticks left out at each episode's start (0.5 s)."""


def velocity_error(estimator: str, bandwidth: float, seeds: list[int], ticks: int) -> np.ndarray:
    """The RMS error [m/s, rad/s] of the estimated velocities, mean over the episodes."""
    scale = np.array(ESTIMATE_VELOCITY_SCALES)
    true_qd, ref_vel = OBS["true_qd"], OBS["ref_vel"]
    first = OBS["true_qd"] + 2 + 10 + 2  # the plant's entries, the base's features, the position errors
    errors = []
    for seed in seeds:
        env = gym.make("agents:PipeRobotResidual-v0", scenario="randomized", decision_period=1, full_state=True,
                       estimator=estimator, estimator_bandwidth=bandwidth)
        obs, _ = env.reset(seed=seed)
        estimated, true = [], []
        for _ in range(ticks):
            # the entries are the estimate after a tick on this observation: the state it measured
            estimated.append(obs[first : first + 2] * scale + obs[ref_vel : ref_vel + 2])
            obs = env.step(np.zeros(2, np.float32))[0]
            true.append(obs[true_qd : true_qd + 2])
        gap = np.array(estimated[1:]) - np.array(true[:-1])
        errors.append(np.sqrt(np.mean(gap[SKIP:] ** 2, axis=0)))
    return np.mean(errors, axis=0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=5, help="randomized episodes, seeds 0.. (default 5)")
    parser.add_argument("--seconds", type=float, default=3.0, help="of each episode (default 3)")
    args = parser.parse_args()
    if args.episodes < 1 or not 0.5 < args.seconds <= 10.0:
        parser.error("--episodes must be >= 1 and --seconds in (0.5, 10]")
    seeds, ticks = list(range(args.episodes)), int(round(args.seconds * 1000))
    base = 1.0 / (2.0 * np.pi * make_controller("antsmc_ndo", "randomized").gains.observer.eps)
    print("| estimator | bandwidth [Hz] | RMS error, x velocity [m/s] | θ velocity [rad/s] |")
    print("|---|---|---|---|")
    for estimator, bandwidths in BANDWIDTHS.items():
        for bandwidth in sorted({*bandwidths, base} if estimator == "observer" else bandwidths):
            error = velocity_error(estimator, bandwidth, seeds, ticks)
            note = " (antsmc_ndo's own observer)" if bandwidth == base else ""
            print(f"| {estimator}{note} | {bandwidth:.3g} | {error[0]:.2g} | {error[1]:.2g} |")


if __name__ == "__main__":
    main()
