"""The residual env's step: the base controller and the plant, tick by tick, in one Numba call."""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import NDArray

from baselines import layout as B
from baselines.kernel import control_env
from pipe_robot_env import layout as L
from pipe_robot_env.kernel import advance_env

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")
_jit_parallel = numba.njit(cache=True, nogil=True, error_model="numpy", parallel=True)

N_FEATURES = 10
"""Entries the residual env's observation adds after the plant's (five pairs)."""
_FLOAT32_MAX = float(np.finfo(np.float32).max)  # beyond, the float32 observation would be inf


class Residual(NamedTuple):
    """The residual env's own arrays, beside the plant's and the base controller's."""

    scale: float
    """Residual torque at |a| = 1, as a fraction of tau_max."""
    previous: NDArray[np.float64]
    """(N, 2): the previous residual action (the smoothness reward's reference)."""
    seen: NDArray[np.float64]
    """(N, plant obs dim): scratch, the plant's observation as the base controller reads it."""
    obs: NDArray[np.float64]
    """(N, plant obs dim + N_FEATURES): the agent's observation."""


@_jit
def features_env(g, c, plant_obs, features):  # type: ignore[no-untyped-def]
    """The base controller's signals as the residual observation shows them (``BASE_FEATURES``),
    from its state row ``c`` and the plant observation of the same env, into ``features``; all
    zero before its first tick. The reference is read as float32, as the env's observation
    gives it. False if a feature is non-finite or beyond float32."""
    if c[B.C_STARTED] == 0.0:
        features[:] = 0.0
        return True
    ok = True
    for j in range(2):
        ref = float(np.float32(plant_obs[L.OBS_REF + j]))
        scale = L.OBS_ERROR_SCALE_X if j == 0 else L.OBS_ERROR_SCALE_THETA
        features[j] = (c[B.C_QH + j] - ref) / scale
        features[2 + j] = c[B.C_S + j] / g[B.G_PHI + j]
        features[4 + j] = c[B.C_DH + j] / g[B.G_TAU_MAX + j]
        features[6 + j] = c[B.C_KH + j] / max(g[B.G_K_MAX], 1e-9)
        features[8 + j] = (c[B.C_TAU + j] - c[B.C_EXTRA + j]) / g[B.G_TAU_MAX + j]
    for k in range(N_FEATURES):
        ok = ok and abs(features[k]) <= _FLOAT32_MAX
    return ok


@_jit
def base_features(control, plant_obs, features):  # type: ignore[no-untyped-def]
    """``features_env`` for every env: ``features`` (N, N_FEATURES)."""
    for i in range(plant_obs.shape[0]):
        features_env(control.gains, control.state[i], plant_obs[i], features[i])


@_jit
def observe_env(plant, control, res, i):  # type: ignore[no-untyped-def]
    """Env i's agent observation: the plant's, then the base controller's features. Features
    that overflow end the episode as diverged, and the observation keeps its last finite ones."""
    plant_dim = plant.obs.shape[1]
    features = np.empty(N_FEATURES)
    if features_env(control.gains, control.state[i], plant.obs[i], features):
        res.obs[i, plant_dim:] = features
    else:
        plant.flags[i] = L.DIVERGED
    res.obs[i, :plant_dim] = plant.obs[i]


@_jit
def residual_env(plant, cfg, control, res, i, r_x, r_th):  # type: ignore[no-untyped-def]
    """One decision of env i: the residual (r_x, r_th) is held for the decision period; each
    tick the base controller acts on the newest measurement, the residual torque is added
    before saturation, the plant steps one tick.

    The reward's tracking term is the mean over the period's ticks (zero after a termination);
    effort and smoothness are on the residual, the agent's own action. The base controller
    reads the observation rounded to float32 and its action is rounded to float32, as through
    ``PipeRobot-v0``'s spaces, so that a zero residual reproduces the base controller on the
    plain env bit for bit. A base controller driven to a non-finite torque ends the episode as
    ``DIVERGED`` before the plant sees the torque, so the plant keeps its last finite state.
    """
    p, o, seen = plant.params[i], plant.obs[i], res.seen[i]
    extra_x = r_x * res.scale * p[L.A_TAU_MAX]
    extra_th = r_th * res.scale * p[L.A_TAU_MAX + 1]
    tracking = 0.0
    for _ in range(cfg.decision_period):
        for k in range(o.shape[0]):
            seen[k] = np.float32(o[k])
        a_x, a_th = control_env(control.kind, control.gains, control.state[i], seen, extra_x, extra_th)
        a_x, a_th = float(np.float32(a_x)), float(np.float32(a_th))
        if not (np.isfinite(a_x) and np.isfinite(a_th)):
            plant.flags[i] = L.DIVERGED
            break
        advance_env(plant, i, a_x, a_th, 1, cfg)
        tracking += plant.out[i, L.O_TRACKING]
        if plant.flags[i] != L.OK or plant.state[i, L.X_TICK] >= cfg.episode_ticks:
            break
    d_x, d_th = r_x - res.previous[i, 0], r_th - res.previous[i, 1]
    plant.out[i, L.O_TRACKING] = tracking / cfg.decision_period
    plant.out[i, L.O_EFFORT] = -p[L.R_W_EFFORT] * 0.5 * (r_x * r_x + r_th * r_th)
    plant.out[i, L.O_SMOOTH] = -p[L.R_W_SMOOTH] * (d_x * d_x + d_th * d_th)
    res.previous[i, 0], res.previous[i, 1] = r_x, r_th
    observe_env(plant, control, res, i)


# Each env reads and writes only its own rows: the serial and the parallel loop give the same
# results bit for bit, and the serial one spares a single env the threads' start-up.


@_jit
def residual_step_batch(plant, cfg, control, res, residual, active):  # type: ignore[no-untyped-def]
    """``residual_env`` for the active envs, one after the other."""
    for i in range(residual.shape[0]):
        if active[i]:
            residual_env(plant, cfg, control, res, i, residual[i, 0], residual[i, 1])


@_jit_parallel
def residual_step_batch_parallel(plant, cfg, control, res, residual, active):  # type: ignore[no-untyped-def]
    """``residual_step_batch`` with the envs shared among Numba's threads."""
    for i in numba.prange(residual.shape[0]):
        if active[i]:
            residual_env(plant, cfg, control, res, i, residual[i, 0], residual[i, 1])
