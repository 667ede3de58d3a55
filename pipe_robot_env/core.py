"""The batched core shared by the single env, the native vector env and the SB3 adapter.

It owns the arrays of N envs and calls the one kernel; the shells only translate between
Gymnasium's (or SB3's) conventions and these arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from pipe_robot_env import _kernel
from pipe_robot_env import _layout as L
from pipe_robot_env.draw import draw_episode, max_impacts, reference_width
from pipe_robot_env.scenario import REFERENCE_KINDS, Scenario

ObsArray = NDArray[np.float32]
# The info table, read by the single env, the native vector env and the SB3 adapter alike. Every
# info, on reset and on step, holds every key, as numeric numpy scalars and arrays (so that
# vector envs and TorchRL batch them into tensors; strings would not): "time", the step fields,
# the episode's draws and "termination_reason" (a code, 0 while the episode runs).
# step fields: (array, first column, width)
STEP_INFO_FIELDS: dict[str, tuple[str, int, int]] = {
    "reward_tracking": ("out", L.O_TRACKING, 1), "reward_effort": ("out", L.O_EFFORT, 1),
    "reward_smoothness": ("out", L.O_SMOOTH, 1), "tracking_error": ("out", L.O_ERR, 2),
    "q": ("state", L.X_POS, 2), "qd": ("state", L.X_VEL, 2), "q_ref": ("out", L.O_REF, 2),
    "tau_applied": ("out", L.O_TAU, 2), "tau_ext": ("out", L.O_EXT, 2), "disturbance": ("out", L.O_DIST, 2),
    "friction": ("out", L.O_FRICTION, 2),
}
# the episode's draws, fixed from reset on: name -> shape per env and dtype
EPISODE_INFO_FIELDS: dict[str, tuple[tuple[int, ...], Any]] = {
    "params": ((len(L.PARAMS_FIELDS),), np.float64), "inclination_told": ((), np.float64),
    "friction_scale": ((), np.float64), "actuator_lag": ((), np.float64),
    "encoder_noise": ((2,), np.float64), "reference_kind": ((), np.int64), "n_impacts": ((), np.int64),
}
PARAMS_FIELDS = L.PARAMS_FIELDS
"""The entries of ``info["params"]``, the true plant's draws, in order (a flat array rather
than a dict, so that every info batches into tensors)."""


def _take(array: NDArray[Any], rows: NDArray[np.int64] | slice | int) -> Any:
    """``array[rows]`` as a fresh value (a copy of an array, or a numpy scalar)."""
    value = array[rows]
    return value.copy() if isinstance(value, np.ndarray) else value


def check_actions(actions: NDArray[Any], num_envs: int) -> NDArray[np.float64]:
    """Validate normalized actions of shape (N, 2): refuse NaN/inf, clip to [-1, 1]."""
    a = np.asarray(actions, dtype=np.float64)
    if a.shape != (num_envs, 2) and not (num_envs == 1 and a.shape == (2,)):
        expected = "(2,)" if num_envs == 1 else f"({num_envs}, 2)"
        raise ValueError(f"action must have shape {expected} (2 normalized torques per env), got {a.shape}")
    a = a.reshape(num_envs, 2)
    if not np.isfinite(a).all():
        bad = np.argwhere(~np.isfinite(a))[0]
        raise ValueError(
            f"action must be finite (normalized torques in [-1, 1]); got {a[tuple(bad)]} "
            f"for env {bad[0]}, joint {('x', 'theta')[bad[1]]}"
        )
    return np.clip(a, -1.0, 1.0)


class BatchCore:
    """State, parameters and outputs of ``num_envs`` envs of one scenario."""

    def __init__(self, scenario: Scenario, num_envs: int, full_state: bool = False):
        if num_envs < 1:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        self.scenario = scenario
        self.num_envs = num_envs
        self.full_state = full_state
        self.obs_dim = L.OBS_FULL if full_state else L.OBS_BASE
        self.model = L.FRICTION_MODELS.index(scenario.friction.model)
        n = num_envs
        self.params = np.zeros((n, L.P_SIZE))
        self.state = np.zeros((n, L.S_SIZE))
        self.refs = np.zeros((n, 2, reference_width(scenario)))
        self.impacts = np.zeros((n, max_impacts(scenario), 4))
        self.rng_state = np.zeros(n, dtype=np.uint64)
        self.out = np.zeros((n, L.OUT_SIZE))
        self.obs = np.zeros((n, self.obs_dim))
        self.plant_obs = self.obs  # what the kernel writes; a subclass may extend ``obs`` beyond it
        self.flags = np.zeros(n, dtype=np.int64)
        self.steps = np.zeros(n, dtype=np.int64)
        self._episode = {name: np.zeros((n, *shape), dtype=dtype)
                         for name, (shape, dtype) in EPISODE_INFO_FIELDS.items()}

    def reset_env(self, i: int, rng: np.random.Generator) -> dict[str, Any]:
        """Draw a new episode for env ``i`` from ``rng``; its observation is left in ``obs[i]``."""
        seed, drawn = draw_episode(self.scenario, rng, self.params[i], self.state[i], self.refs[i], self.impacts[i])
        self.rng_state[i] = np.uint64(seed)
        for name in EPISODE_INFO_FIELDS:
            self._episode[name][i] = drawn[name] if name != "reference_kind" else REFERENCE_KINDS.index(drawn[name])
        self.out[i] = 0.0
        self.flags[i] = L.OK
        self.steps[i] = 0
        idx = np.array([i])
        _kernel.observe_batch(self.params, self.state, self.refs, self.rng_state, self.out, self.plant_obs, idx,
                              self.scenario.control_dt, self.full_state)
        return drawn

    def step(self, actions: NDArray[np.float64], active: NDArray[np.bool_]) -> None:
        sc = self.scenario
        _kernel.step_batch(self.params, self.state, self.refs, self.impacts, self.rng_state, actions, active,
                           self.out, self.plant_obs, self.flags, self.model, sc.control_dt, sc.substeps,
                           sc.decision_period, sc.episode_ticks, self.full_state)
        self.steps[active] += 1

    def terminated(self) -> NDArray[np.bool_]:
        return self.flags != L.OK

    def truncated(self) -> NDArray[np.bool_]:
        return self.state[:, L.X_TICK] >= self.scenario.episode_ticks

    def rewards(self) -> NDArray[np.float64]:
        return self.out[:, L.O_TRACKING] + self.out[:, L.O_EFFORT] + self.out[:, L.O_SMOOTH]

    def info_arrays(self, rows: NDArray[np.int64] | slice | int) -> dict[str, Any]:
        """The per-step info fields of the envs in ``rows`` (a leading env axis unless ``rows`` is
        one index); views of fresh copies of the buffers, so they are safe to keep."""
        out, state = np.array(self.out[rows]), np.array(self.state[rows])
        arrays: dict[str, Any] = {"time": state[..., L.X_TICK] * self.scenario.control_dt}
        for key, (source, col, width) in STEP_INFO_FIELDS.items():
            block = out if source == "out" else state
            arrays[key] = block[..., col] if width == 1 else block[..., col : col + width]
        return arrays

    def infos(self, rows: NDArray[np.int64] | slice | int) -> dict[str, Any]:
        """The whole info of the envs in ``rows`` (the step fields, the episode's draws and the
        termination reason), with a leading env axis unless ``rows`` is one index; safe to keep."""
        info = self.info_arrays(rows)
        for name, values in self._episode.items():
            info[name] = _take(values, rows)
        info["termination_reason"] = _take(self.flags, rows)
        return info

    def step_info(self, i: int) -> dict[str, Any]:
        """The ``info`` of env ``i`` as its last reset or step left it (safe to keep)."""
        return self.infos(i)
