"""The harness under faults: failures scored honestly, damaged parts redone, crashes mid-write,
killed parents, Ctrl-C, policies that emit NaN, file permissions."""

from __future__ import annotations

import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from baselines import make_controller
from evaluation import results as results_module
from evaluation.episodes import episode_rows
from evaluation.results import read_results, write_atomic
from evaluation.rollout import POLICY_NON_FINITE
from evaluation.runner import evaluate
from evaluation.suites import suite_scenarios

SHORT = 0.5


def test_no_failed_episode_scores_better_than_a_completed_one_on_its_seed(tmp_path: Path) -> None:
    # on `hard`, seed 9 takes PID and SMC out of the envelope after about 8 s while ctc and
    # antsmc_ndo complete (the benchmark's episodes, with the 600-trial gains)
    path = evaluate(suite_scenarios(scenario="hard"), ["pid", "ctc", "smc", "antsmc_ndo"], [4, 9], tmp_path,
                    progress=False, workers=1)
    rows = read_results(path)
    mixed = 0
    for seed in (4, 9):
        on_seed = [r for r in rows if r["seed"] == seed]
        failed = [r for r in on_seed if r["failed"]]
        completed = [r for r in on_seed if not r["failed"]]
        mixed += bool(failed and completed)
        for bad in failed:
            assert bad["termination_reason"] and 0 < bad["failure_time"] < 10.0
            for good in completed:
                assert bad["rmse_x"] >= good["rmse_x"] and bad["rmse_theta"] >= good["rmse_theta"], (bad, good)
                assert bad["iae_x"] >= good["iae_x"] and bad["nrmse"] > good["nrmse"]
    assert mixed, "the scenario no longer mixes failed and completed episodes on a seed"


def _run(tmp_path: Path) -> Path:
    return evaluate(suite_scenarios(scenario="nominal"), ["pid", "smc"], [0, 1], tmp_path, episode_time=SHORT,
                    progress=False, workers=1)


