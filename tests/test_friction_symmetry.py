"""Friction acts the same in both directions: break-away, stick-slip and mirrored trajectories."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from pipe_robot_env import layout as L
from pipe_robot_env.config import Range
from pipe_robot_env.core import BatchCore
from pipe_robot_env.presets import get_preset
from pipe_robot_env.scenario import PlantConfig, ReferenceConfig, Scenario, SensorConfig

STILL = ReferenceConfig(amplitude_x=Range.fixed(0.0), amplitude_theta=Range.fixed(0.0))
NO_NOISE = SensorConfig(noise_x=Range.fixed(0.0), noise_theta=Range.fixed(0.0))
ALL = np.ones(1, dtype=bool)
FS_X, FC_X = 37.5, 25.0  # the lugre preset's axial static and Coulomb levels [N]
TAU_MAX_X = 250.0


def level_pipe(model: str = "lugre", episode_time: float = 4.0) -> Scenario:
    """The lugre preset's friction (or another model with its levels) on a level pipe, robot at rest at
    the origin: the plant is then symmetric under (x, theta, torque) -> -(x, theta, torque)."""
    sc = get_preset("lugre")
    return sc.replace(friction=dataclasses.replace(sc.friction, model=model), decision_period=1,
                      episode_time=episode_time, plant=PlantConfig(inclination=Range.fixed(0.0)), reference=STILL,
                      sensors=NO_NOISE, envelope_x=1e9, envelope_theta=1e9)


def fresh_core(sc: Scenario) -> BatchCore:
    core = BatchCore(sc, 1)
    core.reset_env(0, np.random.default_rng(0))
    assert not core.state[0, :4].any()  # at rest at the origin
    return core


def force_ramp(direction: float) -> tuple[np.ndarray, np.ndarray]:
    """Axial force ramp of 20 N/s in ``direction``; the applied force and the position per tick."""
    core = fresh_core(level_pipe(episode_time=3.0))
    forces, positions = [], []
    for k in range(3000):
        force = direction * 20.0 * k * 1e-3
        core.step(np.array([[force / TAU_MAX_X, 0.0]]), ALL)
        forces.append(force)
        positions.append(core.state[0, L.X_POS])
    return np.array(forces), np.array(positions)


@pytest.mark.parametrize("direction", [1.0, -1.0])
def test_lugre_breaks_away_at_the_static_force_in_both_directions(direction: float) -> None:
    forces, positions = force_ramp(direction)
    assert np.abs(positions[np.abs(forces) < 0.9 * FS_X]).max() < 1e-4  # stuck: pre-sliding only
    moved = np.abs(positions) > 1e-3
    assert moved.any(), "never broke away"
    break_away = forces[np.argmax(moved)]
    assert 0.9 * FS_X < direction * break_away < 1.05 * FS_X
    assert direction * break_away > 1.2 * FC_X
    assert np.sign(positions[-1]) == direction  # it slid the way it was pushed


def test_lugre_break_away_is_the_same_both_ways() -> None:
    forward, backward = force_ramp(1.0), force_ramp(-1.0)
    np.testing.assert_array_equal(forward[0], -backward[0])
    np.testing.assert_allclose(forward[1], -backward[1], rtol=1e-9, atol=1e-12)


def spring_drive(direction: float) -> np.ndarray:
    """A 2000 N/m spring whose end moves at 1 cm/s in ``direction``; the crawler's velocity per tick."""
    core = fresh_core(level_pipe())
    velocities = []
    for k in range(4000):
        force = 2000.0 * (direction * 0.01 * k * 1e-3 - core.state[0, L.X_POS])
        core.step(np.array([[force / TAU_MAX_X, 0.0]]), ALL)
        velocities.append(core.state[0, L.X_VEL])
    return np.array(velocities)


@pytest.mark.parametrize("direction", [1.0, -1.0])
def test_lugre_stick_slip_in_both_directions(direction: float) -> None:
    v = direction * spring_drive(direction)  # positive when moving the way the spring pulls
    stuck = np.abs(v) < 1e-4
    assert np.count_nonzero(np.diff(stuck.astype(int))) >= 6  # at least three stick-slip cycles in 4 s
    assert v.max() > 3 * 0.01  # slips overshoot the drive speed
    assert v.min() > -0.01  # and never run back against the spring's pull
    assert 0.3 < stuck.mean() < 0.95


@pytest.mark.parametrize("model", ["lugre", "stribeck", "coulomb_viscous"])
def test_reversed_torques_give_the_mirrored_motion(model: str) -> None:
    """Open-loop torques through repeated stick and slip on both joints, then the same torques
    reversed: position, velocity, bristle state, friction and the lumped disturbance all mirror."""
    runs = []
    for sign in (1.0, -1.0):
        core = fresh_core(level_pipe(model, episode_time=3.0))
        rows = []
        for k in range(3000):
            t = k * 1e-3
            a = sign * np.array([[0.3 * np.sin(np.pi * t) + 0.05, 0.15 * np.sin(1.4 * np.pi * t)]])
            core.step(a, ALL)
            rows.append(np.concatenate([core.state[0, :6], core.out[0, L.O_FRICTION : L.O_FRICTION + 2],
                                        core.out[0, L.O_DIST : L.O_DIST + 2]]))
        runs.append(np.array(rows))
    forward, backward = runs
    assert np.ptp(forward[:, 0]) > 0.01 and np.ptp(forward[:, 1]) > 0.05  # both joints really moved
    scale = np.abs(forward).max(axis=0) + 1e-300
    np.testing.assert_allclose(forward / scale, -backward / scale, rtol=0, atol=1e-9)
