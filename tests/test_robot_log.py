"""The robot log format: round trip, one-line refusals naming the file and field, the wrapper."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from pipe_robot_env import PARAMS
from pipe_robot_env.robot_log import LOG_FORMAT_VERSION, EpisodeLogger, RobotLog, read_log, write_log


def _log(n: int = 50) -> RobotLog:
    t = np.arange(1, n + 1) * 1e-3
    q = np.stack([0.1 * np.sin(t), 0.2 * np.cos(t)], -1)
    return RobotLog(t, q, np.ones((n, 2)), np.full(n, 0.5), 1e-3, 9.81, "hand", -1, {})


def test_round_trip(tmp_path):
    path = write_log(tmp_path / "a.npz", _log())
    back = read_log(path)
    assert back.samples == 50 and back.scenario == "hand" and back.seed == -1 and back.truth == {}
    np.testing.assert_array_equal(back.q_measured, _log().q_measured)


def _save(path, **arrays):
    np.savez(path, **arrays)
    return path


def _arrays(log: RobotLog) -> dict:
    return {"format_version": np.int64(LOG_FORMAT_VERSION), "time": log.time, "q_measured": log.q_measured,
            "tau_applied": log.tau_applied, "inclination_told": log.inclination_told, "dt": 1e-3,
            "gravity": 9.81, "scenario": np.str_("hand"), "seed": np.int64(3)}


@pytest.mark.parametrize("change, field", [
    ({"format_version": np.int64(2)}, "format_version"),
    ({"q_measured": np.ones((50, 3))}, "q_measured"),
    ({"tau_applied": np.full((50, 2), np.nan)}, "tau_applied"),
    ({"time": np.r_[np.arange(25), np.arange(25)] * 1e-3}, "time"),
    ({"dt": -1.0}, "dt"),
    ({"extra_field": np.ones(3)}, "extra_field"),
])
def test_bad_file_is_refused_naming_file_and_field(tmp_path, change, field):
    path = _save(tmp_path / "bad.npz", **{**_arrays(_log()), **change})
    with pytest.raises(ValueError) as err:
        read_log(path)
    message = str(err.value)
    assert message.startswith(f"{path}: {field} ") and "\n" not in message


def test_missing_key_and_not_npz(tmp_path):
    arrays = _arrays(_log())
    del arrays["inclination_told"]
    with pytest.raises(ValueError, match="inclination_told is missing"):
        read_log(_save(tmp_path / "m.npz", **arrays))
    (tmp_path / "x.npz").write_text("not a log")
    with pytest.raises(ValueError, match="not an NPZ robot log"):
        read_log(tmp_path / "x.npz")


def test_wrapper_logs_any_policy(tmp_path):
    env = EpisodeLogger(gym.make("PipeRobot-v0", scenario="mismatch", decision_period=1, episode_time=0.05),
                        tmp_path)
    for seed in (4, 5):
        obs, info = env.reset(seed=seed)
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(env.action_space.sample())
            done = terminated or truncated
    env.close()
    assert [p.name for p in env.paths] == ["episode_0.npz", "episode_1.npz"]
    log = read_log(env.paths[1])
    assert log.samples == 50 and log.seed == 5 and log.scenario == "mismatch"
    np.testing.assert_allclose(log.time, np.arange(1, 51) * 1e-3)
    np.testing.assert_allclose(log.truth["truth_q"][-1], info["q"])
    assert log.truth["truth_params"][PARAMS["m_body"]] == pytest.approx(info["params"][PARAMS["m_body"]])
    noise = log.q_measured - log.truth["truth_q"]  # the default encoders: 1e-5 noise, no quantization
    assert 2e-6 < np.std(noise) < 5e-5
