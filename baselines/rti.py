"""The MPC's real-time iteration, linearization and condensing, compiled with Numba.

``condensed_qps`` builds, for each env, the condensed QP of one RTI step: the plan simulated
forward on the nominal model by RK4, its exact sensitivities (the RK4 stages' chain rule on
the model's analytic Jacobian), and the Hessian and gradient in the plan's change. It computes
what ``baselines.mpc.build_qp_data`` gives as a CasADi expression graph (exact Jacobians by
CasADi's algorithmic differentiation), which tests hold it to; compiled, it runs several times
faster than CasADi's virtual machine evaluates that graph (``benchmarks/bench_mpc.py``). The
nominal model's terms come from ``pipe_robot_env.terms``, the plant's own code.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import NDArray

from pipe_robot_env.kernel import key_caches_on_sources
from pipe_robot_env.terms import coriolis_term, gravity_terms, inverse_dynamics, mass_terms, nominal_friction

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")
_jit_parallel = numba.njit(cache=True, nogil=True, error_model="numpy", parallel=True)


class RtiModel(NamedTuple):
    """What one RTI step needs: the nominal model, the steps, the weights."""

    robot: NDArray[np.float64]
    """(m_body, m_arm, inertia_arm, l_com, gravity)."""
    friction: NDArray[np.float64]
    """(coulomb x, coulomb theta, viscous x, viscous theta, v_eps)."""
    tau_max: NDArray[np.float64]
    """(2,): the plan is in tau / tau_max."""
    step: float
    """[s]: one step of the horizon (the solve period)."""
    substeps: int
    """RK4 substeps per step."""
    Q: NDArray[np.float64]
    """(4, 4): the stage weight on (x, theta, x_dot, theta_dot), dt included."""
    R: NDArray[np.float64]
    """(2, 2): the weight on the normalized torque's departure from the feedforward, dt included."""
    Q_end: NDArray[np.float64]
    """(4, 4): the last step's weight, the cost-to-go added."""


@_jit
def _derivative(x, tau, cos_a, sin_a, d, robot, friction, f, Fx, Ftau):  # type: ignore[no-untyped-def]
    """f = dx/dt of the nominal model at x under tau and the disturbance d, with its Jacobians
    Fx (4 x 4) and Ftau (4 x 2), written in place."""
    m_body, m_arm, inertia_arm, l_com, gravity = robot[0], robot[1], robot[2], robot[3], robot[4]
    theta, x_dot, theta_dot = x[1], x[2], x[3]
    cos_th, sin_th = math.cos(theta), math.sin(theta)
    m11, m12, m22 = mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com)
    c12 = coriolis_term(sin_th, theta_dot, m_arm, l_com)
    g_x, g_theta = gravity_terms(cos_th, sin_th, cos_a, sin_a, m_body, m_arm, l_com, gravity)
    v_eps = friction[4]
    r_x = tau[0] - nominal_friction(x_dot, friction[0], friction[2], v_eps) + d[0] - c12 * theta_dot - g_x
    r_theta = tau[1] - nominal_friction(theta_dot, friction[1], friction[3], v_eps) + d[1] - g_theta
    inv_det = 1.0 / (m11 * m22 - m12 * m12)
    a_x = (m22 * r_x - m12 * r_theta) * inv_det
    a_theta = (m11 * r_theta - m12 * r_x) * inv_det
    # slopes of r, and of M (only m12 depends on theta)
    ml = m_arm * l_com
    dm12 = -ml * sin_th
    drx_dth = ml * cos_th * theta_dot * theta_dot
    drth_dth = ml * gravity * (cos_th * cos_a + sin_th * sin_a)
    tx, tth = math.tanh(x_dot / v_eps), math.tanh(theta_dot / v_eps)
    drx_dxd = -(friction[0] * (1.0 - tx * tx) / v_eps + friction[2])
    drx_dthd = 2.0 * ml * sin_th * theta_dot
    drth_dthd = -(friction[1] * (1.0 - tth * tth) / v_eps + friction[3])
    # d a / d theta = M^-1 (d r / d theta - dM/dtheta a)
    sx, sth = drx_dth - dm12 * a_theta, drth_dth - dm12 * a_x
    f[0], f[1], f[2], f[3] = x_dot, theta_dot, a_x, a_theta
    Fx[:] = 0.0
    Fx[0, 2] = 1.0
    Fx[1, 3] = 1.0
    Fx[2, 1] = (m22 * sx - m12 * sth) * inv_det
    Fx[3, 1] = (m11 * sth - m12 * sx) * inv_det
    Fx[2, 2] = m22 * drx_dxd * inv_det
    Fx[3, 2] = -m12 * drx_dxd * inv_det
    Fx[2, 3] = (m22 * drx_dthd - m12 * drth_dthd) * inv_det
    Fx[3, 3] = (m11 * drth_dthd - m12 * drx_dthd) * inv_det
    Ftau[:] = 0.0
    Ftau[2, 0], Ftau[2, 1] = m22 * inv_det, -m12 * inv_det
    Ftau[3, 0], Ftau[3, 1] = -m12 * inv_det, m11 * inv_det


