"""Training a user can trust to resume: what a resume loads is said, a folder it cannot continue is
refused before anything is written, evaluations never go back in steps, one replay buffer is
kept, and Ctrl-C or SIGTERM leaves a checkpoint to resume from."""

from __future__ import annotations

import csv
import dataclasses
import signal
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from stable_baselines3.common.callbacks import BaseCallback

from agents.train import TrainConfig, TrainingInterrupted, train
from evaluation.cli import main
from pipe_robot_env.config import to_dict

# off-policy with its buffer, on one env, learning from the first steps; 0.5 s episodes
TINY = {"learning_starts": 20, "batch_size": 16, "buffer_size": 1000, "train_freq": 4, "gradient_steps": 1,
        "n_envs": 1, "policy_kwargs": {"net_arch": [8]}}


@pytest.fixture
def short_scenario(tmp_path: Path) -> str:
    path = tmp_path / "short.yaml"
    path.write_text("base: randomized\nepisode_time: 0.5\n")
    return str(path)


def _config(out: Path, scenario: str, **changes: object) -> TrainConfig:
    fields = {"algo": "sac", "out": str(out), "scenario": scenario, "total_timesteps": 400, "eval_freq": 50,
              "eval_episodes": 1, "checkpoint_freq": 100, "progress_bar": False, "hyperparams": TINY, **changes}
    return TrainConfig(**fields)  # type: ignore[arg-type]


class RaiseAt(BaseCallback):
    """Raise ``error`` once the env step reaches ``step`` (a crash, or Ctrl-C)."""

    def __init__(self, step: int, error: BaseException):
        super().__init__()
        self.step, self.error = step, error

    def _on_step(self) -> bool:
        if self.num_timesteps >= self.step:
            raise self.error
        return True


class BufferAtStart(BaseCallback):
    """The replay buffer's size when training starts."""

    size = -1

    def _on_training_start(self) -> None:
        self.size = self.model.replay_buffer.size()  # type: ignore[attr-defined]

    def _on_step(self) -> bool:
        return True


def _evaluated_steps(out: Path) -> list[int]:
    with (out / "evaluations.csv").open() as f:
        return [int(row["timesteps"]) for row in csv.DictReader(f)]


def _files(folder: Path, pattern: str) -> list[str]:
    return sorted(p.name for p in folder.glob(pattern))


def test_a_resume_after_a_crash_goes_on_from_the_checkpoint_with_its_buffer(tmp_path: Path,
                                                                            short_scenario: str) -> None:
    out = tmp_path / "run"
    with pytest.raises(RuntimeError, match="crash"):  # killed past its last checkpoint (step 200)
        train(_config(out, short_scenario), callbacks=[RaiseAt(250, RuntimeError("crash"))])
    assert _evaluated_steps(out) == [50, 100, 150, 200, 250]
    assert _files(out / "checkpoints", "model_*_steps.zip") == ["model_100_steps.zip", "model_200_steps.zip"]
    assert _files(out / "checkpoints", "*.pkl") == ["model_replay_buffer_200_steps.pkl"]  # the newest only

    said: list[str] = []
    probe = BufferAtStart()
    train(_config(out, short_scenario, resume=True), callbacks=[probe], log=said.append)
    assert said[0] == f"resuming from {out / 'checkpoints' / 'model_200_steps.zip'} at step 200"
    assert any("dropped 1 evaluation(s) after step 200" in line for line in said), said
    # the checkpoint's replay buffer, not an empty one (SB3 stores a step's transition after its callbacks)
    assert probe.size == 200 - 1
    assert _evaluated_steps(out) == [50, 100, 150, 200, 250, 300, 350, 400]  # 250 is the resumed run's
    with (out / "evaluations.csv").open() as f:
        walls = [float(row["wall_seconds"]) for row in csv.DictReader(f)]
    assert walls == sorted(walls)  # the resumed run's clock goes on from the rows it kept
    assert _files(out / "checkpoints", "*.pkl") == ["model_replay_buffer_400_steps.pkl"]
    assert not list((out / "checkpoints").glob(".*"))  # no temporary file left behind


def test_ctrl_c_saves_a_checkpoint_that_a_resume_loads(tmp_path: Path, short_scenario: str) -> None:
    out = tmp_path / "run"
    with pytest.raises(TrainingInterrupted, match=r"saved a checkpoint at step 150 \(.*model_150_steps.zip\): "
                                                  "add --resume to continue"):
        train(_config(out, short_scenario, eval_freq=0), callbacks=[RaiseAt(150, KeyboardInterrupt())])
    assert _files(out / "checkpoints", "*") == ["model_100_steps.zip", "model_150_steps.zip",
                                                "model_replay_buffer_150_steps.pkl"]
    said: list[str] = []
    train(_config(out, short_scenario, eval_freq=0, total_timesteps=200, resume=True), log=said.append)
    assert said == [f"resuming from {out / 'checkpoints' / 'model_150_steps.zip'} at step 150"]


