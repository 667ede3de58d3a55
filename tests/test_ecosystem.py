"""At home in other RL codebases: infos that batch into tensors, a native vector env that
returns exactly what ``SyncVectorEnv`` does (infos and masks included), Gymnasium's vector
attribute API, and a spec whose ``max_episode_steps`` is where the env truncates."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from pipe_robot_env import TERMINATION_REASONS

IDS = ["PipeRobot-v0", "PipeRobotResidual-v0"]
# short episodes, and an axial envelope that random torques leave at different steps
ENDS = {"base": "randomized", "episode_time": 0.08, "envelope_x": 0.004}


def _assert_same(a: Any, b: Any, where: str = "info") -> None:
    """Equal values of equal types (dtypes included), recursively through dicts."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and sorted(a) == sorted(b), f"{where}: keys {sorted(a)} != {sorted(b)}"
        for key in a:
            _assert_same(a[key], b[key], f"{where}[{key!r}]")
        return
    if isinstance(a, tuple):
        assert isinstance(b, tuple) and len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            _assert_same(x, y, f"{where}[{k}]")
        return
    if isinstance(a, np.ndarray) and a.dtype == object:  # final_obs: arrays or None
        assert isinstance(b, np.ndarray) and b.dtype == object and a.shape == b.shape, where
        for x, y in zip(a, b, strict=True):
            assert (x is None) == (y is None), where
            if x is not None:
                _assert_same(x, y, where)
        return
    assert type(a) is type(b), f"{where}: {type(a)} != {type(b)}"
    if isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, f"{where}: {a.dtype}{a.shape} != {b.dtype}{b.shape}"
    np.testing.assert_array_equal(a, b, err_msg=where)


def _pair(env_id: str, n: int, mode: AutoresetMode, **kwargs: Any) -> tuple[Any, SyncVectorEnv]:
    native = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", autoreset_mode=mode, **kwargs)
    sync = SyncVectorEnv([lambda: gym.make(env_id, **kwargs) for _ in range(n)], autoreset_mode=mode)
    return native, sync


@pytest.mark.parametrize("mode", [AutoresetMode.SAME_STEP, AutoresetMode.NEXT_STEP])
@pytest.mark.parametrize("env_id", IDS)
def test_native_vector_env_returns_what_sync_vector_env_does(env_id: str, mode: AutoresetMode) -> None:
    native, sync = _pair(env_id, 4, mode, scenario=ENDS)
    _assert_same(native.reset(seed=3), sync.reset(seed=3), "reset")
    rng = np.random.default_rng(0)
    ends = partial = terminations = 0
    for t in range(40):
        actions = rng.uniform(-1, 1, (4, 2)).astype(np.float32)
        got, want = native.step(actions), sync.step(actions)
        for name, x, y in zip(("obs", "reward", "terminated", "truncated", "info"), got, want, strict=True):
            _assert_same(x, y, f"step {t} {name}")
        done = got[2] | got[3]
        ends += int(done.sum())
        terminations += int(got[2].sum())
        partial += 0 < done.sum() < 4  # some envs end, others run on: the masks matter
    assert partial >= 3 and 2 <= terminations < ends  # both terminations and truncations


@pytest.mark.parametrize("env_id", IDS)
def test_infos_have_the_same_numeric_keys_on_reset_and_step(env_id: str) -> None:
    """What TorchRL's info reader needs: one key set, fixed shapes, numbers only."""
    env = gym.make(env_id, scenario=ENDS)
    _, info = env.reset(seed=0)
    layout = {key: np.shape(value) for key, value in info.items()}
    rng = np.random.default_rng(1)
    reasons = set()
    for _ in range(60):
        _, _, terminated, truncated, info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        assert {key: np.shape(value) for key, value in info.items()} == layout
        for key, value in info.items():
            assert isinstance(value, (np.ndarray, np.number)) and np.issubdtype(value.dtype, np.number), key
        reasons.add(TERMINATION_REASONS[info["termination_reason"]])
        if terminated or truncated:
            _, info = env.reset()
            assert {key: np.shape(value) for key, value in info.items()} == layout
            assert info["termination_reason"] == 0 and info["time"] == 0.0
    assert "left_envelope_x" in reasons and "" in reasons


def test_vector_attribute_api_matches_sync_vector_env() -> None:
    native, sync = _pair("PipeRobot-v0", 3, AutoresetMode.NEXT_STEP, scenario="randomized")
    for name in ("scenario", "observation_space", "action_space", "render_mode"):
        values = native.get_attr(name)
        assert isinstance(values, tuple) and len(values) == 3
        assert values == sync.get_attr(name), name
    assert native.call("scenario") == native.get_attr("scenario")
    assert native.call("get_wrapper_attr", "action_space") == sync.call("get_wrapper_attr", "action_space")
    # seeding through set_attr: the same episodes as SyncVectorEnv seeded the same way
    for env in (native, sync):
        env.set_attr("np_random", [seeding.np_random(50 + i)[0] for i in range(3)])
    _assert_same(native.reset(), sync.reset(), "reset after set_attr")
    assert all(isinstance(g, np.random.Generator) for g in native.get_attr("np_random"))
    actions = np.full((3, 2), 0.2, np.float32)
    native.step(actions), sync.step(actions)
    for mine, theirs in zip(native.call("step_info"), sync.call("unwrapped"), strict=True):
        _assert_same(mine, theirs._core.step_info(0), "step_info")
    with pytest.raises(AttributeError, match="no attribute 'nope' it can serve"):
        native.get_attr("nope")
    with pytest.raises(AttributeError, match="cannot set 'scenario'"):
        native.set_attr("scenario", "nominal")
    with pytest.raises(ValueError, match="a list or tuple of 3 values"):
        native.set_attr("np_random", [np.random.default_rng(0)])
    with pytest.raises(ValueError, match="one Generator shared by several envs"):
        native.set_attr("np_random", np.random.default_rng(0))
    with pytest.raises(AttributeError, match="supports only the env methods"):
        native.call("launch")


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize(
    "kwargs, steps",
    [({}, 1000), ({"decision_period": 3}, 3334), ({"scenario": "nominal", "episode_time": 0.05}, 5),
     ({"scenario": {"control_dt": 0.002, "episode_time": 0.1}, "decision_period": 7}, 8)],
)
def test_spec_max_episode_steps_is_where_the_env_truncates(env_id: str, kwargs: dict, steps: int) -> None:
    env = gym.make(env_id, **kwargs)
    assert env.spec.max_episode_steps == steps == env.unwrapped.scenario.max_episode_steps
    assert "TimeLimit" not in str(env)  # the env truncates itself: no second, possibly different, limit
    vec = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point", **kwargs)
    assert vec.spec.max_episode_steps == steps
    if steps > 100:
        return
    remade = gym.make(env.spec)  # through the spec: a TimeLimit at the same step
    for e in (env, remade):
        e.reset(seed=0)
        for k in range(1, steps + 1):
            _, _, terminated, truncated, _ = e.step(np.zeros(2, np.float32))
            assert not terminated and truncated == (k == steps)