@_jit
def _matmul(a, b, out):  # type: ignore[no-untyped-def]
    """out = a @ b for small matrices (a may be a transpose), without BLAS's call overhead."""
    for i in range(a.shape[0]):
        for j in range(b.shape[1]):
            total = 0.0
            for k in range(a.shape[1]):
                total += a[i, k] * b[k, j]
            out[i, j] = total


@_jit
def _matvec_t(a, v, out):  # type: ignore[no-untyped-def]
    """out = a' @ v."""
    for i in range(a.shape[1]):
        total = 0.0
        for k in range(a.shape[0]):
            total += a[k, i] * v[k]
        out[i] = total


@_jit
def _model_jacobian_times(Fx, m, out):  # type: ignore[no-untyped-def]
    """out = Fx @ m for the model's Jacobian: its first rows select the velocities, and no
    acceleration depends on the axial position."""
    for j in range(m.shape[1]):
        out[0, j] = m[2, j]
        out[1, j] = m[3, j]
        for r in (2, 3):
            out[r, j] = Fx[r, 1] * m[1, j] + Fx[r, 2] * m[2, j] + Fx[r, 3] * m[3, j]


@_jit
def _identity(out):  # type: ignore[no-untyped-def]
    for i in range(out.shape[0]):
        for j in range(out.shape[1]):
            out[i, j] = 1.0 if i == j else 0.0


@_jit
def linearized_step(x, u, cos_a, sin_a, d, model, x_next, A, B):  # type: ignore[no-untyped-def]
    """One step of the horizon from x under the normalized torque u held: x_next and its
    Jacobians A = dx_next/dx, B = dx_next/du, written in place (RK4, ``model.substeps``)."""
    h = model.step / model.substeps
    tau = u * model.tau_max
    f, Fx, Fu = np.empty(4), np.empty((4, 4)), np.empty((4, 2))
    y, dy, dyu = np.empty(4), np.empty((4, 4)), np.empty((4, 2))
    dk, dku = np.empty((4, 4)), np.empty((4, 2))
    k_sum, dk_sum, dku_sum = np.zeros(4), np.zeros((4, 4)), np.zeros((4, 2))
    A_sub, product, product_u = np.empty((4, 4)), np.empty((4, 4)), np.empty((4, 2))
    xs = x.copy()
    _identity(A)
    B[:] = 0.0
    for _ in range(model.substeps):
        # each stage: k = f(y), dk = Fx dy, dku = Fx dyu + Fu at y = xs + c k_previous
        y[:] = xs
        _identity(dy)
        dyu[:] = 0.0
        k_sum[:] = 0.0
        dk_sum[:] = 0.0
        dku_sum[:] = 0.0
        for stage in range(4):
            _derivative(y, tau, cos_a, sin_a, d, model.robot, model.friction, f, Fx, Fu)
            _model_jacobian_times(Fx, dy, dk)
            _model_jacobian_times(Fx, dyu, dku)
            weight = 1.0 if stage == 0 or stage == 3 else 2.0
            c = 0.5 * h if stage < 2 else h  # the next stage's offset
            for r in range(4):
                for j in range(2):
                    dku[r, j] += Fu[r, j] * model.tau_max[j]
                k_sum[r] += weight * f[r]
                for j in range(4):
                    dk_sum[r, j] += weight * dk[r, j]
                for j in range(2):
                    dku_sum[r, j] += weight * dku[r, j]
                if stage < 3:
                    y[r] = xs[r] + c * f[r]
                    for j in range(4):
                        dy[r, j] = (1.0 if r == j else 0.0) + c * dk[r, j]
                    for j in range(2):
                        dyu[r, j] = c * dku[r, j]
        for r in range(4):
            xs[r] += (h / 6.0) * k_sum[r]
            for j in range(4):
                A_sub[r, j] = (1.0 if r == j else 0.0) + (h / 6.0) * dk_sum[r, j]
        _matmul(A_sub, B, product_u)
        for r in range(4):
            for j in range(2):
                B[r, j] = product_u[r, j] + (h / 6.0) * dku_sum[r, j]
        _matmul(A_sub, A, product)
        A[:] = product
    x_next[:] = xs


@_jit
def _preview(ref, s, q, qd, qdd):  # type: ignore[no-untyped-def]
    """The reference s ahead by Taylor's cubic from ref = (position, velocity, acceleration, jerk) pairs."""
    for j in range(2):
        r0, v0, a0, j0 = ref[j], ref[2 + j], ref[4 + j], ref[6 + j]
        q[j] = r0 + v0 * s + a0 * (s * s / 2) + j0 * (s**3 / 6)
        qd[j] = v0 + a0 * s + j0 * (s * s / 2)
        qdd[j] = a0 + j0 * s


