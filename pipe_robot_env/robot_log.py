"""The robot log: what a real in-pipe robot records in one episode, one NPZ file per episode.

Format version 1 (``LOG_FORMAT_VERSION``); every array is float64 unless said, T samples:

============================  ============  ==================================================
key                           shape         meaning
============================  ============  ==================================================
``format_version``            ()  int       1
``time``                      (T,)          sample time [s], strictly increasing
``q_measured``                (T, 2)        encoder positions (x [m], theta [rad]) at ``time``,
                                            with their noise and quantization
``tau_applied``               (T, 2)        torque the actuators applied (F [N], tau [N m]) over
                                            the interval that ends at ``time``
``inclination_told``          (T,)          the pipe inclination the robot is told [rad]
``dt``                        ()            nominal sample period [s], > 0
``gravity``                   ()            gravitational acceleration [m/s^2]
``scenario``                  ()  str       name of the scenario or robot the log comes from
``seed``                      ()  int       episode seed (-1: none, e.g. a real robot)
============================  ============  ==================================================

A simulated log also holds the truth, under keys that start with ``truth_`` and that no
identification reads (tests and validation compare against them): ``truth_q`` and
``truth_qd`` (T, 2), the true state at ``time``; ``truth_params`` (6,), the true plant's
``PARAMS_FIELDS`` (m_body, m_arm, inertia_arm, l_com, inclination, gravity);
``truth_friction_scale`` (), the drawn factor on the scenario's friction levels.

:func:`write_log` writes a file atomically; :func:`read_log` validates one (version, keys,
shapes, finite values, increasing time) and refuses a bad one in one line naming the file and
the field. :class:`EpisodeLogger` is a Gymnasium wrapper that logs any policy's episodes.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from pipe_robot_env import layout as L

LOG_FORMAT_VERSION = 1
"""The version this code writes and reads."""
TRUTH_PREFIX = "truth_"
"""Keys of the true state and parameters start with it (simulated logs only)."""
PARAMS_FIELDS = L.PARAMS_FIELDS
_SERIES = {"time": 1, "q_measured": 2, "tau_applied": 2, "inclination_told": 1}
"""The per-sample series and their columns (1: a vector of T)."""
_TRUTH_SHAPES = {"truth_q": 2, "truth_qd": 2}
MIN_SAMPLES = 10
"""Fewest samples a log may hold."""


@dataclass(frozen=True)
class RobotLog:
    """One episode's log, validated (see the module docstring for each field's meaning)."""

    time: NDArray[np.float64]
    q_measured: NDArray[np.float64]
    tau_applied: NDArray[np.float64]
    inclination_told: NDArray[np.float64]
    dt: float
    gravity: float
    scenario: str
    seed: int
    truth: dict[str, NDArray[np.float64]]
    """The ``truth_*`` arrays by key, empty for a real robot's log."""
    path: str = ""
    """The file it was read from (for messages)."""

    @property
    def samples(self) -> int:
        return int(self.time.shape[0])


def write_log(path: str | Path, log: RobotLog) -> Path:
    """Write ``log`` to ``path`` (an ``.npz``), atomically: a crash never leaves half a file."""
    path = Path(path)
    arrays: dict[str, Any] = {
        "format_version": np.int64(LOG_FORMAT_VERSION), "time": log.time, "q_measured": log.q_measured,
        "tau_applied": log.tau_applied, "inclination_told": log.inclination_told, "dt": np.float64(log.dt),
        "gravity": np.float64(log.gravity), "scenario": np.str_(log.scenario), "seed": np.int64(log.seed),
    }
    for key, value in log.truth.items():
        if not key.startswith(TRUTH_PREFIX):
            raise ValueError(f"truth key {key!r} must start with {TRUTH_PREFIX!r}")
        arrays[key] = np.asarray(value, dtype=np.float64)
    _validate(arrays, str(path))
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".npz")
    os.close(fd)
    try:
        np.savez_compressed(tmp, **arrays)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def read_log(path: str | Path) -> RobotLog:
    """Read and validate a log; a bad file raises one ValueError line naming it and the field."""
    name = str(path)
    if not Path(path).is_file():
        raise ValueError(f"log {name!r} does not exist")
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
    except (OSError, ValueError, EOFError) as err:
        raise ValueError(f"{name}: not an NPZ robot log ({' '.join(str(err).split())[:120]})") from None
    return _validate(arrays, name)


