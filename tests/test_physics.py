"""The plant: energy conservation, LuGre accuracy and behaviour, disturbances, sensors, actuators."""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import numpy as np
import pytest

from pipe_robot_env import OBS, PARAMS
from pipe_robot_env import layout as L
from pipe_robot_env.config import Range
from pipe_robot_env.core import BatchCore
from pipe_robot_env.dynamics import forward_dynamics, nominal_friction, total_energy
from pipe_robot_env.params import RobotParams
from pipe_robot_env.presets import get_preset
from pipe_robot_env.scenario import (
    ActuatorConfig,
    DisturbanceConfig,
    FrictionConfig,
    NominalParams,
    PlantConfig,
    ReferenceConfig,
    Scenario,
    SensorConfig,
)

STILL = ReferenceConfig(amplitude_x=Range.fixed(0.0), amplitude_theta=Range.fixed(0.0))
NO_NOISE = SensorConfig(noise_x=Range.fixed(0.0), noise_theta=Range.fixed(0.0))
ALL = np.ones(1, dtype=bool)


def core_for(scenario: Scenario, seed: int = 0) -> BatchCore:
    core = BatchCore(scenario, 1)
    core.reset_env(0, np.random.default_rng(seed))
    return core


def free_motion(inclination: float, theta0: float) -> Scenario:
    """No friction, disturbance or torque; a wide envelope so nothing terminates."""
    return Scenario(
        plant=PlantConfig(inclination=Range.fixed(inclination)), friction=FrictionConfig(model="none"),
        sensors=NO_NOISE, reference=STILL, initial_error_theta=Range.fixed(theta0), episode_time=10.0,
        decision_period=100, envelope_x=1e9, envelope_theta=1e9,
    )


@pytest.mark.parametrize("inclination, theta0", [(0.0, 1.0), (0.5, 2.5), (-1.2, -0.3)])
def test_energy_is_conserved_over_10_s(inclination: float, theta0: float) -> None:
    """|E(t) - E(0)| < 1e-6 relative, over 10 s of free motion with the default 10 substeps."""
    core = core_for(free_motion(inclination, theta0))
    p = RobotParams(inclination=inclination)
    energy = [total_energy(core.state[0, 0:2], core.state[0, 2:4], p)]
    kinetic_scale = 0.0
    for _ in range(100):
        core.step(np.zeros((1, 2)), ALL)
        energy.append(total_energy(core.state[0, 0:2], core.state[0, 2:4], p))
        kinetic_scale = max(kinetic_scale, float(energy[-1] - total_energy(core.state[0, 0:2], [0, 0], p)))
    assert core.flags[0] == L.OK and core.state[0, L.X_TICK] == 10_000
    drift = np.max(np.abs(np.array(energy) - energy[0]))
    # relative to the energy that moves around (E(0) itself can be near zero on a level pipe)
    scale = max(abs(float(energy[0])), kinetic_scale)
    assert kinetic_scale > 0.1  # the test would be void if nothing moved
    assert drift / scale < 1e-6


def lugre_run(substeps: int) -> np.ndarray:
    sc = get_preset("lugre").replace(substeps=substeps, decision_period=1, episode_time=3.0, sensors=NO_NOISE,
                                     envelope_x=1e9, envelope_theta=1e9)
    core = core_for(sc)
    trace = []
    for k in range(3000):
        t = k * 1e-3
        a = np.array([[0.3 * np.sin(np.pi * t) + 0.05, 0.15 * np.sin(1.4 * np.pi * t)]])
        core.step(a, ALL)
        trace.append(core.state[0, :4].copy())
    return np.array(trace)


def test_lugre_halving_the_substep_changes_little() -> None:
    """Default 10 substeps vs 20, open-loop torques over 3 s that drive the robot through
    repeated stick and slip: |dx| < 1e-4 m, |dtheta| < 1e-3 rad (measured 5.8e-5 m, 3.5e-4 rad;
    the error halves with the step, first order, from the velocity frozen per substep)."""
    coarse, fine, finer = lugre_run(10), lugre_run(20), lugre_run(40)
    diff = np.abs(coarse - fine).max(axis=0)
    assert diff[0] < 1e-4 and diff[1] < 1e-3
    assert np.abs(fine - finer).max(axis=0)[0] < 0.7 * diff[0]  # converges as the step shrinks


