"""The batched control kernel: observers and the ladder's control laws, compiled with Numba.

A controller's arrays travel as one :class:`Control` record; ``control_env`` runs one env's
tick, so that other kernels (the residual env's) can interleave it with the plant's. The
nominal model's terms come from ``pipe_robot_env.terms``, the same code the plant runs with
the true parameters.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import NDArray

from baselines import layout as B
from pipe_robot_env import layout as L
from pipe_robot_env.kernel import key_caches_on_sources
from pipe_robot_env.terms import (
    acceleration,
    coriolis_term,
    gravity_terms,
    inverse_dynamics,
    mass_terms,
    nominal_friction,
)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")
_jit_parallel = numba.njit(cache=True, nogil=True, error_model="numpy", parallel=True)


class Control(NamedTuple):
    """A batched controller's arrays, laid out as ``baselines.layout`` says."""

    kind: int
    """The rung (``B.PID`` ... ``B.ANTSMC_NDO``)."""
    gains: NDArray[np.float64]
    """(G_SIZE,): gains and nominal model, shared by the batch."""
    state: NDArray[np.float64]
    """(N, C_SIZE): each env's observer states, integrators, adaptive gains and signals."""


@_jit
def beta(e, gamma, mu):  # type: ignore[no-untyped-def]
    """Singularity-free |e|^g sign(e) and its slope (docs/model.md section 6): a quadratic patch for |e| < mu."""
    a = abs(e)
    if a >= mu:
        return math.copysign(a**gamma, e), gamma * a ** (gamma - 1.0)
    r1 = (2.0 - gamma) * mu ** (gamma - 1.0)
    r2 = (gamma - 1.0) * mu ** (gamma - 2.0)
    return r1 * e + r2 * e * a, r1 + 2.0 * r2 * a


@_jit
def boundary_sat(x):  # type: ignore[no-untyped-def]
    return min(max(x, -1.0), 1.0)


@_jit
def _observe(g, c, y_x, y_th, cos_a, sin_a, use_ndo):  # type: ignore[no-untyped-def]
    """One explicit-Euler step of the high-gain observer and the disturbance observer, fed the
    saturated torque of the previous tick. The observer predicts to the new tick and corrects
    with the innovation y - q_pred: comparing y with the old estimate instead would leave a
    bias of dt^2 a1/eps qd, a third of a millimetre at the paper's gains."""
    dt = g[B.G_DT]
    qx, qth, vx, vth = c[B.C_QH], c[B.C_QH + 1], c[B.C_VH], c[B.C_VH + 1]
    cos_th, sin_th = math.cos(qth), math.sin(qth)
    f0_x = nominal_friction(vx, g[B.G_COULOMB], g[B.G_VISCOUS], g[B.G_V_EPS])
    f0_th = nominal_friction(vth, g[B.G_COULOMB + 1], g[B.G_VISCOUS + 1], g[B.G_V_EPS])
    tau_x, tau_th = c[B.C_TAU_S], c[B.C_TAU_S + 1]
    dh_x, dh_th = c[B.C_DH], c[B.C_DH + 1]
    acc_x, acc_th = acceleration(cos_th, sin_th, vth, tau_x + dh_x - f0_x, tau_th + dh_th - f0_th, cos_a, sin_a,
                                  g[B.G_M_BODY], g[B.G_M_ARM], g[B.G_INERTIA], g[B.G_L_COM], g[B.G_GRAVITY])
    h1 = g[B.G_A1] / g[B.G_EPS]
    h2 = g[B.G_A2] / (g[B.G_EPS] * g[B.G_EPS])
    # predict to the new tick, then correct with the innovation of the new measurement
    qx_pred, qth_pred = qx + dt * vx, qth + dt * vth
    vx_pred, vth_pred = vx + dt * acc_x, vth + dt * acc_th
    in_x, in_th = y_x - qx_pred, y_th - qth_pred
    if use_ndo:
        ell = g[B.G_NDO]
        c12 = coriolis_term(sin_th, vth, g[B.G_M_ARM], g[B.G_L_COM])
        g_x, g_th = gravity_terms(cos_th, sin_th, cos_a, sin_a, g[B.G_M_BODY], g[B.G_M_ARM], g[B.G_L_COM],
                                  g[B.G_GRAVITY])
        # z' = L (-C0^T vh + G0 + F0 - tau_s - dh); C0^T vh = (0, c12 vx)
        c[B.C_Z] += dt * ell * (g_x + f0_x - tau_x - dh_x)
        c[B.C_Z + 1] += dt * ell * (-c12 * vx + g_th + f0_th - tau_th - dh_th)
    qx_new, qth_new = qx_pred + dt * h1 * in_x, qth_pred + dt * h1 * in_th
    vx_new, vth_new = vx_pred + dt * h2 * in_x, vth_pred + dt * h2 * in_th
    c[B.C_QH], c[B.C_QH + 1], c[B.C_VH], c[B.C_VH + 1] = qx_new, qth_new, vx_new, vth_new
    if use_ndo:
        ell = g[B.G_NDO]
        m11, m12, m22 = mass_terms(math.cos(qth_new), g[B.G_M_BODY], g[B.G_M_ARM], g[B.G_INERTIA], g[B.G_L_COM])
        c[B.C_DH] = c[B.C_Z] + ell * (m11 * vx_new + m12 * vth_new)
        c[B.C_DH + 1] = c[B.C_Z + 1] + ell * (m12 * vx_new + m22 * vth_new)


