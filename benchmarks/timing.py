"""Timing shared by the benchmark scripts."""

from __future__ import annotations

import time
from collections.abc import Callable


def per_call(fn: Callable[[], object], calls: int, repeats: int) -> float:
    """Best (least disturbed) mean seconds per call over ``repeats`` runs of ``calls`` calls:
    on a shared machine the minimum is the figure least polluted by other load."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls)
    return best
