"""pipe-robot train --seeds: one run folder per seed, finished seeds kept, unfinished ones resumed."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from agents.train import TrainConfig
from evaluation.cli import main
from evaluation.sweep import plan, run_sweep, seed_folder

TINY = {"learning_starts": 20, "batch_size": 16, "buffer_size": 1000, "train_freq": 4, "gradient_steps": 1,
        "n_envs": 1, "policy_kwargs": {"net_arch": [8]}}


def _config(out: Path, scenario: str, **changes: object) -> TrainConfig:
    fields = {"out": str(out), "scenario": scenario, "total_timesteps": 60, "eval_freq": 0, "checkpoint_freq": 0,
              "progress_bar": False, "hyperparams": TINY, **changes}
    return TrainConfig(**fields)  # type: ignore[arg-type]


@pytest.fixture
def short_scenario(tmp_path: Path) -> str:
    path = tmp_path / "short.yaml"
    path.write_text("base: randomized\nepisode_time: 0.2\n")
    return str(path)


def test_a_sweep_trains_each_seed_in_its_folder_and_keeps_finished_ones(tmp_path: Path, short_scenario: str) -> None:
    out = tmp_path / "sweep"
    said: list[str] = []
    folders = run_sweep(_config(out, short_scenario), [3, 1], workers=1, log=said.append)
    assert folders == [out / "seed_3", out / "seed_1"]
    for seed, folder in zip((3, 1), folders, strict=True):
        record = yaml.safe_load((folder / "config.yaml").read_text())
        assert record["config"]["seed"] == seed and record["config"]["out"] == str(folder)
        assert (folder / "policy.safetensors").is_file()
    model = (out / "seed_3" / "model.zip").stat().st_mtime_ns
    run_sweep(_config(out, short_scenario), [1, 3], workers=1, log=said.append)
    assert said[-1] == "kept finished runs of seeds 1, 3"
    assert (out / "seed_3" / "model.zip").stat().st_mtime_ns == model  # not trained again


def test_the_plan_resumes_a_seed_with_a_checkpoint_and_starts_a_new_one(tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    (seed_folder(out, 0) / "checkpoints").mkdir(parents=True)
    (seed_folder(out, 0) / "checkpoints" / "model_40_steps.zip").write_bytes(b"")
    seed_folder(out, 1).mkdir()  # started, killed before its first checkpoint
    for name in ("policy.yaml", "policy.safetensors"):
        (seed_folder(out, 2) / name).parent.mkdir(exist_ok=True)
        (seed_folder(out, 2) / name).write_text("")
    todo, done = plan(_config(out, "randomized"), [0, 1, 2])
    assert done == [2]
    assert [(run.seed, run.resume, run.out) for run in todo] == [(0, True, str(out / "seed_0")),
                                                                 (1, False, str(out / "seed_1"))]


def test_a_sweep_says_which_seeds_of_its_folder_it_leaves_out(tmp_path: Path, short_scenario: str) -> None:
    out = tmp_path / "sweep"
    for seed in (5, 7):
        seed_folder(out, seed).mkdir(parents=True)
    (out / "seed_notes").mkdir()  # not a seed
    said: list[str] = []
    run_sweep(_config(out, short_scenario), [0], workers=1, log=said.append)
    assert said[0] == f"note: {out} also holds seeds 5, 7, which this sweep (seeds 0) leaves as they are"
    said.clear()
    run_sweep(_config(out, short_scenario), [0], workers=1, log=said.append)
    assert said[0].startswith("note:") and said[1] == "kept finished runs of seeds 0"


def test_resume_with_seeds_is_refused_in_one_line(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["train", "--out", str(tmp_path / "s"), "--seeds", "0-1", "--resume", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--resume is implied by --seeds" in err and "\n" not in err
    assert not (tmp_path / "s").exists()
