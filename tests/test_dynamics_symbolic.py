"""The rigid-body model against a symbolic Euler-Lagrange derivation (docs/model.md section 1).

T and V are written exactly as in docs/model.md; sympy derives the equations of motion, from them
M, the Christoffel-form C, G, the energy and the forward dynamics, which are compared with
``pipe_robot_env.dynamics`` at random states and parameters, scalar and batched.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp
from sympy.calculus.euler import euler_equations

from pipe_robot_env import dynamics
from pipe_robot_env.params import RobotParams

N_STATES = 50
PARAM_NAMES = ("m_body", "m_arm", "inertia_arm", "l_com", "gravity", "inclination")
# the package evaluates each term in a few float operations, as sympy's lambdified form does;
# where a difference cancels (sin(theta - alpha) expanded, T + V, M^-1), the error is relative
# to the size of the terms, hence the scaled absolute tolerances below
RTOL = 1e-12
ATOL_REL = 1e-13


@pytest.fixture(scope="module")
def sym():
    """The symbolic model, derived once: expressions and their lambdified numpy functions."""
    t = sp.Symbol("t")
    m_b, m_a, inertia, l_c, g = sp.symbols("m_body m_arm inertia_arm l_com gravity", positive=True)
    alpha = sp.Symbol("inclination", real=True)
    xf, thf = sp.Function("x")(t), sp.Function("theta")(t)
    J = inertia + m_a * l_c**2

    def kinetic(xd, thd, th):
        return (sp.Rational(1, 2) * (m_b + m_a) * xd**2 + m_a * l_c * sp.cos(th) * xd * thd
                + sp.Rational(1, 2) * J * thd**2)

    def potential(x, th):
        return (m_b + m_a) * g * x * sp.sin(alpha) + m_a * g * l_c * sp.cos(th - alpha)

    lagrangian = kinetic(xf.diff(t), thf.diff(t), thf) - potential(xf, thf)
    # euler_equations gives dL/dq - d/dt dL/dqd = 0; the generalized force is its negative
    el = euler_equations(lagrangian, [xf, thf], t)
    x, th, xd, thd, xdd, thdd = sp.symbols("x theta x_dot theta_dot x_ddot theta_ddot", real=True)
    f_x, f_th = sp.symbols("f_x f_theta", real=True)
    plain = [(xf.diff(t, 2), xdd), (thf.diff(t, 2), thdd), (xf.diff(t), xd), (thf.diff(t), thd),
             (xf, x), (thf, th)]
    lhs = sp.Matrix([sp.expand(-eq.lhs.subs(plain)) for eq in el])  # = M qdd + C qd + G
    q, qd, qdd = sp.Matrix([x, th]), sp.Matrix([xd, thd]), sp.Matrix([xdd, thdd])

    M = lhs.jacobian(qdd)
    G = lhs.subs({xdd: 0, thdd: 0, xd: 0, thd: 0})
    coriolis_terms = sp.simplify(lhs - M * qdd - G)  # C(q, qd) qd, from Euler-Lagrange
    C = sp.zeros(2, 2)  # Christoffel symbols of the first kind, contracted with qd
    for k in range(2):
        for j in range(2):
            C[k, j] = sum(sp.Rational(1, 2) * (M[k, j].diff(q[i]) + M[k, i].diff(q[j]) - M[i, j].diff(q[k])) * qd[i]
                          for i in range(2))
    C = sp.simplify(C)
    M_dot = sum((M.diff(q[i]) * qd[i] for i in range(2)), sp.zeros(2, 2))
    energy = kinetic(xd, thd, th) + potential(x, th)
    solution = sp.solve(list(lhs - sp.Matrix([f_x, f_th])), [xdd, thdd], dict=True)
    assert len(solution) == 1
    qdd_expr = sp.Matrix([sp.simplify(solution[0][xdd]), sp.simplify(solution[0][thdd])])
    energy_rate = (sp.Matrix([energy]).jacobian(q) * qd + sp.Matrix([energy]).jacobian(qd) * qdd)[0, 0]

    params = (m_b, m_a, inertia, l_c, g, alpha)
    args = (x, th, xd, thd, f_x, f_th, xdd, thdd, *params)

    def numeric(expr):
        """A numpy function of the ``args`` values returning ``expr`` broadcast over them."""
        scalar = not isinstance(expr, sp.MatrixBase)
        m = sp.Matrix([[expr]]) if scalar else sp.Matrix(expr)
        fns = [sp.lambdify(args, e, modules="numpy") for e in m]

        def evaluate(*values):
            shape = np.broadcast_shapes(*(np.shape(v) for v in values))
            cols = [np.broadcast_to(np.asarray(fn(*values), dtype=float), shape) for fn in fns]
            out = np.stack(cols, -1).reshape(*shape, *m.shape)
            return out[..., 0, 0] if scalar else out

        return evaluate

    return SimpleNamespace(
        t=t, xf=xf, thf=thf, q=q, qd=qd, params=params, x=x, th=th, xd=xd, thd=thd, alpha=alpha,
        m_b=m_b, m_a=m_a, inertia=inertia, l_c=l_c, g=g, kinetic=kinetic, potential=potential,
        lhs=lhs, M=M, C=C, G=G, coriolis_terms=coriolis_terms, M_dot=M_dot, energy=energy,
        qdd=qdd_expr, energy_rate=energy_rate,
        M_fn=numeric(M), C_fn=numeric(C), G_fn=numeric(G.T), E_fn=numeric(energy), qdd_fn=numeric(qdd_expr.T),
        M_dot_fn=numeric(M_dot), energy_rate_fn=numeric(energy_rate),
    )


def _draw(rng: np.random.Generator, n: int) -> SimpleNamespace:
    """n random states, forces and plant parameters (within RobotParams' ranges)."""
    p = {
        "m_body": rng.uniform(1.0, 40.0, n), "m_arm": rng.uniform(0.2, 10.0, n),
        "inertia_arm": rng.uniform(0.0, 0.2, n), "l_com": rng.uniform(0.02, 0.6, n),
        "gravity": rng.uniform(0.0, 15.0, n), "inclination": rng.uniform(-np.pi / 2, np.pi / 2, n),
    }
    q = np.stack([rng.uniform(-10.0, 10.0, n), rng.uniform(-2 * np.pi, 2 * np.pi, n)], -1)
    qd = rng.uniform(-5.0, 5.0, (n, 2))
    force = np.stack([rng.uniform(-300.0, 300.0, n), rng.uniform(-15.0, 15.0, n)], -1)
    return SimpleNamespace(p=p, q=q, qd=qd, force=force)


def _args(q, qd, force, p, qdd=None):
    """Values for the lambdified functions, in the fixture's ``args`` order."""
    qdd = np.zeros_like(q) if qdd is None else qdd
    return (q[..., 0], q[..., 1], qd[..., 0], qd[..., 1], force[..., 0], force[..., 1], qdd[..., 0], qdd[..., 1],
            *(np.asarray(p[k], dtype=float) for k in PARAM_NAMES))


def _scales(q, qd, p):
    """Magnitudes of the terms summed in G, E and qdd, for the absolute tolerances."""
    m_t = p["m_body"] + p["m_arm"]
    m_l = p["m_arm"] * p["l_com"]
    J = p["inertia_arm"] + p["m_arm"] * p["l_com"] ** 2
    g_scale = np.stack([m_t * p["gravity"], m_l * p["gravity"]], -1)
    e_scale = (m_t * qd[..., 0] ** 2 + m_l * np.abs(qd[..., 0] * qd[..., 1]) + J * qd[..., 1] ** 2
               + m_t * p["gravity"] * np.abs(q[..., 0]) + m_l * p["gravity"])
    return g_scale, e_scale


def _compare(sym, q, qd, force, p_values, params: RobotParams) -> None:
    args = _args(q, qd, force, p_values)
    g_scale, e_scale = _scales(q, qd, p_values)

    M = dynamics.mass_matrix(q, params)
    np.testing.assert_allclose(M, sym.M_fn(*args), rtol=RTOL, atol=0.0)
    np.testing.assert_allclose(dynamics.coriolis_matrix(q, qd, params), sym.C_fn(*args), rtol=RTOL, atol=0.0)
    G = dynamics.gravity_vector(q, params)
    # rtol alone, but for theta ~ alpha, where the package's expanded sin(theta - alpha) cancels
    assert np.all(np.abs(G - sym.G_fn(*args)[..., 0, :]) <= RTOL * np.abs(G) + ATOL_REL * g_scale)
    E = dynamics.total_energy(q, qd, params)
    assert E.shape == q.shape[:-1]
    assert np.all(np.abs(E - sym.E_fn(*args)) <= RTOL * np.abs(E) + ATOL_REL * e_scale)

    qdd = dynamics.forward_dynamics(q, qd, force, params)
    qdd_sym = sym.qdd_fn(*args)[..., 0, :]
    # the error of solving M qdd = r is relative to |M^-1| |r|, r = f - C qd - G summed term by term
    C = dynamics.coriolis_matrix(q, qd, params)
    r_scale = np.abs(force) + np.abs(np.einsum("...ij,...j->...i", C, qd)) + g_scale
    m_inv = np.linalg.norm(np.linalg.inv(M), ord=2, axis=(-2, -1))
    bound = 1e-12 * m_inv[..., None] * np.linalg.norm(r_scale, axis=-1)[..., None]
    assert np.all(np.abs(qdd - qdd_sym) <= RTOL * np.abs(qdd_sym) + bound)
    # and the solution satisfies the symbolic equations of motion M qdd + C qd + G = f
    np.testing.assert_allclose(np.einsum("...ij,...j->...i", sym.M_fn(*args), qdd)
                               + np.einsum("...ij,...j->...i", sym.C_fn(*args), qd) + sym.G_fn(*args)[..., 0, :],
                               force, rtol=0.0, atol=1e-12 * np.max(r_scale))


# ---------------------------------------------------------------------- symbolic checks


def test_model_md_energies_follow_from_the_kinematics(sym):
    """T and V of docs/model.md are those of the body on the axis and the arm CoM p_c."""
    s = sym
    a = sp.Matrix([sp.cos(s.alpha), sp.sin(s.alpha)])
    n = sp.Matrix([-sp.sin(s.alpha), sp.cos(s.alpha)])
    p_body = s.xf * a
    p_c = (s.xf + s.l_c * sp.sin(s.thf)) * a + s.l_c * sp.cos(s.thf) * n
    v_b, v_c = p_body.diff(s.t), p_c.diff(s.t)
    T = (s.m_b * v_b.dot(v_b) + s.m_a * v_c.dot(v_c) + s.inertia * s.thf.diff(s.t) ** 2) / 2
    V = s.g * (s.m_b * p_body[1] + s.m_a * p_c[1])
    assert sp.simplify(T - s.kinetic(s.xf.diff(s.t), s.thf.diff(s.t), s.thf)) == 0
    assert sp.simplify(V - s.potential(s.xf, s.thf)) == 0


def test_christoffel_form_reproduces_euler_lagrange(sym):
    assert sp.simplify(sym.C * sym.qd - sym.coriolis_terms) == sp.zeros(2, 1)
    assert sp.simplify(sym.G - sp.Matrix([sym.potential(sym.x, sym.th)]).jacobian(sym.q).T) == sp.zeros(2, 1)
    assert sym.M == sym.M.T
    # the closed forms written in docs/model.md
    assert sp.simplify(sym.M[0, 1] - sym.m_a * sym.l_c * sp.cos(sym.th)) == 0
    assert sp.simplify(sym.C - sp.Matrix([[0, -sym.m_a * sym.l_c * sp.sin(sym.th) * sym.thd], [0, 0]])) == sp.zeros(2)
    assert sp.simplify(sym.G[1] + sym.m_a * sym.g * sym.l_c * sp.sin(sym.th - sym.alpha)) == 0
    # Mdot - 2C is skew-symmetric, exactly
    N = sym.M_dot - 2 * sym.C
    assert sp.simplify(N + N.T) == sp.zeros(2)


# ---------------------------------------------------------------------- against the package


def test_scalar_states_match_the_symbolic_model(sym):
    rng = np.random.default_rng(20240601)
    d = _draw(rng, N_STATES)
    for k in range(N_STATES):
        p_values = {name: float(v[k]) for name, v in d.p.items()}
        params = RobotParams(**p_values)
        assert dynamics.mass_matrix(d.q[k], params).shape == (2, 2)
        assert dynamics.total_energy(d.q[k], d.qd[k], params).shape == ()
        _compare(sym, d.q[k], d.qd[k], d.force[k], p_values, params)


def test_batched_parameter_arrays_match_the_symbolic_model(sym):
    rng = np.random.default_rng(7)
    d = _draw(rng, N_STATES)
    params = RobotParams(**d.p)  # every field an array of shape (N,)
    assert dynamics.mass_matrix(d.q, params).shape == (N_STATES, 2, 2)
    assert dynamics.coriolis_matrix(d.q, d.qd, params).shape == (N_STATES, 2, 2)
    assert dynamics.gravity_vector(d.q, params).shape == (N_STATES, 2)
    assert dynamics.total_energy(d.q, d.qd, params).shape == (N_STATES,)
    assert dynamics.forward_dynamics(d.q, d.qd, d.force, params).shape == (N_STATES, 2)
    _compare(sym, d.q, d.qd, d.force, d.p, params)
    # the batch equals the envs one by one
    for k in (0, N_STATES // 2, N_STATES - 1):
        one = RobotParams(**{name: float(v[k]) for name, v in d.p.items()})
        np.testing.assert_array_equal(dynamics.mass_matrix(d.q, params)[k], dynamics.mass_matrix(d.q[k], one))
        np.testing.assert_array_equal(dynamics.forward_dynamics(d.q, d.qd, d.force, params)[k],
                                      dynamics.forward_dynamics(d.q[k], d.qd[k], d.force[k], one))


def test_broadcasting_scalar_parameters_and_a_second_batch_axis(sym):
    rng = np.random.default_rng(99)
    d = _draw(rng, N_STATES)
    # scalar parameters against a batch of states
    p_values = {name: float(v[0]) for name, v in d.p.items()}
    _compare(sym, d.q, d.qd, d.force, p_values, RobotParams(**p_values))
    # parameters of shape (N,) against states of shape (3, N, 2)
    q = np.stack([d.q, d.q[::-1], d.q + 0.1])
    qd = np.stack([d.qd, -d.qd, d.qd[::-1]])
    force = np.stack([d.force, d.force[::-1], -d.force])
    assert dynamics.forward_dynamics(q, qd, force, RobotParams(**d.p)).shape == (3, N_STATES, 2)
    _compare(sym, q, qd, force, d.p, RobotParams(**d.p))


def test_mass_matrix_is_symmetric_positive_definite(sym):
    rng = np.random.default_rng(3)
    d = _draw(rng, N_STATES)
    d.p["inertia_arm"][:5] = 0.0  # a point-mass arm: J = m_arm l_com^2, still definite
    M = dynamics.mass_matrix(d.q, RobotParams(**d.p))
    np.testing.assert_array_equal(M, np.swapaxes(M, -1, -2))
    assert np.all(np.linalg.eigvalsh(M) > 0.0)
    np.linalg.cholesky(M)  # raises if not positive definite
    # det M = m_body J + m_arm^2 l_com^2 sin^2 theta + m_arm I  >= m_body m_arm l_com^2 > 0
    det_sym = sp.lambdify((sym.th, *sym.params), sp.simplify(sym.M.det()), modules="numpy")
    det = np.linalg.det(M)
    np.testing.assert_allclose(det, det_sym(d.q[:, 1], *(d.p[k] for k in PARAM_NAMES)), rtol=1e-10)
    assert np.all(det >= d.p["m_body"] * d.p["m_arm"] * d.p["l_com"] ** 2 * (1 - 1e-12))


def test_mdot_minus_2c_is_skew_symmetric_numerically(sym):
    rng = np.random.default_rng(11)
    d = _draw(rng, N_STATES)
    params = RobotParams(**d.p)
    # Mdot along the motion by a central difference of the package's M (error ~ h^2)
    h = 1e-6
    M_dot = (dynamics.mass_matrix(d.q + h * d.qd, params) - dynamics.mass_matrix(d.q - h * d.qd, params)) / (2 * h)
    m_l = (d.p["m_arm"] * d.p["l_com"])[:, None, None]
    scale = m_l * np.abs(d.qd[:, 1])[:, None, None]
    np.testing.assert_allclose(M_dot, sym.M_dot_fn(*_args(d.q, d.qd, d.force, d.p)), rtol=0.0,
                               atol=1e-7 * scale.max())
    N = M_dot - 2.0 * dynamics.coriolis_matrix(d.q, d.qd, params)
    assert np.all(np.abs(N + np.swapaxes(N, -1, -2)) <= 1e-7 * scale)
    assert np.abs(N).max() > 1.0  # not trivially zero
    # hence qd^T (Mdot - 2C) qd = 0: the Coriolis forces do no work
    work = np.einsum("ni,nij,nj->n", d.qd, N, d.qd)
    assert np.all(np.abs(work) <= 1e-7 * scale[:, 0, 0] * np.sum(d.qd**2, -1))


def test_energy_rate_is_the_power_of_the_applied_forces(sym):
    """dE/dt = qd . f along forward_dynamics (gravity is in E, C does no work)."""
    rng = np.random.default_rng(5)
    d = _draw(rng, N_STATES)
    params = RobotParams(**d.p)
    qdd = dynamics.forward_dynamics(d.q, d.qd, d.force, params)
    rate = sym.energy_rate_fn(*_args(d.q, d.qd, d.force, d.p, qdd=qdd))
    power = np.sum(d.qd * d.force, -1)
    M = dynamics.mass_matrix(d.q, params)
    scale = np.abs(d.qd) @ np.ones(2) * (np.abs(d.force).sum(-1) + np.abs(np.einsum("nij,nj->ni", M, qdd)).sum(-1))
    assert np.all(np.abs(rate - power) <= 1e-12 * scale)
    # with no force the energy is stationary
    zero = np.zeros_like(d.force)
    qdd0 = dynamics.forward_dynamics(d.q, d.qd, zero, params)
    rate0 = sym.energy_rate_fn(*_args(d.q, d.qd, zero, d.p, qdd=qdd0))
    assert np.all(np.abs(rate0) <= 1e-12 * scale + 1e-12)
