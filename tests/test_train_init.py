"""``train()`` starts a residual agent as exactly its base controller: a zero residual, before any learning."""

from __future__ import annotations

import copy

import gymnasium as gym
import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from agents.policies import LearnedController, load_model
from agents.train import TrainConfig, train
from baselines import default_gains, load_gains, make_controller

# learning_rate 0: the optimizers run but cannot move a weight, so the saved model is the one
# train() built, whatever the budget makes SB3 do (PPO updates after its first rollout). Copied per
# call: SB3 writes into the policy_kwargs it is given.
UNTRAINED = {"learning_rate": 0.0, "learning_starts": 1000, "batch_size": 32, "buffer_size": 1000, "n_envs": 2,
             "policy_kwargs": {"net_arch": [16]}}
PPO_UNTRAINED = {"learning_rate": 0.0, "n_steps": 16, "batch_size": 32, "n_envs": 2,
                 "policy_kwargs": {"net_arch": [16]}}


@pytest.fixture(scope="module", params=["sac", "td3", "ppo"])
def untrained(request, tmp_path_factory):  # type: ignore[no-untyped-def]
    algo = request.param
    out = tmp_path_factory.mktemp(algo)
    path = train(TrainConfig(algo=algo, env="residual", scenario="randomized", out=str(out), total_timesteps=32,
                             eval_freq=0, checkpoint_freq=0, progress_bar=False,
                             hyperparams=copy.deepcopy(PPO_UNTRAINED if algo == "ppo" else UNTRAINED)))
    return path


def test_train_builds_a_policy_whose_residual_is_zero(untrained) -> None:  # type: ignore[no-untyped-def]
    """On observations of real episodes (and on arbitrary ones), the deterministic action is 0."""
    model = load_model(untrained, "residual")
    env = gym.make("agents:PipeRobotResidual-v0", scenario="randomized")
    observations = []
    for seed in (1, 2):
        obs, _ = env.reset(seed=seed)
        for _ in range(20):
            observations.append(obs)
            obs, *_ = env.step(env.action_space.sample())
    observations.extend(np.random.default_rng(0).normal(0.0, 3.0, (50, obs.size)).astype(np.float32))
    actions, _ = model.predict(np.array(observations), deterministic=True)
    np.testing.assert_array_equal(actions, 0.0)


def test_train_builds_an_agent_that_is_the_base_controller(untrained) -> None:  # type: ignore[no-untyped-def]
    """The trained-but-not-yet-learned agent on the plain env acts exactly as antsmc_ndo, tick by tick."""
    learned = LearnedController("untrained", untrained, "randomized")
    base = make_controller("antsmc_ndo", "randomized")
    envs = [gym.make("PipeRobot-v0", scenario="randomized", decision_period=1) for _ in range(2)]
    obs = [env.reset(seed=5)[0] for env in envs]
    for k in range(300):
        start = np.array([k == 0])
        a_learned, _ = learned.predict(obs[0], episode_start=start)
        a_base, _ = base.predict(obs[1], episode_start=start)
        np.testing.assert_array_equal(a_learned, a_base)
        steps = [env.step(a) for env, a in zip(envs, (a_learned, a_base), strict=True)]
        obs = [s[0] for s in steps]
        np.testing.assert_array_equal(steps[0][4]["q"], steps[1][4]["q"])
        if steps[1][2] or steps[1][3]:
            break
    assert k > 100


def test_an_agent_trained_on_other_base_gains_ships_with_them(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """--base-gains: the untrained agent is antsmc_ndo with those gains over its tuned ones, tick by tick."""
    gains_file = tmp_path / "wide.yaml"
    gains_file.write_text("sliding:\n  phi: [0.11, 0.28]\n")
    path = train(TrainConfig(algo="sac", env="residual", out=str(tmp_path / "run"), total_timesteps=32, eval_freq=0,
                             checkpoint_freq=0, progress_bar=False, base_gains=str(gains_file),
                             hyperparams=copy.deepcopy(UNTRAINED)))
    learned = LearnedController("wide", path.parent, "randomized")
    expected = load_gains(gains_file, default_gains("antsmc_ndo"))
    assert learned.base.gains == expected and expected != default_gains("antsmc_ndo")
    assert expected.observer == default_gains("antsmc_ndo").observer  # the rest stays as tuned
    base = make_controller("antsmc_ndo", "randomized", gains=expected)
    env = gym.make("PipeRobot-v0", scenario="randomized", decision_period=1)
    obs, _ = env.reset(seed=5)
    for k in range(200):
        start = np.array([k == 0])
        a_learned, _ = learned.predict(obs, episode_start=start)
        np.testing.assert_array_equal(a_learned, base.predict(obs, episode_start=start)[0])
        obs, *_ = env.step(a_learned)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"env": "pure", "base_gains": "x.yaml"}, "base_gains applies to the residual and gains envs only, not pure"),
    ({"env": "residual", "base_gains": "missing.yaml"}, "gains file 'missing.yaml' does not exist"),
])
def test_base_gains_are_refused_in_one_line_before_anything_is_written(kwargs, message, tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        TrainConfig(out=str(tmp_path / "run"), **kwargs)
    assert not (tmp_path / "run").exists()
