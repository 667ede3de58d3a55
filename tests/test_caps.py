"""CAPS action-smoothness regularization of SAC and PPO (agents.algos.SmoothSAC, SmoothPPO)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from stable_baselines3 import PPO, SAC

from agents.algos import SmoothPPO, SmoothSAC
from agents.train import TrainConfig, train
from agents.vec_env import PipeRobotSB3VecEnv
from agents.weights import load_policy

SMALL = {"learning_starts": 64, "batch_size": 64, "buffer_size": 5000, "train_freq": 8, "gradient_steps": 8,
         "policy_kwargs": {"net_arch": [32, 32]}}


def fitted(cls: type[SAC], steps: int = 600, **options: float) -> SAC:
    env = PipeRobotSB3VecEnv(2, "randomized", episode_time=0.5)
    model = cls("MlpPolicy", env, seed=5, verbose=0, **SMALL, **options)
    return model.learn(steps)


def actor_vector(model: SAC) -> np.ndarray:
    return torch.nn.utils.parameters_to_vector(model.actor.parameters()).detach().numpy()


def test_with_zero_weights_it_is_sb3_sac_bit_for_bit() -> None:
    np.testing.assert_array_equal(actor_vector(fitted(SmoothSAC)), actor_vector(fitted(SAC)))


def test_the_penalty_is_the_weighted_mean_distance_of_deterministic_actions() -> None:
    model = SmoothSAC("MlpPolicy", PipeRobotSB3VecEnv(1, "randomized"), seed=0, caps_temporal=2.0, **SMALL)
    obs, successor = torch.randn(16, 13), torch.randn(16, 13)
    mu = model.actor(obs, deterministic=True)
    expected = 2.0 * (mu - model.actor(successor, deterministic=True)).norm(dim=1).mean()
    torch.testing.assert_close(model.caps_penalty(obs, successor), expected)
    assert float(model.caps_penalty(obs, obs).detach()) == 0.0
    model.caps_temporal, model.caps_spatial, model.caps_sigma = 0.0, 3.0, 1e-9  # a vanishing perturbation
    assert float(model.caps_penalty(obs, successor).detach()) < 1e-5


def test_the_spatial_term_makes_the_policy_less_sensitive_to_its_observation() -> None:
    def sensitivity(model: SAC) -> float:
        obs = torch.as_tensor(model.replay_buffer.observations[:500, 0])
        near = obs + 0.05 * torch.randn(obs.shape, generator=torch.Generator().manual_seed(1))
        with torch.no_grad():
            change = model.actor(obs, deterministic=True) - model.actor(near, deterministic=True)
            return float(change.norm(dim=1).mean())

    # a fast learning rate, so that 600 decisions move the actor well away from its initialization
    plain = fitted(SmoothSAC, learning_rate=3e-3)
    smooth = fitted(SmoothSAC, learning_rate=3e-3, caps_spatial=10.0, caps_sigma=0.05)
    assert sensitivity(smooth) < 0.5 * sensitivity(plain)
    assert "sample" not in vars(smooth.replay_buffer) and "step" not in vars(smooth.actor.optimizer)


def test_train_passes_the_weights_and_records_them(tmp_path) -> None:  # type: ignore[no-untyped-def]
    config = TrainConfig(algo="sac", env="pure", out=str(tmp_path / "run"), total_timesteps=120, eval_freq=0,
                         checkpoint_freq=0, progress_bar=False, caps_temporal_weight=0.5, caps_spatial_weight=0.25,
                         caps_spatial_std=0.1, hyperparams={**SMALL, "learning_starts": 60, "n_envs": 2})
    model = SmoothSAC.load(train(config))
    assert (model.caps_temporal, model.caps_spatial, model.caps_sigma) == (0.5, 0.25, 0.1)
    recorded = load_policy(tmp_path / "run").description["training"]
    assert (recorded["caps_temporal_weight"], recorded["caps_spatial_weight"]) == (0.5, 0.25)


@pytest.mark.parametrize(("fields", "message"), [
    ({"caps_temporal_weight": -1.0}, r"caps_temporal_weight must be in \[0, 1e6\], got -1.0"),
    ({"caps_spatial_std": 0.0}, r"caps_spatial_std must be in \(0, 1e3\], got 0.0"),
    ({"algo": "td3", "caps_spatial_weight": 1.0}, "apply to sac and ppo only, not td3"),
])
def test_bad_caps_settings_are_refused_with_the_field_named(fields: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        TrainConfig(**fields)


PPO_SMALL = {"n_steps": 32, "batch_size": 32, "n_epochs": 2, "policy_kwargs": {"net_arch": [32, 32]}}


def fitted_ppo(cls: type[PPO], steps: int = 256, **options: float) -> PPO:
    env = PipeRobotSB3VecEnv(4, "randomized", episode_time=0.2)
    model = cls("MlpPolicy", env, seed=5, verbose=0, **PPO_SMALL, **options)
    return model.learn(steps)


def policy_vector(model: PPO) -> np.ndarray:
    return torch.nn.utils.parameters_to_vector(model.policy.parameters()).detach().numpy()


def test_ppo_with_zero_weights_is_sb3_ppo_bit_for_bit() -> None:
    np.testing.assert_array_equal(policy_vector(fitted_ppo(SmoothPPO)), policy_vector(fitted_ppo(PPO)))


def test_the_ppo_penalty_is_the_weighted_mean_distance_of_deterministic_actions() -> None:
    model = SmoothPPO("MlpPolicy", PipeRobotSB3VecEnv(1, "randomized"), seed=0, caps_temporal=2.0, **PPO_SMALL)
    obs, successor = torch.randn(16, 13), torch.randn(16, 13)

    def mu(x: torch.Tensor) -> torch.Tensor:
        return model.policy.get_distribution(x).distribution.mean

    torch.testing.assert_close(model.caps_penalty(obs, successor), 2.0 * (mu(obs) - mu(successor)).norm(dim=1).mean())
    assert float(model.caps_penalty(obs, obs).detach()) == 0.0


def test_ppo_successors_stay_within_the_env_and_the_episode() -> None:
    model = SmoothPPO("MlpPolicy", PipeRobotSB3VecEnv(2, "randomized"), seed=0, caps_temporal=1.0, **PPO_SMALL)
    buffer = model.rollout_buffer
    buffer.buffer_size, buffer.n_envs = 4, 2
    # rows as RolloutBuffer.get leaves them, env by env; each observation is 10 * env + step
    buffer.observations = np.array([[10.0 * env + step] for env in range(2) for step in range(4)], np.float32)
    buffer.episode_starts = np.zeros((4, 2), np.float32)
    buffer.episode_starts[2, 1] = 1.0  # env 1 starts a new episode at step 2
    here, successors = model.successor_pairs(np.arange(8))
    pairs = sorted(zip(here[:, 0].tolist(), successors[:, 0].tolist(), strict=True))
    assert pairs == [(0.0, 1.0), (1.0, 2.0), (2.0, 3.0), (10.0, 11.0), (12.0, 13.0)]


def test_the_ppo_spatial_term_makes_the_policy_less_sensitive_to_its_observation() -> None:
    def sensitivity(model: PPO) -> float:
        obs = torch.as_tensor(model.rollout_buffer.observations[:500]).reshape(-1, 13)
        near = obs + 0.05 * torch.randn(obs.shape, generator=torch.Generator().manual_seed(1))
        with torch.no_grad():
            dist = model.policy.get_distribution
            return float((dist(obs).mode() - dist(near).mode()).norm(dim=1).mean())

    plain = fitted_ppo(SmoothPPO, learning_rate=3e-3)
    smooth = fitted_ppo(SmoothPPO, learning_rate=3e-3, caps_spatial=10.0, caps_sigma=0.05)
    assert sensitivity(smooth) < 0.5 * sensitivity(plain)
    assert "_get_samples" not in vars(smooth.rollout_buffer) and "step" not in vars(smooth.policy.optimizer)


def test_train_passes_the_weights_to_ppo(tmp_path) -> None:  # type: ignore[no-untyped-def]
    config = TrainConfig(algo="ppo", env="residual", out=str(tmp_path / "run"), total_timesteps=64, eval_freq=0,
                         checkpoint_freq=0, progress_bar=False, caps_temporal_weight=0.5, caps_spatial_weight=0.25,
                         caps_spatial_std=0.1, hyperparams={**PPO_SMALL, "n_envs": 2})
    model = SmoothPPO.load(train(config))
    assert (model.caps_temporal, model.caps_spatial, model.caps_sigma) == (0.5, 0.25, 0.1)
