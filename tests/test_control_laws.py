"""Each rung's control law and the observers' update, one tick at a time, against their closed forms
written with the public model functions (docs/model.md sections 4-7)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from baselines import make_controller
from baselines.gains import gains_from_dict, lqr_feedback
from baselines.kernel import beta
from baselines.observers import DisturbanceObserver, HighGainObserver
from pipe_robot_env import OBS
from pipe_robot_env.dynamics import coriolis_matrix, gravity_vector, mass_matrix, nominal_friction
from pipe_robot_env.params import RobotParams
from pipe_robot_env.presets import get_preset

NOMINAL = get_preset("nominal").nominal
TAU_MAX = np.array([250.0, 12.0])
Y = np.array([0.013, -0.21])  # measured q: not the origin, so a start that drops a joint shows
REF, REF_VEL, REF_ACC, ALPHA = np.array([0.01, -0.2]), np.array([0.05, 0.3]), np.array([0.4, -1.1]), 0.35


pytestmark = pytest.mark.usefixtures("design_rule_gains")  # the control laws at the design-rule gains


# a second case inside the boundary layers (|s| < phi on both joints), where each joint's phi counts
NEAR = {"y": REF + 1.5e-3, "ref_vel": np.array([0.03, 0.03])}
# and one far outside them on the positive side
ABOVE = {"y": REF + np.array([0.01, 0.02]), "ref_vel": np.array([-0.02, -0.05])}


def observation(y: np.ndarray = Y, ref_vel: np.ndarray = REF_VEL) -> np.ndarray:
    obs = np.zeros((1, 13))
    obs[0, OBS["q_measured"] : OBS["q_measured"] + 2] = y
    obs[0, OBS["ref"] : OBS["ref"] + 2] = REF
    obs[0, OBS["ref_vel"] : OBS["ref_vel"] + 2] = ref_vel
    obs[0, OBS["ref_acc"] : OBS["ref_acc"] + 2] = REF_ACC
    obs[0, OBS["inclination"]] = ALPHA
    return obs


def beta_power(e: np.ndarray, gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """|e|^g sign(e) and its slope, away from the patch around zero."""
    return np.sign(e) * np.abs(e) ** gamma, gamma * np.abs(e) ** (gamma - 1.0)


def first_tick_torque(name: str, gains, y: np.ndarray = Y, ref_vel: np.ndarray = REF_VEL  # type: ignore[no-untyped-def]
                      ) -> np.ndarray:
    """The first tick starts the observer at qh = q_m, vh = 0, dh = 0, kh = k_init: then
    tau = M0(qh) v + G0(qh) (C0 vh and F0(vh) vanish), or PID's -(kp e + kd ed)."""
    e, ed = y - REF, -ref_vel
    if name == "pid":
        return -(np.array(gains.pid.kp) * e + np.array(gains.pid.kd) * ed)
    if name == "ctc":
        v = REF_ACC - np.array(gains.ctc.kd) * ed - np.array(gains.ctc.kp) * e
    elif name == "lqr":  # the integral of the error is still zero
        _, kp, kd = (np.array(k) for k in lqr_feedback(gains.lqr))
        v = REF_ACC - kd * ed - kp * e
    else:
        sl = gains.sliding
        k1 = np.array(sl.k1)
        if name == "smc":
            s, a_eq = ed + k1 * e, REF_ACC - k1 * ed
        else:
            assert (np.abs(e) > sl.mu).all()
            b, slope = beta_power(e, sl.gamma)
            k2 = np.array(sl.k2)
            s, a_eq = ed + k1 * e + k2 * b, REF_ACC - k1 * ed - k2 * slope * ed
        k = np.array(gains.adaptive.k_init if name == "antsmc_ndo" else sl.switching)
        v = a_eq - np.array(sl.reaching) * s - k * np.clip(s / np.array(sl.phi), -1.0, 1.0)
        if (y == NEAR["y"]).all():
            assert (np.abs(s) < np.array(sl.phi)).all(), s
    robot = RobotParams(inclination=ALPHA)
    return mass_matrix(y, robot) @ v + gravity_vector(y, robot)


