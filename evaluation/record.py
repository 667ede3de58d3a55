"""``pipe-robot record``: a controller's episodes on a scenario, written as robot logs.

Each seed's episode runs through the one evaluation path (``evaluation.episodes``) and is
written as ``OUT/seed_SEED.npz`` in the format of ``pipe_robot_env.robot_log``: what a real
robot logs (measured positions, applied torques, told inclination), the truth kept apart.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np

from evaluation.episodes import GainsLike, episode_rows
from pipe_robot_env.params import as_float
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.robot_log import RobotLog, write_log
from pipe_robot_env.scenario import REFERENCE_KINDS, Scenario


def recording_scenario(scenario: Scenario | str, reference: str | None = None) -> Scenario:
    """The scenario, its reference kind replaced by ``reference`` if given."""
    sc = resolve_scenario(scenario)
    if reference is None:
        return sc
    if reference not in (*REFERENCE_KINDS, "mixed"):
        raise ValueError(f"--reference must be one of {', '.join((*REFERENCE_KINDS, 'mixed'))}, got {reference!r}")
    return sc.replace(reference=dataclasses.replace(sc.reference, kind=reference))  # type: ignore[arg-type]


def record(controller: str | Any, scenario: Scenario | str, seeds: list[int], out: str | Path, *,
           reference: str | None = None, episode_time: float | None = None, gains: GainsLike = None
           ) -> list[dict[str, Any]]:
    """Run one episode per seed and write its log; returns per seed its path, samples and end."""
    sc = recording_scenario(scenario, reference)
    if episode_time is not None:
        sc = sc.replace(episode_time=episode_time)
    _, traces = episode_rows(controller, sc, list(seeds), gains=gains)
    assert traces.q_measured is not None and traces.qd is not None and traces.params is not None
    assert traces.inclination_told is not None and traces.friction_scale is not None
    out = Path(out)
    written = []
    for i, seed in enumerate(seeds):
        n = int(np.isfinite(traces.q[:, i, 0]).sum())  # a failed episode's trace stops at its failure
        told = np.full(n, float(traces.inclination_told[i]))
        log = RobotLog(traces.time[:n], traces.q_measured[:n, i], traces.tau[:n, i], told, traces.dt,
                       as_float(sc.nominal.robot.gravity), sc.name, int(seed),
                       {"truth_q": traces.q[:n, i], "truth_qd": traces.qd[:n, i], "truth_params": traces.params[i],
                        "truth_friction_scale": np.float64(traces.friction_scale[i])})
        path = write_log(out / f"seed_{seed}.npz", log)
        written.append({"path": str(path), "samples": n, "failed": bool(traces.failed[i]),
                        "reason": traces.termination_reason[i]})
    return written
