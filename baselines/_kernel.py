"""The batched control kernel: observers and the ladder's control laws, compiled with Numba.

The nominal model's terms come from ``pipe_robot_env.dynamics``, the same code the plant runs
with the true parameters.
"""

from __future__ import annotations

import math

import numba

from baselines._layout import (
    ANTSMC_NDO,
    C_DH,
    C_EXTRA,
    C_INT,
    C_KH,
    C_QH,
    C_S,
    C_STARTED,
    C_TAU,
    C_TAU_S,
    C_VH,
    C_Z,
    CTC,
    G_A1,
    G_A2,
    G_COULOMB,
    G_DT,
    G_EPS,
    G_ETA,
    G_GAMMA,
    G_GRAVITY,
    G_INERTIA,
    G_K1,
    G_K2,
    G_K_INIT,
    G_K_MAX,
    G_K_MIN,
    G_KD,
    G_KI,
    G_KP,
    G_L_COM,
    G_M_ARM,
    G_M_BODY,
    G_MU,
    G_NDO,
    G_PHI,
    G_REACH,
    G_SWITCH,
    G_TAU_MAX,
    G_V_EPS,
    G_VISCOUS,
    NTSMC,
    NTSMC_NDO,
    PID,
)
from pipe_robot_env._layout import OBS_INCLINATION, OBS_Q_MEASURED, OBS_REF, OBS_REF_ACC, OBS_REF_VEL
from pipe_robot_env.dynamics import _acceleration, _coriolis_term, _gravity_terms, _mass_terms, _nominal_friction

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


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
    dt = g[G_DT]
    qx, qth, vx, vth = c[C_QH], c[C_QH + 1], c[C_VH], c[C_VH + 1]
    cos_th, sin_th = math.cos(qth), math.sin(qth)
    f0_x = _nominal_friction(vx, g[G_COULOMB], g[G_VISCOUS], g[G_V_EPS])
    f0_th = _nominal_friction(vth, g[G_COULOMB + 1], g[G_VISCOUS + 1], g[G_V_EPS])
    tau_x, tau_th = c[C_TAU_S], c[C_TAU_S + 1]
    dh_x, dh_th = c[C_DH], c[C_DH + 1]
    acc_x, acc_th = _acceleration(cos_th, sin_th, vth, tau_x + dh_x - f0_x, tau_th + dh_th - f0_th, cos_a, sin_a,
                                  g[G_M_BODY], g[G_M_ARM], g[G_INERTIA], g[G_L_COM], g[G_GRAVITY])
    h1 = g[G_A1] / g[G_EPS]
    h2 = g[G_A2] / (g[G_EPS] * g[G_EPS])
    # predict to the new tick, then correct with the innovation of the new measurement
    qx_pred, qth_pred = qx + dt * vx, qth + dt * vth
    vx_pred, vth_pred = vx + dt * acc_x, vth + dt * acc_th
    in_x, in_th = y_x - qx_pred, y_th - qth_pred
    if use_ndo:
        ell = g[G_NDO]
        c12 = _coriolis_term(sin_th, vth, g[G_M_ARM], g[G_L_COM])
        g_x, g_th = _gravity_terms(cos_th, sin_th, cos_a, sin_a, g[G_M_BODY], g[G_M_ARM], g[G_L_COM], g[G_GRAVITY])
        # z' = L (-C0^T vh + G0 + F0 - tau_s - dh); C0^T vh = (0, c12 vx)
        c[C_Z] += dt * ell * (g_x + f0_x - tau_x - dh_x)
        c[C_Z + 1] += dt * ell * (-c12 * vx + g_th + f0_th - tau_th - dh_th)
    qx_new, qth_new = qx_pred + dt * h1 * in_x, qth_pred + dt * h1 * in_th
    vx_new, vth_new = vx_pred + dt * h2 * in_x, vth_pred + dt * h2 * in_th
    c[C_QH], c[C_QH + 1], c[C_VH], c[C_VH + 1] = qx_new, qth_new, vx_new, vth_new
    if use_ndo:
        ell = g[G_NDO]
        m11, m12, m22 = _mass_terms(math.cos(qth_new), g[G_M_BODY], g[G_M_ARM], g[G_INERTIA], g[G_L_COM])
        c[C_DH] = c[C_Z] + ell * (m11 * vx_new + m12 * vth_new)
        c[C_DH + 1] = c[C_Z + 1] + ell * (m12 * vx_new + m22 * vth_new)


@_jit
def _start(g, c, y_x, y_th):  # type: ignore[no-untyped-def]
    """Episode start (docs/model.md section 4): qh = q_m, vh = 0 limits the peaking; dh = 0, kh = k_init."""
    c[:] = 0.0
    c[C_QH], c[C_QH + 1] = y_x, y_th
    c[C_KH], c[C_KH + 1] = g[G_K_INIT], g[G_K_INIT + 1]
    c[C_STARTED] = 1.0