def test_resuming_a_folder_without_a_checkpoint_is_refused_in_one_line(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "run"
    out.mkdir()
    (out / "evaluations.csv").write_text("timesteps,mean_return,std_return,mean_length,wall_seconds\n10,1,0,5,1\n")
    # a tiny budget: were the refusal missing, the test would fail fast, not train for long
    assert main(["train", "--out", str(out), "--resume", "--no-progress", "--timesteps", "8", "--eval-freq", "0",
                 "--checkpoint-freq", "0"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nothing to resume" in err and "holds no checkpoint" in err, err
    assert sorted(p.name for p in out.iterdir()) == ["evaluations.csv"]  # nothing written, nothing truncated
    assert _evaluated_steps(out) == [10]


@pytest.mark.parametrize("resume", [False, True])
@pytest.mark.parametrize("change", [{"algo": "td3"}, {"env": "pure"}])
def test_another_algo_or_env_than_the_folders_is_refused_before_anything_is_written(
        tmp_path: Path, change: dict[str, str], resume: bool) -> None:
    out = tmp_path / "run"
    (out / "checkpoints").mkdir(parents=True)
    (out / "checkpoints" / "model_64_steps.zip").write_bytes(b"a checkpoint")
    record = yaml.safe_dump({"config": to_dict(TrainConfig(algo="sac", env="residual", out=str(out)))})
    (out / "config.yaml").write_text(record)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    with pytest.raises(ValueError, match=f"{out} holds a sac run on the residual env .*: choose another --out"):
        train(TrainConfig(out=str(out), resume=resume, progress_bar=False, **change))  # type: ignore[arg-type]
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def test_a_fresh_run_over_an_earlier_runs_checkpoints_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "run"
    (out / "checkpoints").mkdir(parents=True)
    (out / "checkpoints" / "model_64_steps.zip").write_bytes(b"a checkpoint")
    with pytest.raises(ValueError, match="holds checkpoints of an earlier run .*model_64_steps.zip.*add --resume"):
        train(TrainConfig(out=str(out), progress_bar=False))
    assert sorted(p.name for p in out.rglob("*")) == ["checkpoints", "model_64_steps.zip"]


@pytest.mark.parametrize("stop", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_a_stopped_pipe_robot_train_saves_a_checkpoint_and_exits_130_with_one_line(tmp_path: Path, short_scenario: str,
                                                                                   stop: signal.Signals,
                                                                                   start_train) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "run"
    proc = start_train(tmp_path, ["--out", str(out), "--scenario", short_scenario, "--timesteps", "1000000",
                                  "--eval-freq", "0", "--checkpoint-freq", "100", "--no-progress"], TINY)
    try:
        deadline = time.monotonic() + 240
        while not (out / "checkpoints" / "model_100_steps.zip").exists():  # training is under way
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()[1][-2000:]
            time.sleep(0.2)
        proc.send_signal(stop)
        _, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 130, err[-2000:]
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("pipe-robot train: interrupted; saved a checkpoint at step "), err
    step = int(lines[0].split("at step ")[1].split()[0])
    assert step >= 100 and (out / "checkpoints" / f"model_{step}_steps.zip").is_file()
    assert _files(out / "checkpoints", "*.pkl") == [f"model_replay_buffer_{step}_steps.pkl"]


def test_a_normalized_run_checkpoints_its_statistics_and_ships_them(tmp_path: Path, short_scenario: str) -> None:
    out = tmp_path / "run"
    config = _config(out, short_scenario, algo="ppo", env="pure", normalize=True, total_timesteps=64,
                     checkpoint_freq=16, eval_freq=32, hyperparams={"n_envs": 1, "n_steps": 16, "batch_size": 16})
    train(config)
    stats = sorted(p.name for p in (out / "checkpoints").glob("model_vecnormalize_*_steps.pkl"))
    assert stats == [f"model_vecnormalize_{n}_steps.pkl" for n in (16, 32, 48, 64)]  # one per checkpoint
    normalization = yaml.safe_load((out / "policy.yaml").read_text())["observation"]["normalization"]
    assert normalization["kind"] == "mean_std"
    said: list[str] = []
    train(dataclasses.replace(config, total_timesteps=96, resume=True), log=said.append)
    assert not any("start afresh" in line for line in said)


@pytest.mark.parametrize(("algo", "env", "normalize"), [("sac", "residual", False), ("ppo", "pure", True)])
def test_a_checkpoint_exports_the_policy_it_holds(tmp_path: Path, short_scenario: str, algo: str, env: str,
                                                  normalize: bool) -> None:
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.algos import ALGOS
    from agents.checkpoints import normalizer_path
    from agents.train import export_checkpoint, make_vec_env
    from agents.weights import load_policy

    hyperparams = TINY if algo == "sac" else {"n_envs": 1, "n_steps": 16, "batch_size": 16}
    config = _config(tmp_path / "run", short_scenario, algo=algo, env=env, normalize=normalize, total_timesteps=64,
                     checkpoint_freq=32, eval_freq=0, hyperparams=hyperparams)
    train(config)
    checkpoint = tmp_path / "run" / "checkpoints" / "model_32_steps.zip"
    policy = load_policy(export_checkpoint(checkpoint, tmp_path / "export"))
    model = ALGOS[algo, env != "pure"].load(checkpoint, device="cpu")
    obs = np.random.default_rng(0).normal(0.0, 1.0, (50, policy.observation_dim)).astype(np.float32)
    seen = obs
    if normalize:
        stats = VecNormalize.load(str(normalizer_path(checkpoint)), make_vec_env(config, 1))
        seen = stats.normalize_obs(obs)
    np.testing.assert_allclose(policy.act(obs), model.predict(seen, deterministic=True)[0], rtol=0, atol=2e-5)
    assert policy.description["training"]["total_timesteps"] == 32
