"""The closed-loop identification experiment resumes from its work folder: the logs and the
identified scenario are made once per plant, and a second run gives the same table."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("scipy")
pytest.importorskip("optuna")

from experiments import identify_closed_loop  # noqa: E402

TINY = ["--trials", "2", "--tune-seeds", "1", "--tune-seconds", "0.5", "--held-out", "2"]


def test_a_run_with_a_work_folder_resumes_without_recording_again(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(identify_closed_loop, "data_file", lambda page: tmp_path / "closed.json")
    work = tmp_path / "work"
    out = tmp_path / "docs" / "closed.md"
    assert identify_closed_loop.main(["--plant", "0", "1", *TINY, "--work", str(work), "--out", str(out)]) == 0
    first = capsys.readouterr().out
    plant1 = work / "plant1"
    identified = (plant1 / "identified.yaml").stat().st_mtime_ns
    logs = sorted(p.stat().st_mtime_ns for p in (plant1 / "logs").iterdir())
    assert identify_closed_loop.main(["--plant", "1", *TINY, "--work", str(work)]) == 0
    second = capsys.readouterr().out
    assert (plant1 / "identified.yaml").stat().st_mtime_ns == identified
    assert sorted(p.stat().st_mtime_ns for p in (plant1 / "logs").iterdir()) == logs
    rows = [line for line in first.splitlines() if line.startswith("| 1 |")]
    assert rows and rows == [line for line in second.splitlines() if line.startswith("| 1 |")]
    assert (out.parent / "figures" / "identify_closed_loop.png").stat().st_size > 0
    assert "figures/identify_closed_loop.png" in out.read_text()
    kept = json.loads((tmp_path / "closed.json").read_text())
    assert [p["plant"] for p in kept] == [0, 1] and all(len(p["results"]["identified"]["nrmse"]) == 2 for p in kept)


def test_the_ratio_interval_is_paired_and_holds_the_ratio() -> None:
    rng = np.random.default_rng(5)
    base = rng.uniform(0.3, 3.0, size=20)  # episodes differ far more than the two controllers do
    tuned = base * 1.02
    paired = identify_closed_loop.ratio_interval(list(tuned), list(base), seed=0)
    assert paired["ratio"] == pytest.approx(1.02)
    assert paired["ratio_low"] == pytest.approx(1.02) and paired["ratio_high"] == pytest.approx(1.02)
    noisy = identify_closed_loop.ratio_interval(list(base * rng.uniform(0.9, 1.1, 20)), list(base), seed=0)
    assert noisy["ratio_low"] < noisy["ratio"] < noisy["ratio_high"]


def test_plants_must_be_distinct(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        identify_closed_loop.main(["--plant", "0", "0", *TINY])
    assert "--plant takes distinct indices" in capsys.readouterr().err


def test_the_identification_records_with_fixed_gains_of_its_own() -> None:
    """The recording gains are a file of the experiments, complete for antsmc_ndo, so that a retuning
    of the shipped gains leaves the identification's logs as they are."""
    from baselines.gains import ControllerGains, load_gains
    from experiments.protocol import IDENTIFICATION_GAINS

    fixed = load_gains(IDENTIFICATION_GAINS).to_dict()
    written = yaml.safe_load(IDENTIFICATION_GAINS.read_text())
    assert {"observer", "ndo", "sliding", "adaptive"} <= set(written)
    assert fixed != ControllerGains().to_dict()
