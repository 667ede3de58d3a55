"""Run a suite: one job per (scenario, controller), all seeds of a job in one batch.

Every finished job is written at once, atomically, to ``OUT/parts/``; an interrupted run
resumes by skipping the jobs already there, after checking them: a damaged part (empty,
truncated, the wrong rows) is said and redone. ``OUT/manifest.json`` records the arguments: a
folder holding results of other arguments is refused unless ``overwrite``. Backends: ``local``
(worker processes, which exit when their parent dies and leave Ctrl-C to it) and ``ray`` (an
existing cluster at ``address``, or a local one); a job is deterministic, so both give the same
numbers.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import shutil
import signal
import sys
import threading
import time
from collections.abc import Callable, Generator
from contextlib import closing
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any, TypeVar

import numba
import numpy as np

from baselines import CONTROLLERS as CLASSICAL
from baselines import default_gains, load_gains
from evaluation.episodes import check_controllers, episode_rows
from evaluation.results import part_problem, safe_name, save_part, write_text_atomic
from evaluation.suites import SuiteScenario
from pipe_robot_env.config import check_writable, to_dict
from pipe_robot_env.scenario import Scenario

TRACE_EVERY = 10
"""Ticks between the samples of the traces kept for figures (the first seed of each job)."""
BACKENDS = ("local", "ray")
JobResult = tuple[list[dict[str, Any]], dict[str, np.ndarray]]

T = TypeVar("T")
R = TypeVar("R")


@dataclass(frozen=True)
class Job:
    key: str
    scenario: Scenario
    axis: str | None
    severity: float | None
    controller: str
    seeds: tuple[int, ...]
    gains: dict[str, Any] | None = field(default=None, hash=False)
    """The classical controller's full gains when they are not its shipped defaults."""


def run_job(job: Job) -> JobResult:
    """Episode rows and the first seed's decimated traces of one job (runs in a worker)."""
    rows, traces = episode_rows(job.controller, job.scenario, list(job.seeds), gains=job.gains)
    for row in rows:
        row.update(axis=job.axis, severity=job.severity)
    sample = slice(TRACE_EVERY - 1, None, TRACE_EVERY)
    figure_traces = {name: getattr(traces, name)[sample, 0] for name in
                     ("q", "q_ref", "tau", "disturbance", "d_hat", "k_hat")}
    figure_traces["time"] = traces.time[sample]
    figure_traces["controller"] = np.array(job.controller)  # a run folder's key is made path-safe
    figure_traces["tau_max"] = np.array(traces.tau_max)
    figure_traces["failure_time"] = np.array(rows[0]["failure_time"] if rows[0]["failed"] else np.nan)
    return rows, figure_traces


def resolve_gains(gains: dict[str, str] | None, controllers: list[str]) -> dict[str, dict[str, Any]]:
    """``{rung: gains file}`` -> ``{rung: full gains}``, checked: classical rungs being evaluated."""
    resolved = {}
    for name, path in (gains or {}).items():
        if name not in CLASSICAL:
            raise ValueError(f"--gains {name}=...: gains apply to the classical controllers "
                             f"({', '.join(CLASSICAL)}), not to {name!r}")
        if name not in controllers:
            raise ValueError(f"--gains {name}=...: {name} is not among the controllers evaluated")
        resolved[name] = load_gains(path, default_gains(name)).to_dict()
    return resolved


def make_jobs(entries: list[SuiteScenario], controllers: list[str], seeds: list[int],
              gains: dict[str, dict[str, Any]] | None = None) -> list[Job]:
    gains = gains or {}
    jobs = []
    for i, entry in enumerate(entries):
        safe = safe_name(entry.scenario.name)
        for name in controllers:
            jobs.append(Job(f"{i:03d}_{safe}__{safe_name(name)}", entry.scenario, entry.axis, entry.severity, name,
                            tuple(seeds), gains.get(name)))
    return jobs


def manifest(jobs: list[Job], seeds: list[int], label: str) -> dict[str, Any]:
    scenarios = {job.scenario.name: to_dict(job.scenario) for job in jobs}
    digest = hashlib.sha256(json.dumps(scenarios, sort_keys=True, default=str).encode()).hexdigest()
    gains = {job.controller: job.gains for job in jobs if job.gains is not None}
    return {"suite": label, "controllers": sorted({j.controller for j in jobs}), "seeds": seeds,
            "scenarios": list(scenarios), "scenario_digest": digest, "jobs": len(jobs), "gains": gains}


