"""Residual env, training, shipped agents and their loading."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from numpy.typing import NDArray

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from agents._kernel import (
    CHATTER_PRIOR_PER_TICK,
    CHATTER_PRIOR_TICKS,
    ESTIMATE_VELOCITY_SCALE_THETA,
    ESTIMATE_VELOCITY_SCALE_X,
)
from agents.algos import ResidualSAC, ZeroResidualStart, zero_residual
from agents.policies import LearnedController, load_model
from agents.registry import PRETRAINED_DESCRIPTIONS, all_controllers, make_controller
from agents.residual import ResidualOptions
from agents.train import (
    ENV_IDS,
    HYPERPARAMS,
    TrainConfig,
    export_run,
    load_hyperparams,
    make_vec_env,
    train,
    training_scenario,
)
from agents.vec_env import PipeRobotResidualSB3VecEnv
from agents.weights import DESCRIPTION_FILE, WEIGHTS_FILE, combine_policies, load_policy
from baselines import default_gains
from baselines import layout as B
from baselines import make_controller as make_classical
from evaluation.episodes import episode_rows
from evaluation.rollout import run_episodes
from pipe_robot_env import TERMINATION_REASONS

TINY = {"learning_starts": 50, "batch_size": 32, "buffer_size": 2000, "train_freq": 4, "gradient_steps": 1,
        "n_envs": 2}


@pytest.mark.parametrize("scenario", ["paper", "randomized"])
def test_zero_residual_reproduces_antsmc_ndo_exactly(scenario: str) -> None:
    residual = gym.make("agents:PipeRobotResidual-v0", scenario=scenario, decision_period=1)
    plain = gym.make("PipeRobot-v0", scenario=scenario, decision_period=1)
    controller = make_classical("antsmc_ndo", scenario)
    obs_r, _ = residual.reset(seed=3)
    obs_p, _ = plain.reset(seed=3)
    for k in range(1500):
        action, _ = controller.predict(obs_p, episode_start=np.array([k == 0]))
        obs_p, rew_p, term_p, trunc_p, info_p = plain.step(action)
        obs_r, rew_r, term_r, trunc_r, info_r = residual.step(np.zeros(2, np.float32))
        np.testing.assert_array_equal(obs_r[:13], obs_p)
        np.testing.assert_array_equal(info_r["q"], info_p["q"])
        np.testing.assert_array_equal(info_r["tau_base"], controller.signals["tau"][0])
        assert (term_r, trunc_r) == (term_p, trunc_p)
        if term_p or trunc_p:
            break
    assert k == 1499  # the base controller kept the robot in its envelope


def test_residual_is_added_before_saturation_and_seen_by_the_base() -> None:
    env = gym.make("agents:PipeRobotResidual-v0", scenario="paper", residual_scale=0.2)
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([1.0, -1.0], np.float32))
    np.testing.assert_allclose(info["tau_residual"], [0.2 * 250, -0.2 * 12])
    expected = np.clip(info["tau_base"] + info["tau_residual"], [-250, -12], [250, 12])
    np.testing.assert_allclose(info["tau_applied"], expected, rtol=1e-6)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (23,) and not obs[13:].any()  # no base signals before its first tick


def test_residual_vector_env_equals_single_envs(rng: np.random.Generator) -> None:
    vec = gym.make_vec("agents:PipeRobotResidual-v0", num_envs=3, vectorization_mode="vector_entry_point",
                       episode_time=0.3)
    singles = [gym.make("agents:PipeRobotResidual-v0", episode_time=0.3) for _ in range(3)]
    obs, _ = vec.reset(seed=40)
    for i, env in enumerate(singles):
        np.testing.assert_array_equal(obs[i], env.reset(seed=40 + i)[0])
    for _ in range(25):
        actions = rng.uniform(-1, 1, (3, 2)).astype(np.float32)
        obs, rewards, term, trunc, _ = vec.step(actions)
        for i, env in enumerate(singles):
            o, r, te, tr, _ = env.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r
        if (term | trunc).any():
            break


@pytest.mark.parametrize("options", [{}, {"boundary_layer_range": 2.0, "boundary_layer_hold": 4}])
def test_residual_env_passes_the_checkers(options) -> None:  # type: ignore[no-untyped-def]
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gym.make("agents:PipeRobotResidual-v0", episode_time=0.5, **options)
    check_env(env.unwrapped, skip_render_check=True)
    sb3_check_env(env)


def test_zero_initialized_policy_is_the_base_controller() -> None:
    env = PipeRobotResidualSB3VecEnv(2, "randomized", episode_time=0.2)
    for cls in (ResidualSAC,):
        model = cls("MlpPolicy", env, seed=0, device="cpu", learning_starts=10, policy_kwargs={"net_arch": [16]})
        zero_residual(model)
        action, _ = model.predict(env.reset(), deterministic=True)
        np.testing.assert_array_equal(action, 0.0)


def test_a_ppo_policy_with_gsde_starts_as_the_base_controller_with_small_exploration() -> None:
    from stable_baselines3 import PPO

    env = PipeRobotResidualSB3VecEnv(2, "randomized", episode_time=0.2)
    model = PPO("MlpPolicy", env, seed=0, device="cpu", use_sde=True, n_steps=16, batch_size=16,
                policy_kwargs={"net_arch": [16]})
    zero_residual(model)
    obs = env.reset()
    np.testing.assert_array_equal(model.predict(obs, deterministic=True)[0], 0.0)
    model.policy.reset_noise(2)
    explored = np.array([model.predict(obs, deterministic=False)[0] for _ in range(3)])
    assert 0.0 < np.abs(explored).max() <= 4 * 0.1  # a few standard deviations of at most 0.1


@pytest.mark.parametrize("algo", ["sac", "td3", "ppo"])
def test_tiny_training_saves_loads_and_resumes(algo: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    extra = {"n_steps": 32, "batch_size": 32, "n_envs": 2} if algo == "ppo" else TINY
    config = TrainConfig(algo=algo, env="residual", out=str(tmp_path / algo), total_timesteps=256, eval_freq=128,
                         eval_episodes=1, checkpoint_freq=128, progress_bar=False, hyperparams=extra,
                         decision_period=10)
    path = train(config)
    assert path.is_file() and (path.parent / "config.yaml").is_file()
    exported = load_policy(path.parent)  # every run folder also holds the weights-only export
    assert exported.description["algorithm"] == algo and exported.base_controller["name"] == "antsmc_ndo"
    assert (path.parent / "evaluations.csv").read_text().count("\n") >= 2
    model = load_model(path, "residual")
    assert model.num_timesteps >= 256
    resumed = train(TrainConfig(**{**config.__dict__, "total_timesteps": 512, "resume": True}))
    assert load_model(resumed, "residual").num_timesteps >= 512


@pytest.mark.parametrize("algo", ["sac", "ppo"])
def test_the_same_seed_trains_the_same_weights_and_another_seed_others(algo: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    extra = {"n_steps": 32, "batch_size": 32, "n_envs": 2} if algo == "ppo" else TINY

    def weights(seed: int, name: str) -> bytes:
        config = TrainConfig(algo=algo, env="residual", out=str(tmp_path / name), seed=seed, total_timesteps=256,
                             eval_freq=128, eval_episodes=1, checkpoint_freq=128, progress_bar=False,
                             hyperparams=extra)
        return (train(config).parent / WEIGHTS_FILE).read_bytes()

    first = weights(0, "first")
    assert weights(0, "again") == first
    assert weights(1, "other") != first

def _tiny_sac(tmp_path: Path, **options: Any) -> Path:
    """A residual SAC agent trained for 200 decisions under ``options`` (TrainConfig fields, or
    ResidualOptions fields): its model's path."""
    residual = ResidualOptions(**{name: options.pop(name) for name in ResidualOptions.names() if name in options})
    return train(TrainConfig(algo="sac", out=str(tmp_path / "run"), total_timesteps=200, eval_freq=0,
                             checkpoint_freq=0, progress_bar=False, hyperparams=TINY, residual=residual, **options))


