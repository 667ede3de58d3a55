"""The documented observation layout, for every registered id, with and without ``full_state``.

Values are checked against the true state and ``info`` (and, for the reference, against its
closed form), so a field written to the wrong index, left at zero or scaled wrongly fails.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotResidual-v0 and PipeRobotGains-v0)
from agents.residual import BASE_FEATURES
from baselines import layout as B
from pipe_robot_env import OBS

PROJECT_IDS = sorted(env_id for env_id, spec in gym.registry.items()
                     if str(spec.entry_point).startswith(("pipe_robot_env.", "agents.")))
# the adversary's observation is not the plant's: tests/test_adversary.py checks its layout
IDS = [env_id for env_id in PROJECT_IDS if env_id != "PipeRobotAdversary-v0"]
# noiseless encoders, so that measured positions equal the true ones (to float32); a wide
# envelope, so that a constant action runs the whole test
EXACT = {"base": "nominal", "sensors": {"noise_x": 0.0, "noise_theta": 0.0}, "envelope_x": 100.0,
         "envelope_theta": 100.0}
ERROR_SCALE = np.array([0.01, 0.05])
ACTION = np.array([0.3, -0.2], np.float32)
GAIN_ACTION = np.array([0.3, -0.2, 0.5, -0.5, 0.2, 0.4], np.float32)  # PipeRobotGains-v0's: multipliers != 1


def test_every_project_id_is_covered() -> None:
    assert PROJECT_IDS == ["PipeRobot-v0", "PipeRobotAdversary-v0", "PipeRobotGains-v0", "PipeRobotResidual-v0"]
    assert IDS == ["PipeRobot-v0", "PipeRobotGains-v0", "PipeRobotResidual-v0"]


def _reference(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The nominal preset's reference in closed form: A sin(w t), zero phase."""
    amp = np.array([0.2, 0.5])
    w = 2 * math.pi * np.array([0.25, 0.5])
    return amp * np.sin(w * t), amp * w * np.cos(w * t), -amp * w**2 * np.sin(w * t)


@pytest.mark.parametrize("full_state", [False, True])
@pytest.mark.parametrize("env_id", IDS)
def test_plant_observation_layout(env_id: str, full_state: bool) -> None:
    env = gym.make(env_id, scenario=EXACT, full_state=full_state)
    controlled = env_id != "PipeRobot-v0"  # a base controller inside
    action = GAIN_ACTION if env_id == "PipeRobotGains-v0" else ACTION
    plant_dim = 17 if full_state else 13
    assert env.observation_space.shape == (plant_dim + (2 * len(BASE_FEATURES) if controlled else 0),)
    obs, info = env.reset(seed=0)
    assert obs[OBS["inclination"]] == np.float32(info["inclination_told"])
    steps = 0
    for _ in range(60):
        obs, _, terminated, truncated, info = env.step(action)
        steps += 1
        assert not (terminated or truncated)
        assert obs in env.observation_space
        q, q_ref = info["q"], info["q_ref"]
        np.testing.assert_allclose(obs[OBS["q_measured"] : OBS["q_measured"] + 2], q, rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(obs[OBS["ref"] : OBS["ref"] + 2], q_ref, rtol=1e-6, atol=1e-7)
        ref, vel, acc = _reference(info["time"])
        np.testing.assert_allclose(obs[OBS["ref"] : OBS["ref"] + 2], ref, rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(obs[OBS["ref_vel"] : OBS["ref_vel"] + 2], vel, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(obs[OBS["ref_acc"] : OBS["ref_acc"] + 2], acc, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(obs[OBS["error"] : OBS["error"] + 2], (q - q_ref) / ERROR_SCALE,
                                   rtol=1e-5, atol=1e-5)
        # a controlled env's plant saw the base torque (plus the residual), saturated (no lag here)
        applied = info["tau_applied"] / env.unwrapped.scenario.actuators.tau_max if controlled else ACTION
        np.testing.assert_allclose(obs[OBS["prev_action"] : OBS["prev_action"] + 2], applied, rtol=1e-6)
        assert obs[OBS["inclination"]] == np.float32(0.5)
        if full_state:
            np.testing.assert_allclose(obs[OBS["true_q"] : OBS["true_q"] + 2], q, rtol=1e-6, atol=1e-7)
            np.testing.assert_allclose(obs[OBS["true_qd"] : OBS["true_qd"] + 2], info["qd"], rtol=1e-6, atol=1e-7)
            assert np.abs(info["qd"]).max() > 1e-3  # the robot moves: zeros would not pass
    assert steps == 60


@pytest.mark.parametrize("full_state", [False, True])
@pytest.mark.parametrize("env_id", ["PipeRobotResidual-v0", "PipeRobotGains-v0"])
def test_base_feature_layout(env_id: str, full_state: bool) -> None:
    """The base controller's features after the plant's entries, each scaled as documented: by
    its base gains, whatever multipliers the gain-scheduling env's action sets."""
    residual = env_id == "PipeRobotResidual-v0"
    action = ACTION if residual else GAIN_ACTION
    env = gym.make(env_id, scenario={"base": "paper", "sensors": EXACT["sensors"]}, full_state=full_state)
    core = env.unwrapped._core
    gains = core.base.gains
    tau_max = np.array(env.unwrapped.scenario.actuators.tau_max)
    b = 17 if full_state else 13
    obs, _ = env.reset(seed=0)
    np.testing.assert_array_equal(obs[b:], 0.0)  # before the base controller's first tick
    d_hat, d_true = [], []
    for k in range(300):
        obs, _, _, _, info = env.step(action)
        f = obs[b:].astype(np.float64)
        np.testing.assert_allclose(f[0:2], (info["q"] - info["q_ref"]) / ERROR_SCALE, atol=0.1)  # observer error
        np.testing.assert_allclose(f[2:4], core.base.state[0, B.C_S : B.C_S + 2] / np.array(gains.sliding.phi),
                                   rtol=1e-6, atol=1e-6)
        assert np.all(f[6:8] >= gains.adaptive.k_min / gains.adaptive.k_max - 1e-6) and np.all(f[6:8] <= 1 + 1e-6)
        tau_base = info["tau_base"] if residual else core.base.state[0, B.C_TAU : B.C_TAU + 2]
        np.testing.assert_allclose(f[8:10], tau_base / tau_max, rtol=1e-6, atol=1e-7)
        if residual:
            np.testing.assert_allclose(info["tau_residual"], ACTION * 0.2 * tau_max, rtol=1e-6)
        if k >= 100:
            d_hat.append(f[4:6])
            d_true.append(info["disturbance"] / tau_max)
    # the disturbance estimate follows the true lumped disturbance on average
    np.testing.assert_allclose(np.mean(d_hat, axis=0), np.mean(d_true, axis=0), atol=2e-3)
    assert np.abs(np.mean(d_true, axis=0)).max() > 5e-3