def test_true_lumped_disturbance_is_the_external_wrench_for_a_perfect_model() -> None:
    sc = Scenario(friction=FrictionConfig(model="none"), nominal=NominalParams(coulomb=(0.0, 0.0), viscous=(0.0, 0.0)),
                  disturbances=DisturbanceConfig(constant_x=Range.fixed(15.0), constant_theta=Range.fixed(0.5)),
                  sensors=NO_NOISE, envelope_x=1e9, envelope_theta=1e9)
    env = gym.make("PipeRobot-v0", scenario=sc)
    env.reset(seed=0)
    for _ in range(20):
        _, _, _, _, info = env.step(np.array([0.1, -0.2], np.float32))
        np.testing.assert_allclose(info["disturbance"], [15.0, 0.5], rtol=1e-9)
        np.testing.assert_allclose(info["tau_ext"], [15.0, 0.5])


def test_true_lumped_disturbance_matches_its_definition() -> None:
    """d = M0 qdd + C0 qd + G0 + F0(qd) - tau, with qdd of the true plant (docs/model.md section 3)."""
    env = gym.make("PipeRobot-v0", scenario="paper")
    _, reset_info = env.reset(seed=1)
    true = RobotParams(**{name: reset_info["params"][k] for name, k in PARAMS.items()})
    nominal = RobotParams(inclination=reset_info["inclination_told"])
    sc = env.unwrapped.scenario
    for _ in range(30):
        _, _, _, _, info = env.step(np.array([0.3, 0.1], np.float32))
    q, qd, tau = info["q"], info["qd"], info["tau_applied"]
    qdd = forward_dynamics(q, qd, tau + info["tau_ext"] - info["friction"], true)
    f0 = nominal_friction(qd, sc.nominal.coulomb, sc.nominal.viscous, sc.nominal.v_eps)
    nominal_force = forward_dynamics(q, qd, np.zeros(2), nominal)  # = -M0^-1 (C0 qd + G0)
    from pipe_robot_env.dynamics import mass_matrix

    m0 = mass_matrix(q, nominal)
    expected = m0 @ (qdd - nominal_force) + f0 - tau
    np.testing.assert_allclose(info["disturbance"], expected, rtol=1e-8, atol=1e-9)
    np.testing.assert_allclose(info["tau_ext"], [15.0, 0.5])


def test_disturbances_are_seeded_and_all_appear() -> None:
    sc = get_preset("disturbed").replace(sensors=NO_NOISE, decision_period=1, envelope_x=1e9, envelope_theta=1e9)

    def wrench(seed: int) -> np.ndarray:
        core = core_for(sc, seed)
        trace = []
        for k in range(10_000):
            # a slow drive through several weld seams, so seam forces and cable drag act
            core.step(np.array([[np.clip(0.4 * np.sin(0.2 * np.pi * k * 1e-3), -1, 1), 0.0]]), ALL)
            trace.append(core.out[0, L.O_EXT : L.O_EXT + 2].copy())
        return np.array(trace)

    a, b, c = wrench(0), wrench(0), wrench(1)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    # impacts are short pulses: the wrench's largest tick-to-tick jumps dwarf its typical ones
    jumps = np.abs(np.diff(a[:, 1]))
    assert jumps.max() > 20 * np.median(jumps)


def test_impacts_follow_the_poisson_rate() -> None:
    sc = Scenario(disturbances=DisturbanceConfig(impact_rate=2.0, impact_x=Range(10.0, 20.0)), episode_time=10.0)
    counts = []
    for seed in range(200):
        core = BatchCore(sc, 1)
        counts.append(core.reset_env(0, np.random.default_rng(seed))["n_impacts"])
    assert np.mean(counts) == pytest.approx(20.0, rel=0.1)  # rate x duration
    assert np.var(counts) == pytest.approx(20.0, rel=0.35)  # Poisson: variance = mean


