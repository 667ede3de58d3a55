"""The gain-scheduling env: a zero action is the base controller, an action scales its gains."""

from __future__ import annotations

import copy
import pickle
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotGains-v0)
from agents.gain_scheduling import SLIDING_BASES
from agents.vec_env import PipeRobotGainsSB3VecEnv
from baselines import layout as B
from baselines import make_controller


def _versus_plain(base: str, scenario: str, action: np.ndarray, steps: int, scale_gains: bool) -> int:
    """Step the gains env under ``action`` beside PipeRobot-v0 driven by ``base``, its gain row
    scaled by the multipliers the gains env reports (if ``scale_gains``); asserts they agree bit
    for bit; returns the steps run."""
    gains_env = gym.make("PipeRobotGains-v0", scenario=scenario, decision_period=1, base=base)
    plain = gym.make("PipeRobot-v0", scenario=scenario, decision_period=1)
    controller = make_controller(base, scenario)
    gains_env.reset(seed=3)
    obs_p, _ = plain.reset(seed=3)
    core = gains_env.unwrapped._core
    for k in range(steps):
        obs_g, _, term_g, trunc_g, info_g = gains_env.step(action)
        if scale_gains and k == 0:
            m, g = info_g["gain_multipliers"], controller.arrays.gains
            g[B.G_REACH : B.G_REACH + 2] *= m[0:2]
            g[B.G_PHI : B.G_PHI + 2] *= m[2:4]
            g[B.G_K_SCALE : B.G_K_SCALE + 2] = m[4:6]
        act, _ = controller.predict(obs_p, episode_start=np.array([k == 0]))
        obs_p, _, term_p, trunc_p, info_p = plain.step(act)
        np.testing.assert_array_equal(obs_g[:13], obs_p)
        np.testing.assert_array_equal(info_g["q"], info_p["q"])
        assert info_g["reward_tracking"] == info_p["reward_tracking"]
        np.testing.assert_array_equal(core.base.state, controller.state)
        assert (term_g, trunc_g) == (term_p, trunc_p)
        if term_p or trunc_p:
            break
    return k + 1


@pytest.mark.parametrize("base", SLIDING_BASES)
def test_zero_action_reproduces_the_base_controller_exactly(base: str) -> None:
    assert _versus_plain(base, "randomized", np.zeros(6, np.float32), 600, scale_gains=False) == 600


def test_zero_action_reproduces_antsmc_ndo_exactly_on_the_paper_case() -> None:
    assert _versus_plain("antsmc_ndo", "paper", np.zeros(6, np.float32), 1500, scale_gains=False) == 1500


@pytest.mark.parametrize("base", SLIDING_BASES)
def test_an_action_is_the_base_controller_with_its_gains_scaled(base: str) -> None:
    """Each entry scales its own gain: the plain env with a controller whose gain row is scaled
    alike follows the same trajectory bit for bit (k-hat scaled in the law, not adapted)."""
    action = np.array([1.0, -1.0, 0.5, -0.5, -1.0, 1.0], np.float32)
    env = gym.make("PipeRobotGains-v0", scenario="randomized", base=base)
    env.reset(seed=0)
    info = env.step(action)[4]
    np.testing.assert_allclose(info["gain_multipliers"], 3.0 ** action.astype(np.float64), rtol=1e-15)
    assert _versus_plain(base, "randomized", action, 400, scale_gains=True) == 400


@pytest.mark.usefixtures("design_rule_gains")  # a base whose every scaled gain acts from the first ticks
def test_each_scaled_gain_changes_the_torque() -> None:
    """So that the test above is not passed by an env that ignores (part of) its action."""
    def torques(action: np.ndarray) -> np.ndarray:
        env = gym.make("PipeRobotGains-v0", scenario="randomized", decision_period=1)
        env.reset(seed=1)
        return np.array([env.step(action)[4]["tau_applied"] for _ in range(300)])  # k-hat grows from 0

    unscaled = torques(np.zeros(6, np.float32))
    for k in range(6):
        action = np.zeros(6, np.float32)
        action[k] = 1.0
        assert not np.array_equal(torques(action)[:, k % 2], unscaled[:, k % 2]), f"entry {k} did nothing"


