"""The nominal model as CasADi expressions, for optimizers (MPC, trajectory optimization).

The functions have the names and signatures of ``pipe_robot_env.dynamics`` and call the same
scalar terms of ``pipe_robot_env.terms``, so the physics still exists once. They take CasADi
symbols (``SX``, ``MX``) or numbers for the states, the torques and the parameters: ``p`` is a
:class:`~pipe_robot_env.params.RobotParams` (numbers) or any object with its fields, such as
:func:`robot_symbols`' (symbols). With numbers only, the results are ``casadi.DM``.

``forward_dynamics`` includes the nominal friction F0 of docs/model.md section 2 and an optional
lumped disturbance; :func:`rk4_step` and :func:`discrete_step` discretize it for MPC.

Needs the ``control`` extra (``pip install 'pipe-robot-gym[control]'``); importing
``pipe_robot_env`` itself never imports CasADi.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

from pipe_robot_env import terms
from pipe_robot_env.scenario import NominalParams

try:
    import casadi as ca
except ImportError:  # pragma: no cover - the message is the point
    raise ImportError("pipe_robot_env.symbolic needs CasADi: pip install 'pipe-robot-gym[control]'") from None

Expr = Any
"""A CasADi expression (SX, MX or DM) or a number."""

_NOMINAL = NominalParams()


class RobotSymbols(NamedTuple):
    """The fields of ``RobotParams`` as symbols (or any values), for a model with free parameters."""

    m_body: Expr
    m_arm: Expr
    inertia_arm: Expr
    l_com: Expr
    gravity: Expr
    inclination: Expr


def robot_symbols(kind: Any = None, prefix: str = "") -> RobotSymbols:
    """``RobotParams``' six fields as fresh CasADi symbols of ``kind`` (``casadi.SX`` by default)."""
    sym = (kind or ca.SX).sym
    return RobotSymbols(*(sym(prefix + name) for name in RobotSymbols._fields))


def _pair(v: Any, name: str) -> tuple[Expr, Expr]:
    """The two entries of a per-joint quantity: a CasADi 2-vector, or two numbers."""
    if isinstance(v, (ca.SX, ca.MX, ca.DM)):
        if v.numel() != 2:
            raise ValueError(f"{name} must have 2 entries (axial, arm), got shape {v.shape}")
        return v[0], v[1]
    values = [float(x) for x in (v.tolist() if hasattr(v, "tolist") else v)]
    if len(values) != 2:
        raise ValueError(f"{name} must have 2 entries (axial, arm), got {len(values)}")
    return ca.DM(values[0]), ca.DM(values[1])


def _p(p: Any) -> tuple[Expr, ...]:
    """(cos alpha, sin alpha, m_body, m_arm, inertia_arm, l_com, gravity), as ``dynamics._p``."""
    alpha = p.inclination
    cos_a, sin_a = (ca.cos(alpha), ca.sin(alpha)) if isinstance(alpha, (ca.SX, ca.MX)) else (
        math.cos(float(alpha)), math.sin(float(alpha)))
    return (cos_a, sin_a, *(v if isinstance(v, (ca.SX, ca.MX, ca.DM)) else float(v)
                            for v in (p.m_body, p.m_arm, p.inertia_arm, p.l_com, p.gravity)))


def _matrix(a: Expr, b: Expr, c: Expr, d: Expr) -> Expr:
    return ca.vertcat(ca.horzcat(a, b), ca.horzcat(c, d))


def mass_matrix(q: Any, p: Any) -> Expr:
    """M(q), 2 x 2."""
    _, theta = _pair(q, "q")
    _, _, m_body, m_arm, inertia_arm, l_com, _ = _p(p)
    m11, m12, m22 = terms.mass_terms(ca.cos(theta), m_body, m_arm, inertia_arm, l_com)
    return _matrix(m11, m12, m12, m22)


def coriolis_matrix(q: Any, qd: Any, p: Any) -> Expr:
    """C(q, qd) in Christoffel form, 2 x 2."""
    _, theta = _pair(q, "q")
    _, theta_dot = _pair(qd, "qd")
    _, _, _, m_arm, _, l_com, _ = _p(p)
    return _matrix(0, terms.coriolis_term(ca.sin(theta), theta_dot, m_arm, l_com), 0, 0)


def gravity_vector(q: Any, p: Any) -> Expr:
    """G(q) = dV/dq, 2 x 1."""
    _, theta = _pair(q, "q")
    cos_a, sin_a, m_body, m_arm, _, l_com, gravity = _p(p)
    return ca.vertcat(*terms.gravity_terms(ca.cos(theta), ca.sin(theta), cos_a, sin_a, m_body, m_arm, l_com, gravity))


