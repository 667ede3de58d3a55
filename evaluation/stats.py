"""Statistics over episodes and training runs: means, spread, bootstrap intervals, comparisons.

All resampling is seeded, so a report's intervals are the same on every run.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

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


CVAR_LEVEL = 0.1
"""The tail that CVaR averages: the worst tenth of the episodes."""


def cvar(values: Sequence[float], level: float = CVAR_LEVEL) -> float:
    """Conditional value at risk of a loss (higher is worse): the mean of its worst ``level``
    fraction of the episodes. Where ``level`` x n is not a whole number of episodes, the one on the
    boundary counts by the fraction of it inside the tail (Rockafellar and Uryasev's definition);
    below one episode's worth, it is the worst episode."""
    if not 0.0 < level <= 1.0:
        raise ValueError(f"level must be in (0, 1], got {level}")
    x = np.sort(np.asarray(values, dtype=float))[::-1]
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan")
    tail = level * x.size
    whole = min(int(np.floor(tail)), x.size)
    if whole == 0:
        return float(x[0])
    part = tail - whole
    return float((x[:whole].sum() + (part * x[whole] if whole < x.size else 0.0)) / tail)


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


# Statistics over training runs (Agarwal et al. 2021, "Deep RL at the edge of the statistical
# precipice"): a score matrix (runs x tasks) holds one learned controller's score per training
# seed (rows) and evaluation episode (columns), lower is better. The estimators are rliable's,
# written out so that the evaluation extra stays free of rliable's dependencies (a test checks
# them against rliable.metrics).


def iqm(scores: NDArray[np.float64]) -> float:
    """Interquartile mean of all entries: the mean of the middle 50%, a quarter cut from each
    end (``scipy.stats.trim_mean(scores, 0.25, axis=None)``)."""
    x = np.sort(np.asarray(scores, dtype=float), axis=None)
    cut = int(0.25 * x.size)
    return float(x[cut : x.size - cut].mean())


def probability_of_improvement(ours: NDArray[np.float64], reference: NDArray[np.float64]) -> float:
    """P(a run of ``ours`` scores lower than a run of ``reference`` on the same task), ties
    counting a half, averaged over tasks: the Mann-Whitney U statistic over nx * ny per task.
    ``ours`` is (runs x tasks); ``reference`` (runs' x tasks), one row for a deterministic one."""
    x, y = np.asarray(ours, dtype=float), np.asarray(reference, dtype=float)
    if x.ndim != 2 or y.ndim != 2 or x.shape[1] != y.shape[1]:
        raise ValueError(f"scores must be (runs, tasks) matrices over the same tasks, got {x.shape} and {y.shape}")
    lower = (x[:, None, :] < y[None, :, :]).mean(axis=(0, 1))
    ties = (x[:, None, :] == y[None, :, :]).mean(axis=(0, 1))
    return float(np.mean(lower + 0.5 * ties))


def stratified_bootstrap_ci(scores: NDArray[np.float64], statistic: Callable[[NDArray[np.float64]], float] = iqm,
                            level: float = 0.95, samples: int = BOOTSTRAP_SAMPLES,
                            seed: int = BOOTSTRAP_SEED) -> tuple[float, float]:
    """Percentile interval of ``statistic`` over bootstrap copies of a (runs x tasks) matrix,
    each resampling the runs with replacement within every task (rliable's stratified
    bootstrap): it asks how the figure would move with other training seeds."""
    x = np.asarray(scores, dtype=float)
    if x.ndim != 2 or x.shape[0] < 1:
        raise ValueError(f"scores must be a (runs, tasks) matrix, got shape {x.shape}")
    rng = np.random.default_rng(seed)
    runs, tasks = x.shape
    columns = np.arange(tasks)
    values = [statistic(x[rng.integers(0, runs, (runs, tasks)), columns]) for _ in range(samples)]
    tail = 100 * (1 - level) / 2
    lo, hi = np.percentile(values, [tail, 100 - tail])
    return float(lo), float(hi)
