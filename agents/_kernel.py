"""The residual env's step: the base controller and the plant, tick by tick, in one Numba call."""

from __future__ import annotations

import numba
import numpy as np

from baselines._kernel import control_batch
from pipe_robot_env._kernel import step_batch
from pipe_robot_env._layout import (
    A_TAU_MAX,
    DIVERGED,
    O_EFFORT,
    O_SMOOTH,
    O_TRACKING,
    OK,
    R_W_EFFORT,
    R_W_SMOOTH,
    X_TICK,
)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def residual_step_batch(params, state, refs, impacts, rng, obs, flags, out, model, dt, substeps,  # type: ignore[no-untyped-def]
                        episode_ticks, kind, gains, ctrl, residual, residual_scale, prev_residual, active,
                        decision_period, running, skip, extra, total, seen, full_state):
    """Hold the residual for ``decision_period`` ticks; each tick the base controller acts on
    the newest measurement, the residual torque is added before saturation, the plant steps.

    ``obs`` is the plant's observation, updated every tick. The reward's tracking term is the
    mean over the period's ticks (zero after a termination); effort and smoothness are on the
    residual, the agent's own action. The base controller reads the observation rounded to
    float32 (``seen``) and its action is rounded to float32, as through ``PipeRobot-v0``'s
    spaces, so that a zero residual reproduces the base controller on the plain env bit for bit.

    A base controller driven to a non-finite torque ends its env's episode as ``DIVERGED``
    before the plant sees the torque, so the plant keeps its last finite state.
    """
    n = params.shape[0]
    tracking = [0.0] * n
    for i in range(n):
        running[i] = active[i]
        for j in range(2):
            extra[i, j] = residual[i, j] * residual_scale * params[i, A_TAU_MAX + j]
    for _ in range(decision_period):
        for i in range(n):
            skip[i] = not running[i]
            for k in range(obs.shape[1]):
                seen[i, k] = np.float32(obs[i, k])
        control_batch(kind, gains, ctrl, seen, skip, extra, total)
        for i in range(n):
            total[i, 0], total[i, 1] = np.float32(total[i, 0]), np.float32(total[i, 1])
            if running[i] and not (np.isfinite(total[i, 0]) and np.isfinite(total[i, 1])):
                flags[i] = DIVERGED
                running[i] = False
        step_batch(params, state, refs, impacts, rng, total, running, out, obs, flags, model, dt, substeps, 1,
                   episode_ticks, full_state)
        for i in range(n):
            if running[i]:
                tracking[i] += out[i, O_TRACKING]
                if flags[i] != OK or state[i, X_TICK] >= episode_ticks:
                    running[i] = False
    for i in range(n):
        if active[i]:
            r0, r1 = residual[i, 0], residual[i, 1]
            d0, d1 = r0 - prev_residual[i, 0], r1 - prev_residual[i, 1]
            out[i, O_TRACKING] = tracking[i] / decision_period
            out[i, O_EFFORT] = -params[i, R_W_EFFORT] * 0.5 * (r0 * r0 + r1 * r1)
            out[i, O_SMOOTH] = -params[i, R_W_SMOOTH] * (d0 * d0 + d1 * d1)
            prev_residual[i, 0], prev_residual[i, 1] = r0, r1
