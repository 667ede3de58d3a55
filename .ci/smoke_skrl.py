"""Smoke test: skrl wraps the native vector env of PipeRobot-v0 and trains PPO on it briefly.

``skrl.envs.wrappers.torch.wrap_env`` around ``gymnasium.make_vec(..., vectorization_mode=
"vector_entry_point")`` (in ``SAME_STEP`` autoreset mode: skrl resets a vector env once and
relies on it to reset its finished envs within the step); a few hundred env steps of PPO,
across episode ends, must run and leave finite weights, then a rollout of the trained policy
must give finite observations and rewards.
"""

from __future__ import annotations

import gymnasium as gym
import torch
from skrl.agents.torch.ppo import PPO
from skrl.envs.wrappers.torch import wrap_env
from skrl.memories.torch import RandomMemory
from skrl.models.torch import DeterministicMixin, GaussianMixin, Model
from skrl.trainers.torch import SequentialTrainer

import pipe_robot_env  # noqa: F401  (registers PipeRobot-v0 in this process)

NUM_ENVS, ROLLOUTS, TIMESTEPS = 4, 32, 96  # 384 env steps, 3 PPO updates; episodes of 50 steps


class Policy(GaussianMixin, Model):
    def __init__(self, observation_space, action_space, device):  # type: ignore[no-untyped-def]
        Model.__init__(self, observation_space=observation_space, action_space=action_space, device=device)
        GaussianMixin.__init__(self, clip_actions=True)
        self.net = torch.nn.Sequential(torch.nn.Linear(self.num_observations, 32), torch.nn.Tanh(),
                                       torch.nn.Linear(32, self.num_actions))
        self.log_std = torch.nn.Parameter(torch.full((self.num_actions,), -1.0))

    def compute(self, inputs, role=""):  # type: ignore[no-untyped-def]
        return self.net(inputs["observations"]), {"log_std": self.log_std}


class Value(DeterministicMixin, Model):
    def __init__(self, observation_space, action_space, device):  # type: ignore[no-untyped-def]
        Model.__init__(self, observation_space=observation_space, action_space=action_space, device=device)
        DeterministicMixin.__init__(self)
        self.net = torch.nn.Sequential(torch.nn.Linear(self.num_observations, 32), torch.nn.Tanh(),
                                       torch.nn.Linear(32, 1))

    def compute(self, inputs, role=""):  # type: ignore[no-untyped-def]
        return self.net(inputs["observations"]), {}


def main() -> None:
    torch.manual_seed(0)
    native = gym.make_vec("PipeRobot-v0", num_envs=NUM_ENVS, vectorization_mode="vector_entry_point",
                          autoreset_mode="SameStep", scenario="randomized", episode_time=0.5)
    env = wrap_env(native, wrapper="gymnasium")
    assert env.num_envs == NUM_ENVS, env.num_envs
    obs_space, act_space, device = env.observation_space, env.action_space, env.device
    models = {"policy": Policy(obs_space, act_space, device), "value": Value(obs_space, act_space, device)}
    agent = PPO(models=models, memory=RandomMemory(memory_size=ROLLOUTS, num_envs=NUM_ENVS, device=device),
                observation_space=obs_space, action_space=act_space, device=device,
                cfg={"rollouts": ROLLOUTS, "learning_epochs": 2, "mini_batches": 2,
                     "experiment": {"write_interval": 0, "checkpoint_interval": 0}})
    trainer = SequentialTrainer(env=env, agents=agent, cfg={"timesteps": TIMESTEPS, "headless": True,
                                                             "disable_progressbar": True,
                                                             "close_environment_at_exit": False})
    trainer.train()
    for name, p in models["policy"].named_parameters():
        assert torch.isfinite(p).all(), f"policy weight {name} is not finite after training"

    obs, _ = env.reset()
    ends, total = 0, 0.0
    for _ in range(100):
        with torch.no_grad():
            actions, _ = models["policy"].act({"observations": obs}, role="policy")
        obs, reward, terminated, truncated, _ = env.step(actions)
        assert torch.isfinite(obs).all() and torch.isfinite(reward).all()
        ends += int((terminated | truncated).sum())
        total += float(reward.sum())
    env.close()
    assert ends >= NUM_ENVS, ends
    print(f"skrl PPO on PipeRobot-v0: {TIMESTEPS * NUM_ENVS} training env steps, then {100 * NUM_ENVS} "
          f"evaluation steps with {ends} episode ends, mean reward {total / (100 * NUM_ENVS):.3f}")


if __name__ == "__main__":
    main()