@pytest.mark.parametrize("case", [{"y": Y, "ref_vel": REF_VEL}, NEAR, ABOVE], ids=["far", "in_the_layer", "above"])
@pytest.mark.parametrize("name", ["pid", "ctc", "lqr", "smc", "ntsmc", "ntsmc_ndo", "antsmc_ndo"])
def test_first_tick_torque_is_the_control_law(name: str, case: dict) -> None:
    controller = make_controller(name, "nominal")
    tau = first_tick_torque(name, controller.gains, **case)
    assert (np.abs(tau) < TAU_MAX).all() and (np.abs(tau) > 1e-3 * TAU_MAX).all(), tau
    action = controller.act(observation(**case))
    np.testing.assert_allclose(controller.signals["tau"][0], tau, rtol=1e-10)
    np.testing.assert_allclose(action[0], tau / TAU_MAX, rtol=1e-6)
    np.testing.assert_array_equal(controller.signals["q_hat"][0], case["y"])
    np.testing.assert_array_equal(controller.signals["v_hat"][0], 0.0)


@pytest.mark.parametrize("case", [NEAR, ABOVE], ids=["in_the_layer", "above"])
def test_adaptive_gain_starts_at_k_init_and_grows_by_eta_s_dt(case: dict) -> None:
    """kh = k_init per joint at the start; one unsaturated tick outside the layer adds dt eta |s|."""
    controller = make_controller("antsmc_ndo", "nominal", gains={"adaptive": {"k_init": [5.0, 7.0]}})
    tau = first_tick_torque("antsmc_ndo", controller.gains, **case)
    assert (np.abs(tau) < TAU_MAX).all()
    controller.act(observation(**case))
    s = controller.signals["s"][0]
    outside = np.abs(s) > np.array(controller.gains.sliding.phi)
    assert outside.all() or not outside.any()
    growth = controller.dt * controller.gains.adaptive.eta * np.abs(s) * outside
    np.testing.assert_allclose(controller.signals["k_hat"][0], np.array([5.0, 7.0]) + growth, rtol=1e-12)


def test_extra_torque_is_added_per_joint_before_saturation() -> None:
    controller = make_controller("ntsmc", "nominal")
    base = first_tick_torque("ntsmc", controller.gains)
    extra = np.array([[30.0, -20.0]])  # the arm's sum saturates, the crawler's does not
    action = controller.act(observation(), extra=extra)
    np.testing.assert_allclose(controller.signals["tau"][0], base + extra[0], rtol=1e-10)
    np.testing.assert_allclose(action[0], np.clip(base + extra[0], -TAU_MAX, TAU_MAX) / TAU_MAX, rtol=1e-6)
    assert action[0, 1] == -1.0


def test_terminal_surface_slope_outside_the_patch() -> None:
    gamma, mu = 0.6, 1e-3
    for e in (2e-3, -0.03, 0.1, 1.7):
        value, slope = beta(e, gamma, mu)
        assert value == pytest.approx(math.copysign(abs(e) ** gamma, e), rel=1e-12)
        assert slope == pytest.approx(gamma * abs(e) ** (gamma - 1.0), rel=1e-12)


@pytest.mark.parametrize("name", ["smc", "ntsmc", "ntsmc_ndo"])
def test_fixed_gain_controllers_do_not_adapt(name: str) -> None:
    controller = make_controller(name, "nominal")
    obs = observation()
    for _ in range(30):
        controller.act(obs)
    np.testing.assert_array_equal(controller.signals["k_hat"][0], controller.gains.adaptive.k_init)