def evaluate(entries: list[SuiteScenario], controllers: list[str], seeds: list[int], out: Path, *,
             label: str = "custom", backend: str = "local", workers: int | None = None, address: str | None = None,
             overwrite: bool = False, progress: bool = True, episode_time: float | None = None,
             gains: dict[str, str] | None = None) -> Path:
    """Run (or resume) a suite into ``out``; returns the merged ``results.jsonl``.
    ``episode_time`` shortens (or lengthens) every scenario's episodes; ``gains`` maps a
    classical rung to a gains YAML file that replaces its shipped gains."""
    if episode_time is not None:
        entries = [dataclasses.replace(e, scenario=e.scenario.replace(episode_time=episode_time)) for e in entries]
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; valid: {', '.join(BACKENDS)}")
    if backend == "ray":
        _import_ray()
    check_controllers(controllers)
    check_writable(out, "--out", folder=True)
    jobs = make_jobs(entries, controllers, seeds, resolve_gains(gains, controllers))
    wanted = manifest(jobs, seeds, label)
    manifest_path, parts = out / "manifest.json", out / "parts"
    if manifest_path.exists() and not overwrite:
        try:
            held = json.loads(manifest_path.read_text())
        except (ValueError, RecursionError):
            raise ValueError(f"{manifest_path}: damaged (not the JSON of a run's arguments); pass --overwrite to "
                             "start again, or choose another --out") from None
        if held != wanted:
            raise ValueError(f"{out} holds results of different arguments; pass --overwrite to replace them, "
                             "or choose another --out")
    out.mkdir(parents=True, exist_ok=True)
    if overwrite and parts.exists():
        shutil.rmtree(parts)
    parts.mkdir(exist_ok=True)
    write_text_atomic(manifest_path, json.dumps(wanted, indent=1))
    pending = []
    for job in jobs:
        problem = part_problem(parts, job.key, job.controller, job.seeds)
        if problem is not None and problem != "missing":
            print(f"redoing a damaged job: {problem}", file=sys.stderr)
        if problem is not None:
            pending.append(job)
    bar = _progress(len(jobs), len(jobs) - len(pending), progress)
    with closing(_run(pending, backend, workers, address)) as finished:  # an interrupt stops the workers at once
        for job, (rows, traces) in finished:
            save_part(parts, job.key, rows, traces)
            bar.update(1)
    bar.close()
    results = out / "results.jsonl"
    write_text_atomic(results, "".join((parts / f"{job.key}.jsonl").read_text() for job in jobs))
    return results


def _run(jobs: list[Job], backend: str, workers: int | None, address: str | None
         ) -> Generator[tuple[Job, JobResult], None, None]:
    by_key = {job.key: job for job in jobs}
    for key, result in parallel_map(_keyed_job, jobs, backend, workers, address):
        yield by_key[key], result


def parallel_map(fn: Callable[[T], R], items: list[T], backend: str, workers: int | None, address: str | None
                 ) -> Generator[R, None, None]:
    """``fn`` over ``items``, results as they finish: as Ray tasks (``backend="ray"``), else in
    ``workers`` spawned processes (default: one per core, at most one per item), or in this
    process when that makes one."""
    if not items:
        return
    if backend == "ray":
        yield from ray_map(fn, items, address)
        return
    workers = workers or min(len(items), os.cpu_count() or 1)
    if workers == 1:
        yield from map(fn, items)
        return
    yield from process_map(fn, items, workers)


def process_map(fn: Callable[[T], R], items: list[T], workers: int) -> Generator[R, None, None]:
    """``fn`` over ``items`` in ``workers`` spawned processes, results as they finish. The workers
    leave Ctrl-C to the parent, die with it and keep to one thread (``_worker_init``); an error
    or an interrupt stops them all at once, so none outlives the run."""
    pool = get_context("spawn").Pool(workers, initializer=_worker_init, initargs=(os.getpid(),))
    try:
        yield from pool.imap_unordered(fn, items)
        pool.close()
    finally:
        pool.terminate()
        pool.join()


def _keyed_job(job: Job) -> tuple[str, JobResult]:
    return job.key, run_job(job)


def _worker_init(parent: int) -> None:
    """Leave Ctrl-C to the parent (it stops the pool), exit when the parent dies, even by
    ``kill -9``, instead of waiting forever on its pipe, and keep to one thread: the workers
    already fill the cores."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    numba.set_num_threads(1)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()


def _import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise ValueError("the ray backend needs ray: pip install 'pipe-robot-gym[ray]'") from None
    return ray


def _on_one_thread(fn: Callable[[T], R], item: T) -> R:
    """``fn(item)`` in a Ray task, which has one CPU: its kernels keep to one thread."""
    numba.set_num_threads(1)
    return fn(item)


def ray_map(fn: Callable[[T], R], items: list[T], address: str | None) -> Generator[R, None, None]:
    """``fn`` over ``items`` as Ray tasks of one CPU each (on the cluster at ``address``, or a
    local one started and stopped here), results as they finish."""
    ray = _import_ray()
    started = not ray.is_initialized()
    if started:
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 runtime_env={"working_dir": None} if address else None)
    try:
        remote = ray.remote(num_cpus=1)(_on_one_thread)
        refs = [remote.remote(fn, item) for item in items]
        while refs:
            done, refs = ray.wait(refs, num_returns=1)
            yield ray.get(done[0])
    finally:
        if started:
            ray.shutdown()


class _NoBar:
    def update(self, n: int) -> None:
        pass

    def close(self) -> None:
        pass


def _progress(total: int, done: int, enabled: bool) -> Any:
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, initial=done, unit="job", desc="evaluate")
