"""The stable-baselines3 VecEnv adapter reproduces single PipeRobotEnv episodes and trains."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import VecEnv, VecMonitor, VecNormalize

from agents.vec_env import PipeRobotSB3VecEnv
from pipe_robot_env import TERMINATION_REASONS
from pipe_robot_env.env import PipeRobotEnv

SHORT = {"episode_time": 0.5, "decision_period": 10}  # 50 steps per episode
# random actions leave the default envelope within the episode; with this one nothing
# terminates, so every episode is truncated
WIDE = {"base": "randomized", "envelope_x": 1e3, "envelope_theta": 1e3}
N = 4
SEED = 1234
STEPS = 120  # more than two 50-step episodes: covers the auto-reset, twice for truncated envs


def _actions(steps: int = STEPS, n: int = N) -> np.ndarray:
    return np.random.default_rng(7).uniform(-1.0, 1.0, (steps, n, 2)).astype(np.float32)


def _single_runs(scenario, seed, actions, **kw):
    """Run N single envs (env i reset with seed + i, later resets without seed) on ``actions``."""
    steps, n, _ = actions.shape
    first_obs, first_infos = [], []
    obs = np.zeros((steps, n, 13 if not kw.get("full_state") else 17), dtype=np.float32)
    rewards = np.zeros((steps, n))
    dones = np.zeros((steps, n), dtype=bool)
    finals: dict[tuple[int, int], tuple[np.ndarray, bool, bool, dict, dict]] = {}
    for i in range(n):
        env = PipeRobotEnv(scenario, **SHORT, **kw)
        o, info = env.reset(seed=seed + i)
        first_obs.append(o)
        first_infos.append(info)
        for t in range(steps):
            o, r, term, trunc, info = env.step(actions[t, i])
            rewards[t, i] = r
            if term or trunc:
                dones[t, i] = True
                o_next, reset_info = env.reset()
                finals[t, i] = (o, term, trunc, info, reset_info)
                o = o_next
            obs[t, i] = o
    return np.stack(first_obs), first_infos, obs, rewards, dones, finals


@pytest.mark.parametrize("scenario", ["randomized", WIDE], ids=["terminations", "truncations"])
def test_reproduces_single_envs_with_autoreset(scenario):
    actions = _actions()
    first_obs, first_infos, exp_obs, exp_rew, exp_done, finals = _single_runs(scenario, SEED, actions)
    venv = PipeRobotSB3VecEnv(N, scenario, **SHORT)
    assert venv.seed(SEED) == [SEED + i for i in range(N)]
    obs = venv.reset()
    assert obs.dtype == np.float32 and obs.shape == (N, 13)
    np.testing.assert_array_equal(obs, first_obs)
    for i in range(N):
        np.testing.assert_array_equal(venv.reset_infos[i]["params"], first_infos[i]["params"])
        assert venv.reset_infos[i]["reference_kind"] == first_infos[i]["reference_kind"]

    n_terminated = n_truncated = 0
    for t in range(STEPS):
        obs, rewards, dones, infos = venv.step(actions[t])
        assert isinstance(infos, list) and len(infos) == N
        np.testing.assert_array_equal(dones, exp_done[t])
        np.testing.assert_array_equal(rewards, exp_rew[t].astype(np.float32))
        # after a finished episode, obs[i] is already the next episode's first observation
        np.testing.assert_array_equal(obs, exp_obs[t])
        for i, info in enumerate(infos):
            if not dones[i]:
                assert "terminal_observation" not in info
                assert not info.get("TimeLimit.truncated", False)
                terms = info["reward_tracking"] + info["reward_effort"] + info["reward_smoothness"]
                assert np.float32(terms) == rewards[i]
                continue
            last_obs, term, trunc, last_info, reset_info = finals[t, i]
            assert info["terminal_observation"].dtype == np.float32
            np.testing.assert_array_equal(info["terminal_observation"], last_obs)
            assert info["TimeLimit.truncated"] is (trunc and not term)
            assert info.get("termination_reason") == last_info.get("termination_reason")
            np.testing.assert_array_equal(info["q"], last_info["q"])
            assert info["time"] == last_info["time"]
            np.testing.assert_array_equal(venv.reset_infos[i]["params"], reset_info["params"])
            n_terminated += term
            n_truncated += trunc and not term
    if scenario == "randomized":
        assert n_terminated > 0
    else:
        assert n_terminated == 0 and n_truncated >= 2 * N  # every env truncated at steps 50 and 100
        assert exp_done[49].all() and exp_done[99].all()


def test_terminated_at_the_time_limit_is_not_a_timeout():
    # a one-tick episode whose only tick leaves a 1 nm envelope: terminated and truncated at once
    scenario = {"base": "nominal", "envelope_x": 1e-9}
    kw = {"episode_time": 0.001, "decision_period": 1}
    env = PipeRobotEnv(scenario, **kw)
    env.reset(seed=0)
    _, _, term, trunc, _ = env.step(np.ones(2, dtype=np.float32))
    assert term and trunc
    venv = PipeRobotSB3VecEnv(2, scenario, **kw)
    venv.reset()
    _, _, dones, infos = venv.step(np.ones((2, 2), dtype=np.float32))
    assert dones.all()
    for info in infos:
        assert info["TimeLimit.truncated"] is False
        assert TERMINATION_REASONS[info["termination_reason"]] == "left_envelope_x"


def test_seeds_are_used_once_and_unseeded_resets_are_random():
    venv = PipeRobotSB3VecEnv(N, **SHORT)
    venv.seed(SEED)
    venv.reset()
    second = venv.reset()  # no seed left: each env continues its own stream
    for i in range(N):
        env = PipeRobotEnv(**SHORT)
        env.reset(seed=SEED + i)
        np.testing.assert_array_equal(second[i], env.reset()[0])
    assert venv._seeds == [None] * N
    a = PipeRobotSB3VecEnv(2, **SHORT).reset()
    b = PipeRobotSB3VecEnv(2, **SHORT).reset()
    assert not np.array_equal(a, b)
    assert not np.array_equal(a[0], a[1])


def test_spaces_and_full_state_match_the_single_env():
    venv = PipeRobotSB3VecEnv(3, "nominal", full_state=True, **SHORT)
    env = PipeRobotEnv("nominal", full_state=True, **SHORT)
    assert venv.observation_space == env.observation_space
    assert venv.action_space == env.action_space
    assert venv.num_envs == 3 and isinstance(venv, VecEnv)
    assert venv.reset().shape == (3, 17)
    assert venv.scenario.episode_time == 0.5 and venv.scenario.decision_period == 10


def test_action_checks_and_step_before_reset():
    venv = PipeRobotSB3VecEnv(2, "nominal", **SHORT)
    with pytest.raises(gym.error.ResetNeeded):
        venv.step(np.zeros((2, 2), dtype=np.float32))
    venv.reset()
    bad = np.zeros((2, 2), dtype=np.float32)
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        venv.step(bad)
    with pytest.raises(ValueError, match="finite"):
        venv.step(np.full((2, 2), np.inf, dtype=np.float32))
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((3, 2), dtype=np.float32))
    with pytest.raises(RuntimeError, match="step_async"):
        venv.step_wait()
    # out-of-box actions are clipped, as in the single env
    clipped = PipeRobotSB3VecEnv(2, "nominal", **SHORT)
    venv.seed(0)
    clipped.seed(0)
    venv.reset()
    clipped.reset()
    big = np.array([[5.0, -7.0], [0.5, 3.0]], dtype=np.float32)
    np.testing.assert_array_equal(venv.step(big)[0], clipped.step(np.clip(big, -1, 1))[0])
    venv.close()
    with pytest.raises(gym.error.ClosedEnvironmentError):
        venv.reset()


def test_attributes_methods_and_wrappers():
    venv = PipeRobotSB3VecEnv(3, "nominal", **SHORT)
    assert venv.render_mode is None
    assert venv.get_attr("render_mode") == [None, None, None]
    assert venv.get_attr("scenario", indices=[0, 2]) == [venv.scenario, venv.scenario]
    assert venv.get_attr("observation_space", indices=1) == [venv.observation_space]
    assert venv.has_attr("action_space") and not venv.has_attr("no_such_attribute")
    with pytest.raises(AttributeError, match="no_such_attribute"):
        venv.get_attr("no_such_attribute")
    with pytest.raises(IndexError):
        venv.get_attr("scenario", indices=[3])
    assert venv.env_is_wrapped(Monitor) == [False, False, False]
    assert venv.env_is_wrapped(gym.wrappers.TimeLimit, indices=[1]) == [False]

    # np_random: the per-env generator, settable one env at a time; reset draws from it
    rngs = venv.get_attr("np_random")
    assert len({id(r) for r in rngs}) == 3 and all(isinstance(r, np.random.Generator) for r in rngs)
    venv.set_attr("np_random", np.random.default_rng(42), indices=2)
    obs = venv.reset()
    env = PipeRobotEnv("nominal", **SHORT)
    env.reset(seed=0)
    env.np_random = np.random.default_rng(42)
    np.testing.assert_array_equal(obs[2], env.reset()[0])
    with pytest.raises(ValueError, match="one env at a time"):
        venv.set_attr("np_random", np.random.default_rng(0))
    with pytest.raises(TypeError):
        venv.set_attr("np_random", 3, indices=0)
    with pytest.raises(AttributeError, match="cannot set"):
        venv.set_attr("scenario", None)

    venv.step(np.zeros((3, 2), dtype=np.float32))
    (full,) = venv.env_method("step_info", indices=[1])
    assert full["time"] == pytest.approx(0.01) and full["q"].shape == (2,)
    assert venv.env_method("get_wrapper_attr", "render_mode") == [None] * 3
    with pytest.raises(AttributeError, match="step_info"):
        venv.env_method("compute_reward")
    with pytest.raises(NotImplementedError):
        venv.env_method("render")
    with pytest.raises(NotImplementedError):
        venv.get_images()


def test_vec_monitor_and_vec_normalize():
    # 20-step episodes that always truncate: every env finishes at step 20
    kw = {"episode_time": 0.2, "decision_period": 10}
    actions = _actions(20, 2) * 0.5
    plain = PipeRobotSB3VecEnv(2, WIDE, **kw)
    plain.seed(5)
    plain.reset()
    venv = VecNormalize(VecMonitor(PipeRobotSB3VecEnv(2, WIDE, **kw)), gamma=0.9)
    venv.seed(5)
    obs = venv.reset()
    assert obs.shape == (2, 13) and np.isfinite(obs).all()
    returns = np.zeros(2)
    for t in range(20):
        raw_obs, raw_rew, raw_done, raw_infos = plain.step(actions[t])
        obs, rew, done, infos = venv.step(actions[t])
        returns += raw_rew
        np.testing.assert_array_equal(done, raw_done)
        assert np.isfinite(obs).all() and np.isfinite(rew).all()
        np.testing.assert_allclose(obs, venv.normalize_obs(raw_obs), rtol=1e-6)
        np.testing.assert_allclose(venv.get_original_obs(), raw_obs)
    assert done.all()
    for i, info in enumerate(infos):
        assert info["episode"]["l"] == 20
        assert info["episode"]["r"] == pytest.approx(returns[i], rel=1e-5)
        assert info["TimeLimit.truncated"] is True
        # VecNormalize normalizes the terminal observation with the statistics of this step
        np.testing.assert_allclose(info["terminal_observation"],
                                   venv.normalize_obs(raw_infos[i]["terminal_observation"]), rtol=1e-6)
    assert venv.obs_rms.count > 20


def test_tiny_ppo_learns_on_the_adapter():
    venv = VecNormalize(VecMonitor(PipeRobotSB3VecEnv(4, episode_time=0.2, decision_period=10)))
    model = PPO("MlpPolicy", venv, n_steps=16, batch_size=32, n_epochs=2, device="cpu", seed=0,
                policy_kwargs={"net_arch": [16]})
    assert venv.unwrapped._seeds == [0, 1, 2, 3]  # PPO(seed=0) seeds env i with i
    before = [p.detach().clone() for p in model.policy.parameters()]
    model.learn(total_timesteps=128)
    assert model.num_timesteps >= 128
    assert any(not np.allclose(b.numpy(), p.detach().numpy())
               for b, p in zip(before, model.policy.parameters(), strict=True))
    assert len(model.ep_info_buffer) > 0  # episodes of at most 20 steps ended in 32 steps per env
    assert all(1 <= ep["l"] <= 20 for ep in model.ep_info_buffer)
    actions, _ = model.predict(venv.reset(), deterministic=True)
    assert actions.shape == (4, 2) and np.all(np.abs(actions) <= 1.0)
