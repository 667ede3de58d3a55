"""The release steps as commands: installing tuned gains copies every rung's file or none."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from baselines.gains import TUNED_DIR
from experiments import release


def tuned_results(root: Path, rungs: list[str]) -> Path:
    """A tuning --out folder holding the shipped gains as each rung's result."""
    for rung in rungs:
        (root / rung / "single").mkdir(parents=True)
        shutil.copyfile(TUNED_DIR / f"{rung}.yaml", root / rung / "single" / "gains.yaml")
    return root


def test_install_gains_copies_each_rungs_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(release, "TUNED_DIR", tmp_path / "tuned")
    tuned = tuned_results(tmp_path / "results", ["pid", "antsmc_ndo"])
    installed = release.install_gains(tuned, ["pid", "antsmc_ndo"])
    assert [p.name for p in installed] == ["pid.yaml", "antsmc_ndo.yaml"]
    for rung in ("pid", "antsmc_ndo"):
        assert (tmp_path / "tuned" / f"{rung}.yaml").read_bytes() == (TUNED_DIR / f"{rung}.yaml").read_bytes()


def test_a_malformed_gains_file_installs_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(release, "TUNED_DIR", tmp_path / "tuned")
    tuned = tuned_results(tmp_path / "results", ["pid", "antsmc_ndo"])
    (tuned / "antsmc_ndo" / "single" / "gains.yaml").write_text("sliding: {phi: [-1.0, 2.0]}\n")
    with pytest.raises(ValueError):
        release.install_gains(tuned, ["pid", "antsmc_ndo"])
    assert not (tmp_path / "tuned").exists()
    with pytest.raises(ValueError, match="no tuned gains for ctc"):
        release.install_gains(tuned, ["ctc"])