def test_features_are_scaled_by_the_base_gains_and_rewards_are_on_the_action() -> None:
    env = gym.make("PipeRobotGains-v0", scenario="paper", gain_range=2.0)
    core = env.unwrapped._core
    gains, reward = core.base.gains, env.unwrapped.scenario.reward
    obs, _ = env.reset(seed=0)
    np.testing.assert_array_equal(obs[13:], 0.0)  # before the base controller's first tick
    first = np.array([0.5, -0.5, 1.0, 1.0, 0.0, -1.0], np.float32)
    second = np.array([0.0, 0.25, -1.0, 1.0, 0.5, 0.0], np.float32)
    env.step(first)
    obs, r, _, _, info = env.step(second)
    np.testing.assert_allclose(obs[15:17], core.base.state[0, B.C_S : B.C_S + 2] / np.array(gains.sliding.phi),
                               rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(obs[21:23], core.base.state[0, B.C_TAU : B.C_TAU + 2]
                               / np.array(env.unwrapped.scenario.actuators.tau_max), rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(info["gain_multipliers"], 2.0 ** second.astype(np.float64), rtol=1e-15)
    assert info["reward_effort"] == pytest.approx(-reward.effort_weight * np.mean(second.astype(float) ** 2))
    assert info["reward_smoothness"] == pytest.approx(-reward.smoothness_weight
                                                      * np.sum((second.astype(float) - first) ** 2))
    assert r == pytest.approx(info["reward_tracking"] + info["reward_effort"] + info["reward_smoothness"])


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"base": "pid"}, r"base must be one of smc, ntsmc, ntsmc_ndo, antsmc_ndo"),
    ({"base": "ctc"}, r"base must be one of smc, ntsmc, ntsmc_ndo, antsmc_ndo"),
    ({"gain_range": 1.0}, r"gain_range must be a number in \(1, 100\]"),
    ({"gain_range": 0.5}, r"gain_range must be a number in \(1, 100\]"),
    ({"gain_range": 100.5}, r"gain_range must be a number in \(1, 100\]"),
    ({"gain_range": float("nan")}, r"gain_range must be a number in \(1, 100\]"),
    ({"gain_range": "3"}, r"gain_range must be a number in \(1, 100\]"),
])
def test_bad_options_are_refused_in_one_line(kwargs: dict[str, Any], match: str) -> None:
    for make in (lambda: gym.make("PipeRobotGains-v0", **kwargs), lambda: PipeRobotGainsSB3VecEnv(2, **kwargs)):
        with pytest.raises(ValueError, match=match) as error:
            make()
        assert "\n" not in str(error.value)


def test_bad_actions_are_refused_naming_the_entry() -> None:
    env = gym.make("PipeRobotGains-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action must have shape \(6,\) \(6 gain exponents per env\), got \(2,\)"):
        env.step(np.zeros(2, np.float32))
    bad = np.zeros(6, np.float32)
    bad[3] = np.nan
    with pytest.raises(ValueError, match=r"got nan for env 0, boundary layer theta"):
        env.step(bad)
    vec = gym.make_vec("PipeRobotGains-v0", num_envs=2, vectorization_mode="vector_entry_point")
    vec.reset(seed=0)
    bad = np.zeros((2, 6), np.float32)
    bad[1, 4] = np.inf
    with pytest.raises(ValueError, match=r"got inf for env 1, switching x"):
        vec.step(bad)


def test_vector_envs_equal_single_envs(rng: np.random.Generator) -> None:
    n = 3
    vec = gym.make_vec("PipeRobotGains-v0", num_envs=n, vectorization_mode="vector_entry_point", episode_time=0.3)
    sb3 = PipeRobotGainsSB3VecEnv(n, episode_time=0.3)
    singles = [gym.make("PipeRobotGains-v0", episode_time=0.3) for _ in range(n)]
    assert vec.single_action_space == sb3.action_space == singles[0].action_space
    obs, _ = vec.reset(seed=40)
    sb3.seed(40)
    np.testing.assert_array_equal(sb3.reset(), obs)
    for i, env in enumerate(singles):
        np.testing.assert_array_equal(obs[i], env.reset(seed=40 + i)[0])
    for _ in range(25):
        actions = rng.uniform(-1, 1, (n, 6)).astype(np.float32)
        obs, rewards, term, trunc, infos = vec.step(actions)
        obs_sb3, rewards_sb3, _, _ = sb3.step(actions)
        np.testing.assert_array_equal(obs_sb3, obs)
        np.testing.assert_array_equal(rewards_sb3, rewards.astype(np.float32))
        for i, env in enumerate(singles):
            o, r, _, _, info = env.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r
            np.testing.assert_array_equal(infos["gain_multipliers"][i], info["gain_multipliers"])
            np.testing.assert_array_equal(sb3.env_method("step_info", indices=i)[0]["gain_multipliers"],
                                          info["gain_multipliers"])
        if (term | trunc).any():
            break


