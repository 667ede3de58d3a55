"""The disturbance observer earns its place: where the model is wrong, its estimate follows the true
lumped disturbance and compensating it cuts the tracking error several times (docs/model.md sections 5-7)."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from baselines import ControllerGains, make_controller
from evaluation.rollout import Traces, run_episodes

DESIGN = ControllerGains()
"""The control laws are checked at the documented design-rule gains, not at the shipped tuned ones."""

SEEDS = [0, 1]
EPISODE_TIME = 3.0
SETTLED = 500  # ticks: after the observers' and the sliding surfaces' transients


@functools.cache
def closed_loop(name: str, preset: str) -> Traces:
    traces = run_episodes(make_controller(name, preset, num_envs=len(SEEDS), gains=DESIGN), preset, SEEDS,
                          episode_time=EPISODE_TIME)
    assert not traces.failed.any(), (name, preset)
    return traces


def rmse(name: str, preset: str) -> np.ndarray:
    """Per joint, over both seeds, after the transient."""
    return np.sqrt(np.mean(closed_loop(name, preset).error[SETTLED:] ** 2, axis=(0, 1)))


# paper: plant 30% heavier, 25% more Coulomb friction, a constant wrench; mismatch: masses, inertia
# and CoM within +-30%. Measured RMSE of ntsmc: paper 4.8e-4 m / 1.2e-2 rad, mismatch 4.5e-4 / 3.5e-2;
# with the NDO 8-60 times lower.
NTSMC_AT_LEAST = {"paper": (2e-4, 5e-3), "mismatch": (2e-4, 1e-2)}


@pytest.mark.parametrize("preset", sorted(NTSMC_AT_LEAST))
@pytest.mark.parametrize("name", ["ntsmc_ndo", "antsmc_ndo"])
def test_ndo_compensation_cuts_the_error_where_the_model_is_wrong(name: str, preset: str) -> None:
    without = rmse("ntsmc", preset)
    assert (without > NTSMC_AT_LEAST[preset]).all(), without  # the preset really challenges the model
    with_ndo = rmse(name, preset)
    assert (with_ndo < 0.25 * without).all(), (with_ndo, without)


def test_each_rung_of_the_ladder_beats_the_one_below_on_the_paper_preset() -> None:
    """pid > ctc > smc > ntsmc > ntsmc_ndo in RMSE, by at least 1.5 on both joints (measured
    ratios 1.8-12; antsmc_ndo sits beside ntsmc_ndo: its gain adapts, it is not a finer law)."""
    ladder = ["pid", "ctc", "smc", "ntsmc", "ntsmc_ndo"]
    errors = {name: rmse(name, "paper") for name in ladder}
    for lower, upper in zip(ladder, ladder[1:], strict=False):
        assert (errors[upper] * 1.5 < errors[lower]).all(), (lower, errors[lower], upper, errors[upper])
    assert (rmse("antsmc_ndo", "paper") < 0.25 * errors["ntsmc"]).all()


def first_order_lag(d: np.ndarray, gain: float, dt: float) -> np.ndarray:
    """What an ideal observer dh' = L (d - dh), started at zero, makes of d (exact for d held per tick)."""
    keep = np.exp(-gain * dt)
    out = np.zeros_like(d)
    for k in range(1, d.shape[0]):
        out[k] = keep * out[k - 1] + (1.0 - keep) * d[k - 1]
    return out


@pytest.mark.parametrize("preset", ["paper", "mismatch", "disturbed"])
def test_disturbance_estimate_follows_the_true_lumped_disturbance(preset: str) -> None:
    """In closed loop under ntsmc_ndo, d_hat against the env's true d (info["disturbance"]): within
    30% rms of d's size from the ideal first-order lag of d (measured 3-18%), within 50% of d itself
    (measured 8-37%: impacts and friction reversals are faster than the observer), mean bias below 10%."""
    controller = make_controller("ntsmc_ndo", preset, gains=DESIGN)
    traces = closed_loop("ntsmc_ndo", preset)
    d, d_hat = traces.disturbance, traces.d_hat
    lagged = first_order_lag(d, controller.gains.ndo.gain, 1e-3)
    size = np.sqrt(np.mean(d[SETTLED:] ** 2, axis=(0, 1)))
    assert (size > [2.0, 0.1]).all(), size  # the disturbance is really there
    def rms(x: np.ndarray) -> np.ndarray:
        return np.sqrt(np.mean(x[SETTLED:] ** 2, axis=(0, 1)))

    assert (rms(d_hat - lagged) < 0.3 * size).all(), (rms(d_hat - lagged), size)
    assert (rms(d_hat - d) < 0.5 * size).all(), (rms(d_hat - d), size)
    bias = np.abs(np.mean(d_hat[SETTLED:] - d[SETTLED:], axis=(0, 1)))
    assert (bias < 0.1 * size).all(), (bias, size)
