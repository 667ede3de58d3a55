"""Reference trajectories: velocity and acceleration of every kind are the derivatives of its position."""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import numpy as np
import pytest

from pipe_robot_env import OBS
from pipe_robot_env import layout as L
from pipe_robot_env.core import BatchCore
from pipe_robot_env.kernel import reference
from pipe_robot_env.presets import get_preset
from pipe_robot_env.scenario import REFERENCE_KINDS, Scenario

H = 1e-5  # [s] central-difference step: truncation ~ H^2 q''' / 6, rounding ~ 1e-16 q / H, both < 1e-8 here


def scenario_of(kind: str) -> Scenario:
    """The randomized preset's reference ranges (segment times 1-3 s: move durations differ from 1 s,
    so a wrong power of the duration shows), with one kind."""
    sc = get_preset("randomized")
    return sc.replace(reference=dataclasses.replace(sc.reference, kind=kind), episode_time=8.0)


def drawn_rows(kind: str, seed: int, scenario: Scenario | None = None) -> np.ndarray:
    core = BatchCore(scenario or scenario_of(kind), 1)
    drawn = core.reset_env(0, np.random.default_rng(seed))
    assert drawn["reference_kind"] == kind
    return core.refs[0]


def derivative_errors(row: np.ndarray, times: np.ndarray) -> tuple[float, float, float, float]:
    """max |dq/dt - v|, max |dv/dt - a| by central differences, and the scales max |v|, max |a|."""
    err_v = err_a = scale_v = scale_a = 0.0
    for t in times:
        pos, vel, acc = reference(row, t)
        pos_plus, vel_plus, _ = reference(row, t + H)
        pos_minus, vel_minus, _ = reference(row, t - H)
        err_v = max(err_v, abs((pos_plus - pos_minus) / (2 * H) - vel))
        err_a = max(err_a, abs((vel_plus - vel_minus) / (2 * H) - acc))
        scale_v, scale_a = max(scale_v, abs(vel)), max(scale_a, abs(acc))
    return err_v, err_a, scale_v, scale_a


@pytest.mark.parametrize("kind", REFERENCE_KINDS)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_reference_velocity_and_acceleration_are_derivatives_of_the_position(kind: str, seed: int) -> None:
    """At 2000 random times over 8 s, both joints: |fd - exact| < 1e-6 of the signal's peak."""
    rows = drawn_rows(kind, seed)
    times = np.random.default_rng(seed).uniform(H, 8.0, 2000)
    for j in range(2):
        err_v, err_a, scale_v, scale_a = derivative_errors(rows[j], times)
        if scale_v == 0.0:  # a joint may stand still (the crawler's sinusoid can have zero amplitude)
            assert scale_a == 0.0 and np.ptp([reference(rows[j], t)[0] for t in times]) == 0.0
            continue
        assert err_v < 1e-6 * scale_v, (j, err_v, scale_v)
        assert err_a < 1e-6 * scale_a, (j, err_a, scale_a)


@pytest.mark.parametrize("seed", [0, 1])
def test_min_jerk_moves_reach_their_targets_and_dwell(seed: int) -> None:
    """Each of the episode's moves ends on its target (the sum of the deltas so far) and rests
    there, at zero velocity and acceleration, until the next move starts."""
    for row in drawn_rows("min_jerk", seed):
        t0, dur, delta = (row[L.REF_SEGMENTS + i :: 3] for i in range(3))
        used = np.isfinite(t0)
        assert used.sum() >= 3 and not used.all()
        targets = np.cumsum(delta[used])
        for k in range(used.sum()):
            end = t0[k] + dur[k]
            for t in (end + 1e-9, end + 0.4 * (t0[k + 1] - end) if k + 1 < used.sum() else end + 0.1):
                pos, vel, acc = reference(row, t)
                assert pos == pytest.approx(targets[k], abs=1e-9) and abs(vel) < 1e-7 and abs(acc) < 1e-4


@pytest.mark.parametrize("seed", [0, 1])
def test_scan_advances_a_step_per_stage_while_the_arm_sweeps(seed: int) -> None:
    x_row, theta_row = drawn_rows("scan", seed)
    t0, dur, step = (x_row[L.REF_SEGMENTS + i :: 3] for i in range(3))
    used = np.isfinite(t0)
    for k in range(used.sum()):
        assert reference(x_row, t0[k] + dur[k] + 1e-9)[0] == pytest.approx((k + 1) * step[0], abs=1e-9)
    sweep = [reference(theta_row, t)[0] for t in np.linspace(0.0, 8.0, 801)]
    assert 0.0 < np.ptp(sweep) <= 2 * 0.6 + 1e-12  # within twice the largest arm amplitude


@pytest.mark.parametrize("kind", ["sinusoid", "multisine", "min_jerk"])
def test_references_stay_within_their_amplitude(kind: str) -> None:
    """The randomized preset draws amplitudes up to 0.2 m and 0.6 rad; sinusoids' shares sum to one
    and min-jerk targets lie within +-amplitude, so no reference leaves that band."""
    for seed in range(4):
        rows = drawn_rows(kind, seed)
        for j, bound in enumerate((0.2, 0.6)):
            values = np.array([reference(rows[j], t)[0] for t in np.linspace(0.0, 8.0, 1601)])
            assert np.abs(values).max() <= bound + 1e-12, (seed, j)
            assert np.abs(values).max() > 0.05 * bound