def _replay_matches_the_env(path: Path, env_id: str, seed: int, **env_kwargs: object) -> NDArray[np.float32]:
    """Drive ``env_id`` with the weights-only policy in ``path`` and replay the same agent, as a
    LearnedController, on PipeRobot-v0 every tick: the same true states, bit for bit. Returns the
    largest action the policy took, entry by entry."""
    env = gym.make(f"agents:{env_id}", scenario="randomized", **env_kwargs)
    plain = gym.make("PipeRobot-v0", scenario="randomized", decision_period=1,
                     full_state=bool(env_kwargs.get("full_state", False)))
    controller = LearnedController("tiny", path, "randomized")
    obs, _ = env.reset(seed=seed)
    obs_plain, _ = plain.reset(seed=seed)
    largest = np.zeros(env.action_space.shape, np.float32)
    for k in range(60):
        # the weights-only policy the controller loads (its actions equal SB3's: tests/test_weights.py)
        action = controller.policy.act(obs[None])[0]
        largest = np.maximum(largest, np.abs(action))
        obs, _, term, trunc, info = env.step(action)
        for tick in range(10):
            a, _ = controller.predict(obs_plain, episode_start=np.array([k == 0 and tick == 0]))
            obs_plain, _, _, _, info_plain = plain.step(a)
        np.testing.assert_array_equal(info["q"], info_plain["q"])
        if "boundary_layer_multipliers" in info:
            np.testing.assert_array_equal(info["boundary_layer_multipliers"], controller.boundary_layer_multipliers[0])
        if term or trunc:
            break
    return largest