@pytest.mark.parametrize("damage", ["truncated", "empty"])
def test_a_damaged_part_is_redone_not_taken_as_finished(tmp_path: Path, damage: str, capsys) -> None:  # type: ignore[no-untyped-def]
    complete = read_results(_run(tmp_path))
    part = sorted((tmp_path / "parts").glob("*__smc.jsonl"))[0]
    text = part.read_text()
    part.write_text(text[: len(text) // 2] if damage == "truncated" else "")
    again = read_results(_run(tmp_path))
    assert [r["seed"] for r in again] == [r["seed"] for r in complete]
    assert [r["rmse_x"] for r in again] == [r["rmse_x"] for r in complete]
    assert f"redoing a damaged job: {part}" in capsys.readouterr().err


def test_a_crash_mid_write_leaves_no_part_behind(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    target = tmp_path / "file.jsonl"

    def crash(path: Path) -> None:
        path.write_text('{"seed": 0, "rmse')
        raise OSError("disk full")

    with pytest.raises(OSError):
        write_atomic(target, crash)
    assert not target.exists() and list(tmp_path.iterdir()) == []
    # through the runner: the job whose rows were being written counts as not done
    real = results_module.write_text_atomic

    def crash_on_rows(path: Path, text: str) -> None:
        if path.suffix == ".jsonl" and "parts" in path.parts:
            write_atomic(path, crash)
        real(path, text)

    monkeypatch.setattr(results_module, "write_text_atomic", crash_on_rows)
    with pytest.raises(OSError):
        _run(tmp_path)
    monkeypatch.undo()
    assert not list((tmp_path / "parts").glob("*.jsonl"))
    assert len(read_results(_run(tmp_path))) == 4


def test_results_files_follow_the_umask(tmp_path: Path) -> None:
    from evaluation.report import write_outputs

    write_outputs(_run(tmp_path).parent)
    mask = os.umask(0)
    os.umask(mask)
    for name in ("results.jsonl", "summary.csv", "report.md", "manifest.json"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o666 & ~mask, name
    for part in (tmp_path / "parts").iterdir():
        assert stat.S_IMODE(part.stat().st_mode) == 0o666 & ~mask, part


def test_the_ray_backend_without_ray_fails_before_writing(tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setitem(sys.modules, "ray", None)
    with pytest.raises(ValueError, match="the ray backend needs ray"):
        evaluate(suite_scenarios(scenario="nominal"), ["pid"], [0], tmp_path / "out", backend="ray", progress=False)
    assert not (tmp_path / "out").exists()


class _Policy:
    """CTC, but env 1 emits NaN from tick 50 on, and the first call is slow (a compilation)."""

    def __init__(self) -> None:
        self.calls = 0
        self.ctc = make_controller("ctc", "nominal", num_envs=2)

    def predict(self, obs, state=None, episode_start=None, deterministic=True):  # type: ignore[no-untyped-def]
        self.calls += 1
        if self.calls == 1:
            time.sleep(0.3)
        action, _ = self.ctc.predict(obs, episode_start=episode_start)
        if self.calls > 51:  # the warm-up call, then ticks 0..49 finite
            action[1] = np.nan
        return action, None


def test_a_policy_that_emits_nan_fails_its_episode_and_compilation_is_not_timed() -> None:
    rows, traces = episode_rows(_Policy(), "nominal", [0, 1], episode_time=SHORT)
    assert not rows[0]["failed"] and rows[0]["duration"] == pytest.approx(SHORT)
    assert rows[1]["failed"] and rows[1]["termination_reason"] == POLICY_NON_FINITE
    assert rows[1]["failure_time"] == pytest.approx(0.05) and rows[1]["rmse_x"] == 0.25
    assert np.isnan(traces.q[50:, 1]).all() and np.isfinite(traces.q[:50, 1]).all()
    assert rows[0]["compute_us_per_tick"] < 1000 and rows[0]["compute_us_p90"] < 1000


def _cli(out: Path, *extra: str) -> subprocess.Popen:
    argv = [sys.executable, "-m", "evaluation.cli", "evaluate", "--scenario", "nominal", "--controllers",
            "pid,ctc,smc,ntsmc,ntsmc_ndo,antsmc_ndo", "--seeds", "2", "--workers", "2", "--no-progress",
            "--out", str(out), *extra]
    # a terminal's default SIGINT: a CI job run in the background may hand its children SIGINT ignored
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": os.getcwd()},
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _children(pid: int) -> set[int]:
    found = set()
    for task in Path(f"/proc/{pid}/task").glob("*"):
        children = (task / "children").read_text().split()
        found |= {int(c) for c in children}
    return found


def _workers(pid: int) -> set[int]:
    return {c for c in _children(pid) if b"spawn_main" in Path(f"/proc/{c}/cmdline").read_bytes()}


def _cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _alive(pid: int) -> bool:
    try:
        return "zombie" not in Path(f"/proc/{pid}/status").read_text()
    except FileNotFoundError:
        return False


def _wait(condition, seconds: float) -> bool:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.1)
    return False


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="reads child processes from /proc")
def test_workers_exit_when_their_parent_is_killed(tmp_path: Path) -> None:
    proc = _cli(tmp_path / "run", "--episode-time", "200")  # jobs far longer than the wait below
    assert _wait(lambda: len(_workers(proc.pid)) == 2, 60), "no workers started"
    workers = _workers(proc.pid)
    # killed while they run jobs (not while they start up, when a dead parent stops them anyway)
    assert _wait(lambda: all(_cpu_seconds(w) > 3.0 for w in workers), 120)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()  # not communicate(): a surviving worker would hold the pipes open
    try:
        assert _wait(lambda: not any(_alive(w) for w in workers), 8), "worker processes outlived their parent"
    finally:
        for w in workers:
            if _alive(w):
                os.kill(w, signal.SIGKILL)
        proc.communicate()


def test_ctrl_c_ends_in_one_line_and_keeps_the_finished_jobs(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = _cli(out, "--episode-time", "10")  # seconds of work left after the first job
    # a finished job's rows, not the temporary a job writes them to first (hidden, same suffix)
    assert _wait(lambda: any(not p.name.startswith(".") for p in (out / "parts").glob("*.jsonl"))
                 if (out / "parts").exists() else False, 120)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.strip().splitlines() == [
        "pipe-robot evaluate: interrupted; finished work is kept: run the same command again to resume"]
    kept = sorted(p.name for p in (out / "parts").glob("*.jsonl"))
    assert 1 <= len(kept) < 6
    assert not (out / "results.jsonl").exists()


def test_traces_skip_a_temporary_left_by_a_killed_run(tmp_path: Path) -> None:
    from evaluation.results import traces_of

    (tmp_path / "parts").mkdir()
    (tmp_path / "parts" / ".nominal_nominal__pid.npz.x1y2.npz").write_bytes(b"half-written")
    assert traces_of(tmp_path, "nominal") == {}