@_jit
def control_batch(kind, g, c, obs, skip, extra, actions):  # type: ignore[no-untyped-def]
    """One control tick for every env: observers, control law, saturation, adaptation.

    ``extra`` (N, 2) is a torque added to the law's before saturation (a residual agent's; zero
    otherwise): saturation, anti-windup and the observers all see the sum, which is what the
    actuators get. ``skip[i]`` holds env i's last saturated torque without touching its state
    (a non-finite measurement under the ``hold`` policy). ``actions`` gets tau_s / tau_max.
    """
    use_ndo = kind == NTSMC_NDO or kind == ANTSMC_NDO
    terminal = kind == NTSMC or kind == NTSMC_NDO or kind == ANTSMC_NDO
    dt = g[G_DT]
    for i in range(obs.shape[0]):
        ci = c[i]
        o = obs[i]
        if skip[i]:
            actions[i, 0] = ci[C_TAU_S] / g[G_TAU_MAX]
            actions[i, 1] = ci[C_TAU_S + 1] / g[G_TAU_MAX + 1]
            continue
        alpha = o[OBS_INCLINATION]
        cos_a, sin_a = math.cos(alpha), math.sin(alpha)
        y_x, y_th = o[OBS_Q_MEASURED], o[OBS_Q_MEASURED + 1]
        if ci[C_STARTED] == 0.0:
            _start(g, ci, y_x, y_th)
        else:
            _observe(g, ci, y_x, y_th, cos_a, sin_a, use_ndo)
        qx, qth, vx, vth = ci[C_QH], ci[C_QH + 1], ci[C_VH], ci[C_VH + 1]
        e0, e1 = qx - o[OBS_REF], qth - o[OBS_REF + 1]
        ed0, ed1 = vx - o[OBS_REF_VEL], vth - o[OBS_REF_VEL + 1]
        if kind == PID:
            tau0 = -(g[G_KP] * e0 + g[G_KI] * ci[C_INT] + g[G_KD] * ed0)
            tau1 = -(g[G_KP + 1] * e1 + g[G_KI + 1] * ci[C_INT + 1] + g[G_KD + 1] * ed1)
        else:
            if kind == CTC:
                v0 = o[OBS_REF_ACC] - g[G_KD] * ed0 - g[G_KP] * e0
                v1 = o[OBS_REF_ACC + 1] - g[G_KD + 1] * ed1 - g[G_KP + 1] * e1
            else:
                s0, a0 = _surface(g, 0, e0, ed0, o[OBS_REF_ACC], terminal)
                s1, a1 = _surface(g, 1, e1, ed1, o[OBS_REF_ACC + 1], terminal)
                ci[C_S], ci[C_S + 1] = s0, s1
                k0 = ci[C_KH] if kind == ANTSMC_NDO else g[G_SWITCH]
                k1 = ci[C_KH + 1] if kind == ANTSMC_NDO else g[G_SWITCH + 1]
                v0 = a0 - g[G_REACH] * s0 - k0 * boundary_sat(s0 / g[G_PHI])
                v1 = a1 - g[G_REACH + 1] * s1 - k1 * boundary_sat(s1 / g[G_PHI + 1])
            cos_th, sin_th = math.cos(qth), math.sin(qth)
            m11, m12, m22 = _mass_terms(cos_th, g[G_M_BODY], g[G_M_ARM], g[G_INERTIA], g[G_L_COM])
            c12 = _coriolis_term(sin_th, vth, g[G_M_ARM], g[G_L_COM])
            g_x, g_th = _gravity_terms(cos_th, sin_th, cos_a, sin_a, g[G_M_BODY], g[G_M_ARM], g[G_L_COM],
                                       g[G_GRAVITY])
            tau0 = (m11 * v0 + m12 * v1 + c12 * vth + g_x
                    + _nominal_friction(vx, g[G_COULOMB], g[G_VISCOUS], g[G_V_EPS]) - ci[C_DH])
            tau1 = (m12 * v0 + m22 * v1 + g_th
                    + _nominal_friction(vth, g[G_COULOMB + 1], g[G_VISCOUS + 1], g[G_V_EPS]) - ci[C_DH + 1])
        ci[C_TAU], ci[C_TAU + 1] = tau0 + extra[i, 0], tau1 + extra[i, 1]
        ci[C_EXTRA], ci[C_EXTRA + 1] = extra[i, 0], extra[i, 1]
        for j in range(2):
            limit = g[G_TAU_MAX + j]
            tau = ci[C_TAU + j]
            saturated = abs(tau) > limit
            ci[C_TAU_S + j] = min(max(tau, -limit), limit)
            actions[i, j] = ci[C_TAU_S + j] / limit
            # anti-windup: neither the integrator nor the adaptive gain grows while saturated
            if kind == PID and not saturated:
                ci[C_INT + j] += dt * (e0 if j == 0 else e1)
            if kind == ANTSMC_NDO and not saturated and abs(ci[C_S + j]) > g[G_PHI + j]:
                ci[C_KH + j] = min(max(ci[C_KH + j] + dt * g[G_ETA] * abs(ci[C_S + j]), g[G_K_MIN]), g[G_K_MAX])


@_jit
def _surface(g, j, e, ed, acc_ref, terminal):  # type: ignore[no-untyped-def]
    """Sliding variable s and the equivalent acceleration a_eq of joint j (docs/model.md section 6)."""
    k1 = g[G_K1 + j]
    if terminal:
        b, slope = beta(e, g[G_GAMMA], g[G_MU])
        k2 = g[G_K2 + j]
        return ed + k1 * e + k2 * b, acc_ref - k1 * ed - k2 * slope * ed
    return ed + k1 * e, acc_ref - k1 * ed


@_jit
def observe_batch(g, c, measured, applied, inclination, use_ndo):  # type: ignore[no-untyped-def]
    """The observers alone: a new measurement and the torque applied since the previous one."""
    for i in range(measured.shape[0]):
        ci = c[i]
        if ci[C_STARTED] == 0.0:
            _start(g, ci, measured[i, 0], measured[i, 1])
            continue
        ci[C_TAU_S], ci[C_TAU_S + 1] = applied[i, 0], applied[i, 1]
        alpha = inclination[i]
        _observe(g, ci, measured[i, 0], measured[i, 1], math.cos(alpha), math.sin(alpha), use_ndo)
