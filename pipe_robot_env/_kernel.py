"""The batched simulation kernel, compiled with Numba.

One call advances N envs by one decision period (``decision_period`` control ticks, each of
``substeps`` RK4 substeps). The rigid-body terms come from ``pipe_robot_env.dynamics``,
compiled here unchanged, so the physics exists once.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from pipe_robot_env import dynamics
from pipe_robot_env._layout import (
    A_TAU_MAX,
    C_COS_ALPHA,
    C_COS_TOLD,
    C_LAG_KEEP,
    C_SIN_ALPHA,
    C_SIN_TOLD,
    D_CABLE_BASE,
    D_CABLE_GAIN,
    D_CONST,
    D_SEAM_FORCE,
    D_SEAM_PHASE,
    D_SEAM_SPACING,
    D_SEAM_WIDTH,
    D_SINE,
    D_SINE_OMEGA,
    D_SINE_PHASE,
    D_STEP,
    D_STEP_TIME,
    D_X_START,
    DIVERGED,
    E_ENV,
    F_COULOMB,
    F_SIGMA0,
    F_SIGMA1,
    F_STATIC,
    F_V_EPS,
    F_VISCOUS,
    F_VS,
    IMP_DUR,
    IMP_T0,
    IMP_TH,
    IMP_X,
    LEFT_ENVELOPE_THETA,
    LEFT_ENVELOPE_X,
    N_ALPHA,
    N_COULOMB,
    N_GRAVITY,
    N_INERTIA,
    N_L_COM,
    N_M_ARM,
    N_M_BODY,
    N_SINES,
    N_V_EPS,
    N_VISCOUS,
    O_DIST,
    O_EFFORT,
    O_ERR,
    O_EXT,
    O_FRICTION,
    O_QM,
    O_REF,
    O_REF_ACC,
    O_REF_VEL,
    O_SMOOTH,
    O_TAU,
    O_TICKS,
    O_TRACKING,
    OBS_ERROR,
    OBS_ERROR_SCALE_THETA,
    OBS_ERROR_SCALE_X,
    OBS_INCLINATION,
    OBS_PREV_ACTION,
    OBS_Q_MEASURED,
    OBS_REF,
    OBS_REF_ACC,
    OBS_REF_VEL,
    OBS_TRUE_Q,
    OK,
    P_GRAVITY,
    P_INERTIA,
    P_L_COM,
    P_M_ARM,
    P_M_BODY,
    R_SCALE,
    R_W_EFFORT,
    R_W_SMOOTH,
    REF_OFFSET,
    REF_SEGMENTS,
    REF_SINES,
    S_NOISE,
    S_RES,
    X_POS,
    X_PREV_A,
    X_TAU,
    X_TH,
    X_THD,
    X_TICK,
    X_VEL,
    X_Z,
)

_jit = numba.njit(cache=True, nogil=True, error_model="numpy", fastmath={"nsz", "arcp", "contract", "afn", "reassoc"})

mass_terms = dynamics._mass_terms
coriolis_term = dynamics._coriolis_term
gravity_terms = dynamics._gravity_terms
acceleration = dynamics._acceleration
nominal_friction = dynamics._nominal_friction

FRICTION_NONE, FRICTION_COULOMB_VISCOUS, FRICTION_STRIBECK, FRICTION_LUGRE = 0, 1, 2, 3
# beyond these the state is called diverged (the episode terminates with the last finite state)
MAX_SPEED = 1e3
MAX_POSITION = 1e4
CABLE_V_EPS = 0.01  # [m/s] smoothing of the cable drag's sign


@_jit
def stribeck_level(v, coulomb, static, vs):  # type: ignore[no-untyped-def]
    """g(v) = Fc + (Fs - Fc) exp(-(v/vs)^2)."""
    r2 = (v / vs) ** 2
    if r2 > 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb
        return coulomb
    return coulomb + (static - coulomb) * _exp_neg(r2)


@_jit
def _exp_neg(x):  # type: ignore[no-untyped-def]
    """exp(-x) for x >= 0; a Taylor polynomial below 1e-3 (error < x^5/120 < 1e-17) saves the call."""
    if x < 1e-3:
        return 1.0 - x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0))))
    return math.exp(-x)


@_jit
def _one_minus_exp_neg(x):  # type: ignore[no-untyped-def]
    """1 - exp(-x) for x >= 0 without cancellation; Taylor below 1e-3 as in ``_exp_neg``."""
    if x < 1e-3:
        return x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0))))
    return -math.expm1(-x)


@_jit
def smooth_sign(v, v_eps):  # type: ignore[no-untyped-def]
    """tanh(v / v_eps); beyond 20 it equals +-1 to double precision, so skip the call."""
    r = v / v_eps
    if abs(r) > 20.0:
        return math.copysign(1.0, r)
    return math.tanh(r)


@_jit
def static_friction(model, p, j, v):  # type: ignore[no-untyped-def]
    """Memoryless friction of joint j at velocity v (models none, coulomb_viscous, stribeck)."""
    if model == FRICTION_COULOMB_VISCOUS:
        return p[F_COULOMB + j] * smooth_sign(v, p[F_V_EPS]) + p[F_VISCOUS + j] * v
    if model == FRICTION_STRIBECK:
        g = stribeck_level(v, p[F_COULOMB + j], p[F_STATIC + j], p[F_VS + j])
        return g * smooth_sign(v, p[F_V_EPS]) + p[F_VISCOUS + j] * v
    return 0.0


@_jit
def lugre_substep(p, j, v, z, h):  # type: ignore[no-untyped-def]
    """Exact bristle update over h with v frozen (docs/model.md section 2); returns (z+, mean friction)."""
    sigma0 = p[F_SIGMA0 + j]
    g = stribeck_level(v, p[F_COULOMB + j], p[F_STATIC + j], p[F_VS + j])
    rate_h = sigma0 * abs(v) * h / g
    if rate_h < 1e-12:
        z_new = z + v * h
        z_mean = z + 0.5 * v * h
    else:
        z_ss = g * math.copysign(1.0, v) / sigma0
        gone = _one_minus_exp_neg(rate_h)
        z_new = z_ss + (z - z_ss) * (1.0 - gone)
        z_mean = z_ss + (z - z_ss) * gone / rate_h
    force = sigma0 * z_mean + p[F_SIGMA1 + j] * (z_new - z) / h + p[F_VISCOUS + j] * v
    return z_new, force


@_jit
def lugre_force(p, j, v, z):  # type: ignore[no-untyped-def]
    """Instantaneous LuGre force sigma0 z + sigma1 zdot + sigma2 v."""
    sigma0 = p[F_SIGMA0 + j]
    g = stribeck_level(v, p[F_COULOMB + j], p[F_STATIC + j], p[F_VS + j])
    z_dot = v - sigma0 * abs(v) * z / g
    return sigma0 * z + p[F_SIGMA1 + j] * z_dot + p[F_VISCOUS + j] * v


@_jit
def true_acceleration(p, model, cos_a, sin_a, cos_th, sin_th, x_dot, theta_dot, f_x, f_theta):  # type: ignore[no-untyped-def]
    """Plant acceleration; static friction is evaluated here, LuGre force arrives in f."""
    if model == FRICTION_COULOMB_VISCOUS or model == FRICTION_STRIBECK:
        f_x -= static_friction(model, p, 0, x_dot)
        f_theta -= static_friction(model, p, 1, theta_dot)
    return acceleration(cos_th, sin_th, theta_dot, f_x, f_theta, cos_a, sin_a,
                        p[P_M_BODY], p[P_M_ARM], p[P_INERTIA], p[P_L_COM], p[P_GRAVITY])


@_jit
def rotate(cos_th, sin_th, delta):  # type: ignore[no-untyped-def]
    """(cos, sin) of theta + delta from those of theta; Taylor terms to delta^5 when small.

    The RK4 stages move theta by at most h * theta_dot; below 1e-2 rad the truncation error
    (delta^6 / 720 < 2e-15) is at the level of rounding, and two libm calls are saved per stage.
    """
    if abs(delta) < 1e-2:
        d2 = delta * delta
        cos_d = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0))
        sin_d = delta * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0)))
    else:
        cos_d, sin_d = math.cos(delta), math.sin(delta)
    return cos_th * cos_d - sin_th * sin_d, sin_th * cos_d + cos_th * sin_d


@_jit
def external_wrench(p, impacts, t, x, x_dot):  # type: ignore[no-untyped-def]
    """tau_ext at time t: constant, step, sinusoid, impacts, cable drag, weld seams."""
    on = 1.0 if t >= p[D_STEP_TIME] else 0.0
    w = p[D_SINE_OMEGA] * t
    f_x = p[D_CONST] + on * p[D_STEP] + p[D_SINE] * math.sin(w + p[D_SINE_PHASE])
    f_th = p[D_CONST + 1] + on * p[D_STEP + 1] + p[D_SINE + 1] * math.sin(w + p[D_SINE_PHASE + 1])
    for k in range(impacts.shape[0]):
        t0 = impacts[k, IMP_T0]
        if t < t0:
            break
        dur = impacts[k, IMP_DUR]
        if t < t0 + dur:
            shape = math.sin(math.pi * (t - t0) / dur)
            f_x += impacts[k, IMP_X] * shape
            f_th += impacts[k, IMP_TH] * shape
    cable = p[D_CABLE_BASE] + p[D_CABLE_GAIN] * abs(x - p[D_X_START])
    if cable > 0.0:
        f_x -= cable * smooth_sign(x_dot, CABLE_V_EPS)
    if p[D_SEAM_FORCE] > 0.0:
        spacing = p[D_SEAM_SPACING]
        u = (x - p[D_SEAM_PHASE]) % spacing - 0.5 * spacing
        r = u / p[D_SEAM_WIDTH]
        if r * r < 90.0:  # beyond, the bump's force is below 1e-18 of its peak
            f_x += p[D_SEAM_FORCE] * r * math.exp(0.5 * (1.0 - r * r))
    return f_x, f_th


@_jit
def reference(ref, t):  # type: ignore[no-untyped-def]
    """(q_d, qd_d, qdd_d) of one joint: offset + sinusoids + sorted min-jerk segments."""
    pos = ref[REF_OFFSET]
    vel = 0.0
    acc = 0.0
    for k in range(N_SINES):
        a = ref[REF_SINES + 3 * k]
        if a != 0.0:
            w = ref[REF_SINES + 3 * k + 1]
            arg = w * t + ref[REF_SINES + 3 * k + 2]
            s = math.sin(arg)
            pos += a * s
            vel += a * w * math.cos(arg)
            acc -= a * w * w * s
    for k in range((ref.shape[0] - REF_SEGMENTS) // 3):
        base = REF_SEGMENTS + 3 * k
        t0 = ref[base]
        if t <= t0:
            break
        dur = ref[base + 1]
        delta = ref[base + 2]
        tau = (t - t0) / dur
        if tau >= 1.0:
            pos += delta
        else:
            tau2 = tau * tau
            pos += delta * tau2 * tau * (10.0 - 15.0 * tau + 6.0 * tau2)
            vel += delta * 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / dur
            acc += delta * 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (dur * dur)
    return pos, vel, acc


@_jit
def _next_uniform(rng, i):  # type: ignore[no-untyped-def]
    """splitmix64: a per-env stream, so draws never depend on how envs are batched."""
    s = rng[i] + np.uint64(0x9E3779B97F4A7C15)
    rng[i] = s
    z = (s ^ (s >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    return (float(z >> np.uint64(11)) + 1.0) * (1.0 / 9007199254740992.0)


@_jit
def _normal_pair(rng, i):  # type: ignore[no-untyped-def]
    """Two standard normals by Marsaglia's polar method (no sin/cos)."""
    while True:
        u = 2.0 * _next_uniform(rng, i) - 1.0
        v = 2.0 * _next_uniform(rng, i) - 1.0
        r2 = u * u + v * v
        if 0.0 < r2 < 1.0:
            scale = math.sqrt(-2.0 * math.log(r2) / r2)
            return u * scale, v * scale


