"""Every command refuses bad input in one line naming the file (and line) or the flag, exits 2 and
leaves its output as it was; a diverging episode still scores finite."""

from __future__ import annotations

import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from agents.registry import PRETRAINED_DIR
from evaluation.cli import main
from evaluation.metrics import episode_metrics
from evaluation.rollout import Traces

SWEEP = Path(__file__).parents[1] / "experiments" / "runs" / "residual_ppo_phi1.1"
QUICK = ["--seeds", "1", "--episode-time", "0.2", "--no-progress", "--workers", "1"]


def _refused(capsys, argv: list[str], *fragments: str) -> str:  # type: ignore[no-untyped-def]
    """Run the CLI; it must exit 2 with one line holding every fragment."""
    capsys.readouterr()
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith(f"pipe-robot {argv[0]}: error: "), err[0]
    for fragment in fragments:
        assert fragment in err[0], err[0]
    return err[0]


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


# --- files that are valid JSON or YAML but not what they should be ---------------------------

def _results(tmp_path: Path) -> Path:
    out = tmp_path / "results"
    assert main(["evaluate", "--scenario", "nominal", "--controllers", "pid", "--out", str(out), *QUICK]) == 0
    return out


@pytest.mark.parametrize("damage, fragment", [
    (lambda row: {k: v for k, v in row.items() if k != "scenario"}, ":1: no 'scenario' field"),
    (lambda row: row | {"failed": "no"}, ":1: 'failed' must be bool, got str"),
    (lambda row: row | {"rmse_x": [1]}, ":1: 'rmse_x' must be int or float, got list"),
    (lambda row: [row], ":1: not a JSON object"),
])
def test_plot_refuses_a_results_row_without_its_fields_naming_file_and_line(tmp_path: Path, capsys, damage,  # type: ignore[no-untyped-def]
                                                                            fragment: str) -> None:
    out = _results(tmp_path)
    results = out / "results.jsonl"
    row = json.loads(results.read_text())
    results.write_text(json.dumps(damage(row)) + "\n")
    before = _snapshot(out)
    _refused(capsys, ["plot", str(out)], f"{results}{fragment}")
    assert _snapshot(out) == before


def _search(tmp_path: Path) -> tuple[list[str], Path]:
    out = tmp_path / "search"
    argv = ["falsify", "pid", "--budget", "8", "--popsize", "4", "--episode-time", "0.3", "--out", str(out)]
    assert main(argv) == 0
    return argv, out


@pytest.mark.parametrize("damage, fragment", [
    (lambda line: "garbage\n", ":2: not a complete JSON row"),
    (lambda line: json.dumps({k: v for k, v in json.loads(line).items() if k != "rows"}) + "\n", ":2: no 'rows' field"),
    (lambda line: json.dumps(json.loads(line) | {"u": [[0.5]]}) + "\n", ":2: 1 u for 4 rows"),
    (lambda line: json.dumps(json.loads(line) | {"rows": [{"nrmse": 1.0}] * 4}) + "\n", ":2: rows[0]: no 'cost' field"),
])
def test_falsify_refuses_a_damaged_record_naming_file_and_line(tmp_path: Path, capsys, damage,  # type: ignore[no-untyped-def]
                                                                fragment: str) -> None:
    argv, out = _search(tmp_path)
    record = out / "search.jsonl"
    lines = record.read_text().splitlines(keepends=True)
    record.write_text(lines[0] + damage(lines[1]))
    before = _snapshot(out)
    _refused(capsys, argv, f"{record}{fragment}")
    assert _snapshot(out) == before


@pytest.mark.parametrize("text, fragment", [
    ("pid: !!python/object/apply:os.system [echo hi]\n", "not valid YAML: could not determine a constructor"),
    ("pid: {kp: [1\n", "not valid YAML: expected ',' or ']'"),
    ("- 1\n- 2\n", "a gains file must be a mapping"),
    ("pid: " + "[" * 100 + "]" * 100 + "\n", "nested too deeply"),
    ("pid: {kp: [1, 2]}\nextra: 1\n", "unknown field(s) ['extra']"),
])
@pytest.mark.parametrize("command", ["evaluate", "falsify"])
def test_a_malformed_or_tagged_gains_file_is_one_line_and_nothing_is_written(tmp_path: Path, capsys, text: str,  # type: ignore[no-untyped-def]
                                                                             fragment: str, command: str) -> None:
    gains = tmp_path / "gains.yaml"
    gains.write_text(text)
    out = tmp_path / "out"
    argv = (["evaluate", "--scenario", "nominal", "--controllers", "pid", *QUICK] if command == "evaluate"
            else ["falsify", "pid", "--budget", "8", "--popsize", "4"])
    _refused(capsys, [*argv, "--gains", f"pid={gains}", "--out", str(out)], f"{gains}: ", fragment)
    assert not out.exists()