def test_encoders_quantize_and_add_noise() -> None:
    quantized = get_preset("nominal").replace(
        sensors=SensorConfig(noise_x=Range.fixed(0.0), noise_theta=Range.fixed(0.0), resolution_x=1e-3,
                             resolution_theta=0.01), envelope_x=1e9, envelope_theta=1e9)
    env = gym.make("PipeRobot-v0", scenario=quantized)
    env.reset(seed=0)
    for _ in range(30):
        obs, *_ = env.step(np.array([0.2, 0.2], np.float32))
        steps = np.array(obs[0:2], np.float64) / [1e-3, 0.01]
        np.testing.assert_allclose(steps, np.round(steps), atol=1e-3)
    noisy = get_preset("noisy")
    env = gym.make("PipeRobot-v0", scenario=noisy.replace(
        sensors=dataclasses.replace(noisy.sensors, resolution_x=0.0), envelope_x=1e9, envelope_theta=1e9))
    errors = []
    env.reset(seed=0)
    for _ in range(300):
        obs, _, _, _, info = env.step(np.zeros(2, np.float32))
        errors.append(obs[0] - info["q"][0])
    assert np.std(errors) == pytest.approx(1e-4, rel=0.15)


def test_actuators_lag_and_saturate() -> None:
    sc = get_preset("nominal").replace(actuators=ActuatorConfig(tau_max=(100.0, 5.0), time_constant=Range.fixed(0.02)),
                                       decision_period=1)
    env = gym.make("PipeRobot-v0", scenario=sc)
    env.reset(seed=0)
    applied = [env.step(np.array([1.0, -1.0], np.float32))[4]["tau_applied"] for _ in range(100)]
    applied = np.array(applied)
    # first-order lag, exact per tick: 1 - exp(-t / 20 ms)
    np.testing.assert_allclose(applied[19], [100 * (1 - np.exp(-20 / 20)), -5 * (1 - np.exp(-1))], rtol=1e-9)
    # outside the box the action is clipped to +-1 before the lag: the lag goes on as for (1, -1)
    _, _, _, _, info = env.step(np.array([3.0, -7.0], np.float32))
    keep = np.exp(-1 / 20)
    np.testing.assert_allclose(info["tau_applied"], keep * applied[-1] + (1 - keep) * np.array([100.0, -5.0]),
                               rtol=1e-12)


def test_torque_saturates_after_the_lag() -> None:
    """The kernel saturates the lagged torque: commands beyond tau_max (a residual added to a base
    controller's torque reaches the kernel unclipped) give exactly tau_max once the lag passes it."""
    sc = get_preset("nominal").replace(actuators=ActuatorConfig(tau_max=(100.0, 5.0), time_constant=Range.fixed(0.02)),
                                       decision_period=1, sensors=NO_NOISE)
    core = core_for(sc)
    applied = []
    for _ in range(40):
        core.step(np.array([[3.0, -2.0]]), ALL)
        applied.append(core.out[0, L.O_TAU : L.O_TAU + 2].copy())
    applied = np.array(applied)
    lagged = np.array([300.0, -10.0]) * (1 - np.exp(-np.arange(1, 41) / 20))[:, None]
    below = np.abs(lagged) < [100.0, 5.0]
    np.testing.assert_allclose(applied[below], lagged[below], rtol=1e-9)
    np.testing.assert_array_equal(applied[~below], np.broadcast_to([100.0, -5.0], applied.shape)[~below])
    assert below[0].all() and not below[-1].any()  # both regimes were seen on both joints


