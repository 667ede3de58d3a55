"""evaluation.stats: exact bootstrap quantiles, the interval's coverage, summaries, paired comparisons."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from evaluation.stats import BOOTSTRAP_SAMPLES, BOOTSTRAP_SEED, bootstrap_ci, paired, summarize


def percentile_by_hand(sorted_values: np.ndarray, q: float) -> float:
    """The linearly interpolated order statistic at fraction q (NumPy's default definition),
    written out so the check does not share np.percentile with the code under test."""
    position = q * (sorted_values.size - 1)
    below = math.floor(position)
    above = min(below + 1, sorted_values.size - 1)
    return float(sorted_values[below] + (position - below) * (sorted_values[above] - sorted_values[below]))


def bootstrap_by_hand(x: np.ndarray, level: float, samples: int, seed: int) -> tuple[float, float]:
    """Resample one row at a time from the same generator stream, mean each row by summing."""
    rng = np.random.default_rng(seed)
    rows = rng.integers(0, x.size, (samples, x.size))
    means = np.sort([sum(x[i] for i in row) / x.size for row in rows])
    alpha = 1.0 - level
    return percentile_by_hand(means, alpha / 2), percentile_by_hand(means, 1.0 - alpha / 2)


@pytest.mark.parametrize("level, samples, seed", [(0.95, BOOTSTRAP_SAMPLES, BOOTSTRAP_SEED), (0.9, 500, 7),
                                                  (0.5, 300, 3)])
def test_bootstrap_interval_is_the_exact_percentile_interval(level: float, samples: int, seed: int) -> None:
    x = np.random.default_rng(1).lognormal(0.0, 1.0, 23)
    if samples == BOOTSTRAP_SAMPLES:
        got = bootstrap_ci(x)  # the defaults are the documented level, sample count and seed
    else:
        got = bootstrap_ci(x, level=level, samples=samples, seed=seed)
    expected = bootstrap_by_hand(x, level, samples, seed)
    np.testing.assert_allclose(got, expected, rtol=1e-12)


def test_bootstrap_defaults_are_2000_resamples_seeded_0() -> None:
    """The defaults fix every published interval: changing them changes every report."""
    assert (BOOTSTRAP_SAMPLES, BOOTSTRAP_SEED) == (2000, 0)
    x = np.array([3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0])
    assert bootstrap_ci(x) == pytest.approx(bootstrap_by_hand(x, 0.95, 2000, 0), rel=1e-12)
    two = np.array([1.0, 3.0])  # the smallest sample that is resampled
    assert bootstrap_ci(two) == pytest.approx(bootstrap_by_hand(two, 0.95, 2000, 0), rel=1e-12)
    assert bootstrap_ci(two) != (1.0, 1.0)


def test_bootstrap_interval_has_the_width_of_its_level() -> None:
    """On normal data the percentile interval is mean +- z sigma / sqrt(n): z = 1.96 at 95%,
    1.645 at 90%. A 90% interval reported as 95% is 16% too narrow."""
    x = np.random.default_rng(2).normal(3.0, 2.0, 400)
    standard_error = x.std(ddof=0) / math.sqrt(x.size)
    for level, z in ((0.95, 1.959964), (0.9, 1.644854), (0.99, 2.575829)):
        lo, hi = bootstrap_ci(x, level=level, samples=4000)
        assert (hi - lo) / (2 * z * standard_error) == pytest.approx(1.0, abs=0.05), level
        assert (lo + hi) / 2 == pytest.approx(x.mean(), abs=0.1 * standard_error)


def test_bootstrap_interval_covers_the_true_mean_at_its_level() -> None:
    """400 data sets of 100 normal draws: the 95% interval holds the true mean 92.5-97% of the
    time (measured 94.3%; 94.7% over 1000 sets); a 90% one holds it 89% of the time."""
    rng = np.random.default_rng(3)
    hits = 0
    trials = 400
    for _ in range(trials):
        lo, hi = bootstrap_ci(rng.normal(0.0, 1.0, 100), samples=1000, seed=int(rng.integers(1 << 30)))
        hits += lo <= 0.0 <= hi
    assert 0.925 <= hits / trials <= 0.97


def test_bootstrap_ignores_non_finite_values_and_degenerate_inputs() -> None:
    warnings.simplefilter("error")  # an empty input is answered, not averaged ("mean of empty slice")
    x = np.array([1.0, 5.0, 2.0, 8.0, 3.0])
    with_gaps = np.array([1.0, np.nan, 5.0, 2.0, np.inf, 8.0, -np.inf, 3.0])
    assert bootstrap_ci(with_gaps) == bootstrap_ci(x)
    assert bootstrap_ci([4.0]) == (4.0, 4.0)
    assert bootstrap_ci([np.nan, 4.0]) == (4.0, 4.0)
    for empty in ([], [np.nan, np.inf]):
        lo, hi = bootstrap_ci(empty)
        assert math.isnan(lo) and math.isnan(hi)
    # seeded: the same every call, another seed gives another interval
    assert bootstrap_ci(x, seed=5) == bootstrap_ci(x, seed=5)
    assert bootstrap_ci(x, seed=5) != bootstrap_ci(x, seed=6)
    lo, hi = bootstrap_ci(x)
    assert x.min() < lo < x.mean() < hi < x.max()


def test_summarize_reports_the_finite_values() -> None:
    values = [4.0, np.nan, 1.0, 7.0, 2.0, np.inf]
    finite = np.array([4.0, 1.0, 7.0, 2.0])
    s = summarize(values)
    assert s["n"] == 4 and isinstance(s["n"], int)
    assert s["mean"] == pytest.approx(3.5)
    assert s["std"] == pytest.approx(math.sqrt(((finite - 3.5) ** 2).sum() / 3))  # sample std, ddof = 1
    assert s["median"] == pytest.approx(3.0)
    assert (s["ci_low"], s["ci_high"]) == bootstrap_ci(finite, level=0.95)
    pair = summarize([1.0, 4.0])
    assert pair["std"] == pytest.approx(math.sqrt(4.5)) and pair["median"] == 2.5
    assert (pair["ci_low"], pair["ci_high"]) == bootstrap_ci([1.0, 4.0])
    one = summarize([2.5])
    assert one["n"] == 1 and one["std"] == 0.0 and one["mean"] == one["median"] == one["ci_low"] == 2.5
    empty = summarize([np.nan])
    assert empty["n"] == 0
    assert all(math.isnan(empty[k]) for k in ("mean", "std", "median", "ci_low", "ci_high"))


def test_paired_comparison_of_the_same_seeds() -> None:
    warnings.simplefilter("error")
    ours = [1.0, 3.0, 2.0, 4.0, np.nan, 5.0, 1.0, -3.0]
    reference = [2.0, 2.0, 4.0, 4.0, 1.0, np.inf, 0.0, -2.0]
    # kept: the first four pairs and the last (NaN, inf and a zero reference are dropped; a negative
    # reference is a number like any other)
    change = np.array([1 / 2, 3 / 2, 2 / 4, 4 / 4, 3 / 2]) - 1.0
    p = paired(ours, reference)
    assert p["n"] == 5
    assert p["win_rate"] == pytest.approx(0.6)  # 1 < 2, 2 < 4, -3 < -2; a tie (4, 4) is not a win
    assert p["relative_median"] == pytest.approx(np.median(change))
    assert p["relative_mean"] == pytest.approx(change.mean())
    assert (p["relative_ci_low"], p["relative_ci_high"]) == bootstrap_ci(change)
    assert p["relative_ci_low"] < p["relative_mean"] < p["relative_ci_high"]
    single = paired([1.0], [4.0])
    assert single["n"] == 1 and single["win_rate"] == 1.0 and single["relative_mean"] == -0.75
    assert (single["relative_ci_low"], single["relative_ci_high"]) == (-0.75, -0.75)
    none = paired([np.nan], [1.0])
    assert none["n"] == 0 and math.isnan(none["win_rate"]) and math.isnan(none["relative_ci_high"])


def test_cvar_is_the_mean_of_the_worst_tenth_counting_a_split_episode_by_its_share() -> None:
    from evaluation.stats import cvar

    assert cvar(range(1, 21)) == pytest.approx((20 + 19) / 2)  # 2 of 20 episodes
    assert cvar(list(range(1, 16))) == pytest.approx((15 + 0.5 * 14) / 1.5)  # 1.5 of 15
    assert cvar([3.0, 1.0, 2.0]) == 3.0  # under one episode's worth: the worst
    assert cvar([1.0, float("nan"), 5.0, 2.0], level=0.5) == pytest.approx((5.0 + 0.5 * 2.0) / 1.5)  # of 3 finite
    assert cvar(range(10), level=1.0) == pytest.approx(4.5)  # the whole sample: its mean
    assert math.isnan(cvar([]))
    x = np.random.default_rng(0).lognormal(size=1000)
    assert cvar(x) == pytest.approx(np.sort(x)[-100:].mean()) and cvar(x) > np.quantile(x, 0.9)
    with pytest.raises(ValueError, match=r"level must be in \(0, 1\]"):
        cvar(x, level=0.0)
