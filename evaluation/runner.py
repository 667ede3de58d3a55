"""Run a suite: one job per (scenario, controller), all seeds of a job in one batch.

Every finished job is written at once, atomically, to ``OUT/parts/``; an interrupted run
resumes by skipping the jobs already there. ``OUT/manifest.json`` records the arguments: a
folder holding results of other arguments is refused unless ``overwrite``. Backends: ``local``
(worker processes) and ``ray`` (an existing cluster at ``address``, or a local one); a job is
deterministic, so both give the same numbers.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.suites import SuiteScenario
from pipe_robot_env.config import to_dict
from pipe_robot_env.scenario import Scenario

TRACE_EVERY = 10
"""Ticks between the samples of the traces kept for figures (the first seed of each job)."""
BACKENDS = ("local", "ray")


@dataclass(frozen=True)
class Job:
    key: str
    scenario: Scenario
    axis: str | None
    severity: float | None
    controller: str
    seeds: tuple[int, ...]


def run_job(job: Job) -> tuple[list[dict[str, Any]], dict[str, np.ndarray]]:
    """Episode rows and the first seed's decimated traces of one job (runs in a worker)."""
    from baselines.metrics import episode_metrics
    from baselines.rollout import run_episodes
    from evaluation.registry import make_controller

    sc = job.scenario.replace(decision_period=1)
    controller = make_controller(job.controller, sc, num_envs=len(job.seeds))
    traces = run_episodes(controller, sc, list(job.seeds))
    has_ndo = bool(np.any(traces.d_hat[np.isfinite(traces.d_hat)] != 0.0))
    rows = episode_metrics(traces, sc.actuators.tau_max, sc.control_dt, has_ndo)
    for row in rows:
        row.update(controller=job.controller, scenario=sc.name, axis=job.axis, severity=job.severity)
    sample = slice(TRACE_EVERY - 1, None, TRACE_EVERY)
    figure_traces = {name: getattr(traces, name)[sample, 0] for name in
                     ("q", "q_ref", "tau", "disturbance", "d_hat", "k_hat")}
    figure_traces["time"] = traces.time[sample]
    figure_traces["tau_max"] = np.array(sc.actuators.tau_max)
    return rows, figure_traces


def make_jobs(entries: list[SuiteScenario], controllers: list[str], seeds: list[int]) -> list[Job]:
    jobs = []
    for i, entry in enumerate(entries):
        safe = entry.scenario.name.replace("/", "_").replace(" ", "_")
        for name in controllers:
            jobs.append(Job(f"{i:03d}_{safe}__{name}", entry.scenario, entry.axis, entry.severity, name, tuple(seeds)))
    return jobs


def manifest(jobs: list[Job], seeds: list[int], label: str) -> dict[str, Any]:
    scenarios = {job.scenario.name: to_dict(job.scenario) for job in jobs}
    digest = hashlib.sha256(json.dumps(scenarios, sort_keys=True, default=str).encode()).hexdigest()
    return {"suite": label, "controllers": sorted({j.controller for j in jobs}), "seeds": seeds,
            "scenarios": list(scenarios), "scenario_digest": digest, "jobs": len(jobs)}


def _write_atomic(path: Path, write: Callable[[Path], None]) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _save_part(parts: Path, job: Job, rows: list[dict[str, Any]], traces: dict[str, np.ndarray]) -> None:
    _write_atomic(parts / f"{job.key}.npz", lambda p: np.savez_compressed(p.open("wb"), **traces))
    # the rows last: a job counts as done when its .jsonl exists
    _write_atomic(parts / f"{job.key}.jsonl",
                  lambda p: p.write_text("".join(json.dumps(r) + "\n" for r in rows)))


def evaluate(entries: list[SuiteScenario], controllers: list[str], seeds: list[int], out: Path, *,
             label: str = "custom", backend: str = "local", workers: int | None = None, address: str | None = None,
             overwrite: bool = False, progress: bool = True, episode_time: float | None = None) -> Path:
    """Run (or resume) a suite into ``out``; returns the merged ``results.jsonl``.
    ``episode_time`` shortens (or lengthens) every scenario's episodes."""
    if episode_time is not None:
        entries = [dataclasses.replace(e, scenario=e.scenario.replace(episode_time=episode_time)) for e in entries]
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; valid: {', '.join(BACKENDS)}")
    from evaluation.registry import all_controllers

    registry = all_controllers()
    unknown = [c for c in controllers if c not in registry]
    if unknown:
        raise ValueError(f"unknown controller(s) {', '.join(unknown)}; valid: {', '.join(registry)}")
    jobs = make_jobs(entries, controllers, seeds)
    wanted = manifest(jobs, seeds, label)
    out.mkdir(parents=True, exist_ok=True)
    manifest_path, parts = out / "manifest.json", out / "parts"
    if manifest_path.exists() and not overwrite:
        if json.loads(manifest_path.read_text()) != wanted:
            raise ValueError(f"{out} holds results of different arguments; pass --overwrite to replace them, "
                             "or choose another --out")
    if overwrite and parts.exists():
        shutil.rmtree(parts)
    parts.mkdir(exist_ok=True)
    _write_atomic(manifest_path, lambda p: p.write_text(json.dumps(wanted, indent=1)))
    pending = [job for job in jobs if not (parts / f"{job.key}.jsonl").exists()]
    bar = _progress(len(jobs), len(jobs) - len(pending), progress)
    for job, (rows, traces) in _run(pending, backend, workers, address):
        _save_part(parts, job, rows, traces)
        bar.update(1)
    bar.close()
    results = out / "results.jsonl"
    _write_atomic(results, lambda p: p.write_text("".join((parts / f"{job.key}.jsonl").read_text() for job in jobs)))
    return results


def _run(jobs: list[Job], backend: str, workers: int | None, address: str | None
         ) -> Iterator[tuple[Job, tuple[list[dict[str, Any]], dict[str, np.ndarray]]]]:
    if not jobs:
        return
    if backend == "ray":
        yield from _run_ray(jobs, address)
        return
    workers = workers or min(len(jobs), os.cpu_count() or 1)
    if workers == 1:
        for job in jobs:
            yield job, run_job(job)
        return
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
        futures = {pool.submit(run_job, job): job for job in jobs}
        for future in as_completed(futures):
            yield futures[future], future.result()


def _run_ray(jobs: list[Job], address: str | None
             ) -> Iterator[tuple[Job, tuple[list[dict[str, Any]], dict[str, np.ndarray]]]]:
    try:
        import ray
    except ImportError:
        raise ValueError("the ray backend needs ray: pip install 'ray>=2.9'") from None
    started = not ray.is_initialized()
    if started:
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 runtime_env={"working_dir": None} if address else None)
    try:
        remote = ray.remote(run_job)
        refs = {remote.remote(job): job for job in jobs}
        while refs:
            done, _ = ray.wait(list(refs), num_returns=1)
            for ref in done:
                yield refs.pop(ref), ray.get(ref)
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


def read_results(path: Path) -> list[dict[str, Any]]:
    with path.open() as f:
        return [json.loads(line) for line in f if line.strip()]