def test_sb3_sac_runs_on_the_adapter() -> None:
    from stable_baselines3 import SAC
    from stable_baselines3.common.env_checker import check_env

    check_env(gym.make("PipeRobotGains-v0", episode_time=0.3))
    env = PipeRobotGainsSB3VecEnv(2, episode_time=0.2)
    model = SAC("MlpPolicy", env, seed=0, device="cpu", learning_starts=100, batch_size=32, buffer_size=1000,
                policy_kwargs={"net_arch": [16]})
    model.learn(300)
    assert model.num_timesteps >= 300
    action, _ = model.predict(env.reset(), deterministic=True)
    assert action.shape == (2, 6) and np.all(np.abs(action) <= 1)


@pytest.mark.usefixtures("design_rule_gains")  # boundary layers the pushed error leaves
def test_the_switching_multiplier_scales_k_hat_in_the_law_not_its_adaptation() -> None:
    """antsmc_ndo in mid-episode, copied, one copy with G_K_SCALE 2: the next tick, on the arm's
    error outside its boundary layer, adapts k-hat alike and gives torques scaled in their
    switching term."""
    env = gym.make("PipeRobot-v0", scenario="nominal", decision_period=1)
    obs, _ = env.reset(seed=0)
    controller = make_controller("antsmc_ndo", "nominal")
    for _ in range(500):
        obs = env.step(controller.act(obs[None, :])[0])[0]
    plain, scaled = copy.deepcopy(controller), copy.deepcopy(controller)
    scaled.arrays.gains[B.G_K_SCALE : B.G_K_SCALE + 2] = 2.0
    pushed = obs[None, :].astype(np.float64)
    pushed[0, 0:2] += (0.005, 0.02)
    k_before = controller.signals["k_hat"]
    plain.act(pushed)
    scaled.act(pushed)
    assert abs(plain.signals["s"][0, 1]) > plain.gains.sliding.phi[1]  # the arm's k-hat adapts
    assert np.all(np.abs(scaled.signals["tau"]) < np.array(env.unwrapped.scenario.actuators.tau_max))
    assert plain.signals["k_hat"][0, 1] > k_before[0, 1] and np.all(k_before > 0)
    np.testing.assert_array_equal(scaled.signals["k_hat"], plain.signals["k_hat"])
    assert np.all(scaled.signals["tau"] != plain.signals["tau"])


@pytest.mark.parametrize("base", SLIDING_BASES)
def test_extreme_gains_end_episodes_with_a_reason_and_finite_numbers(base: str) -> None:
    """At gain_range 100, corners of the action box, held or switched each step: the observation
    and reward stay finite, and an episode that ends early says why (smc and antsmc_ndo leave
    their envelope in some of these episodes)."""
    env = gym.make("PipeRobotGains-v0", scenario="hard", base=base, gain_range=100.0, episode_time=0.5)
    rng = np.random.default_rng(7)
    for episode in range(6):
        env.reset(seed=episode)
        held = rng.choice([-1.0, 1.0], 6).astype(np.float32)
        for _ in range(50):
            action = held if episode % 2 else rng.choice([-1.0, 1.0], 6).astype(np.float32)
            obs, reward, terminated, truncated, info = env.step(action)
            assert np.all(np.isfinite(obs)) and np.isfinite(reward)
            assert terminated == (info["termination_reason"] != 0)
            if terminated or truncated:
                break


def test_pickled_vector_envs_rebind_their_kernels_and_continue_identically(rng: np.random.Generator) -> None:
    vec = gym.make_vec("PipeRobotGains-v0", num_envs=3, vectorization_mode="vector_entry_point", num_threads=2,
                       episode_time=0.3)
    sb3 = PipeRobotGainsSB3VecEnv(3, num_threads=2, episode_time=0.3)
    vec.reset(seed=0)
    sb3.seed(0)
    sb3.reset()
    actions = rng.uniform(-1, 1, (8, 3, 6)).astype(np.float32)
    vec.step(actions[0])
    sb3.step(actions[0])
    vec_clone, sb3_clone = pickle.loads(pickle.dumps(vec)), pickle.loads(pickle.dumps(sb3))
    for a in actions[1:]:
        np.testing.assert_array_equal(vec.step(a)[0], vec_clone.step(a)[0])
        np.testing.assert_array_equal(sb3.step(a)[0], sb3_clone.step(a)[0])
