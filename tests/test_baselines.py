"""The observers and the ladder of controllers (docs/model.md sections 4-7)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from baselines import CONTROLLERS, make_controller
from baselines.gains import (
    INTEGRATOR_RATE,
    AdaptiveGains,
    ControllerGains,
    ObserverGains,
    SlidingGains,
    ctc_from_modes,
    ctc_from_poles,
    gains_from_dict,
    nominal_inertia,
    pid_from_modes,
    pid_from_poles,
)
from baselines.kernel import beta
from baselines.observers import DisturbanceObserver, HighGainObserver
from evaluation.rollout import run_episodes
from pipe_robot_env import OBS
from pipe_robot_env.config import Range
from pipe_robot_env.params import RobotParams
from pipe_robot_env.scenario import DisturbanceConfig, FrictionConfig, NominalParams, Scenario, SensorConfig

pytestmark = pytest.mark.usefixtures("design_rule_gains")  # the control laws at the design-rule gains


QUIET = SensorConfig(noise_x=Range.fixed(0.0), noise_theta=Range.fixed(0.0))
# the plant equals the nominal model exactly: no friction on either side
PERFECT = Scenario(friction=FrictionConfig(model="none"), nominal=NominalParams(coulomb=(0.0, 0.0), viscous=(0.0, 0.0)),
                   sensors=QUIET, decision_period=1, envelope_x=1e9)


def observe_along(scenario: Scenario, observer_cls: type[HighGainObserver], ticks: int = 3000) -> dict:
    """Drive the true plant with computed torque; feed the observer what a real one gets."""
    env = gym.make("PipeRobot-v0", scenario=scenario)
    controller = make_controller("ctc", scenario)
    observer = observer_cls(scenario)
    obs, _ = env.reset(seed=0)
    observer.update(obs[None, :2], np.zeros((1, 2)), obs[OBS["inclination"]])
    rows: dict[str, list] = {"q_err": [], "v_err": [], "d_err": [], "v_hat": [], "qd": [], "d": []}
    for _ in range(ticks):
        action, _ = controller.predict(obs)
        obs, _, _, _, info = env.step(action)
        est = observer.update(obs[None, :2], info["tau_applied"][None], obs[OBS["inclination"]])
        rows["q_err"].append(est["q_hat"][0] - info["q"])
        rows["v_err"].append(est["v_hat"][0] - info["qd"])
        rows["v_hat"].append(est["v_hat"][0])
        rows["qd"].append(info["qd"])
        rows["d"].append(info["disturbance"])
        if "d_hat" in est:
            rows["d_err"].append(est["d_hat"][0] - info["disturbance"])
    return {k: np.array(v) for k, v in rows.items()}


def test_high_gain_observer_converges_without_peaking() -> None:
    """Noise-free encoders, exact model: after 0.1 s (10 eps) |q error| < 1e-5 m and 2e-5 rad,
    |v error| < 1e-3 m/s and 1e-2 rad/s (measured 1.2e-7, 3.1e-6, 2.7e-4, 3.0e-3); started at
    qh = q_m(0), vh = 0, the velocity estimate never exceeds the true peak speed by 5%."""
    r = observe_along(PERFECT, HighGainObserver)
    assert (np.abs(r["q_err"][100:]).max(axis=0) < [1e-5, 2e-5]).all()
    assert (np.abs(r["v_err"][100:]).max(axis=0) < [1e-3, 1e-2]).all()
    assert (np.abs(r["v_hat"][:100]).max(axis=0) < 1.05 * np.abs(r["qd"][:100]).max(axis=0)).all()


def test_high_gain_observer_with_model_mismatch_stays_bounded() -> None:
    """The nominal preset's plant friction differs from F0: errors stay small but nonzero."""
    r = observe_along(Scenario(sensors=QUIET, decision_period=1), HighGainObserver)
    assert (np.abs(r["q_err"][300:]).max(axis=0) < [1e-4, 5e-4]).all()
    assert (np.abs(r["v_err"][300:]).max(axis=0) < [0.01, 0.05]).all()