def test_learned_residual_controller_matches_the_residual_env(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path)
    _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=9)


@pytest.mark.parametrize("hold", [1, 3])
def test_learned_residual_controller_with_boundary_layers_matches_the_env(tmp_path, hold) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path, boundary_layer_range=2.0, boundary_layer_hold=hold)
    description = load_policy(path.parent).description
    assert (description["boundary_layer_range"], description["boundary_layer_hold"]) == (2.0, hold)
    assert description["action"]["shape"] == [4]
    largest = _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=6, boundary_layer_range=2.0,
                                      boundary_layer_hold=hold)
    assert largest[2:].min() > 1e-3, "the policy never moved a boundary layer: the replay would not check them"


def test_the_boundary_layer_exponents_scale_the_base_controllers_boundary_layers() -> None:
    # a held exponent is the base controller with its boundary layers scaled, and zero is the base itself
    gains = default_gains("antsmc_ndo").to_dict()
    exponents = np.array([0.5, -0.75])
    gains["sliding"]["phi"] = list(np.array(gains["sliding"]["phi"]) * 2.0 ** exponents)
    for held, base_gains in ((exponents, gains), (np.zeros(2), None)):
        hybrid = gym.make("agents:PipeRobotResidual-v0", boundary_layer_range=2.0)
        alone = gym.make("agents:PipeRobotResidual-v0", gains=base_gains)
        hybrid.reset(seed=8)
        alone.reset(seed=8)
        for _ in range(200):
            info = hybrid.step(np.concatenate([np.zeros(2), held]).astype(np.float32))[4]
            info_alone = alone.step(np.zeros(2, np.float32))[4]
            np.testing.assert_array_equal(info["q"], info_alone["q"])
            np.testing.assert_array_equal(info["tau_applied"], info_alone["tau_applied"])


def test_a_boundary_layer_choice_holds_for_its_decisions() -> None:
    # with a hold of 3, the exponents of decisions 1, 2, 4, 5, ... are ignored: the same episode as
    # an agent that repeats each choice
    held_env = gym.make("agents:PipeRobotResidual-v0", boundary_layer_range=2.0, boundary_layer_hold=3)
    repeated = gym.make("agents:PipeRobotResidual-v0", boundary_layer_range=2.0)
    held_env.reset(seed=1)
    repeated.reset(seed=1)
    rng = np.random.default_rng(0)
    choice = np.zeros(2)
    for k in range(60):
        ignored = rng.uniform(-1.0, 1.0, 2)
        if k % 3 == 0:
            choice = rng.uniform(-1.0, 1.0, 2)
        info = held_env.step(np.concatenate([[0.1, 0.0], choice if k % 3 == 0 else ignored]).astype(np.float32))[4]
        info_repeated = repeated.step(np.concatenate([[0.1, 0.0], choice]).astype(np.float32))[4]
        np.testing.assert_array_equal(info["q"], info_repeated["q"])
    with pytest.raises(ValueError, match=r"boundary_layer_hold 3 needs boundary_layer_range set \(the layers"):
        TrainConfig(out="unused", residual=ResidualOptions(boundary_layer_hold=3))
    with pytest.raises(ValueError, match=r"boundary_layer_hold must be an integer in \[1, 10000\] \(decisions\)"):
        gym.make("agents:PipeRobotResidual-v0", boundary_layer_range=2.0, boundary_layer_hold=0)