@_jit
def _measure(p, s, rng, i, out):  # type: ignore[no-untyped-def]
    n_x, n_th = 0.0, 0.0
    if p[S_NOISE] > 0.0 or p[S_NOISE + 1] > 0.0:
        n_x, n_th = _normal_pair(rng, i)
    q_x = s[X_POS] + p[S_NOISE] * n_x
    q_th = s[X_TH] + p[S_NOISE + 1] * n_th
    if p[S_RES] > 0.0:
        q_x = p[S_RES] * np.floor(q_x / p[S_RES] + 0.5)  # np: a float, where an int64 could overflow
    if p[S_RES + 1] > 0.0:
        q_th = p[S_RES + 1] * np.floor(q_th / p[S_RES + 1] + 0.5)
    out[O_QM] = q_x
    out[O_QM + 1] = q_th


@_jit
def _track(p, s, ref, dt, out):  # type: ignore[no-untyped-def]
    """Reference and true tracking error at the current tick, into ``out``."""
    t = s[X_TICK] * dt
    for j in range(2):
        pos, vel, acc = reference(ref[j], t)
        out[O_REF + j] = pos
        out[O_REF_VEL + j] = vel
        out[O_REF_ACC + j] = acc
        out[O_ERR + j] = s[X_POS + j] - pos


