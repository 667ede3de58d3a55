"""Statistics over episodes: mean, spread, bootstrap confidence intervals, paired comparisons.

All resampling is seeded, so a report's intervals are the same on every run.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

BOOTSTRAP_SAMPLES = 2000
BOOTSTRAP_SEED = 0


def bootstrap_ci(values: Sequence[float], level: float = 0.95, samples: int = BOOTSTRAP_SAMPLES,
                 seed: int = BOOTSTRAP_SEED) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan"), float("nan")
    if x.size == 1:
        return float(x[0]), float(x[0])
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, x.size, (samples, x.size))].mean(axis=1)
    tail = 100 * (1 - level) / 2
    lo, hi = np.percentile(means, [tail, 100 - tail])
    return float(lo), float(hi)


def summarize(values: Sequence[float]) -> dict[str, float]:
    """Mean, standard deviation, median and the 95% bootstrap interval of the mean."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return {"n": 0, "mean": float("nan"), "std": float("nan"), "median": float("nan"),
                "ci_low": float("nan"), "ci_high": float("nan")}
    lo, hi = bootstrap_ci(x)
    return {"n": int(x.size), "mean": float(x.mean()), "std": float(x.std(ddof=1)) if x.size > 1 else 0.0,
            "median": float(np.median(x)), "ci_low": lo, "ci_high": hi}


def paired(ours: Sequence[float], reference: Sequence[float]) -> dict[str, float]:
    """Paired comparison on the same seeds (lower is better): win rate of ``ours``, and the
    relative change ours / reference - 1 (median and 95% bootstrap interval of its mean)."""
    a, b = np.asarray(ours, dtype=float), np.asarray(reference, dtype=float)
    keep = np.isfinite(a) & np.isfinite(b) & (b != 0)
    a, b = a[keep], b[keep]
    if a.size == 0:
        return {"n": 0, "win_rate": float("nan"), "relative_median": float("nan"),
                "relative_mean": float("nan"), "relative_ci_low": float("nan"), "relative_ci_high": float("nan")}
    change = a / b - 1.0
    lo, hi = bootstrap_ci(change)
    return {"n": int(a.size), "win_rate": float(np.mean(a < b)), "relative_median": float(np.median(change)),
            "relative_mean": float(change.mean()), "relative_ci_low": lo, "relative_ci_high": hi}
