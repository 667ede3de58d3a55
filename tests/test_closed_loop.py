"""The closed-loop identification experiment resumes from its work folder: the logs and the
identified scenario are made once, and a second run gives the same table."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("scipy")
pytest.importorskip("optuna")

from experiments import identify_closed_loop  # noqa: E402

TINY = ["--plant", "0", "--trials", "2", "--tune-seeds", "1", "--tune-seconds", "0.5", "--held-out", "1"]


def test_a_run_with_a_work_folder_resumes_without_recording_again(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    work = tmp_path / "work"
    assert identify_closed_loop.main([*TINY, "--work", str(work)]) == 0
    first = capsys.readouterr().out
    identified = (work / "identified.yaml").stat().st_mtime_ns
    logs = sorted(p.stat().st_mtime_ns for p in (work / "logs").iterdir())
    assert identify_closed_loop.main([*TINY, "--work", str(work)]) == 0
    second = capsys.readouterr().out
    assert (work / "identified.yaml").stat().st_mtime_ns == identified
    assert sorted(p.stat().st_mtime_ns for p in (work / "logs").iterdir()) == logs
    table = [line for line in first.splitlines() if line.startswith("|")]
    assert table and table == [line for line in second.splitlines() if line.startswith("|")]
