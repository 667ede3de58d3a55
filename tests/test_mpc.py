"""The mpc and mpc_ndo rungs: hard torque limits, determinism, per-env resets, the evaluation
path and where they do not fit (their tracking bounds are in test_baselines' table)."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotResidual-v0)
from baselines import CONTROLLERS, make_controller
from baselines.controllers import kernel_rungs
from evaluation.cli import main
from evaluation.rollout import run_episodes
from pipe_robot_env.config import Range
from pipe_robot_env.presets import resolve_scenario

pytest.importorskip("daqp")

MPC_RUNGS = ("mpc", "mpc_ndo")


@pytest.mark.parametrize(("name", "mpc_gains"), [("mpc", {}), ("mpc_ndo", {}),
                                                 ("mpc", {"horizon": 0.001, "solve_period": 0.001})])
def test_the_compiled_qp_is_the_one_casadi_differentiates(name: str, mpc_gains: dict) -> None:
    """The RTI's linearization and condensing (Numba) against the same QP built on the symbolic
    model with CasADi's algorithmic differentiation, at random states, plans, references,
    inclinations and disturbances: the shipped horizons, and one step of one substep."""
    pytest.importorskip("casadi")
    from baselines.mpc import build_qp_data, horizon_steps, rti_model
    from baselines.rti import condensed_qp

    sc = resolve_scenario("randomized")
    controller = make_controller(name, sc, gains={"mpc": mpc_gains} if mpc_gains else None)
    gains, dt = controller.gains, controller.dt
    model, n, reference = rti_model(sc, gains, dt), horizon_steps(gains, dt), build_qp_data(sc, gains, dt)
    rng = np.random.default_rng(3)
    for _ in range(10):
        x0 = rng.normal(size=4) * [0.05, 0.8, 0.3, 2.0]
        plan, ref = rng.uniform(-1.0, 1.0, (2, n)), rng.normal(size=8) * [0.05, 0.5, 0.2, 1.0, 1.0, 5.0, 10.0, 50.0]
        alpha, d = rng.uniform(-1.5, 1.5), rng.normal(size=2) * [5.0, 1.0]
        H, g, predicted = np.empty((2 * n, 2 * n)), np.empty(2 * n), np.empty((4, n))
        condensed_qp(model, x0, plan, ref, alpha, d, H, g, predicted)
        for ours, theirs in zip((H, g, predicted), reference(x0, plan, ref, alpha, d), strict=True):
            theirs = np.asarray(theirs).reshape(ours.shape)
            np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-12 * np.abs(theirs).max())


def test_the_rungs_are_registered_outside_the_kernel() -> None:
    for name in MPC_RUNGS:
        assert name in CONTROLLERS and not CONTROLLERS[name].kernel
    assert "antsmc_ndo" in kernel_rungs() and not set(MPC_RUNGS) & set(kernel_rungs())


@pytest.mark.parametrize("name", MPC_RUNGS)
def test_torque_limits_are_hard_constraints_of_the_qp(name: str) -> None:
    """Far from the reference, and with stiff weights, the unconstrained optimum is beyond the
    limits: the QP's own torque (``signals["tau"]``, before any clip) reaches them and never passes them."""
    sc = resolve_scenario("nominal").replace(initial_error_x=Range.fixed(0.2), initial_error_theta=Range.fixed(0.9))
    controller = make_controller(name, sc, num_envs=2, gains={"mpc": {"position": [2e4, 400.0]}})
    traces = run_episodes(controller, sc, [0, 1], episode_time=0.3)
    command = np.abs(traces.tau_command[np.isfinite(traces.tau_command[:, :, 0])])
    limits = np.array(sc.actuators.tau_max)
    assert (command <= limits * (1 + 1e-9)).all(), command.max(axis=0)
    assert (command.max(axis=0) >= 0.999 * limits).all()  # the limits were active


@pytest.mark.parametrize("name", MPC_RUNGS)
def test_closed_loop_is_deterministic(name: str) -> None:
    runs = [run_episodes(make_controller(name, "randomized", num_envs=2), "randomized", [5, 6], episode_time=0.5)
            for _ in range(2)]
    np.testing.assert_array_equal(runs[0].q, runs[1].q)
    np.testing.assert_array_equal(runs[0].tau_command, runs[1].tau_command)
    np.testing.assert_array_equal(runs[0].d_hat, runs[1].d_hat)


