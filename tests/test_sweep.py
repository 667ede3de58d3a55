"""pipe-robot train --seeds: one run folder per seed, finished seeds kept, unfinished ones resumed."""

from __future__ import annotations

import os
import re
import signal
import time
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


@pytest.mark.parametrize("stop", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_a_stopped_sweep_has_each_worker_save_its_checkpoint_and_leaves_no_process(tmp_path: Path, short_scenario: str,
                                                                                  stop: signal.Signals,
                                                                                  start_train) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "sweep"
    # its own process group, signalled whole, as a terminal's Ctrl-C or a scheduler's stop is
    proc = start_train(tmp_path, ["--out", str(out), "--scenario", short_scenario, "--seeds", "0-1", "--workers", "2",
                                  "--timesteps", "1000000", "--eval-freq", "0", "--checkpoint-freq", "100"],
                       TINY, start_new_session=True)
    try:
        deadline = time.monotonic() + 240
        while not all((seed_folder(out, k) / "checkpoints" / "model_100_steps.zip").exists() for k in (0, 1)):
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()[1][-2000:]
            time.sleep(0.2)
        os.killpg(proc.pid, stop)
        _, err = proc.communicate(timeout=120)
    finally:
        left = _wait_group_gone(proc.pid, 10)
        if left:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err[-2000:]
    lines = err.strip().splitlines()
    assert lines[-1] == "pipe-robot train: interrupted; finished work is kept: run the same command again to resume"
    saved = sorted(lines[:-1])
    assert len(saved) == 2, err
    for seed, line in enumerate(saved):
        found = re.fullmatch(rf"seed {seed}: saved a checkpoint at step (\d+) \((.*)\): add --resume to continue", line)
        assert found, err
        checkpoint = seed_folder(out, seed) / "checkpoints" / f"model_{found[1]}_steps.zip"
        assert int(found[1]) >= 100 and Path(found[2]) == checkpoint and checkpoint.is_file()
    assert not left, f"processes of the sweep outlived it: {left}"


def _wait_group_gone(group: int, seconds: float) -> list[str]:
    """The command lines of the processes still in ``group`` after up to ``seconds``."""
    deadline = time.monotonic() + seconds
    while True:
        left = []
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rsplit(")", 1)[1].split()
                if int(fields[2]) == group and fields[0] != "Z":
                    left.append((stat.parent / "cmdline").read_bytes().replace(b"\0", b" ").decode())
            except (FileNotFoundError, ProcessLookupError):
                continue
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.2)