@_jit
def _observe(p, s, out, obs, full_state):  # type: ignore[no-untyped-def]
    for j in range(2):
        obs[OBS_Q_MEASURED + j] = out[O_QM + j]
        obs[OBS_REF + j] = out[O_REF + j]
        obs[OBS_REF_VEL + j] = out[O_REF_VEL + j]
        obs[OBS_REF_ACC + j] = out[O_REF_ACC + j]
        obs[OBS_ERROR + j] = (out[O_QM + j] - out[O_REF + j]) / (OBS_ERROR_SCALE_X if j == 0 else OBS_ERROR_SCALE_THETA)
        obs[OBS_PREV_ACTION + j] = s[X_PREV_A + j]
    obs[OBS_INCLINATION] = p[N_ALPHA]
    if full_state:
        for j in range(4):
            obs[OBS_TRUE_Q + j] = s[X_POS + j]


@_jit
def observe_batch(params, state, refs, rng, out, obs, indices, dt, full_state):  # type: ignore[no-untyped-def]
    """Fill the observation of the envs in ``indices`` (after a reset)."""
    for i in indices:
        _track(params[i], state[i], refs[i], dt, out[i])
        _measure(params[i], state[i], rng, i, out[i])
        _observe(params[i], state[i], out[i], obs[i], full_state)