def test_episode_start_resets_that_env_alone() -> None:
    env = gym.make_vec("PipeRobot-v0", num_envs=2, vectorization_mode="vector_entry_point", scenario="randomized",
                       decision_period=1)
    obs, _ = env.reset(seed=[3, 4])
    running, twin, fresh = (make_controller("mpc_ndo", "randomized", num_envs=2) for _ in range(3))
    start = np.ones(2, dtype=bool)
    for _ in range(25):  # past two solves
        action, _ = running.predict(obs, episode_start=start)
        twin.predict(obs, episode_start=start)
        start[:] = False
        obs, *_ = env.step(action)
    reset_one, _ = running.predict(obs, episode_start=np.array([True, False]))
    went_on, _ = twin.predict(obs, episode_start=np.array([False, False]))
    restarted, _ = fresh.predict(obs, episode_start=np.array([True, True]))
    np.testing.assert_array_equal(reset_one[0], restarted[0])
    np.testing.assert_array_equal(reset_one[1], went_on[1])
    assert not np.array_equal(went_on[0], restarted[0])  # the reset changed env 0's torque
    assert running.signals["d_hat"][0].tolist() == [0.0, 0.0] and running.signals["d_hat"][1].any()


def test_a_non_finite_measurement_raises_or_holds_that_env() -> None:
    env = gym.make_vec("PipeRobot-v0", num_envs=2, vectorization_mode="vector_entry_point", scenario="nominal",
                       decision_period=1)
    obs, _ = env.reset(seed=[0, 1])
    strict, holding = make_controller("mpc", "nominal", num_envs=2), make_controller("mpc", "nominal", num_envs=2,
                                                                                    on_invalid="hold")
    for _ in range(20):  # the next call solves
        action, _ = holding.predict(obs)
        strict.predict(obs)
        obs, *_ = env.step(action)
    bad = obs.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="mpc: non-finite observation for env 0"):
        strict.predict(bad)
    before = holding.signals
    held, _ = holding.predict(bad)
    np.testing.assert_array_equal(held[0], (before["tau_s"][0] / np.array([250.0, 12.0])).astype(np.float32))
    np.testing.assert_array_equal(holding.signals["q_hat"][0], before["q_hat"][0])  # its observer did not move
    assert not np.array_equal(holding.signals["q_hat"][1], before["q_hat"][1])


def test_pipe_robot_evaluate_runs_the_mpc_rungs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "mpc"
    assert main(["evaluate", "--scenario", "nominal", "--controllers", "mpc,mpc_ndo", "--seeds", "2",
                 "--episode-time", "1", "--workers", "1", "--out", str(out), "--no-progress"]) == 0
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert sorted((r["controller"], r["seed"]) for r in rows) == [("mpc", 0), ("mpc", 1), ("mpc_ndo", 0),
                                                                  ("mpc_ndo", 1)]
    assert not any(r["failed"] for r in rows)


def test_residual_env_refuses_an_mpc_base_naming_the_valid_ones() -> None:
    with pytest.raises(ValueError, match=r"base must be one of pid, ctc, .*antsmc_ndo \(a rung of the Numba control "
                                         r"kernel\), got 'mpc'"):
        gym.make("agents:PipeRobotResidual-v0", scenario="nominal", base="mpc")


@pytest.mark.parametrize(("gains", "message"), [
    ({"mpc": {"horizon": 0.8}}, r"mpc.horizon must be in \(0, 0.5\], got 0.8"),
    ({"mpc": {"solve_period": 0.02}}, r"mpc.solve_period must be in \(0, 0.01\], got 0.02"),
    ({"mpc": {"horizon": 0.004, "solve_period": 0.005}}, r"mpc.horizon must be >= mpc.solve_period"),
    ({"mpc": {"torque": [1.0, 0.0]}}, r"mpc.torque\[1\] must be in \(0, inf\]"),
])
def test_bad_gains_are_refused_in_one_line(gains: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        make_controller("mpc", "nominal", gains=gains)