@pytest.mark.parametrize("disturbance, settle, tolerance", [
    (DisturbanceConfig(constant_x=Range.fixed(15.0), constant_theta=Range.fixed(0.5)), 0.2, 0.05),
    (DisturbanceConfig(sine_x=Range.fixed(15.0), sine_theta=Range.fixed(0.5), sine_frequency=Range.fixed(0.2)),
     0.2, 0.05),
])
def test_disturbance_observer_tracks_an_external_force(disturbance: DisturbanceConfig, settle: float,
                                                       tolerance: float) -> None:
    """Within 5% of the force's amplitude (15 N, 0.5 N m) after 0.2 s = 8 / L (measured: 0.2%
    and 0.7% for the constant, 3.0% and 3.3% for the 0.2 Hz sinusoid: the lag of dh' = L (d - dh))."""
    r = observe_along(PERFECT.replace(disturbances=disturbance), DisturbanceObserver)
    start = int(settle / 1e-3)
    error = np.abs(r["d_err"][start:]).max(axis=0)
    assert (error < tolerance * np.array([15.0, 0.5])).all()
    assert (np.abs(r["d"][start:]).max(axis=0) > [14.0, 0.45]).all()  # the force really was there


def test_disturbance_observer_stays_near_zero_without_disturbance() -> None:
    r = observe_along(PERFECT, DisturbanceObserver)
    assert np.abs(r["d"]).max() < 1e-10  # a perfect model: d is zero
    assert (np.abs(r["d_err"][200:]).max(axis=0) < [0.1, 0.005]).all()  # measured 0.036 N, 0.0019 N m


def test_terminal_surface_is_finite_and_smooth_through_zero() -> None:
    gamma, mu = 0.6, 1e-3
    errors = np.concatenate([np.linspace(-5 * mu, 5 * mu, 2001), [0.0, 1e-300, -1e-300, mu, -mu]])
    values, slopes = np.array([beta(e, gamma, mu) for e in errors]).T
    assert np.isfinite(values).all() and np.isfinite(slopes).all()
    assert slopes.max() <= (2 - gamma) * mu ** (gamma - 1) + 1e-9  # bounded, at e = 0
    # value and slope match |e|^g sign(e) at |e| = mu: continuous, with a continuous derivative
    for side in (1.0, -1.0):
        inside = beta(side * mu * (1 - 1e-9), gamma, mu)
        assert inside[0] == pytest.approx(side * mu**gamma, rel=1e-6)
        assert inside[1] == pytest.approx(gamma * mu ** (gamma - 1), rel=1e-6)
    # far from zero it is the paper's surface
    assert beta(0.1, gamma, mu)[0] == pytest.approx(0.1**gamma)