@_jit
def _lumped_disturbance(p, s, model, tau_x, tau_th, ext_x, ext_th, out):  # type: ignore[no-untyped-def]
    """d = M0 qdd + C0 qd + G0 + F0(qd) - tau_s, on the true state and acceleration (docs/model.md section 3)."""
    theta, x_dot, theta_dot = s[X_TH], s[X_VEL], s[X_THD]
    if model == FRICTION_LUGRE:
        fr_x = lugre_force(p, 0, x_dot, s[X_Z])
        fr_th = lugre_force(p, 1, theta_dot, s[X_Z + 1])
    else:
        fr_x = static_friction(model, p, 0, x_dot)
        fr_th = static_friction(model, p, 1, theta_dot)
    c, s_ = math.cos(theta), math.sin(theta)
    xdd, thdd = acceleration(c, s_, theta_dot, tau_x + ext_x - fr_x, tau_th + ext_th - fr_th,
                             p[C_COS_ALPHA], p[C_SIN_ALPHA], p[P_M_BODY], p[P_M_ARM],
                             p[P_INERTIA], p[P_L_COM], p[P_GRAVITY])
    m11, m12, m22 = mass_terms(c, p[N_M_BODY], p[N_M_ARM], p[N_INERTIA], p[N_L_COM])
    c12 = coriolis_term(s_, theta_dot, p[N_M_ARM], p[N_L_COM])
    g_x, g_th = gravity_terms(c, s_, p[C_COS_TOLD], p[C_SIN_TOLD], p[N_M_BODY], p[N_M_ARM],
                              p[N_L_COM], p[N_GRAVITY])
    f0_x = nominal_friction(x_dot, p[N_COULOMB], p[N_VISCOUS], p[N_V_EPS])
    f0_th = nominal_friction(theta_dot, p[N_COULOMB + 1], p[N_VISCOUS + 1], p[N_V_EPS])
    out[O_DIST] = m11 * xdd + m12 * thdd + c12 * theta_dot + g_x + f0_x - tau_x
    out[O_DIST + 1] = m12 * xdd + m22 * thdd + g_th + f0_th - tau_th
    out[O_FRICTION] = fr_x
    out[O_FRICTION + 1] = fr_th


@_jit
def _integrate_tick(p, s, model, cos_a, sin_a, tau_x, tau_th, ext_x, ext_th, h, substeps):  # type: ignore[no-untyped-def]
    """RK4 substeps of the rigid body; LuGre bristles by their exact update. False if diverged."""
    x, th, xd, thd = s[X_POS], s[X_TH], s[X_VEL], s[X_THD]
    z_x, z_th = s[X_Z], s[X_Z + 1]
    for _ in range(substeps):
        f_x = tau_x + ext_x
        f_th = tau_th + ext_th
        if model == FRICTION_LUGRE:
            z_x, fr_x = lugre_substep(p, 0, xd, z_x, h)
            z_th, fr_th = lugre_substep(p, 1, thd, z_th, h)
            f_x -= fr_x
            f_th -= fr_th
        c, sn = math.cos(th), math.sin(th)
        a1x, a1t = true_acceleration(p, model, cos_a, sin_a, c, sn, xd, thd, f_x, f_th)
        c2, s2 = rotate(c, sn, 0.5 * h * thd)
        v2x, v2t = xd + 0.5 * h * a1x, thd + 0.5 * h * a1t
        a2x, a2t = true_acceleration(p, model, cos_a, sin_a, c2, s2, v2x, v2t, f_x, f_th)
        c3, s3 = rotate(c, sn, 0.5 * h * v2t)
        v3x, v3t = xd + 0.5 * h * a2x, thd + 0.5 * h * a2t
        a3x, a3t = true_acceleration(p, model, cos_a, sin_a, c3, s3, v3x, v3t, f_x, f_th)
        c4, s4 = rotate(c, sn, h * v3t)
        v4x, v4t = xd + h * a3x, thd + h * a3t
        a4x, a4t = true_acceleration(p, model, cos_a, sin_a, c4, s4, v4x, v4t, f_x, f_th)
        x += h * (xd + h / 6.0 * (a1x + a2x + a3x))
        th += h * (thd + h / 6.0 * (a1t + a2t + a3t))
        xd += h / 6.0 * (a1x + 2.0 * a2x + 2.0 * a3x + a4x)
        thd += h / 6.0 * (a1t + 2.0 * a2t + 2.0 * a3t + a4t)
    if not (abs(xd) < MAX_SPEED and abs(thd) < MAX_SPEED and abs(x) < MAX_POSITION
            and abs(th) < MAX_POSITION and math.isfinite(z_x) and math.isfinite(z_th)):
        return False
    s[X_POS], s[X_TH], s[X_VEL], s[X_THD] = x, th, xd, thd
    s[X_Z], s[X_Z + 1] = z_x, z_th
    return True


