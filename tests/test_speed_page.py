"""The speed page's tables are written by the bench scripts (``--write``), between markers, never
by hand: the page holds each script's section, and writing one replaces only that section."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("timing", ROOT / "benchmarks" / "timing.py")
assert spec is not None and spec.loader is not None
timing = importlib.util.module_from_spec(spec)
spec.loader.exec_module(timing)


@pytest.mark.parametrize("section", ["bench_env", "bench_agents"])
def test_the_speed_page_has_each_bench_scripts_section(section: str) -> None:
    text = timing.SPEED_PAGE.read_text()
    assert re.search(rf"<!-- {section}:start -->\n.*?<!-- {section}:end -->", text, flags=re.DOTALL)
    assert (ROOT / "benchmarks" / f"{section}.py").read_text().count(f'"{section}"') == 1


def test_writing_a_section_replaces_it_and_nothing_else(tmp_path: Path) -> None:
    page = tmp_path / "speed.md"
    page.write_text("intro\n<!-- a:start -->\nold\n<!-- a:end -->\nmiddle\n<!-- b:start -->\nkept\n<!-- b:end -->\n")
    timing.write_section(page, "a", ["| new | table |"])
    assert page.read_text() == ("intro\n<!-- a:start -->\n| new | table |\n<!-- a:end -->\nmiddle\n"
                                "<!-- b:start -->\nkept\n<!-- b:end -->\n")
    with pytest.raises(SystemExit, match="no <!-- c:start -->"):
        timing.write_section(page, "c", ["x"])


def test_the_ratios_are_medians_of_per_round_ratios() -> None:
    rounds = [{"ref": 1.0, "ours": 2.0}, {"ref": 2.0, "ours": 5.0}, {"ref": 4.0, "ours": 12.0}]
    assert timing.median_ratio(rounds, "ours", "ref") == 2.5  # the rounds' ratios: 2, 2.5, 3
    assert timing.median_time(rounds, "ours") == 5.0
    calls = []
    measured = timing.interleaved({"ref": lambda: calls.append("ref"), "ours": lambda: calls.append("ours")},
                                  {"ref": 2, "ours": 1}, 3)
    assert calls == ["ref", "ref", "ours"] * 3 and len(measured) == 3
