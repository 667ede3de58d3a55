"""Smoke test: RLlib (ray[rllib], which pins gymnasium 1.2.2) trains on PipeRobotResidual-v0.

A few hundred env steps of PPO through the registered id; fails loudly if RLlib cannot build
the env or a training iteration does not run.
"""

from __future__ import annotations

import math

import ray
from ray.rllib.algorithms.ppo import PPOConfig

import agents  # noqa: F401  (registers PipeRobotResidual-v0 in this process)


def main() -> None:
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    config = (
        PPOConfig()
        .environment("agents:PipeRobotResidual-v0", env_config={"episode_time": 1.0})
        .env_runners(num_env_runners=0)
        .training(train_batch_size=200, minibatch_size=50, num_epochs=1)
    )
    algo = config.build_algo()
    result = algo.train()
    steps = result["num_env_steps_sampled_lifetime"]
    ret = result["env_runners"].get("episode_return_mean", float("nan"))
    algo.stop()
    ray.shutdown()
    assert steps >= 200, steps
    print(f"RLlib PPO on PipeRobotResidual-v0: {steps} env steps, episode return mean {ret:.2f}")
    assert math.isfinite(ret) or math.isnan(ret)


if __name__ == "__main__":
    main()
