"""``pipe_robot_env.symbolic`` (CasADi) against ``pipe_robot_env.dynamics`` at random states and parameters."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from pipe_robot_env import dynamics
from pipe_robot_env.params import RobotParams
from pipe_robot_env.scenario import NominalParams

ca = pytest.importorskip("casadi")
symbolic = pytest.importorskip("pipe_robot_env.symbolic")

N_STATES = 40
TOL = 1e-12


def _draw(rng: np.random.Generator) -> tuple[dict[str, float], np.ndarray, np.ndarray, np.ndarray, dict]:
    p = {"m_body": rng.uniform(1.0, 40.0), "m_arm": rng.uniform(0.2, 10.0), "inertia_arm": rng.uniform(0.0, 0.2),
         "l_com": rng.uniform(0.02, 0.6), "gravity": rng.uniform(0.0, 15.0),
         "inclination": rng.uniform(-np.pi / 2, np.pi / 2)}
    q = np.array([rng.uniform(-10, 10), rng.uniform(-2 * np.pi, 2 * np.pi)])
    qd = rng.uniform(-5.0, 5.0, 2) * rng.choice([1.0, 1e-3])  # some inside the friction's smoothing
    tau = np.array([rng.uniform(-300, 300), rng.uniform(-15, 15)])
    friction = {"coulomb": tuple(rng.uniform(0, 30, 2)), "viscous": tuple(rng.uniform(0, 20, 2)),
                "v_eps": float(rng.uniform(1e-3, 0.1)), "disturbance": tuple(rng.uniform(-20, 20, 2))}
    return p, q, qd, tau, friction


def _close(a, b) -> None:
    a, b = np.asarray(a, dtype=float).reshape(np.shape(b)), np.asarray(b, dtype=float)
    assert np.all(np.abs(a - b) <= TOL * (1.0 + np.abs(b))), (a, b)


def test_numbers_and_symbols_match_dynamics_within_1e_12() -> None:
    # one function of symbols for every draw: states, torques, parameters and friction all free
    q, qd, tau, d = (ca.SX.sym(n, 2) for n in ("q", "qd", "tau", "d"))
    fc, fv, v_eps = ca.SX.sym("fc", 2), ca.SX.sym("fv", 2), ca.SX.sym("v_eps")
    p_sym = symbolic.robot_symbols()
    functions = ca.Function("model", [q, qd, tau, d, fc, fv, v_eps, *p_sym], [
        symbolic.mass_matrix(q, p_sym), symbolic.coriolis_matrix(q, qd, p_sym), symbolic.gravity_vector(q, p_sym),
        symbolic.nominal_friction(qd, fc, fv, v_eps),
        symbolic.forward_dynamics(q, qd, tau, p_sym, coulomb=fc, viscous=fv, v_eps=v_eps, disturbance=d)])
    rng = np.random.default_rng(31)
    for _ in range(N_STATES):
        p, q_v, qd_v, tau_v, fr = _draw(rng)
        params = RobotParams(**p)
        friction = dynamics.nominal_friction(qd_v, np.array(fr["coulomb"]), np.array(fr["viscous"]), fr["v_eps"])
        force = tau_v - friction + np.array(fr["disturbance"])
        expected = (dynamics.mass_matrix(q_v, params), dynamics.coriolis_matrix(q_v, qd_v, params),
                    dynamics.gravity_vector(q_v, params), friction, dynamics.forward_dynamics(q_v, qd_v, force, params))
        # numbers in, casadi.DM out
        numeric = (symbolic.mass_matrix(q_v, params), symbolic.coriolis_matrix(q_v, qd_v, params),
                   symbolic.gravity_vector(q_v, params),
                   symbolic.nominal_friction(qd_v, fr["coulomb"], fr["viscous"], fr["v_eps"]),
                   symbolic.forward_dynamics(q_v, qd_v, tau_v, params, **fr))
        evaluated = functions(q_v, qd_v, tau_v, fr["disturbance"], fr["coulomb"], fr["viscous"], fr["v_eps"],
                              *(p[k] for k in p_sym._fields))
        for got_numeric, got_symbolic, want in zip(numeric, evaluated, expected, strict=True):
            _close(got_numeric, want)
            _close(got_symbolic, want)


def test_the_default_friction_is_the_nominal_models() -> None:
    nominal = NominalParams()
    qd = np.array([0.004, -0.3])
    want = dynamics.nominal_friction(qd, np.array(nominal.coulomb), np.array(nominal.viscous), nominal.v_eps)
    _close(symbolic.nominal_friction(qd), want)


def test_rk4_step_converges_to_the_plant_integration() -> None:
    """The discretized step: a fine RK4 of ``forward_dynamics`` (numpy, independent of CasADi's
    graph) and ``discrete_step`` agree, and halving the substep shrinks the error ~16 times."""
    nominal = NominalParams()
    p = nominal.robot
    x0 = np.array([0.1, 0.4, 0.3, -1.0])
    tau = np.array([40.0, 1.5])
    friction = {"coulomb": np.array(nominal.coulomb), "viscous": np.array(nominal.viscous)}

    def f(x: np.ndarray) -> np.ndarray:
        force = tau - dynamics.nominal_friction(x[2:], friction["coulomb"], friction["viscous"], nominal.v_eps)
        return np.concatenate([x[2:], dynamics.forward_dynamics(x[:2], x[2:], force, p)])

    x, h = x0.copy(), 1e-5
    for _ in range(1000):  # 10 ms by fine RK4 steps
        k1 = f(x)
        k2 = f(x + h / 2 * k1)
        k3 = f(x + h / 2 * k2)
        k4 = f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    step = symbolic.discrete_step(nominal, 0.01, 10)
    coarse = np.asarray(step(x0, tau, p.inclination, [0.0, 0.0])).ravel()
    fine = np.asarray(symbolic.discrete_step(nominal, 0.01, 20)(x0, tau, p.inclination, [0.0, 0.0])).ravel()
    assert np.abs(fine - x).max() < 1e-8
    assert np.abs(coarse - x).max() / np.abs(fine - x).max() > 8.0  # fourth order
    assert np.abs(x - x0).max() > 1e-3  # it moved


def test_bad_shapes_are_refused_naming_the_argument() -> None:
    with pytest.raises(ValueError, match="q must have 2 entries"):
        symbolic.mass_matrix([0.0, 1.0, 2.0], RobotParams())
    with pytest.raises(ValueError, match="substeps must be an int >= 1"):
        symbolic.rk4_step([0.0] * 4, [0.0, 0.0], 0.01, RobotParams(), substeps=0)


def test_importing_the_env_does_not_import_casadi_and_a_missing_casadi_names_the_extra() -> None:
    code = ("import sys\nimport pipe_robot_env, baselines, agents\nprint('casadi' in sys.modules)\n"
            "sys.modules['casadi'] = None\n"
            "try:\n    import pipe_robot_env.symbolic\nexcept ImportError as err:\n    print(err)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    lines = done.stdout.strip().splitlines()
    assert lines[0] == "False"
    assert len(lines) == 2 and "[control]" in lines[1] and "CasADi" in lines[1]