def test_a_bad_boundary_layer_range_is_refused_in_one_line() -> None:
    for bad in (1.0, 20.0, True):
        with pytest.raises(ValueError, match=r"boundary_layer_range must be None or a number in \(1, 10\]"):
            gym.make("agents:PipeRobotResidual-v0", boundary_layer_range=bad)
    with pytest.raises(ValueError, match="boundary_layer_range needs a base with a boundary layer"):
        gym.make("agents:PipeRobotResidual-v0", base="pid", boundary_layer_range=2.0)
    with pytest.raises(ValueError, match="boundary_layer_range applies to the residual env only, not gains"):
        TrainConfig(env="gains", out="unused", residual=ResidualOptions(boundary_layer_range=2.0))
    env = gym.make("agents:PipeRobotResidual-v0", boundary_layer_range=2.0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action must have shape \(4,\)"):
        env.step(np.zeros(2, np.float32))


def test_learned_gains_controller_matches_the_gains_env(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = train(TrainConfig(algo="sac", env="gains", out=str(tmp_path / "g"), total_timesteps=200, eval_freq=0,
                             checkpoint_freq=0, progress_bar=False, hyperparams=TINY))
    assert load_policy(path.parent).description["gain_range"] == 3.0
    largest = _replay_matches_the_env(path, "PipeRobotGains-v0", seed=4).max()
    assert largest > 1e-3, "the policy never moved the gains: the comparison would be the base controller's"


def test_missing_or_malformed_model_files_give_clear_errors(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match="does not exist"):
        load_model(tmp_path / "nothing.zip", "residual")
    broken = tmp_path / "model.zip"
    broken.write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="no config.yaml beside it"):
        load_model(broken, "residual")
    (tmp_path / "config.yaml").write_text("config: {algo: sac, env: residual, decision_period: 10}\n")
    with pytest.raises(ValueError, match="not a readable stable-baselines3 SAC model"):
        load_model(broken, "residual")
    (tmp_path / "config.yaml").write_text("just: [a, list\n")
    with pytest.raises(ValueError, match="malformed run config"):
        load_model(broken, "residual")


def test_hyperparameter_files_parse_for_every_algo_and_env() -> None:
    for algo in ("sac", "td3", "ppo"):
        for env in ("residual", "pure"):
            params = load_hyperparams(algo, env)
            assert params["policy_kwargs"] == {"net_arch": [64, 64]}
            assert params["n_timesteps"] > 0


def test_invalid_training_options_are_refused() -> None:
    with pytest.raises(ValueError, match="algo must be one of"):
        TrainConfig(algo="dqn")
    with pytest.raises(ValueError, match=r"residual_scale must be a number in \(0, 1\] \(a fraction of tau_max\)"):
        TrainConfig(residual=ResidualOptions(residual_scale=1.5))


@pytest.mark.parametrize("name", sorted(PRETRAINED_DESCRIPTIONS))
def test_registry_loads_each_shipped_agent_and_runs_an_episode(name: str) -> None:
    from evaluation.rollout import run_episodes

    assert name in all_controllers(), f"{name} is not shipped in agents/pretrained"
    controller = make_controller(name, "randomized", num_envs=2)
    traces = run_episodes(controller, "randomized", [10_000, 10_001], episode_time=1.0)
    assert traces.q.shape == (1000, 2, 2)
    finite = np.isfinite(traces.q).all(axis=2)
    for i in range(2):  # finite up to the episode's end; NaN only after a failure
        ticks = int(finite[:, i].sum())
        assert finite[:ticks, i].all() and (ticks == 1000 or traces.failed[i])
    assert not traces.failed.any()  # one second of the randomized preset is well within every agent's reach


def test_observation_entries_beyond_float32_end_the_episode_in_evaluation_as_in_training() -> None:
    # the adaptive switching gain poked beyond float32 after the first tick: the env ends the
    # episode as diverged at that decision's end, and the controller fails it at its next decision
    huge = 1e300
    env = gym.make("agents:PipeRobotResidual-v0", scenario="randomized")
    env.reset(seed=3)
    env.step(np.zeros(2, np.float32))
    env.unwrapped._core.base.arrays.state[0, B.C_KH : B.C_KH + 2] = huge
    _, _, terminated, _, info = env.step(np.zeros(2, np.float32))
    assert terminated and TERMINATION_REASONS[int(info["termination_reason"])] == "diverged"
    controller = make_controller("residual_sac", "randomized")
    plain = gym.make("PipeRobot-v0", scenario="randomized", decision_period=1)
    obs, _ = plain.reset(seed=3)
    actions = []
    for tick in range(2 * controller.decision_period):
        if tick == 1:
            controller.base.arrays.state[0, B.C_KH : B.C_KH + 2] = huge
        action, _ = controller.predict(obs, episode_start=np.array([tick == 0]))
        actions.append(action)
        obs = plain.step(np.nan_to_num(action))[0]
    finite = np.isfinite(actions).all(axis=1)
    assert finite[: controller.decision_period].all() and not finite[controller.decision_period]


@pytest.mark.parametrize("algo", ["sac", "td3"])
def test_train_starts_the_residual_policy_as_the_base_controller(algo: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    # no gradient step happens before learning_starts: the saved policy is the initial one
    path = train(TrainConfig(algo=algo, out=str(tmp_path / algo), total_timesteps=40, eval_freq=0, checkpoint_freq=0,
                             progress_bar=False, hyperparams={**TINY, "learning_starts": 1000}))
    obs = PipeRobotResidualSB3VecEnv(4, "randomized", episode_time=0.2).reset()
    np.testing.assert_array_equal(load_model(path, "residual").predict(obs, deterministic=True)[0], 0.0)
    np.testing.assert_array_equal(load_policy(path.parent).act(obs), 0.0)


def test_rl_zoo3_callback_gives_plain_sb3_the_same_zero_start() -> None:
    from stable_baselines3 import SAC

    env = PipeRobotResidualSB3VecEnv(2, "randomized", episode_time=0.2)
    model = SAC("MlpPolicy", env, seed=0, device="cpu", learning_starts=1000, policy_kwargs={"net_arch": [16]})
    obs = env.reset()
    assert np.abs(model.predict(obs, deterministic=True)[0]).max() > 0  # plain SB3 does not start at zero
    model.learn(20, callback=ZeroResidualStart())
    np.testing.assert_array_equal(model.predict(obs, deterministic=True)[0], 0.0)


@pytest.mark.parametrize("algo", ["sac", "td3", "ppo"])
@pytest.mark.parametrize("env", ["residual", "gains", "pure", "adversary"])
def test_hyperparameter_files_give_rl_zoo3_the_env_and_start_of_pipe_robot_train(algo: str, env: str) -> None:
    import importlib

    import yaml

    from pipe_robot_env.presets import resolve_scenario

    entry = yaml.safe_load((HYPERPARAMS / f"{algo}.yml").read_text())[ENV_IDS[env]]
    config = TrainConfig(algo=algo, env=env)
    kwargs = entry["env_kwargs"]
    assert resolve_scenario(kwargs["scenario"]) == training_scenario(config)
    assert kwargs["decision_period"] == config.decision_period
    assert kwargs.get("residual_scale") == (config.residual.residual_scale if env == "residual" else None)
    assert kwargs.get("gain_range") == (config.gain_range if env == "gains" else None)
    adversary = (config.opponent, list(config.amplitude), list(config.rate)) if env == "adversary" else (None,) * 3
    assert (kwargs.get("controller"), kwargs.get("amplitude"), kwargs.get("rate")) == adversary
    if env in ("residual", "gains"):  # rl-zoo3 imports callbacks by their dotted names
        module, name = entry["callback"].rsplit(".", 1)
        assert getattr(importlib.import_module(module), name) is ZeroResidualStart
    else:
        assert "callback" not in entry
    # the env rl-zoo3 makes (gym.make with env_kwargs) is the one pipe-robot train steps
    single = gym.make(f"agents:{ENV_IDS[env]}" if env != "pure" else ENV_IDS[env], **kwargs)
    vec = make_vec_env(config, 1)
    vec.seed(5)
    obs = vec.reset()
    np.testing.assert_array_equal(single.reset(seed=5)[0], obs[0])
    for _ in range(30):
        action = np.full((1, *single.action_space.shape), 0.3, np.float32)
        obs_v, reward_v, _, _ = vec.step(action)
        obs_s, reward_s, terminated, truncated, _ = single.step(action[0])
        assert reward_v[0] == np.float32(reward_s)
        if terminated or truncated:
            break
        np.testing.assert_array_equal(obs_s, obs_v[0])


def test_hyperparameter_overrides_are_copied_not_shared() -> None:
    from agents.train import load_hyperparams

    overrides = {"policy_kwargs": {"net_arch": [16]}}
    params = load_hyperparams("td3", "residual", overrides)
    params["policy_kwargs"]["use_sde"] = False  # what SB3 does to the mapping it is given
    assert overrides == {"policy_kwargs": {"net_arch": [16]}}


def test_a_residual_cutoff_low_passes_the_residual_torque_tick_by_tick() -> None:
    env = gym.make("agents:PipeRobotResidual-v0", scenario="nominal", decision_period=1, residual_cutoff=20.0)
    tau_max = np.array(env.unwrapped.scenario.actuators.tau_max)
    keep = np.exp(-2.0 * np.pi * 20.0 * env.unwrapped.scenario.control_dt)
    env.reset(seed=0)
    for k in range(1, 30):
        info = env.step(np.ones(2, np.float32))[4]
        np.testing.assert_allclose(info["tau_residual"], (1.0 - keep**k) * 0.2 * tau_max, rtol=1e-12)


def test_a_second_order_residual_filter_is_two_first_order_stages_in_cascade() -> None:
    env = gym.make("agents:PipeRobotResidual-v0", scenario="nominal", decision_period=1, residual_cutoff=20.0,
                   residual_filter_order=2)
    tau_max = np.array(env.unwrapped.scenario.actuators.tau_max)
    keep = np.exp(-2.0 * np.pi * 20.0 * env.unwrapped.scenario.control_dt)
    env.reset(seed=0)
    for k in range(1, 30):  # the critically damped step response, 1 - keep^k - k (1 - keep) keep^k
        info = env.step(np.ones(2, np.float32))[4]
        np.testing.assert_allclose(info["tau_residual"], (1.0 - keep**k - k * (1.0 - keep) * keep**k) * 0.2 * tau_max,
                                   rtol=1e-12)


def test_a_residual_filter_order_is_refused_in_one_line() -> None:
    with pytest.raises(ValueError, match=r"residual_filter_order must be one of 1, 2, got 3"):
        gym.make("agents:PipeRobotResidual-v0", residual_cutoff=10.0, residual_filter_order=3)
    with pytest.raises(ValueError, match=r"residual_filter_order 2 needs residual_cutoff set"):
        TrainConfig(out="unused", residual=ResidualOptions(residual_filter_order=2))
    with pytest.raises(ValueError, match=r"residual_cutoff applies to the residual env only, not gains"):
        TrainConfig(env="gains", out="unused",
                    residual=ResidualOptions(residual_cutoff=10.0, residual_filter_order=2))


def test_a_residual_cutoff_is_refused_beyond_nyquist_in_one_line() -> None:
    with pytest.raises(ValueError, match=r"residual_cutoff must be None or a frequency in \(0, 500\] Hz"):
        gym.make("agents:PipeRobotResidual-v0", residual_cutoff=600.0)


def test_the_residual_variation_weight_charges_the_residual_torques_total_variation() -> None:
    weight, smoothness = 3.0, 0.01  # smoothness: the env's default weight on the squared action change
    env = gym.make("agents:PipeRobotResidual-v0", scenario="nominal", decision_period=4, residual_cutoff=30.0,
                   residual_variation_weight=weight)
    tau_max = np.array(env.unwrapped.scenario.actuators.tau_max)
    keep = np.exp(-2.0 * np.pi * 30.0 * env.unwrapped.scenario.control_dt)
    env.reset(seed=0)
    added, previous = np.zeros(2), np.zeros(2)
    for action in ([1.0, -0.5], [-0.2, 0.7], [-0.2, 0.7]):
        a = np.array(action, dtype=np.float32).astype(np.float64)  # the action space rounds to float32
        variation = 0.0
        for _ in range(4):  # the ticks of one decision, through the low-pass
            moved = keep * added + (1.0 - keep) * a * 0.2 * tau_max
            variation += float(np.sum(np.abs(moved - added) / tau_max))
            added = moved
        info = env.step(a)[4]
        expected = -smoothness * float(np.sum((a - previous) ** 2)) - weight * variation
        assert info["reward_smoothness"] == pytest.approx(expected, rel=1e-9)
        np.testing.assert_allclose(info["tau_residual"], added, rtol=1e-12)
        previous = a
    assert variation > 0.0  # a held action still moves the filtered torque, and is charged for it


def test_the_chattering_ratio_charges_applied_variation_over_the_base_controller_alone() -> None:
    weight, smoothness, seed = 2.0, 0.01, 3
    env = gym.make("agents:PipeRobotResidual-v0", scenario="randomized", decision_period=1,
                   chattering_ratio_weight=weight)
    tau_max = np.array(env.unwrapped.scenario.actuators.tau_max)
    obs, _ = env.reset(seed=seed)
    assert obs.shape == (24,) and obs[-1] == 1.0  # 13 plant entries, 10 base features, the rate at its prior
    # the denominator is the episode run with the base controller alone: the benchmark's figure
    alone = episode_rows("antsmc_ndo", "randomized", [seed])[0][0]["chattering"] / 1000.0
    rng = np.random.default_rng(0)
    own_sum, own_last, applied_last, previous = 0.0, np.zeros(2), np.zeros(2), np.zeros(2)
    ratios = []
    for tick in range(1, 200):
        a = rng.uniform(-0.3, 0.3, 2).astype(np.float32)
        obs, _, _, _, info = env.step(a)
        own_sum += float(np.sum(np.abs(info["tau_base"] - own_last) / tau_max))
        own_last = info["tau_base"]
        applied = float(np.sum(np.abs(info["tau_applied"] - applied_last) / tau_max))
        applied_last = info["tau_applied"]
        ratios.append(applied / alone)
        a64 = a.astype(np.float64)
        expected = -smoothness * float(np.sum((a64 - previous) ** 2)) - weight * ratios[-1]
        assert info["reward_smoothness"] == pytest.approx(expected, rel=1e-9)
        own_rate = (own_sum + CHATTER_PRIOR_PER_TICK * CHATTER_PRIOR_TICKS) / (tick + CHATTER_PRIOR_TICKS)
        assert obs[-1] == pytest.approx(own_rate / CHATTER_PRIOR_PER_TICK, rel=1e-6)  # float32
        previous = a64
    assert min(ratios) > 0.0 and max(ratios) > 1.0  # a dithering residual varies more than the base alone
    assert own_rate > 2.0 * CHATTER_PRIOR_PER_TICK  # and makes the base's own torque vary too, as observed


def test_learned_residual_controller_with_the_chattering_ratio_matches_the_env(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path, chattering_ratio_weight=1.0, estimator_bandwidth=25.0)
    description = load_policy(path.parent).description
    assert description["observation"]["chattering_rate"] is True and description["observation"]["shape"] == [28]
    assert _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=6, chattering_ratio_weight=1.0,
                                   estimator_bandwidth=25.0).max() > 0.0


def test_reward_weights_out_of_range_are_refused_in_one_line(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"chattering_ratio_weight must be a number in \[0, 1000\], got -2"):
        gym.make("agents:PipeRobotResidual-v0", chattering_ratio_weight=-2)
    with pytest.raises(ValueError, match="chattering_ratio_weight applies to the residual env only, not gains"):
        TrainConfig(env="gains", out="unused", residual=ResidualOptions(chattering_ratio_weight=1.0))
    with pytest.raises(ValueError, match=r"residual_variation_weight must be a number in \[0, 1000\], got -1.0"):
        gym.make("agents:PipeRobotResidual-v0", residual_variation_weight=-1.0)
    with pytest.raises(ValueError, match="residual_variation_weight applies to the residual env only, not pure"):
        TrainConfig(env="pure", out="unused", residual=ResidualOptions(residual_variation_weight=1.0))
    with pytest.raises(ValueError, match=r"quadratic_weight must be in \[0, 1000\], got 2000.0"):
        train(TrainConfig(out=str(tmp_path / "q"), quadratic_weight=2000.0))
    assert not (tmp_path / "q").exists()  # refused by the scenario's check, before the folder is written
    for name in ("residual_cutoff", "estimator_bandwidth"):
        with pytest.raises(ValueError, match=name + r" must be None or a frequency in \(0, 500\] Hz"):
            train(TrainConfig(out=str(tmp_path / name), residual=ResidualOptions(**{name: 600.0})))  # type: ignore[arg-type]
        assert not (tmp_path / name).exists()


@pytest.mark.parametrize("order", [1, 2])
def test_learned_residual_controller_with_a_cutoff_matches_the_env(tmp_path, order) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path, residual_cutoff=15.0, residual_filter_order=order)
    description = load_policy(path.parent).description
    assert (description["residual_cutoff"], description["residual_filter_order"]) == (15.0, order)
    _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=2, residual_cutoff=15.0, residual_filter_order=order)