@_jit
def _start(g, c, y_x, y_th):  # type: ignore[no-untyped-def]
    """Episode start (docs/model.md section 4): qh = q_m, vh = 0 limits the peaking; dh = 0, kh = k_init."""
    c[:] = 0.0
    c[B.C_QH], c[B.C_QH + 1] = y_x, y_th
    c[B.C_KH], c[B.C_KH + 1] = g[B.G_K_INIT], g[B.G_K_INIT + 1]
    c[B.C_STARTED] = 1.0


@_jit
def control_env(kind, g, c, o, extra_x, extra_th):  # type: ignore[no-untyped-def]
    """One control tick of one env (state row ``c``, observation ``o``): observers, control
    law, saturation, adaptation. Returns the saturated torque / tau_max.

    (extra_x, extra_th) is a torque added to the law's before saturation (a residual agent's;
    zero otherwise): saturation, anti-windup and the observers all see the sum, which is what
    the actuators get.
    """
    use_ndo = kind == B.NTSMC_NDO or kind == B.ANTSMC_NDO
    terminal = kind == B.NTSMC or kind == B.NTSMC_NDO or kind == B.ANTSMC_NDO
    dt = g[B.G_DT]
    alpha = o[L.OBS_INCLINATION]
    cos_a, sin_a = math.cos(alpha), math.sin(alpha)
    y_x, y_th = o[L.OBS_Q_MEASURED], o[L.OBS_Q_MEASURED + 1]
    if c[B.C_STARTED] == 0.0:
        _start(g, c, y_x, y_th)
    else:
        _observe(g, c, y_x, y_th, cos_a, sin_a, use_ndo)
    qx, qth, vx, vth = c[B.C_QH], c[B.C_QH + 1], c[B.C_VH], c[B.C_VH + 1]
    e0, e1 = qx - o[L.OBS_REF], qth - o[L.OBS_REF + 1]
    ed0, ed1 = vx - o[L.OBS_REF_VEL], vth - o[L.OBS_REF_VEL + 1]
    if kind == B.PID:
        tau0 = -(g[B.G_KP] * e0 + g[B.G_KI] * c[B.C_INT] + g[B.G_KD] * ed0)
        tau1 = -(g[B.G_KP + 1] * e1 + g[B.G_KI + 1] * c[B.C_INT + 1] + g[B.G_KD + 1] * ed1)
    else:
        if kind == B.CTC:
            v0 = o[L.OBS_REF_ACC] - g[B.G_KD] * ed0 - g[B.G_KP] * e0
            v1 = o[L.OBS_REF_ACC + 1] - g[B.G_KD + 1] * ed1 - g[B.G_KP + 1] * e1
        elif kind == B.LQR:
            v0 = o[L.OBS_REF_ACC] - g[B.G_KD] * ed0 - g[B.G_KP] * e0 - g[B.G_KI] * c[B.C_INT]
            v1 = o[L.OBS_REF_ACC + 1] - g[B.G_KD + 1] * ed1 - g[B.G_KP + 1] * e1 - g[B.G_KI + 1] * c[B.C_INT + 1]
        else:
            s0, a0 = _surface(g, 0, e0, ed0, o[L.OBS_REF_ACC], terminal)
            s1, a1 = _surface(g, 1, e1, ed1, o[L.OBS_REF_ACC + 1], terminal)
            c[B.C_S], c[B.C_S + 1] = s0, s1
            k0 = (c[B.C_KH] if kind == B.ANTSMC_NDO else g[B.G_SWITCH]) * g[B.G_K_SCALE]
            k1 = (c[B.C_KH + 1] if kind == B.ANTSMC_NDO else g[B.G_SWITCH + 1]) * g[B.G_K_SCALE + 1]
            v0 = a0 - g[B.G_REACH] * s0 - k0 * boundary_sat(s0 / g[B.G_PHI])
            v1 = a1 - g[B.G_REACH + 1] * s1 - k1 * boundary_sat(s1 / g[B.G_PHI + 1])
        tau0, tau1 = inverse_dynamics(
            math.cos(qth), math.sin(qth), vth, v0, v1,
            nominal_friction(vx, g[B.G_COULOMB], g[B.G_VISCOUS], g[B.G_V_EPS]),
            nominal_friction(vth, g[B.G_COULOMB + 1], g[B.G_VISCOUS + 1], g[B.G_V_EPS]),
            cos_a, sin_a, g[B.G_M_BODY], g[B.G_M_ARM], g[B.G_INERTIA], g[B.G_L_COM], g[B.G_GRAVITY])
        tau0, tau1 = tau0 - c[B.C_DH], tau1 - c[B.C_DH + 1]
    c[B.C_TAU], c[B.C_TAU + 1] = tau0 + extra_x, tau1 + extra_th
    c[B.C_EXTRA], c[B.C_EXTRA + 1] = extra_x, extra_th
    for j in range(2):
        limit = g[B.G_TAU_MAX + j]
        tau = c[B.C_TAU + j]
        saturated = abs(tau) > limit
        c[B.C_TAU_S + j] = min(max(tau, -limit), limit)
        # anti-windup: neither the integrator nor the adaptive gain grows while saturated
        if (kind == B.PID or kind == B.LQR) and not saturated:
            c[B.C_INT + j] += dt * (e0 if j == 0 else e1)
        if kind == B.ANTSMC_NDO and not saturated and abs(c[B.C_S + j]) > g[B.G_PHI + j]:
            c[B.C_KH + j] = min(max(c[B.C_KH + j] + dt * g[B.G_ETA] * abs(c[B.C_S + j]), g[B.G_K_MIN]), g[B.G_K_MAX])
    return c[B.C_TAU_S] / g[B.G_TAU_MAX], c[B.C_TAU_S + 1] / g[B.G_TAU_MAX + 1]


