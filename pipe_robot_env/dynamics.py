"""Euler-Lagrange model of the robot in an inclined pipe (docs/model.md section 1).

The scalar functions prefixed ``_`` are the single source of the physics: they work on NumPy
arrays (the public, batched functions below call them) and, marked ``register_jitable``,
compile unchanged into the Numba simulation kernel (``pipe_robot_env._kernel``).
"""

from __future__ import annotations

import numpy as np
from numba.extending import register_jitable
from numpy.typing import ArrayLike, NDArray

from pipe_robot_env.params import RobotParams

# The kernel evaluates these about 40 times per control tick, so they take the sines and
# cosines of theta and of the inclination alpha rather than the angles: one sincos per call.


@register_jitable
def _mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com):  # type: ignore[no-untyped-def]
    m11 = m_body + m_arm
    m12 = m_arm * l_com * cos_th
    m22 = inertia_arm + m_arm * l_com * l_com
    return m11, m12, m22


@register_jitable
def _coriolis_term(sin_th, theta_dot, m_arm, l_com):  # type: ignore[no-untyped-def]
    """The only non-zero entry C[0, 1] of the Christoffel-form Coriolis matrix."""
    return -m_arm * l_com * sin_th * theta_dot


@register_jitable
def _gravity_terms(cos_th, sin_th, cos_a, sin_a, m_body, m_arm, l_com, gravity):  # type: ignore[no-untyped-def]
    g_x = (m_body + m_arm) * gravity * sin_a
    g_theta = -m_arm * gravity * l_com * (sin_th * cos_a - cos_th * sin_a)  # sin(theta - alpha)
    return g_x, g_theta


@register_jitable
def _acceleration(cos_th, sin_th, theta_dot, f_x, f_theta, cos_a, sin_a, m_body, m_arm, inertia_arm, l_com,  # type: ignore[no-untyped-def]
                  gravity):
    """qdd = M^-1 (f - C qd - G), with f the sum of all generalized forces but inertia."""
    m11, m12, m22 = _mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com)
    c12 = _coriolis_term(sin_th, theta_dot, m_arm, l_com)
    g_x, g_theta = _gravity_terms(cos_th, sin_th, cos_a, sin_a, m_body, m_arm, l_com, gravity)
    r_x = f_x - c12 * theta_dot - g_x
    r_theta = f_theta - g_theta
    inv_det = 1.0 / (m11 * m22 - m12 * m12)
    return (m22 * r_x - m12 * r_theta) * inv_det, (m11 * r_theta - m12 * r_x) * inv_det


@register_jitable
def _energy(x, cos_th, sin_th, x_dot, theta_dot, cos_a, sin_a, m_body, m_arm, inertia_arm, l_com,  # type: ignore[no-untyped-def]
            gravity):
    m11, m12, m22 = _mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com)
    kinetic = 0.5 * m11 * x_dot * x_dot + m12 * x_dot * theta_dot + 0.5 * m22 * theta_dot * theta_dot
    height_arm = cos_th * cos_a + sin_th * sin_a  # cos(theta - alpha)
    potential = (m_body + m_arm) * gravity * x * sin_a + m_arm * gravity * l_com * height_arm
    return kinetic + potential


@register_jitable
def _nominal_friction(v, coulomb, viscous, v_eps):  # type: ignore[no-untyped-def]
    """F0(v) = Fc tanh(v / v_eps) + Fv v: the smooth model the controllers know (docs/model.md section 2)."""
    return coulomb * np.tanh(v / v_eps) + viscous * v


def _split(q: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    q = np.asarray(q, dtype=float)
    if q.shape[-1:] != (2,):
        raise ValueError(f"q and qd must have shape (..., 2), got {q.shape}")
    return q[..., 0], q[..., 1]


def _p(p: RobotParams) -> tuple[NDArray[np.float64], ...]:
    """(cos alpha, sin alpha, m_body, m_arm, inertia_arm, l_com, gravity) as arrays."""
    alpha = np.asarray(p.inclination, dtype=float)
    rest = (np.asarray(v, dtype=float) for v in (p.m_body, p.m_arm, p.inertia_arm, p.l_com, p.gravity))
    return (np.cos(alpha), np.sin(alpha), *rest)


def mass_matrix(q: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """M(q), shape (..., 2, 2)."""
    _, theta = _split(q)
    _, _, m_body, m_arm, inertia_arm, l_com, _ = _p(p)
    m11, m12, m22 = np.broadcast_arrays(*_mass_terms(np.cos(theta), m_body, m_arm, inertia_arm, l_com))
    return np.stack([np.stack([m11, m12], -1), np.stack([m12, m22], -1)], -2)


def coriolis_matrix(q: ArrayLike, qd: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """C(q, qd) in Christoffel form (Mdot - 2C skew-symmetric), shape (..., 2, 2)."""
    _, theta = _split(q)
    _, theta_dot = _split(qd)
    _, _, _, m_arm, _, l_com, _ = _p(p)
    c12 = np.asarray(_coriolis_term(np.sin(theta), theta_dot, m_arm, l_com))
    zero = np.zeros_like(c12)
    return np.stack([np.stack([zero, c12], -1), np.stack([zero, zero], -1)], -2)


def gravity_vector(q: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """G(q) = dV/dq, shape (..., 2)."""
    _, theta = _split(q)
    cos_a, sin_a, m_body, m_arm, _, l_com, gravity = _p(p)
    g_x, g_theta = np.broadcast_arrays(
        *_gravity_terms(np.cos(theta), np.sin(theta), cos_a, sin_a, m_body, m_arm, l_com, gravity))
    return np.stack([g_x, g_theta], -1)


def total_energy(q: ArrayLike, qd: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """E = T + V [J], shape (...)."""
    x, theta = _split(q)
    x_dot, theta_dot = _split(qd)
    return np.asarray(_energy(x, np.cos(theta), np.sin(theta), x_dot, theta_dot, *_p(p)))


def forward_dynamics(q: ArrayLike, qd: ArrayLike, force: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """qdd from M qdd + C qd + G = force, shape (..., 2); ``force`` holds torque, friction, disturbance."""
    _, theta = _split(q)
    _, theta_dot = _split(qd)
    f_x, f_theta = _split(force)
    xdd, thdd = np.broadcast_arrays(
        *_acceleration(np.cos(theta), np.sin(theta), theta_dot, f_x, f_theta, *_p(p)))
    return np.stack([xdd, thdd], -1)


def nominal_friction(qd: ArrayLike, coulomb: ArrayLike, viscous: ArrayLike, v_eps: ArrayLike) -> NDArray[np.float64]:
    """F0(qd) per joint, shape (..., 2); ``coulomb``, ``viscous`` broadcast against (..., 2)."""
    return np.asarray(_nominal_friction(np.asarray(qd, dtype=float), coulomb, viscous, v_eps))