def test_the_state_estimator_follows_the_true_state() -> None:
    env = gym.make("agents:PipeRobotResidual-v0", scenario="nominal", decision_period=1, estimator_bandwidth=30.0,
                   full_state=True)
    obs, _ = env.reset(seed=1)
    assert obs.shape == (31,)  # 17 plant entries with the true state, 10 base features, 4 estimates
    velocity_scale = np.array([ESTIMATE_VELOCITY_SCALE_X, ESTIMATE_VELOCITY_SCALE_THETA])
    position_errors, velocity_errors, velocities = [], [], []
    for tick in range(1500):
        obs = env.step(np.zeros(2, np.float32))[0]
        if tick >= 300:  # after the filter's start from rest
            position = obs[27:29] * np.array([0.01, 0.05]) + obs[2:4]
            velocity = obs[29:31] * velocity_scale + obs[4:6]
            position_errors.append(position - obs[13:15])
            velocity_errors.append(velocity - obs[15:17])
            velocities.append(obs[15:17])
    rms = [np.sqrt(np.mean(np.square(v), axis=0)) for v in (position_errors, velocity_errors, velocities)]
    assert (rms[0] < [2e-5, 5e-5]).all()  # [m, rad]
    assert (rms[1] < 0.02 * rms[2]).all()