def test_inclination_told_differs_by_the_configured_error() -> None:
    sc = get_preset("nominal").replace(plant=PlantConfig(inclination_error=Range(0.05, 0.1)))
    env = gym.make("PipeRobot-v0", scenario=sc)
    obs, info = env.reset(seed=4)
    error = info["inclination_told"] - info["params"][PARAMS["inclination"]]
    assert 0.05 <= error <= 0.1
    assert obs[OBS["inclination"]] == pytest.approx(info["inclination_told"])


@pytest.mark.parametrize("kind", ["sinusoid", "multisine", "min_jerk", "scan"])
def test_reference_kinds_are_smooth_and_consistent(kind: str) -> None:
    """Reference velocity is the derivative of the position (checked by finite differences)."""
    sc = get_preset("randomized").replace(reference=dataclasses.replace(get_preset("randomized").reference, kind=kind),
                                          decision_period=1, episode_time=6.0)
    core = core_for(sc, 3)
    positions, velocities = [], []
    for _ in range(6000):
        core.step(np.zeros((1, 2)), ALL)
        core.flags[:] = 0  # the robot is not controlled; only the reference is looked at
        positions.append(core.out[0, L.O_REF : L.O_REF + 2].copy())
        velocities.append(core.out[0, L.O_REF_VEL : L.O_REF_VEL + 2].copy())
    positions, velocities = np.array(positions), np.array(velocities)
    finite_difference = np.diff(positions, axis=0) / 1e-3
    midpoint_velocity = 0.5 * (velocities[1:] + velocities[:-1])
    np.testing.assert_allclose(finite_difference, midpoint_velocity, atol=1e-4)
    assert np.ptp(positions, axis=0).max() > 0.01


def test_cable_drag_grows_with_the_distance_from_the_start() -> None:
    """tau_ext_x = -(base + gain |x - x_start|) tanh(xd / 1 cm/s), evaluated at the tick's start, with
    the crawler started away from the origin (x_start = 0.3 m) and pushed along the pipe."""
    sc = Scenario(friction=FrictionConfig(model="none"), reference=STILL, sensors=NO_NOISE,
                  disturbances=DisturbanceConfig(cable_base=Range.fixed(4.0), cable_gain=Range.fixed(50.0)),
                  plant=PlantConfig(inclination=Range.fixed(0.0)), initial_error_x=Range.fixed(0.3),
                  decision_period=1, episode_time=1.0, envelope_x=1e9, envelope_theta=1e9)
    core = core_for(sc)
    x, v = core.state[0, L.X_POS], core.state[0, L.X_VEL]
    assert x == 0.3
    for _ in range(400):
        core.step(np.array([[0.4, 0.0]]), ALL)
        expected = -(4.0 + 50.0 * abs(x - 0.3)) * np.tanh(v / 0.01)
        assert core.out[0, L.O_EXT] == pytest.approx(expected, rel=1e-12, abs=1e-12)
        x, v = core.state[0, L.X_POS], core.state[0, L.X_VEL]
    assert x > 0.35 and core.out[0, L.O_EXT] < -6.0  # it moved and the drag grew


def test_a_constant_wrench_does_work_on_both_joints() -> None:
    """No friction, no torque, a constant external wrench (8 N, -0.3 N m): E(t) - E(0) equals its work
    f . (q(t) - q(0)), to 1e-6 of the energy moved, on both joints."""
    sc = free_motion(0.4, 0.8).replace(disturbances=DisturbanceConfig(constant_x=Range.fixed(8.0),
                                                                      constant_theta=Range.fixed(-0.3)))
    core = core_for(sc)
    p = RobotParams(inclination=0.4)
    q0 = core.state[0, 0:2].copy()
    e0 = total_energy(q0, core.state[0, 2:4], p)
    wrench = np.array([8.0, -0.3])
    for _ in range(30):
        core.step(np.zeros((1, 2)), ALL)
        q = core.state[0, 0:2]
        work = wrench * (q - q0)
        gained = total_energy(q, core.state[0, 2:4], p) - e0
        assert gained == pytest.approx(work.sum(), abs=1e-6 * max(1.0, np.abs(work).sum()))
    assert np.abs(work).min() > 0.01  # each joint's force really did work