def test_min_jerk_moves_have_durations_other_than_one_second() -> None:
    """The derivative test above is blind to powers of the duration when it is 1 s: make sure it is not."""
    rows = drawn_rows("min_jerk", 0)
    durations = rows[:, L.REF_SEGMENTS + 1 :: 3][np.isfinite(rows[:, L.REF_SEGMENTS :: 3])]
    assert durations.size > 4 and np.abs(durations - 1.0).min() > 0.05


def test_min_jerk_segment_matches_its_closed_form() -> None:
    """One move of 0.3 m over 0.8 s from t0 = 0.5 s: q = d s(tau), s = 10 tau^3 - 15 tau^4 + 6 tau^5,
    qd = d s'(tau) / T, qdd = d s''(tau) / T^2; peak acceleration 10 / sqrt(3) d / T^2 at tau = 0.211."""
    row = np.zeros(L.REF_SEGMENTS + 3)
    row[L.REF_SEGMENTS :] = (0.5, 0.8, 0.3)
    for t in np.linspace(0.0, 1.5, 61):
        tau = min(max((t - 0.5) / 0.8, 0.0), 1.0)
        s = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
        ds = 30 * tau**2 - 60 * tau**3 + 30 * tau**4
        dds = 60 * tau - 180 * tau**2 + 120 * tau**3
        np.testing.assert_allclose(reference(row, t), (0.3 * s, 0.3 * ds / 0.8, 0.3 * dds / 0.64), atol=1e-12)
    tau_peak = 0.5 - np.sqrt(3) / 6
    assert reference(row, 0.5 + 0.8 * tau_peak)[2] == pytest.approx(10 / np.sqrt(3) * 0.3 / 0.64, rel=1e-9)


def test_sinusoid_matches_its_closed_form() -> None:
    row = np.zeros(L.REF_SEGMENTS + 3)
    row[L.REF_SEGMENTS] = np.inf  # no segment
    row[L.REF_OFFSET] = 0.1
    # all three slots, a negative amplitude and one of exactly 1 among them
    row[L.REF_SINES : L.REF_SINES + 9] = (0.2, 3.0, 0.4, -0.05, 7.0, -1.0, 1.0, 0.5, 0.3)
    for t in np.linspace(0.0, 2.0, 41):
        pos = 0.1 + 0.2 * np.sin(3 * t + 0.4) - 0.05 * np.sin(7 * t - 1) + np.sin(0.5 * t + 0.3)
        vel = 0.6 * np.cos(3 * t + 0.4) - 0.35 * np.cos(7 * t - 1) + 0.5 * np.cos(0.5 * t + 0.3)
        acc = -1.8 * np.sin(3 * t + 0.4) + 2.45 * np.sin(7 * t - 1) - 0.25 * np.sin(0.5 * t + 0.3)
        np.testing.assert_allclose(reference(row, t), (pos, vel, acc), atol=1e-12)


@pytest.mark.parametrize("kind", REFERENCE_KINDS)
def test_observed_reference_is_the_generator_at_the_tick_time(kind: str) -> None:
    """What the env shows (ref, ref_vel, ref_acc) is the generator at t = tick * dt, both joints."""
    sc = scenario_of(kind).replace(envelope_x=1e9, envelope_theta=1e9, decision_period=7)
    env = gym.make("PipeRobot-v0", scenario=sc)
    obs, _ = env.reset(seed=4)
    rows = drawn_rows(kind, 4, sc)  # an env seeded s draws from default_rng(s)
    for step in range(60):
        t = step * 7 * sc.control_dt
        for j in range(2):
            expected = np.float32(reference(rows[j], t))
            got = [obs[OBS["ref"] + j], obs[OBS["ref_vel"] + j], obs[OBS["ref_acc"] + j]]
            np.testing.assert_array_equal(got, expected)
        obs, *_ = env.step(np.zeros(2, np.float32))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_excitation_moves_both_joints_both_ways_within_the_amplitude(seed: int) -> None:
    """The identification reference: zero-mean in each joint, both signs of velocity, bounded by
    the drawn amplitude, with drawn phases even when the scenario's ``random_phase`` is off."""
    sc = scenario_of("excitation")
    sc = sc.replace(reference=dataclasses.replace(sc.reference, random_phase=False))
    core = BatchCore(sc, 1)
    core.reset_env(0, np.random.default_rng(seed))
    rows = core.refs[0]
    times = np.linspace(0.0, 8.0, 4001)
    for j, amplitude in enumerate((sc.reference.amplitude_x.high, sc.reference.amplitude_theta.high)):
        pos, vel, _ = np.array([reference(rows[j], t) for t in times]).T
        assert np.max(np.abs(pos)) <= amplitude + 1e-12
        assert np.mean(vel > 0) > 0.3 and np.mean(vel < 0) > 0.3
        assert np.count_nonzero(rows[j, L.REF_SINES + 2 : L.REF_SEGMENTS : 3]) == L.N_SINES  # drawn phases


def test_mixed_never_draws_the_excitation() -> None:
    sc = get_preset("randomized")
    kinds = {BatchCore(sc, 1).reset_env(0, np.random.default_rng(seed))["reference_kind"] for seed in range(40)}
    assert kinds == {"sinusoid", "multisine", "min_jerk", "scan"}
