"""Euler-Lagrange model of the robot in an inclined pipe (docs/model.md section 1), on arrays.

These batched functions call the scalar terms of ``pipe_robot_env.terms``, the code the Numba
kernels compile, so the physics exists once.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pipe_robot_env import terms
from pipe_robot_env.params import RobotParams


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
    m11, m12, m22 = np.broadcast_arrays(*terms.mass_terms(np.cos(theta), m_body, m_arm, inertia_arm, l_com))
    return np.stack([np.stack([m11, m12], -1), np.stack([m12, m22], -1)], -2)


def coriolis_matrix(q: ArrayLike, qd: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """C(q, qd) in Christoffel form (Mdot - 2C skew-symmetric), shape (..., 2, 2)."""
    _, theta = _split(q)
    _, theta_dot = _split(qd)
    _, _, _, m_arm, _, l_com, _ = _p(p)
    c12 = np.asarray(terms.coriolis_term(np.sin(theta), theta_dot, m_arm, l_com))
    zero = np.zeros_like(c12)
    return np.stack([np.stack([zero, c12], -1), np.stack([zero, zero], -1)], -2)


def gravity_vector(q: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """G(q) = dV/dq, shape (..., 2)."""
    _, theta = _split(q)
    cos_a, sin_a, m_body, m_arm, _, l_com, gravity = _p(p)
    g_x, g_theta = np.broadcast_arrays(
        *terms.gravity_terms(np.cos(theta), np.sin(theta), cos_a, sin_a, m_body, m_arm, l_com, gravity))
    return np.stack([g_x, g_theta], -1)


def total_energy(q: ArrayLike, qd: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """E = T + V [J], shape (...)."""
    x, theta = _split(q)
    x_dot, theta_dot = _split(qd)
    return np.asarray(terms.energy(x, np.cos(theta), np.sin(theta), x_dot, theta_dot, *_p(p)))


def forward_dynamics(q: ArrayLike, qd: ArrayLike, force: ArrayLike, p: RobotParams) -> NDArray[np.float64]:
    """qdd from M qdd + C qd + G = force, shape (..., 2); ``force`` holds torque, friction, disturbance."""
    _, theta = _split(q)
    _, theta_dot = _split(qd)
    f_x, f_theta = _split(force)
    xdd, thdd = np.broadcast_arrays(
        *terms.acceleration(np.cos(theta), np.sin(theta), theta_dot, f_x, f_theta, *_p(p)))
    return np.stack([xdd, thdd], -1)


def nominal_friction(qd: ArrayLike, coulomb: ArrayLike, viscous: ArrayLike, v_eps: ArrayLike) -> NDArray[np.float64]:
    """F0(qd) per joint, shape (..., 2); ``coulomb``, ``viscous`` broadcast against (..., 2)."""
    return np.asarray(terms.nominal_friction(np.asarray(qd, dtype=float), coulomb, viscous, v_eps))
