"""The rigid-body and nominal-friction terms as scalar functions: the single source of the physics.

Marked ``register_jitable``, they compile unchanged into the Numba kernels (the plant's
``pipe_robot_env.kernel`` with the true parameters, the controllers' ``baselines.kernel`` with
the nominal ones), and they work on NumPy arrays as well, which is how
``pipe_robot_env.dynamics`` offers them batched (docs/model.md section 1).

The kernels evaluate these about 40 times per control tick, so they take the sines and cosines
of theta and of the inclination alpha rather than the angles: one sincos per call.
"""

from __future__ import annotations

import numpy as np
from numba.extending import register_jitable


@register_jitable
def mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com):  # type: ignore[no-untyped-def]
    m11 = m_body + m_arm
    m12 = m_arm * l_com * cos_th
    m22 = inertia_arm + m_arm * l_com * l_com
    return m11, m12, m22


@register_jitable
def coriolis_term(sin_th, theta_dot, m_arm, l_com):  # type: ignore[no-untyped-def]
    """The only non-zero entry C[0, 1] of the Christoffel-form Coriolis matrix."""
    return -m_arm * l_com * sin_th * theta_dot


@register_jitable
def gravity_terms(cos_th, sin_th, cos_a, sin_a, m_body, m_arm, l_com, gravity):  # type: ignore[no-untyped-def]
    g_x = (m_body + m_arm) * gravity * sin_a
    g_theta = -m_arm * gravity * l_com * (sin_th * cos_a - cos_th * sin_a)  # sin(theta - alpha)
    return g_x, g_theta


@register_jitable
def acceleration(cos_th, sin_th, theta_dot, f_x, f_theta, cos_a, sin_a, m_body, m_arm, inertia_arm, l_com,  # type: ignore[no-untyped-def]
                  gravity):
    """qdd = M^-1 (f - C qd - G), with f the sum of all generalized forces but inertia."""
    m11, m12, m22 = mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com)
    c12 = coriolis_term(sin_th, theta_dot, m_arm, l_com)
    g_x, g_theta = gravity_terms(cos_th, sin_th, cos_a, sin_a, m_body, m_arm, l_com, gravity)
    r_x = f_x - c12 * theta_dot - g_x
    r_theta = f_theta - g_theta
    inv_det = 1.0 / (m11 * m22 - m12 * m12)
    return (m22 * r_x - m12 * r_theta) * inv_det, (m11 * r_theta - m12 * r_x) * inv_det


@register_jitable
def inverse_dynamics(cos_th, sin_th, theta_dot, acc_x, acc_theta, f_x, f_theta, cos_a, sin_a, m_body, m_arm,  # type: ignore[no-untyped-def]
                     inertia_arm, l_com, gravity):
    """tau = M qdd + C qd + G + f: the generalized forces that give the accelerations (acc_x,
    acc_theta), ``acceleration``'s inverse, with f the friction to overcome."""
    m11, m12, m22 = mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com)
    c12 = coriolis_term(sin_th, theta_dot, m_arm, l_com)
    g_x, g_theta = gravity_terms(cos_th, sin_th, cos_a, sin_a, m_body, m_arm, l_com, gravity)
    tau_x = m11 * acc_x + m12 * acc_theta + c12 * theta_dot + g_x + f_x
    return tau_x, m12 * acc_x + m22 * acc_theta + g_theta + f_theta


@register_jitable
def energy(x, cos_th, sin_th, x_dot, theta_dot, cos_a, sin_a, m_body, m_arm, inertia_arm, l_com,  # type: ignore[no-untyped-def]
            gravity):
    m11, m12, m22 = mass_terms(cos_th, m_body, m_arm, inertia_arm, l_com)
    kinetic = 0.5 * m11 * x_dot * x_dot + m12 * x_dot * theta_dot + 0.5 * m22 * theta_dot * theta_dot
    height_arm = cos_th * cos_a + sin_th * sin_a  # cos(theta - alpha)
    potential = (m_body + m_arm) * gravity * x * sin_a + m_arm * gravity * l_com * height_arm
    return kinetic + potential


@register_jitable
def nominal_friction(v, coulomb, viscous, v_eps):  # type: ignore[no-untyped-def]
    """F0(v) = Fc tanh(v / v_eps) + Fv v: the smooth model the controllers know (docs/model.md section 2)."""
    return coulomb * np.tanh(v / v_eps) + viscous * v
