"""The lqr rung: its Riccati gains against the closed form of the return difference identity,
its law tick by tick, and its integral action with anti-windup."""

from __future__ import annotations

import numpy as np
import pytest

from baselines import layout as B
from baselines import make_controller
from baselines.gains import (
    LQR_ZETA_MIN,
    LqrGains,
    lqr_feedback,
    lqr_weights_from_modes,
    lqr_weights_from_poles,
    pid_from_poles,
)
from pipe_robot_env import OBS
from pipe_robot_env.dynamics import gravity_vector, mass_matrix
from pipe_robot_env.params import RobotParams

pytestmark = pytest.mark.usefixtures("design_rule_gains")


def closed_loop_poly(gains: LqrGains, j: int) -> np.ndarray:
    """s^3 + kd s^2 + kp s + ki of joint j's error dynamics under the LQR feedback."""
    ki, kp, kd = (k[j] for k in lqr_feedback(gains))
    return np.array([1.0, kd, kp, ki])


def test_the_design_rule_weights_place_the_pid_design_poles() -> None:
    surface, reaching, integrator = (8.0, 10.0), (10.0, 15.0), (2.0, 2.0)
    gains = lqr_weights_from_poles(surface, reaching, integrator)
    pid = pid_from_poles((1.0, 1.0), surface, reaching, integrator)  # the same poles on unit inertia
    ki, kp, kd = lqr_feedback(gains)
    np.testing.assert_allclose(ki, pid.ki, rtol=1e-9)
    np.testing.assert_allclose(kp, pid.kp, rtol=1e-9)
    np.testing.assert_allclose(kd, pid.kd, rtol=1e-9)
    for j in range(2):
        poles = np.sort(np.roots(closed_loop_poly(gains, j)).real)
        np.testing.assert_allclose(poles, np.sort([-surface[j], -reaching[j], -integrator[j]]), rtol=1e-6)
    defaults = LqrGains()  # the shipped defaults are these weights
    for name in ("q_int", "q_pos", "q_vel", "r"):
        np.testing.assert_allclose(getattr(defaults, name), getattr(gains, name), rtol=1e-12)


@pytest.mark.parametrize(("zeta", "integrator"), [(LQR_ZETA_MIN, 1e-4), (0.8, 0.1), (1.0, 5.0), (3.0, 40.0)])
def test_the_weights_from_modes_place_a_damped_pair_and_the_integrator_pole(zeta: float, integrator: float) -> None:
    omega = (40.0, 90.0)
    gains = lqr_weights_from_modes(omega, (zeta, zeta), (integrator, 2 * integrator))
    for j in range(2):
        expected = np.polymul([1.0, 2 * zeta * omega[j], omega[j] ** 2], [1.0, (1 + j) * integrator])
        np.testing.assert_allclose(closed_loop_poly(gains, j), expected, rtol=1e-6)


def test_a_pair_less_damped_than_the_weights_allow_is_refused_by_name() -> None:
    with pytest.raises(ValueError, match=r"lqr\.zeta\[1\] must be in \[0\.707107, inf\], got 0\.6"):
        lqr_weights_from_modes((10.0, 10.0), (0.8, 0.6), (1.0, 1.0))


@pytest.mark.parametrize("seed", range(5))
def test_riccati_gains_satisfy_the_return_difference_identity_for_any_weights(seed: int) -> None:
    """p(s) p(-s) = -s^6 + (q_vel / r) s^4 - (q_pos / r) s^2 + q_int / r, and p is Hurwitz."""
    rng = np.random.default_rng(seed)
    q_int, q_pos, q_vel, r = (tuple(10 ** rng.uniform(-1, 5, 2)) for _ in range(4))
    gains = LqrGains(q_int=q_int, q_pos=q_pos, q_vel=q_vel, r=r)
    for j in range(2):
        p = closed_loop_poly(gains, j)
        mirrored = p * np.array([-1.0, 1.0, -1.0, 1.0])  # p(-s)
        expected = np.array([-1.0, 0.0, q_vel[j] / r[j], 0.0, -q_pos[j] / r[j], 0.0, q_int[j] / r[j]])
        np.testing.assert_allclose(np.polymul(p, mirrored), expected, rtol=1e-7, atol=1e-7 * np.abs(expected).max())
        assert (np.roots(p).real < 0).all()


def test_invalid_weights_are_refused_by_name() -> None:
    with pytest.raises(ValueError, match=r"lqr.r\[1\]"):
        LqrGains(r=(1.0, 0.0))


def test_the_first_tick_is_the_law_and_the_integrator_grows_only_unsaturated() -> None:
    controller = make_controller("lqr", "nominal")
    ki, kp, kd = (np.array(k) for k in lqr_feedback(controller.gains.lqr))
    y, ref, ref_vel, ref_acc, alpha = (np.array([0.013, -0.21]), np.array([0.01, -0.2]), np.array([0.05, 0.3]),
                                       np.array([0.4, -1.1]), 0.35)
    obs = np.zeros((1, OBS["inclination"] + 1))
    obs[0, OBS["q_measured"] : OBS["q_measured"] + 2] = y
    obs[0, OBS["ref"] : OBS["ref"] + 2] = ref
    obs[0, OBS["ref_vel"] : OBS["ref_vel"] + 2] = ref_vel
    obs[0, OBS["ref_acc"] : OBS["ref_acc"] + 2] = ref_acc
    obs[0, OBS["inclination"]] = alpha
    controller.act(obs)  # first tick: qh = y, vh = 0, no integral yet
    e, ed = y - ref, -ref_vel
    robot = RobotParams(inclination=alpha)
    tau = mass_matrix(y, robot) @ (ref_acc - kd * ed - kp * e) + gravity_vector(y, robot)
    np.testing.assert_allclose(controller.signals["tau"][0], tau, rtol=1e-10)
    np.testing.assert_allclose(controller.state[0, B.C_INT : B.C_INT + 2], controller.dt * e, rtol=1e-12)
    # a torque far past the limits: the integrator holds (anti-windup)
    before = controller.state[0, B.C_INT : B.C_INT + 2].copy()
    controller.act(obs, extra=np.array([[1e4, 1e3]]))
    np.testing.assert_array_equal(controller.state[0, B.C_INT : B.C_INT + 2], before)