@_jit
def step_batch(params, state, refs, impacts, rng, actions, active, out, obs, flags,  # type: ignore[no-untyped-def]
               model, dt, substeps, decision_period, episode_ticks, full_state):
    """Advance the active envs by one decision period (or to the episode's last tick); write
    outputs, observations and flags."""
    h = dt / substeps
    for i in range(params.shape[0]):
        if not active[i]:
            continue
        p = params[i]
        s = state[i]
        o = out[i]
        keep = p[C_LAG_KEEP]
        cos_a, sin_a = p[C_COS_ALPHA], p[C_SIN_ALPHA]
        tracking = 0.0
        flag = OK
        ticks = 0
        tau_x = tau_th = ext_x = ext_th = 0.0
        for _ in range(min(decision_period, episode_ticks - int(s[X_TICK]))):
            t = s[X_TICK] * dt
            # actuator: first-order lag (exact over the tick), then saturation
            s[X_TAU] = keep * s[X_TAU] + (1.0 - keep) * actions[i, 0] * p[A_TAU_MAX]
            s[X_TAU + 1] = keep * s[X_TAU + 1] + (1.0 - keep) * actions[i, 1] * p[A_TAU_MAX + 1]
            tau_x = min(max(s[X_TAU], -p[A_TAU_MAX]), p[A_TAU_MAX])
            tau_th = min(max(s[X_TAU + 1], -p[A_TAU_MAX + 1]), p[A_TAU_MAX + 1])
            ext_x, ext_th = external_wrench(p, impacts[i], t, s[X_POS], s[X_VEL])
            if not _integrate_tick(p, s, model, cos_a, sin_a, tau_x, tau_th, ext_x, ext_th, h, substeps):
                flag = DIVERGED
                break
            s[X_TICK] += 1.0
            ticks += 1
            _track(p, s, refs[i], dt, o)
            e_x, e_th = o[O_ERR], o[O_ERR + 1]
            r_x = e_x / p[R_SCALE]
            r_th = e_th / p[R_SCALE + 1]
            tracking += 0.5 * math.exp(-r_x * r_x) + 0.5 * math.exp(-r_th * r_th)
            if abs(e_x) > p[E_ENV]:
                flag = LEFT_ENVELOPE_X
                break
            if abs(e_th) > p[E_ENV + 1]:
                flag = LEFT_ENVELOPE_THETA
                break
        a_x, a_th = actions[i, 0], actions[i, 1]
        da_x, da_th = a_x - s[X_PREV_A], a_th - s[X_PREV_A + 1]
        o[O_TRACKING] = tracking / decision_period
        o[O_EFFORT] = -p[R_W_EFFORT] * 0.5 * (a_x * a_x + a_th * a_th)
        o[O_SMOOTH] = -p[R_W_SMOOTH] * (da_x * da_x + da_th * da_th)
        o[O_TAU], o[O_TAU + 1] = tau_x, tau_th
        o[O_EXT], o[O_EXT + 1] = ext_x, ext_th
        o[O_TICKS] = ticks
        s[X_PREV_A], s[X_PREV_A + 1] = a_x, a_th
        _lumped_disturbance(p, s, model, tau_x, tau_th, ext_x, ext_th, o)
        _measure(p, s, rng, i, o)
        _observe(p, s, o, obs[i], full_state)
        flags[i] = flag