@_jit
def _control_with(kind, g, c, obs, skip, extra, actions, i):  # type: ignore[no-untyped-def]
    """Env i's tick with the gain row ``g`` and state row ``c``; a skipped env holds its torque."""
    if skip[i]:
        actions[i, 0], actions[i, 1] = c[B.C_TAU_S] / g[B.G_TAU_MAX], c[B.C_TAU_S + 1] / g[B.G_TAU_MAX + 1]
    else:
        actions[i, 0], actions[i, 1] = control_env(kind, g, c, obs[i], extra[i, 0], extra[i, 1])


@_jit
def control_batch_rows(control, rows, obs, skip, extra, actions):  # type: ignore[no-untyped-def]
    """``control_batch`` with env i's gains in ``rows[i]`` instead of the shared row (a
    gain-scheduling agent's)."""
    for i in range(obs.shape[0]):
        _control_with(control.kind, rows[i], control.state[i], obs, skip, extra, actions, i)


# As the plant's: each env reads and writes only its own rows, so the serial and the parallel
# loop give the same results bit for bit; the serial one spares small batches the threads.


@_jit
def control_batch(control, obs, skip, extra, actions):  # type: ignore[no-untyped-def]
    """One control tick for every env (``control_env``); ``extra`` (N, 2) as there. ``skip[i]``
    holds env i's last saturated torque without touching its state (a non-finite measurement
    under the ``hold`` policy). ``actions`` gets tau_s / tau_max."""
    for i in range(obs.shape[0]):
        _control_with(control.kind, control.gains, control.state[i], obs, skip, extra, actions, i)


@_jit_parallel
def control_batch_parallel(control, obs, skip, extra, actions):  # type: ignore[no-untyped-def]
    """``control_batch`` with the envs shared among Numba's threads."""
    for i in numba.prange(obs.shape[0]):
        _control_with(control.kind, control.gains, control.state[i], obs, skip, extra, actions, i)


@_jit
def _surface(g, j, e, ed, acc_ref, terminal):  # type: ignore[no-untyped-def]
    """Sliding variable s and the equivalent acceleration a_eq of joint j (docs/model.md section 6)."""
    k1 = g[B.G_K1 + j]
    if terminal:
        b, slope = beta(e, g[B.G_GAMMA], g[B.G_MU])
        k2 = g[B.G_K2 + j]
        return ed + k1 * e + k2 * b, acc_ref - k1 * ed - k2 * slope * ed
    return ed + k1 * e, acc_ref - k1 * ed


@_jit
def observe_tick(g, c, y_x, y_th, applied_x, applied_th, inclination, use_ndo):  # type: ignore[no-untyped-def]
    """The observers alone, on one env's state row ``c``: a new measurement (y_x, y_th) and the
    torque applied since the previous one; the first call after a reset starts them."""
    if c[B.C_STARTED] == 0.0:
        _start(g, c, y_x, y_th)
        return
    c[B.C_TAU_S], c[B.C_TAU_S + 1] = applied_x, applied_th
    _observe(g, c, y_x, y_th, math.cos(inclination), math.sin(inclination), use_ndo)


@_jit
def observe_batch(g, c, measured, applied, inclination, use_ndo):  # type: ignore[no-untyped-def]
    """``observe_tick`` for every env: ``measured`` and ``applied`` (N, 2), ``inclination`` (N,)."""
    for i in range(measured.shape[0]):
        observe_tick(g, c[i], measured[i, 0], measured[i, 1], applied[i, 0], applied[i, 1], inclination[i], use_ndo)


key_caches_on_sources(globals(), ("pipe_robot_env", "baselines"))