def observer_by_hand(measurements: list[np.ndarray], torques: list[np.ndarray], gains, dt: float,  # type: ignore[no-untyped-def]
                     with_ndo: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The observers' explicit-Euler predict-correct step (see baselines.kernel._observe) with
    the model's matrices: qh' = vh + h1 (y - q_pred), vh' = M0^-1 (tau + dh - F0 - C0 vh - G0) + h2 (...),
    z' = L (-C0^T vh + G0 + F0 - tau - dh), dh = z + L M0 vh."""
    robot = RobotParams(inclination=ALPHA)
    h1, h2 = gains.observer.a1 / gains.observer.eps, gains.observer.a2 / gains.observer.eps**2
    ell = gains.ndo.gain
    qh, vh, z, dh = measurements[0].copy(), np.zeros(2), np.zeros(2), np.zeros(2)
    for y, tau in zip(measurements[1:], torques, strict=True):
        f0 = nominal_friction(vh, NOMINAL.coulomb, NOMINAL.viscous, NOMINAL.v_eps)
        c0, g0, m0 = coriolis_matrix(qh, vh, robot), gravity_vector(qh, robot), mass_matrix(qh, robot)
        acc = np.linalg.solve(m0, tau + (dh if with_ndo else 0.0) - f0 - c0 @ vh - g0)
        q_pred, v_pred = qh + dt * vh, vh + dt * acc
        innovation = y - q_pred
        if with_ndo:
            z = z + dt * ell * (-c0.T @ vh + g0 + f0 - tau - dh)
        qh, vh = q_pred + dt * h1 * innovation, v_pred + dt * h2 * innovation
        if with_ndo:
            dh = z + ell * mass_matrix(qh, robot) @ vh
    return qh, vh, dh


@pytest.mark.parametrize("observer_cls", [HighGainObserver, DisturbanceObserver])
def test_observer_update_is_the_predict_correct_step(observer_cls: type[HighGainObserver]) -> None:
    rng = np.random.default_rng(7)
    measurements = [Y + 1e-3 * k * np.array([1.0, -2.0]) + 1e-5 * rng.normal(size=2) for k in range(6)]
    torques = [np.array([40.0, -3.0]) + rng.normal(size=2) for _ in range(5)]
    observer = observer_cls("nominal")
    first = observer.update(measurements[0][None], np.zeros((1, 2)), ALPHA)
    np.testing.assert_array_equal(first["q_hat"][0], measurements[0])  # started at the measurement
    np.testing.assert_array_equal(first["v_hat"][0], 0.0)
    for y, tau in zip(measurements[1:], torques, strict=True):
        est = observer.update(y[None], tau[None], ALPHA)
    controller = make_controller("ntsmc_ndo", "nominal")
    qh, vh, dh = observer_by_hand(measurements, torques, controller.gains, observer.dt,
                                  observer_cls is DisturbanceObserver)
    np.testing.assert_allclose(est["q_hat"][0], qh, rtol=1e-12)
    np.testing.assert_allclose(est["v_hat"][0], vh, rtol=1e-10)
    assert np.abs(vh).min() > 1e-3  # the velocity estimate really moved
    if observer_cls is DisturbanceObserver:
        np.testing.assert_allclose(est["d_hat"][0], dh, rtol=1e-9)
        assert np.abs(dh).min() > 1e-3


@pytest.mark.parametrize("observer_cls", [HighGainObserver, DisturbanceObserver])
def test_observer_refuses_non_finite_input_and_restarts_after_reset(observer_cls: type[HighGainObserver]) -> None:
    observer = observer_cls("nominal")
    good_y, good_tau = Y[None], np.zeros((1, 2))
    for y, tau, alpha in ((np.array([[np.nan, 0.0]]), good_tau, ALPHA), (good_y, np.array([[0.0, np.inf]]), ALPHA),
                          (good_y, good_tau, np.nan)):
        with pytest.raises(ValueError, match="must be finite"):
            observer.update(y, tau, alpha)
    observer.update(good_y, good_tau, ALPHA)
    observer.update(good_y + 0.01, np.array([[50.0, 2.0]]), ALPHA)
    for indices in (None, [0]):
        observer.reset(indices)
        est = observer.update(good_y - 0.02, good_tau, ALPHA)  # starts again at the measurement, at rest
        np.testing.assert_array_equal(est["q_hat"][0], Y - 0.02)
        np.testing.assert_array_equal(est["v_hat"][0], 0.0)
        observer.update(good_y + 0.01, np.array([[50.0, 2.0]]), ALPHA)


def test_disturbance_observer_checks_its_gain() -> None:
    with pytest.raises(ValueError, match="ndo.gain must be <"):
        DisturbanceObserver("nominal", gains=gains_from_dict({"ndo": {"gain": 600.0}}))
    HighGainObserver("nominal", gains=gains_from_dict({"ndo": {"gain": 600.0}}))  # it has no NDO
