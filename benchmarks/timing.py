"""Timing shared by the benchmark scripts."""

from __future__ import annotations

import re
import statistics
import time
from collections.abc import Callable, Mapping
from pathlib import Path

SPEED_PAGE = Path(__file__).resolve().parents[1] / "docs" / "speed.md"
"""The documentation page whose tables the bench scripts write (``--write``)."""


def per_call(fn: Callable[[], object], calls: int, repeats: int) -> float:
    """Best (least disturbed) mean seconds per call over ``repeats`` runs of ``calls`` calls:
    the minimum is the figure least polluted by other load on the computer."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def interleaved(fns: Mapping[str, Callable[[], object]], calls: Mapping[str, int],
                rounds: int) -> list[dict[str, float]]:
    """Mean seconds per call of every function, once per round, the functions taking turns
    within each round: a reference and the code measured against it see the same load, so their
    ratio in a round holds when the computer's speed changes between rounds."""
    out = []
    for _ in range(rounds):
        times = {}
        for name, fn in fns.items():
            start = time.perf_counter()
            for _ in range(calls[name]):
                fn()
            times[name] = (time.perf_counter() - start) / calls[name]
        out.append(times)
    return out


def median_ratio(rounds: list[dict[str, float]], name: str, reference: str) -> float:
    """The median over the rounds of ``name``'s time over ``reference``'s in the same round."""
    return statistics.median(r[name] / r[reference] for r in rounds)


def median_time(rounds: list[dict[str, float]], name: str) -> float:
    return statistics.median(r[name] for r in rounds)


def write_section(page: Path, name: str, lines: list[str]) -> None:
    """Replace the lines between ``<!-- NAME:start -->`` and ``<!-- NAME:end -->`` in ``page``."""
    text = page.read_text()
    start, end = f"<!-- {name}:start -->", f"<!-- {name}:end -->"
    pattern = re.compile(re.escape(start) + r".*?" + re.escape(end), flags=re.DOTALL)
    if not pattern.search(text):
        raise SystemExit(f"--write: {page} has no {start} ... {end} section")
    new = pattern.sub(lambda _: "\n".join([start, *lines, end]), text)
    tmp = page.with_suffix(".tmp")
    tmp.write_text(new)
    tmp.replace(page)