def _validate(arrays: dict[str, Any], name: str) -> RobotLog:
    def fail(key: str, message: str) -> ValueError:
        return ValueError(f"{name}: {key} {message}")

    required = ("format_version", *_SERIES, "dt", "gravity", "scenario", "seed")
    for key in required:
        if key not in arrays:
            raise fail(key, f"is missing (a version-{LOG_FORMAT_VERSION} log holds {', '.join(required)})")
    version = np.asarray(arrays["format_version"])
    if version.shape != () or version.dtype.kind not in "iu" or int(version) != LOG_FORMAT_VERSION:
        raise fail("format_version", f"must be {LOG_FORMAT_VERSION}, got {version!r:.40}")
    series: dict[str, NDArray[np.float64]] = {}
    n = None
    for key, columns in {**_SERIES, **{k: c for k, c in _TRUTH_SHAPES.items() if k in arrays}}.items():
        value = _float_array(arrays[key], key, fail)
        n = value.shape[0] if n is None and value.ndim >= 1 else n
        expected = (n,) if columns == 1 else (n, columns)
        if value.shape != expected:
            raise fail(key, f"must have shape {_shape(expected)}, got {_shape(value.shape)}")
        if not np.all(np.isfinite(value)):
            first = int(np.flatnonzero(~np.isfinite(value))[0]) // columns
            raise fail(key, f"must be finite; first bad sample {first}")
        series[key] = value
    assert n is not None
    if n < MIN_SAMPLES:
        raise fail("time", f"must hold at least {MIN_SAMPLES} samples, got {n}")
    steps = np.diff(series["time"])
    if np.any(steps <= 0.0):
        raise fail("time", f"must be strictly increasing; sample {int(np.flatnonzero(steps <= 0.0)[0]) + 1} is not")
    scalars = {}
    for key in ("dt", "gravity"):
        value = _float_array(arrays[key], key, fail)
        if value.shape != () or not np.isfinite(value) or value <= 0.0:
            raise fail(key, f"must be one finite number > 0, got {value!r:.40}")
        scalars[key] = float(value)
    scenario, seed = np.asarray(arrays["scenario"]), np.asarray(arrays["seed"])
    if scenario.shape != () or scenario.dtype.kind != "U":
        raise fail("scenario", f"must be one string, got {scenario!r:.40}")
    if seed.shape != () or seed.dtype.kind not in "iu":
        raise fail("seed", f"must be one integer, got {seed!r:.40}")
    truth: dict[str, NDArray[np.float64]] = {}
    for key in arrays:
        if key.startswith(TRUTH_PREFIX):
            value = series.pop(key) if key in series else _float_array(arrays[key], key, fail)
            if not np.all(np.isfinite(value)):
                raise fail(key, "must be finite")
            truth[key] = value
        elif key not in required:
            raise fail(key, f"is not a field of a version-{LOG_FORMAT_VERSION} log (truth keys start with "
                            f"{TRUTH_PREFIX!r})")
    if "truth_params" in truth and truth["truth_params"].shape != (len(PARAMS_FIELDS),):
        shape = _shape(truth["truth_params"].shape)
        raise fail("truth_params", f"must have shape ({len(PARAMS_FIELDS)},), got {shape}")
    return RobotLog(series["time"], series["q_measured"], series["tau_applied"], series["inclination_told"],
                    scalars["dt"], scalars["gravity"], str(scenario), int(seed), truth, name)


def _float_array(value: Any, key: str, fail: Any) -> NDArray[np.float64]:
    value = np.asarray(value)
    if value.dtype.kind not in "fiu":
        raise fail(key, f"must hold numbers, got dtype {value.dtype}")
    return value.astype(np.float64)


def _shape(shape: tuple[int | None, ...]) -> str:
    return "(" + ", ".join("T" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"


class EpisodeLogger(gym.Wrapper[Any, Any, Any, Any]):
    """Log every episode of a ``PipeRobot-v0`` env (any policy) as a robot log in ``folder``.

    One sample per step: the measured positions of the observation, ``info["tau_applied"]``
    (the last tick's applied torque) and the told inclination. For identification make the
    env with ``decision_period=1``, so every control tick is a sample. An episode's file,
    ``folder/episode_K.npz`` (K counts from ``first_index``), is written when it ends or, if it
    is cut off, on ``close()``; ``paths`` lists those written.
    """

    def __init__(self, env: gym.Env[Any, Any], folder: str | Path, first_index: int = 0):
        super().__init__(env)
        self.folder = Path(folder)
        self.paths: list[Path] = []
        self._index = first_index
        self._rows: list[tuple[float, NDArray[np.float64], NDArray[np.float64], float,
                               NDArray[np.float64], NDArray[np.float64]]] = []
        self._episode: dict[str, Any] = {}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        self._flush()
        obs, info = self.env.reset(seed=seed, options=options)
        self._episode = {"seed": -1 if seed is None else int(seed), "params": np.array(info["params"], dtype=float),
                         "friction_scale": float(info["friction_scale"])}
        return obs, info

    def step(self, action: Any) -> tuple[Any, SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        o = np.asarray(obs, dtype=np.float64)
        q_m = o[L.OBS_Q_MEASURED : L.OBS_Q_MEASURED + 2]
        self._rows.append((float(info["time"]), q_m.copy(), np.array(info["tau_applied"], dtype=float),
                           float(o[L.OBS_INCLINATION]), np.array(info["q"], dtype=float),
                           np.array(info["qd"], dtype=float)))
        if terminated or truncated:
            self._flush()
        return obs, reward, terminated, truncated, info

    def close(self) -> None:
        self._flush()
        super().close()

    def _flush(self) -> None:
        rows, self._rows = self._rows, []
        if len(rows) < MIN_SAMPLES:
            return
        scenario = self.env.unwrapped.scenario  # type: ignore[attr-defined]
        time, q_m, tau, told, q, qd = (np.array(column) for column in zip(*rows, strict=True))
        log = RobotLog(time, q_m, tau, told, scenario.control_dt * scenario.decision_period,
                       float(scenario.nominal.robot.gravity), scenario.name, self._episode["seed"],
                       {"truth_q": q, "truth_qd": qd, "truth_params": self._episode["params"],
                        "truth_friction_scale": np.float64(self._episode["friction_scale"])})
        self.paths.append(write_log(self.folder / f"episode_{self._index}.npz", log))
        self._index += 1