def test_the_observer_estimator_at_the_base_controllers_poles_is_its_observer() -> None:
    eps = make_classical("antsmc_ndo", "randomized").gains.observer.eps
    env = gym.make("agents:PipeRobotResidual-v0", scenario="randomized", decision_period=1, estimator="observer",
                   estimator_bandwidth=1.0 / (2.0 * np.pi * eps))
    obs, _ = env.reset(seed=2)
    scale = np.array([0.01, 0.05])
    twin = []  # its estimates after a tick on each observation, then the base's after the same tick
    base = []
    for _ in range(300):
        twin.append(obs[23:25] * scale + obs[2:4])
        obs = env.step(np.zeros(2, np.float32))[0]
        base.append(obs[13:15] * scale + obs[2:4])
    gap = np.abs(np.array(twin) - np.array(base))
    assert (gap.max(axis=0) < [2e-7, 1e-6]).all(), gap.max(axis=0)  # [m, rad]: float32 entries
    with pytest.raises(ValueError, match="estimator observer needs estimator_bandwidth set"):
        TrainConfig(out="unused", residual=ResidualOptions(estimator="observer"))


def test_learned_residual_controller_with_the_observer_estimator_matches_the_env(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path, estimator_bandwidth=4.0, estimator="observer", residual_cutoff=10.0)
    assert load_policy(path.parent).description["estimator"] == "observer"
    assert _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=5, estimator_bandwidth=4.0,
                                   estimator="observer", residual_cutoff=10.0).max() > 0.0
    # an older run's export, from its model.zip and config.yaml, is the one training wrote
    exported = {name: (path.parent / name).read_bytes() for name in (DESCRIPTION_FILE, WEIGHTS_FILE)}
    for name in exported:
        (path.parent / name).unlink()
    export_run(path.parent)
    for name, content in exported.items():
        assert (path.parent / name).read_bytes() == content, name
    config = path.parent / "config.yaml"
    config.write_text(config.read_text().replace("normalize: false", "normalize: true"))
    with pytest.raises(ValueError, match="a normalized run needs its step's statistics"):
        export_run(path.parent)


