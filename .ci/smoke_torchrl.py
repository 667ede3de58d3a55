"""Smoke test: TorchRL builds PipeRobot-v0 and rolls it out.

Twice: ``GymEnv("pipe_robot_env:PipeRobot-v0", num_envs=4)`` (TorchRL's own AsyncVectorEnv of
single envs) and ``GymWrapper`` around the native vector env (in ``SAME_STEP`` autoreset mode,
which TorchRL requires of a vector env). Both must pass TorchRL's spec
check, which needs every info key on reset and on step as numbers, and run a few hundred env
steps across episode ends with finite observations and rewards.
"""

from __future__ import annotations

import gymnasium as gym
import torch
from torchrl.envs import GymEnv, GymWrapper
from torchrl.envs.utils import check_env_specs

import pipe_robot_env  # noqa: F401  (registers PipeRobot-v0 in this process)

STEPS = 100  # per env: two episodes of 50 decisions
KWARGS = {"scenario": "randomized", "episode_time": 0.5}


def _check(env, label: str) -> None:  # type: ignore[no-untyped-def]
    check_env_specs(env)
    env.set_seed(0)
    rollout = env.rollout(STEPS, break_when_any_done=False)
    nxt = rollout["next"]
    assert torch.isfinite(nxt["observation"]).all() and torch.isfinite(nxt["reward"]).all(), label
    for key in ("termination_reason", "params", "encoder_noise", "tracking_error"):
        assert key in nxt.keys(), f"{label}: info key {key} not read"
    ends = int(nxt["done"].sum())
    assert ends >= 4, f"{label}: {ends} episode ends in {STEPS} steps"
    print(f"TorchRL {label}: {rollout.numel()} env steps, {ends} episode ends, batch {tuple(env.batch_size)}")
    env.close()


def main() -> None:
    _check(GymEnv("pipe_robot_env:PipeRobot-v0", num_envs=4, **KWARGS), "GymEnv(num_envs=4)")
    native = gym.make_vec("PipeRobot-v0", num_envs=4, vectorization_mode="vector_entry_point",
                          autoreset_mode="SameStep", **KWARGS)  # TorchRL reads final_obs
    _check(GymWrapper(native), "GymWrapper(native vector env)")


if __name__ == "__main__":  # TorchRL's AsyncVectorEnv spawns processes that import this file
    main()