@_jit
def _feedforward(ref, s, cos_a, sin_a, d, model, out):  # type: ignore[no-untyped-def]
    """The reference's nominal inverse dynamics s ahead, less d, over tau_max."""
    q, qd, qdd = np.empty(2), np.empty(2), np.empty(2)
    _preview(ref, s, q, qd, qdd)
    robot, friction = model.robot, model.friction
    tau_x, tau_th = inverse_dynamics(math.cos(q[1]), math.sin(q[1]), qd[1], qdd[0], qdd[1],
                                     nominal_friction(qd[0], friction[0], friction[2], friction[4]),
                                     nominal_friction(qd[1], friction[1], friction[3], friction[4]),
                                     cos_a, sin_a, robot[0], robot[1], robot[2], robot[3], robot[4])
    out[0] = (tau_x - d[0]) / model.tau_max[0]
    out[1] = (tau_th - d[1]) / model.tau_max[1]


@_jit
def condensed_qp(model, x0, plan, ref, inclination, d, H, g, predicted):  # type: ignore[no-untyped-def]
    """One env's condensed QP: minimize 1/2 du' H du + g' du over the plan's change du (the
    torques of step k at du[2k : 2k + 2]); ``predicted`` (4, N): the plan's states from x0.
    As ``baselines.mpc.build_qp_data``."""
    n = plan.shape[1]
    cos_a, sin_a = math.cos(inclination), math.sin(inclination)
    As, Bs = np.empty((n, 4, 4)), np.empty((n, 4, 2))
    errors = np.empty((n, 4))
    q_r, qd_r, qdd_r = np.empty(2), np.empty(2), np.empty(2)
    xk = x0.copy()
    x_next = np.empty(4)
    for k in range(n):
        linearized_step(xk, plan[:, k].copy(), cos_a, sin_a, d, model, x_next, As[k], Bs[k])
        xk[:] = x_next
        predicted[:, k] = xk
        _preview(ref, (k + 1) * model.step, q_r, qd_r, qdd_r)
        errors[k, :2] = xk[:2] - q_r
        errors[k, 2:] = xk[2:] - qd_r
    # condensing in O(N^2): W_k = Q_k + A_k' W_{k+1} A_k, H_ij = B_i' W_{i+1} G_{i+1,j} with
    # G_{k,j} = dx_k / du_j, and the gradient by the adjoint w_k = Q_k e_k + A_k' w_{k+1}
    W, w = np.empty((n + 1, 4, 4)), np.empty((n + 1, 4))
    WA, AtWA, Atw = np.empty((4, 4)), np.empty((4, 4)), np.empty(4)
    W[n] = model.Q_end
    w[n] = model.Q_end @ errors[n - 1]
    for k in range(n - 1, 0, -1):
        _matmul(W[k + 1], As[k], WA)
        _matmul(As[k].T, WA, AtWA)
        _matvec_t(As[k], w[k + 1], Atw)
        for r in range(4):
            total = 0.0
            for j in range(4):
                W[k, r, j] = model.Q[r, j] + AtWA[r, j]
                total += model.Q[r, j] * errors[k - 1, j]
            w[k, r] = total + Atw[r]
    ff, G, G_next, WG, block, Btw = np.empty(2), np.empty((4, 2)), np.empty((4, 2)), np.empty((4, 2)), \
        np.empty((2, 2)), np.empty(2)
    for j in range(n):
        G[:] = Bs[j]  # G_{j+1, j}
        for i in range(j, n):
            if i > j:
                _matmul(As[i], G, G_next)  # G_{i+1, j}
                G[:] = G_next
            _matmul(W[i + 1], G, WG)
            _matmul(Bs[i].T, WG, block)
            if i == j:
                block += model.R
            for r in range(2):
                for c in range(2):
                    H[2 * i + r, 2 * j + c] = block[r, c]
                    H[2 * j + c, 2 * i + r] = block[r, c]
        _feedforward(ref, j * model.step, cos_a, sin_a, d, model, ff)
        _matvec_t(Bs[j], w[j + 1], Btw)
        for r in range(2):
            total = 0.0
            for c in range(2):
                total += model.R[r, c] * (plan[c, j] - ff[c])
            g[2 * j + r] = Btw[r] + total


@_jit
def condensed_qps(model, x0, plan, ref, inclination, d, H, g, predicted):  # type: ignore[no-untyped-def]
    """``condensed_qp`` for each env: x0 (M, 4), plan (M, 2, N), ref (M, 8), inclination (M,),
    d (M, 2); H (M, 2N, 2N), g (M, 2N), predicted (M, 4, N) written."""
    for i in range(x0.shape[0]):
        condensed_qp(model, x0[i], plan[i], ref[i], inclination[i], d[i], H[i], g[i], predicted[i])


@_jit_parallel
def condensed_qps_parallel(model, x0, plan, ref, inclination, d, H, g, predicted):  # type: ignore[no-untyped-def]
    for i in numba.prange(x0.shape[0]):
        condensed_qp(model, x0[i], plan[i], ref[i], inclination[i], d[i], H[i], g[i], predicted[i])


key_caches_on_sources(globals(), ("pipe_robot_env", "baselines"))