def test_a_learned_controller_of_an_ensemble_replays_the_env(tmp_path) -> None:  # type: ignore[no-untyped-def]
    options = {"estimator_bandwidth": 25.0, "estimator": "observer", "residual_cutoff": 10.0}
    members = [_tiny_sac(tmp_path / f"seed_{seed}", seed=seed, **options).parent for seed in (0, 1)]
    path = combine_policies(members, tmp_path / "ensemble")
    largest = _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=5, **options)
    assert largest.max() > 0.0


def test_learned_residual_controller_with_a_state_estimator_matches_the_env(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path, estimator_bandwidth=25.0, residual_cutoff=10.0)
    assert load_policy(path.parent).description["estimator_bandwidth"] == 25.0
    assert _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=5, estimator_bandwidth=25.0,
                                   residual_cutoff=10.0).max() > 0.0
    with pytest.raises(ValueError, match=r"estimator_bandwidth must be None or a frequency in \(0, 500\] Hz"):
        gym.make("agents:PipeRobotResidual-v0", estimator_bandwidth=600.0)
    with pytest.raises(ValueError, match="estimator_bandwidth applies to the residual env only, not pure"):
        TrainConfig(env="pure", out="unused", residual=ResidualOptions(estimator_bandwidth=20.0))


def test_an_oracle_residual_agent_observes_the_true_state_in_evaluation_too(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = _tiny_sac(tmp_path, full_state=True)
    assert load_policy(path.parent).description["observation"]["full_state"] is True
    _replay_matches_the_env(path, "PipeRobotResidual-v0", seed=4, full_state=True)
    traces = run_episodes(LearnedController("oracle", path, "nominal"), "nominal", [0], episode_time=0.05)
    assert not traces.failed.any() and np.isfinite(traces.q).all()
    with pytest.raises(ValueError, match=r"full_state applies to the residual, gains and pure envs"):
        TrainConfig(env="adversary", out="unused", full_state=True)


def test_a_history_agent_sees_the_stack_vec_frame_stack_built(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = train(TrainConfig(algo="sac", env="pure", out=str(tmp_path / "h"), total_timesteps=200, eval_freq=0,
                             checkpoint_freq=0, progress_bar=False, hyperparams=TINY, history=3))
    # noise-free encoders: the env at 10 ticks a step and the plain one at 1 then see the same
    # measurements (noise is drawn once a step)
    exact = {"base": "randomized", "sensors": {"noise_x": 0.0, "noise_theta": 0.0}}
    controller = LearnedController("tiny", path, exact)
    assert controller.history == 3 and controller.policy.observation_dim == 3 * 13
    env = gym.make("PipeRobot-v0", scenario=exact)
    plain = gym.make("PipeRobot-v0", scenario=exact, decision_period=1)
    obs, _ = env.reset(seed=6)
    obs_plain, _ = plain.reset(seed=6)
    stack = [np.zeros_like(obs)] * 2 + [obs]  # VecFrameStack at a reset: zeros, then the observation
    for k in range(40):
        action = controller.policy.act(np.concatenate(stack)[None])[0]
        obs, _, term, trunc, info = env.step(action)
        stack = [*stack[1:], obs]
        for tick in range(10):
            a, _ = controller.predict(obs_plain, episode_start=np.array([k == 0 and tick == 0]))
            obs_plain, _, plain_term, plain_trunc, info_plain = plain.step(a)
            if plain_term or plain_trunc:
                break
        np.testing.assert_array_equal(info["q"], info_plain["q"])
        assert (term or trunc) == (plain_term or plain_trunc)
        if term or trunc:
            break
