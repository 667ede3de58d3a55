"""Property tests (Hypothesis) over actions and scenario overrides.

Whatever the action (any float32, huge ones included) and whatever the scenario override
(random values of every field: in range, out of range, of the wrong type, 400-digit integers,
NaN and inf), either the config is refused with a one-line ``ValueError`` naming a field, or
every observation and reward stays finite and inside the observation space. Derandomized,
so that CI sees the same cases every run.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from pipe_robot_env.config import Range
from pipe_robot_env.presets import PRESETS
from pipe_robot_env.scenario import Scenario

IDS = ["PipeRobot-v0", "PipeRobotResidual-v0"]
FUZZ = settings(derandomize=True, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
SHORT = {"scenario": "hard", "episode_time": 0.1}  # 10 decisions: resets happen
MAX_TICK_WORK = 20_000  # substeps per step beyond which a config is not stepped (it would be slow, not wrong)

# any float32, NaN and the infinities included
float32s = st.floats(width=32, allow_nan=True, allow_infinity=True)
actions = st.lists(st.tuples(float32s, float32s), min_size=1, max_size=25)


def _check_obs(env: Any, obs: np.ndarray, reward: Any) -> None:
    space = getattr(env, "single_observation_space", env.observation_space)
    rows = obs if obs.ndim == 2 else obs[None]
    assert np.isfinite(rows).all() and np.isfinite(reward).all()
    assert all(row in space for row in rows)


def _drive(env: Any, sequence: list[tuple[float, float]], n: int | None) -> None:
    """Step ``env`` through ``sequence``; a non-finite action must raise and change nothing."""
    obs, _ = env.reset(seed=0)
    _check_obs(env, obs, 0.0)
    for pair in sequence:
        action = np.array(pair, np.float32) if n is None else np.tile(np.array(pair, np.float32), (n, 1))
        if not np.isfinite(action).all():
            with pytest.raises(ValueError, match="action must be finite"):
                env.step(action)
            continue
        obs, reward, terminated, truncated, _ = env.step(action)
        _check_obs(env, obs, reward)
        if n is None and (terminated or truncated):
            obs, _ = env.reset()
            _check_obs(env, obs, 0.0)


@pytest.mark.parametrize("env_id", IDS)
def test_any_action_keeps_the_single_env_finite(env_id: str) -> None:
    env = gym.make(env_id, **SHORT)

    @settings(FUZZ, max_examples=40)
    @given(actions)
    def check(sequence: list[tuple[float, float]]) -> None:
        _drive(env, sequence, None)

    check()


@pytest.mark.parametrize("env_id", IDS)
def test_any_action_keeps_the_vector_env_finite(env_id: str) -> None:
    env = gym.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point", **SHORT)

    @settings(FUZZ, max_examples=25)
    @given(actions)
    def check(sequence: list[tuple[float, float]]) -> None:
        _drive(env, sequence, 3)

    check()


# ------------------------------------------------------------------ scenario overrides

def _leaves(cls: type, prefix: str = "") -> list[tuple[str, Any, Any]]:
    """(dotted path, type hint, default) of every leaf field of a config dataclass."""
    out = []
    instance = cls()
    for f in dataclasses.fields(cls):
        hint = typing.get_type_hints(cls)[f.name]
        default = getattr(instance, f.name)
        path = f"{prefix}{f.name}"
        if dataclasses.is_dataclass(hint) and hint is not Range:
            out += _leaves(hint, f"{path}.")
        else:
            out.append((path, hint, default))
    return out


LEAVES = [leaf for leaf in _leaves(Scenario) if leaf[0] not in ("name", "description")]
FIELD_NAMES = {path.split(".")[-1] for path, _, _ in LEAVES}

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**400), max_value=10**400),
    st.sampled_from([0, 1, -1, 0.5, 1e-300, 1e300, 10**400, float("nan"), float("inf"), -float("inf")]),
)
wrong_types = st.one_of(st.text(max_size=4), st.none(), st.booleans(), st.lists(st.integers(), max_size=3),
                        st.dictionaries(st.text(max_size=3), st.integers(), max_size=2))


def _near(default: Any) -> st.SearchStrategy[Any]:
    """A plausible value: the default scaled by a factor in [0.25, 2] (often accepted, so that
    accepted configs get stepped too)."""
    if isinstance(default, bool):
        return st.booleans()
    if isinstance(default, int):
        return st.integers(min_value=1, max_value=max(2 * default, 4))
    if isinstance(default, float):
        return st.floats(0.25, 2.0).map(lambda k: k * default if default else k - 0.25)
    if isinstance(default, tuple):
        return st.tuples(*(_near(v) for v in default)).map(list)
    if isinstance(default, Range):
        return st.tuples(_near(default.low), st.floats(0.0, 1.0)).map(
            lambda t: {"low": t[0], "high": t[0] + abs(t[0]) * t[1], "kind": default.kind})
    return st.just(default)


def _value(hint: Any, default: Any) -> st.SearchStrategy[Any]:
    """Two times in three a plausible value, else anything: far out of range, non-finite, huge,
    or of the wrong type."""
    if typing.get_origin(hint) is typing.Literal:
        plausible: st.SearchStrategy[Any] = st.sampled_from(typing.get_args(hint))
        wild = st.one_of(wrong_types, numbers)
    elif hint is Range:
        plausible = _near(default)
        wild = st.one_of(numbers, wrong_types, st.fixed_dictionaries(
            {"low": numbers, "high": numbers, "kind": st.sampled_from(["absolute", "relative", "bogus"])}))
    elif typing.get_origin(hint) is tuple:
        plausible = _near(default)
        wild = st.one_of(st.lists(numbers, min_size=0, max_size=3), wrong_types)
    else:
        plausible = _near(default)
        wild = st.one_of(numbers, wrong_types)
    return st.one_of(plausible, plausible, wild)


@st.composite
def overrides(draw: st.DrawFn) -> tuple[dict[str, Any], list[str]]:
    """A mapping for ``gym.make(scenario=...)``: a preset base and 1 to 3 overridden leaves."""
    chosen = draw(st.lists(st.sampled_from(LEAVES), min_size=1, max_size=3, unique_by=lambda leaf: leaf[0]))
    data: dict[str, Any] = {"base": draw(st.sampled_from(sorted(PRESETS)))}
    for path, hint, default in chosen:
        node = data
        *parents, leaf = path.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = draw(_value(hint, default))
    return data, [path for path, _, _ in chosen]


def _names_a_field(message: str, paths: list[str]) -> bool:
    tokens = message.replace("[", " ").replace(":", " ").replace(",", " ").split()
    names = {part for token in tokens for part in token.split(".")}
    return bool(names & FIELD_NAMES) or any(p.split(".")[0] in message for p in paths)


def _make_and_run(env_id: str, data: dict[str, Any], paths: list[str]) -> bool:
    """Refused with one line naming a field (False), or finite and in the space throughout (True)."""
    try:
        env = gym.make(env_id, scenario=data)
    except ValueError as err:
        message = str(err)
        assert "\n" not in message and _names_a_field(message, paths), (data, message)
        return False
    sc = env.unwrapped.scenario
    obs, _ = env.reset(seed=1)
    _check_obs(env, obs, 0.0)
    if sc.decision_period * sc.substeps > MAX_TICK_WORK:
        return True
    rng = np.random.default_rng(0)
    for _ in range(5):
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1.5, 1.5, 2).astype(np.float32))
        _check_obs(env, obs, reward)
        assert math.isfinite(info["time"])
        if terminated or truncated:
            break
    return True


EXTREMES = [1.7e308, -1e300, 1e-300, 1e6, -1e6, 10**400, float("nan")]


def _set(path: str, value: Any, base: str) -> dict[str, Any]:
    data: dict[str, Any] = {"base": base}
    node = data
    *parents, leaf = path.split(".")
    for part in parents:
        node = node.setdefault(part, {})
    node[leaf] = value
    return data


@pytest.mark.parametrize("path, hint, default", [leaf for leaf in LEAVES if typing.get_origin(leaf[1])
                                                  is not typing.Literal and leaf[1] not in (bool, str)],
                         ids=lambda v: v if isinstance(v, str) else "")
def test_an_extreme_value_in_any_field_is_refused_or_harmless(path: str, hint: Any, default: Any) -> None:
    """Every numeric field at absurd magnitudes, on a plain and on the hardest preset (whose
    quantization and impacts hide some values): refused naming the field, or harmless."""
    for value in EXTREMES:
        as_field = [value, value] if typing.get_origin(hint) is tuple else value
        for env_id, base in (("PipeRobot-v0", "nominal"), ("PipeRobot-v0", "hard"),
                             ("PipeRobotResidual-v0", "nominal")):
            _make_and_run(env_id, _set(path, as_field, base), [path])


@settings(FUZZ, max_examples=250)
@given(overrides(), st.sampled_from(IDS))
def test_any_scenario_override_is_refused_by_field_or_stays_finite(case: tuple[dict, list[str]], env_id: str) -> None:
    data, paths = case
    event("accepted" if _make_and_run(env_id, data, paths) else "refused")
