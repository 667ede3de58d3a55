"""The release steps as commands: installing tuned gains copies every rung's file or none, and an
agent is installed in the current policy format."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml

from agents.policy_format import FORMAT, FORMAT_NAME, read_description
from agents.weights import DESCRIPTION_FILE, WEIGHTS_FILE, load_policy
from baselines.gains import TUNED_DIR
from experiments import release

ROOT = Path(__file__).resolve().parents[1]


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


def test_an_agent_kept_in_an_older_format_is_installed_in_the_current_one(tmp_path: Path,
                                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    run = tmp_path / "runs" / "seed_0"
    shutil.copytree(ROOT / "experiments" / "runs" / "pure_ppo" / "seed_0", run)
    described = read_description(run / DESCRIPTION_FILE)
    old = {key: value for key, value in described.items() if value is not None}  # as a /1 writer left it
    (run / DESCRIPTION_FILE).write_text(yaml.safe_dump({**old, "format": f"{FORMAT_NAME}/1"}, sort_keys=False))
    monkeypatch.setattr(release, "PRETRAINED_DIR", tmp_path / "pretrained")
    monkeypatch.setattr(release, "evaluate_family", lambda folders, seeds: [])
    monkeypatch.setattr(release, "median_run", lambda scores: 0)
    (tmp_path / "pretrained").mkdir()
    assert release.install_agent("pure_ppo", [run], [0]) == run
    installed = tmp_path / "pretrained" / "pure_ppo"
    written = yaml.safe_load((installed / DESCRIPTION_FILE).read_text())
    assert written["format"] == FORMAT and written == described
    assert (installed / WEIGHTS_FILE).read_bytes() == (run / WEIGHTS_FILE).read_bytes()
    assert load_policy(installed).description == described


def test_formats_rewrites_old_descriptions_once_and_a_bad_one_rewrites_none(tmp_path: Path) -> None:
    runs = tmp_path / "runs"
    for seed in (0, 1):
        shutil.copytree(ROOT / "experiments" / "runs" / "pure_ppo" / f"seed_{seed}", runs / f"seed_{seed}")
    old = runs / "seed_0" / DESCRIPTION_FILE
    described = read_description(old)
    as_version_1 = yaml.safe_dump({**{k: v for k, v in described.items() if v is not None},
                                   "format": f"{FORMAT_NAME}/1"}, sort_keys=False)
    old.write_text(as_version_1)
    (runs / "seed_1" / DESCRIPTION_FILE).write_text("format: pipe-robot-policy/1\nenv: nowhere\n")
    with pytest.raises(ValueError, match="seed_1"):
        release.rewrite_formats(runs)
    assert old.read_text() == as_version_1
    shutil.rmtree(runs / "seed_1")
    assert release.rewrite_formats(runs) == (1, [old])
    assert yaml.safe_load(old.read_text()) == described and described["format"] == FORMAT
    assert release.rewrite_formats(runs) == (1, [])