def synthetic_obs(error: tuple[float, float], ref_vel: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    obs = np.zeros((1, 13))
    obs[0, OBS["q_measured"] : OBS["q_measured"] + 2] = error  # the reference stays at zero
    obs[0, OBS["ref_vel"] : OBS["ref_vel"] + 2] = ref_vel
    obs[0, OBS["inclination"]] = 0.5
    return obs


def test_control_is_finite_as_the_error_crosses_zero() -> None:
    controller = make_controller("antsmc_ndo", "nominal")
    for e in np.linspace(-1e-3, 1e-3, 201):
        controller.reset()
        controller.act(synthetic_obs((0.0, 0.0)))
        action = controller.act(synthetic_obs((e, -e)))
        assert np.isfinite(action).all() and np.isfinite(controller.signals["tau"]).all()


def _gain_after(obs_sequence: list[np.ndarray]) -> np.ndarray:
    controller = make_controller("antsmc_ndo", "nominal", gains={"adaptive": {"k_init": [5.0, 5.0]}})
    for obs in obs_sequence:
        controller.act(obs)
    return controller.signals["k_hat"][0]


def test_adaptive_gain_grows_only_outside_the_layer_and_unsaturated() -> None:
    # a tiny error: |s| stays inside the boundary layer (phi = 0.05, 0.1)
    inside = _gain_after([synthetic_obs((1e-4, 1e-4))] * 50)
    np.testing.assert_array_equal(inside, [5.0, 5.0])
    # a moderate error, the reference moving away: |s| > phi but the torque stays in its limits
    outside = _gain_after([synthetic_obs((0.0, 0.0), ref_vel=(0.1, 0.2))] * 20)
    assert (outside > 5.0).all()
    # a huge error: the torque saturates, the gain is frozen (anti-windup)
    saturated = _gain_after([synthetic_obs((0.0, 0.0), ref_vel=(30.0, 60.0))] * 20)
    np.testing.assert_array_equal(saturated, [5.0, 5.0])


# RMSE bounds after the first second (measured on 2 seeds). nominal: pid 11 mm / 151 mrad,
# ctc 0.14 / 0.64, lqr 0.56 / 1.0, smc 0.053 / 0.24, ntsmc 0.020 / 0.082, ntsmc_ndo 0.018 / 0.080,
# antsmc_ndo 0.021 / 0.11; paper (wrong masses and friction, a wrench): pid 15 / 254, ctc 8.6 / 77,
# lqr 5.1 / 66 (its integral removes part of ctc's offset: its bound lies below ctc's error), smc 2.3 / 17,
# ntsmc 0.56 / 7.8,
# ntsmc_ndo 0.077 / 0.64, antsmc_ndo 0.087 / 0.98. On paper each bound lies below the rung beneath's
# error, so a rung that lost its layer fails it: without the NDO's compensation (its estimate still
# feeding the state observer) ntsmc_ndo gives 0.17 / 0.93 and antsmc_ndo 0.18 / 1.2.
TRACKING_BOUNDS = {
    "nominal": {"pid": (0.02, 0.25), "ctc": (3e-4, 1.5e-3), "lqr": (1e-3, 2e-3), "smc": (1e-4, 5e-4),
                "ntsmc": (4e-5, 2e-4), "ntsmc_ndo": (4e-5, 2e-4), "antsmc_ndo": (5e-5, 3e-4), "mpc": (3e-4, 1.5e-3),
                "mpc_ndo": (2e-4, 1.5e-3)},
    "paper": {"pid": (0.03, 0.5), "ctc": (0.012, 0.15), "lqr": (0.008, 0.075), "smc": (4e-3, 0.03),
              "ntsmc": (1e-3, 0.012), "ntsmc_ndo": (1.2e-4, 1.5e-3), "antsmc_ndo": (1.3e-4, 1.5e-3),
              "mpc": (0.015, 0.15), "mpc_ndo": (1e-3, 0.012)},
}
# mpc, mpc_ndo (the ladder's linear poles, solving at 100 Hz): nominal 1.6e-4 / 8.7e-4 and
# 9.5e-5 / 9.1e-4; paper 7.6e-3 / 0.073 (no integral action) and 5.0e-4 / 6.1e-3


@pytest.mark.parametrize("preset", sorted(TRACKING_BOUNDS))
@pytest.mark.parametrize("name", list(CONTROLLERS))
def test_each_controller_tracks_the_reference(name: str, preset: str) -> None:
    if not CONTROLLERS[name].kernel:
        pytest.importorskip("daqp")
    seeds = [0, 1]
    controller = make_controller(name, preset, num_envs=len(seeds))
    traces = run_episodes(controller, preset, seeds, episode_time=4.0)
    assert not traces.failed.any()
    rmse = np.sqrt(np.mean(traces.error[1000:] ** 2, axis=(0, 1)))
    assert (rmse < TRACKING_BOUNDS[preset][name]).all(), rmse


def test_closed_loop_is_deterministic() -> None:
    runs = [run_episodes(make_controller("antsmc_ndo", "randomized", num_envs=3), "randomized", [5, 6, 7],
                         episode_time=1.0) for _ in range(2)]
    np.testing.assert_array_equal(runs[0].q, runs[1].q)
    np.testing.assert_array_equal(runs[0].k_hat, runs[1].k_hat)


def test_batched_controller_equals_one_env_at_a_time() -> None:
    batch = run_episodes(make_controller("antsmc_ndo", "randomized", num_envs=3), "randomized", [1, 2, 3],
                         episode_time=0.5)
    for i, seed in enumerate([1, 2, 3]):
        single = run_episodes(make_controller("antsmc_ndo", "randomized"), "randomized", [seed], episode_time=0.5)
        np.testing.assert_array_equal(batch.q[:, i], single.q[:, 0])


def test_predict_follows_sb3_protocol_and_resets_per_env() -> None:
    controller = make_controller("antsmc_ndo", "nominal", num_envs=2)
    obs = np.repeat(synthetic_obs((0.0, 0.0), ref_vel=(0.1, 0.2)), 2, axis=0)
    for _ in range(10):
        actions, state = controller.predict(obs)
    assert actions.shape == (2, 2) and actions.dtype == np.float32 and state is None
    grown = controller.signals["k_hat"]
    controller.predict(obs, episode_start=np.array([True, False]))
    after = controller.signals["k_hat"]
    assert after[1, 0] > grown[1, 0]  # env 1 went on adapting
    assert after[0, 0] < grown[0, 0]  # env 0 restarted from k_init
    single = make_controller("pid", "nominal")
    action, _ = single.predict(synthetic_obs((0.01, 0.0))[0])
    assert action.shape == (2,) and action[0] < 0  # pushes back against the positive error


def test_non_finite_measurement_raises_or_holds() -> None:
    controller = make_controller("antsmc_ndo", "nominal", num_envs=2)
    good = np.repeat(synthetic_obs((0.001, 0.0), ref_vel=(0.1, 0.0)), 2, axis=0)
    controller.act(good)
    bad = good.copy()
    bad[1, OBS["ref"]] = np.nan
    with pytest.raises(ValueError, match="non-finite reference for env 1"):
        controller.act(bad)
    holding = make_controller("antsmc_ndo", "nominal", num_envs=2, on_invalid="hold")
    last = holding.act(good)
    bad[1, OBS["q_measured"]] = np.inf
    held = holding.act(bad)
    np.testing.assert_array_equal(held[1], last[1])
    assert not np.array_equal(held[0], last[0])  # env 0 kept acting
    assert np.isfinite(held).all()


@pytest.mark.parametrize("make, message", [
    (lambda: SlidingGains(gamma=1.0), r"sliding.gamma must be in \(0, 1\)"),
    (lambda: SlidingGains(gamma=0.0), r"sliding.gamma must be in \(0, 1\]"),
    (lambda: ObserverGains(a1=-2.0), "Hurwitz"),
    (lambda: SlidingGains(phi=(0.0, 0.1)), r"sliding.phi\[0\] must be in \(0, inf\]"),
    (lambda: AdaptiveGains(k_min=10.0, k_max=5.0), r"adaptive.k_max must be in \[10, inf\]"),
    (lambda: make_controller("ntsmc", "nominal", gains={"observer": {"eps": 0.001}}),
     r"observer.eps must be >= 2 control periods"),
    (lambda: make_controller("antsmc_ndo", "nominal", gains={"ndo": {"gain": 600.0}}), "ndo.gain must be <"),
    (lambda: make_controller("lqg", "nominal"), "unknown controller 'lqg'; valid: pid, ctc, lqr, smc"),
    (lambda: gains_from_dict({"sliding": {"phii": 1}}), r"sliding: unknown field\(s\) \['phii'\]"),
])
def test_invalid_gains_are_refused_by_name(make, message: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        make()


def test_gains_load_from_yaml(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "gains.yaml"
    path.write_text("sliding:\n  phi: [0.02, 0.05]\nadaptive:\n  eta: 5.0\n")
    controller = make_controller("antsmc_ndo", "nominal", gains=path)
    assert controller.gains.sliding.phi == (0.02, 0.05) and controller.gains.adaptive.eta == 5.0
    assert controller.gains.sliding.k1 == SlidingGains().k1  # the rest keeps its defaults


@pytest.mark.parametrize(("omega", "zeta", "integrator"), [((30.0, 100.0), (0.5, 0.4), (10.0, 0.2)),
                                                         ((9.0, 12.0), (1.0, 2.5), (2.0, 2.0))])
def test_pid_and_ctc_from_modes_place_the_pair_and_the_integrator_pole(omega, zeta, integrator) -> None:  # type: ignore[no-untyped-def]
    inertia = nominal_inertia()
    pid, ctc = pid_from_modes(omega, zeta, integrator), ctc_from_modes(omega, zeta)
    for j in range(2):
        pair = [1.0, 2 * zeta[j] * omega[j], omega[j] ** 2]
        np.testing.assert_allclose(np.array([inertia[j], pid.kd[j], pid.kp[j], pid.ki[j]]) / inertia[j],
                                   np.polymul(pair, [1.0, integrator[j]]), rtol=1e-12)
        np.testing.assert_allclose([1.0, ctc.kd[j], ctc.kp[j]], pair, rtol=1e-12)
    with pytest.raises(ValueError, match=r"pid\.zeta\[0\] must be in \(0, inf\]"):
        pid_from_modes(omega, (0.0, 1.0), integrator)


def test_default_ladder_gains_share_the_sliding_poles() -> None:
    """The design-rule PID and CTC gains come from the pole design of ``baselines.gains``."""
    sliding = SlidingGains()
    robot = RobotParams()
    inertia = (float(robot.total_mass), float(robot.inertia_pivot))
    defaults = ControllerGains()
    pid = pid_from_poles(inertia, sliding.k1, sliding.reaching, INTEGRATOR_RATE)
    for field in ("kp", "ki", "kd"):
        np.testing.assert_allclose(getattr(defaults.pid, field), getattr(pid, field), rtol=1e-3)
    ctc = ctc_from_poles(sliding.k1, sliding.reaching)
    assert defaults.ctc == ctc
    for j in range(2):  # the error polynomials' roots are the chosen poles
        roots = np.sort(np.roots([inertia[j], pid.kd[j], pid.kp[j], pid.ki[j]]).real)
        np.testing.assert_allclose(roots, np.sort([-sliding.k1[j], -sliding.reaching[j], -INTEGRATOR_RATE[j]]))
        np.testing.assert_allclose(np.sort(np.roots([1, ctc.kd[j], ctc.kp[j]]).real),
                                   np.sort([-sliding.k1[j], -sliding.reaching[j]]))