# --- output paths ---------------------------------------------------------------------------

@pytest.mark.parametrize("where", ["a folder", "under a file"])
def test_render_refuses_an_unwritable_output_before_the_rollout(tmp_path: Path, capsys, monkeypatch,  # type: ignore[no-untyped-def]
                                                                where: str) -> None:
    import evaluation.render as render

    def no_rollout(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise AssertionError("the rollout ran before the output path was checked")

    monkeypatch.setattr(render, "make_controller", no_rollout)
    if where == "a folder":
        out = tmp_path / "roll.gif"
        out.mkdir()
    else:
        (tmp_path / "file").write_text("x")
        out = tmp_path / "file" / "roll.gif"
    _refused(capsys, ["render", "--seconds", "0.2", "--out", str(out)], f"--out {out}: ")


def test_render_writes_whole_files_only(tmp_path: Path, monkeypatch) -> None:
    import PIL.Image

    def crash(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        Path(args[0]).write_bytes(b"GIF89a")
        raise OSError("disk full")

    monkeypatch.setattr(PIL.Image.Image, "save", crash)
    out = tmp_path / "roll.gif"
    assert main(["render", "--seconds", "0.1", "--fps", "10", "--out", str(out)]) == 2
    assert list(tmp_path.iterdir()) == []


def test_ensemble_refuses_an_output_that_cannot_be_a_folder_and_names_a_missing_member(tmp_path: Path,  # type: ignore[no-untyped-def]
                                                                                       capsys) -> None:
    runs = [str(SWEEP / f"seed_{k}") for k in range(2)]
    (tmp_path / "file").write_text("x")
    _refused(capsys, ["ensemble", *runs, "--out", str(tmp_path / "file")], "a file is in the way")
    _refused(capsys, ["ensemble", *runs, "--out", str(tmp_path / "file" / "e")], "is a file, so the folder")
    missing = tmp_path / "no_such_run"
    message = _refused(capsys, ["ensemble", runs[0], str(missing), "--out", str(tmp_path / "e")],
                       f"{missing}: no such folder")
    assert "./policy.yaml" not in message
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


def test_a_weights_header_nested_deeply_is_refused_before_it_is_parsed(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    import hashlib

    folder = tmp_path / "agent"
    shutil.copytree(PRETRAINED_DIR / "residual_sac", folder)
    header = b"[" * 200_000 + b"]" * 200_000
    weights = folder / "policy.safetensors"
    weights.write_bytes(struct.pack("<Q", len(header)) + header)
    description = yaml.safe_load((folder / "policy.yaml").read_text())
    description["weights"]["sha256"] = hashlib.sha256(weights.read_bytes()).hexdigest()
    (folder / "policy.yaml").write_text(yaml.safe_dump(description))
    out = tmp_path / "out"
    _refused(capsys, ["evaluate", "--scenario", "nominal", "--controllers", str(folder), "--out", str(out), *QUICK],
             f"{weights}: not a valid float32 safetensors file (the header nests deeper than 8 levels)")
    assert not out.exists()


def test_evaluate_refuses_a_run_folder_without_weights_and_leaves_no_manifest(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    run = tmp_path / "run"
    run.mkdir()
    shutil.copy(PRETRAINED_DIR / "residual_sac" / "policy.yaml", run)
    out = tmp_path / "out"
    _refused(capsys, ["evaluate", "--scenario", "nominal", "--controllers", str(run), "--out", str(out), *QUICK],
             "weights file 'policy.safetensors' is missing")
    assert not out.exists()
    # and the next, correct, command into that folder runs
    assert main(["evaluate", "--scenario", "nominal", "--controllers", "pid", "--out", str(out), *QUICK]) == 0


# --- flags -----------------------------------------------------------------------------------

def test_a_reversed_holdout_range_is_named_and_called_reversed(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    message = _refused(capsys, ["tune", "pid", "--holdout-seeds", "31019-31000", "--out", str(tmp_path / "t")],
                       "--holdout-seeds: the range '31019-31000' is reversed", "31000-31019")
    assert "--seeds" not in message.replace("--holdout-seeds", "")
    _refused(capsys, ["tune", "pid", "--seeds", "9-3", "--out", str(tmp_path / "t")], "--seeds: the range '9-3'")
    assert not (tmp_path / "t").exists()


# --- training --------------------------------------------------------------------------------

TINY = ["--hyperparams", "learning_starts=20", "batch_size=16", "buffer_size=1000", "train_freq=4",
        "n_envs=1", "policy_kwargs={'net_arch': [8]}"]


@pytest.fixture
def short_scenario(tmp_path: Path) -> str:
    path = tmp_path / "short.yaml"
    path.write_text("base: randomized\nepisode_time: 0.5\n")
    return str(path)


def _train(out: Path, scenario: str, *extra: str) -> list[str]:
    return ["train", "--out", str(out), "--scenario", scenario, "--timesteps", "120", "--eval-freq", "0",
            "--checkpoint-freq", "100", "--no-progress", *TINY, *extra]


@pytest.mark.parametrize("item, fragment", [
    ("no_such_key=1", "'no_such_key' is not a hyperparameter of sac"),
    ("learning_rate=abc", "sac refuses its hyperparameters (AssertionError: The learning rate schedule"),
])
def test_train_refuses_a_bad_hyperparameter_before_writing_the_run_folder(tmp_path: Path, capsys,  # type: ignore[no-untyped-def]
                                                                          short_scenario: str, item: str,
                                                                          fragment: str) -> None:
    out = tmp_path / "run"
    _refused(capsys, [*_train(out, short_scenario), item], "--hyperparams: ", fragment)
    assert not out.exists()


def test_a_resume_whose_config_was_edited_is_refused_and_the_config_kept(tmp_path: Path, capsys,  # type: ignore[no-untyped-def]
                                                                         short_scenario: str) -> None:
    out = tmp_path / "run"
    assert main(_train(out, short_scenario)) == 0
    config = out / "config.yaml"
    record = yaml.safe_load(config.read_text())
    record["config"]["algo"] = "td3"  # edited by hand: the checkpoints are still SAC's
    config.write_text(yaml.safe_dump(record))
    before = _snapshot(out)
    _refused(capsys, [*_train(out, short_scenario, "--algo", "td3", "--resume"), "--timesteps", "200"],
             "a sac checkpoint, which cannot be resumed as a td3 run")
    _refused(capsys, [*_train(out, short_scenario, "--resume"), "--timesteps", "200"], "holds a td3 run")
    assert _snapshot(out) == before  # the edited config.yaml is kept as it was
    config.write_text("config:\n  algo: [sac\n  env: residual\n")
    before = _snapshot(out)
    _refused(capsys, [*_train(out, short_scenario, "--resume"), "--timesteps", "200"],
             f"{config}: not the config of a run", "not valid YAML")
    assert _snapshot(out) == before


# --- signals ---------------------------------------------------------------------------------

def test_sigterm_ends_a_command_with_130_and_keeps_finished_work(tmp_path: Path) -> None:
    out = tmp_path / "run"
    argv = [sys.executable, "-m", "evaluation.cli", "evaluate", "--scenario", "nominal", "--controllers",
            "pid,ctc,smc,ntsmc", "--seeds", "2", "--workers", "1", "--episode-time", "5", "--no-progress",
            "--out", str(out)]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": os.getcwd()})
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not list((out / "parts").glob("*.jsonl")) if (out / "parts").exists() \
            else time.monotonic() < deadline:
        time.sleep(0.1)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.strip().splitlines() == [
        "pipe-robot evaluate: interrupted; finished work is kept: run the same command again to resume"]
    assert 1 <= len(list((out / "parts").glob("*.jsonl"))) < 4


# --- metrics ---------------------------------------------------------------------------------

def test_an_episode_that_ran_away_before_it_failed_scores_finite_and_correct() -> None:
    """Errors of 1e200 on the ticks before the failure: ``x**2`` overflows, their RMS does not."""
    ticks = 400
    q = np.zeros((ticks, 2, 2))
    q[:, 1] = 1e200  # env 1's state ran away ...
    q[300:, 1] = np.nan  # ... and its episode failed at tick 300
    d_hat = np.zeros((ticks, 2, 2))
    d_hat[:, 1] = -1e200
    zeros = np.zeros((ticks, 2, 2))
    traces = Traces(time=np.arange(1, ticks + 1) * 1e-3, q=q, q_ref=zeros, tau=zeros, tau_command=zeros,
                    disturbance=zeros, d_hat=d_hat, k_hat=zeros, failed=np.array([False, True]),
                    termination_reason=["", "diverged"], seeds=[0, 1], tick_seconds=np.full(ticks, 1e-5),
                    tau_max=(250.0, 12.0), dt=1e-3, envelope=(0.25, 0.5), has_disturbance_observer=True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an overflow warning fails the test
        rows = episode_metrics(traces)
    ran_away = rows[1]
    numbers = {k: v for k, v in ran_away.items() if isinstance(v, float)}
    assert all(np.isfinite(v) for v in numbers.values()), numbers
    assert ran_away["rmse_x"] == 0.25 and ran_away["max_err_x"] == 1e200  # scored at the envelope
    assert ran_away["ndo_rmse_x"] == pytest.approx(1e200) and ran_away["d_rms_x"] == 0.0
    assert rows[0]["ndo_rmse_x"] == 0.0 and rows[0]["nrmse"] == 0.0