def nominal_friction(qd: Any, coulomb: Any = _NOMINAL.coulomb, viscous: Any = _NOMINAL.viscous,
                     v_eps: Expr = _NOMINAL.v_eps) -> Expr:
    """F0(qd) = Fc tanh(qd / v_eps) + Fv qd per joint, 2 x 1: ``terms.nominal_friction`` with CasADi's
    tanh (numpy's ufuncs on CasADi values are deprecated)."""
    v = _pair(qd, "qd")
    fc, fv = _pair(coulomb, "coulomb"), _pair(viscous, "viscous")
    return ca.vertcat(*(fc[j] * ca.tanh(v[j] / v_eps) + fv[j] * v[j] for j in range(2)))


def forward_dynamics(q: Any, qd: Any, tau: Any, p: Any, coulomb: Any = _NOMINAL.coulomb,
                     viscous: Any = _NOMINAL.viscous, v_eps: Expr = _NOMINAL.v_eps,
                     disturbance: Any = (0.0, 0.0)) -> Expr:
    """qdd (2 x 1) from M qdd + C qd + G = tau - F0(qd) + d: the nominal model the controllers
    know (docs/model.md section 3), with the lumped disturbance d (zero by default) as the
    disturbance observer estimates it. ``dynamics.forward_dynamics(q, qd, force, p)`` with
    ``force = tau - F0(qd) + d``."""
    _, theta = _pair(q, "q")
    _, theta_dot = _pair(qd, "qd")
    t_x, t_th = _pair(tau, "tau")
    d_x, d_th = _pair(disturbance, "disturbance")
    f0 = nominal_friction(qd, coulomb, viscous, v_eps)
    return ca.vertcat(*terms.acceleration(ca.cos(theta), ca.sin(theta), theta_dot, t_x - f0[0] + d_x,
                                          t_th - f0[1] + d_th, *_p(p)))


def state_derivative(x: Any, tau: Any, p: Any, **friction: Any) -> Expr:
    """d/dt of the state x = (x, theta, x_dot, theta_dot), 4 x 1; ``friction``: the keywords of
    :func:`forward_dynamics` (coulomb, viscous, v_eps, disturbance)."""
    x = x if isinstance(x, (ca.SX, ca.MX, ca.DM)) else ca.DM([float(v) for v in x])
    if x.numel() != 4:
        raise ValueError(f"x must have 4 entries (x, theta, x_dot, theta_dot), got shape {x.shape}")
    q, qd = x[0:2], x[2:4]
    return ca.vertcat(qd, forward_dynamics(q, qd, tau, p, **friction))


def rk4_step(x: Any, tau: Any, dt: float, p: Any, substeps: int = 1, **friction: Any) -> Expr:
    """The state after ``dt`` [s] under the torque ``tau`` held constant: ``substeps`` classic
    Runge-Kutta steps of ``dt / substeps`` (the nominal friction's slope near zero velocity, Fc /
    v_eps over the arm's inertia, is about 1000 1/s: keep ``dt / substeps`` below ~2 ms)."""
    if isinstance(substeps, bool) or not isinstance(substeps, int) or substeps < 1:
        raise ValueError(f"substeps must be an int >= 1, got {substeps!r}")
    h = dt / substeps
    x = x if isinstance(x, (ca.SX, ca.MX, ca.DM)) else ca.DM([float(v) for v in x])
    for _ in range(substeps):
        k1 = state_derivative(x, tau, p, **friction)
        k2 = state_derivative(x + 0.5 * h * k1, tau, p, **friction)
        k3 = state_derivative(x + 0.5 * h * k2, tau, p, **friction)
        k4 = state_derivative(x + h * k3, tau, p, **friction)
        x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return x


def discrete_step(nominal: NominalParams, dt: float, substeps: int = 1) -> Any:
    """``casadi.Function`` ``step(x[4], tau[2], inclination, disturbance[2]) -> x_next[4]``: the
    nominal model of ``nominal`` (a scenario's ``nominal``) over ``dt`` by :func:`rk4_step`, with
    the inclination free (controllers are told it per episode)."""
    x, tau, alpha, d = ca.SX.sym("x", 4), ca.SX.sym("tau", 2), ca.SX.sym("inclination"), ca.SX.sym("disturbance", 2)
    robot = nominal.robot
    p = RobotSymbols(robot.m_body, robot.m_arm, robot.inertia_arm, robot.l_com, robot.gravity, alpha)
    x_next = rk4_step(x, tau, dt, p, substeps, coulomb=nominal.coulomb, viscous=nominal.viscous,
                      v_eps=nominal.v_eps, disturbance=d)
    return ca.Function("step", [x, tau, alpha, d], [x_next], ["x", "tau", "inclination", "disturbance"], ["x_next"])
