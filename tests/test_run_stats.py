"""evaluation.stats over training runs: IQM, the stratified bootstrap and the probability of improvement."""

from __future__ import annotations

import numpy as np
import pytest

from evaluation.stats import iqm, probability_of_improvement, stratified_bootstrap_ci


def test_iqm_is_the_mean_of_the_middle_half() -> None:
    scores = np.array([[100.0, 1.0, 2.0, 3.0], [4.0, 5.0, 6.0, -50.0]])  # sorted: -50 1 2 3 4 5 6 100
    assert iqm(scores) == pytest.approx((2 + 3 + 4 + 5) / 4)


def test_probability_of_improvement_counts_lower_scores_and_half_ties() -> None:
    ours = np.array([[1.0, 5.0], [3.0, 5.0]])
    reference = np.array([[2.0, 5.0]])  # task 0: one of two runs lower; task 1: both tie
    assert probability_of_improvement(ours, reference) == pytest.approx((0.5 + 0.5) / 2)
    assert probability_of_improvement(reference, reference) == 0.5


def test_the_estimators_agree_with_rliable() -> None:
    metrics = pytest.importorskip("rliable.metrics")
    rng = np.random.default_rng(0)
    ours, reference = rng.lognormal(0, 1, (5, 30)), rng.lognormal(0.2, 1, (3, 30))
    assert iqm(ours) == pytest.approx(metrics.aggregate_iqm(ours), rel=1e-12)
    # rliable scores higher-is-better: ours lower than the reference is -ours higher than -reference
    assert probability_of_improvement(ours, reference) == pytest.approx(
        metrics.probability_of_improvement(-ours, -reference), rel=1e-12)


def test_the_bootstrap_resamples_runs_within_each_task() -> None:
    # runs that agree on every task leave nothing to resample: a zero-width interval, even though
    # the tasks differ (resampling across tasks would widen it)
    same_runs = np.tile(np.arange(20.0), (5, 1))
    lo, hi = stratified_bootstrap_ci(same_runs)
    assert lo == hi == pytest.approx(iqm(same_runs))
    rng = np.random.default_rng(1)
    spread = rng.normal(0, 1, (5, 20))
    lo, hi = stratified_bootstrap_ci(spread)
    assert lo < iqm(spread) < hi
    assert (lo, hi) == stratified_bootstrap_ci(spread)  # seeded


def test_a_matrix_of_the_wrong_shape_is_refused() -> None:
    with pytest.raises(ValueError, match="matrices over the same tasks"):
        probability_of_improvement(np.zeros((3, 4)), np.zeros((1, 5)))
    with pytest.raises(ValueError, match=r"\(runs, tasks\) matrix"):
        stratified_bootstrap_ci(np.zeros(4))
