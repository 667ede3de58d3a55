"""The one evaluation path: make a controller, run its episodes, score them.

The runner, ``pipe-robot tune`` and the scripts under ``docs/`` all call :func:`episode_rows`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from agents.registry import all_controllers, make_controller
from agents.weights import DESCRIPTION_FILE, load_policy
from baselines import CONTROLLERS as CLASSICAL
from baselines import ControllerGains
from evaluation.metrics import episode_metrics
from evaluation.rollout import Traces, run_episodes
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.scenario import Scenario

GainsLike = ControllerGains | dict[str, Any] | str | None


def check_controllers(names: list[str]) -> None:
    """Refuse, in one line, names that are neither in the controller registry nor a folder
    holding a weights-only policy (a run's ``policy.yaml``), and a folder whose policy does not
    load (its weights missing or damaged): before any work or any file is written."""
    registry = all_controllers()
    unknown = [n for n in names if n not in registry and not (Path(n) / DESCRIPTION_FILE).is_file()]
    if unknown:
        raise ValueError(f"unknown controller(s) {', '.join(unknown)}; valid: {', '.join(registry)}, or a folder "
                         f"holding a weights-only policy ({DESCRIPTION_FILE})")
    for name in names:
        if name not in registry:
            load_policy(name)


def episode_rows(controller: str | Any, scenario: Scenario | str, seeds: list[int], *, gains: GainsLike = None,
                 episode_time: float | None = None, episode_scenarios: list[Scenario] | None = None,
                 ) -> tuple[list[dict[str, Any]], Traces]:
    """One scored row per seed (see ``evaluation.metrics``) and the batch's traces.

    ``controller``: a registry name (classical or shipped agent), a folder holding a
    weights-only policy (a run's, its ``policy.yaml``) or a policy with SB3's
    ``predict`` built for ``len(seeds)`` envs. ``gains`` (a classical name only): a
    ``ControllerGains``, a mapping or a YAML file over the rung's shipped defaults.
    ``episode_scenarios``: one per seed, each episode drawn from its own (the controller is made
    for ``scenario``; see ``PipeRobotVectorEnv``)."""
    sc = resolve_scenario(scenario).replace(decision_period=1)
    if episode_time is not None:
        sc = sc.replace(episode_time=episode_time)
    if isinstance(controller, str):
        if gains is not None and controller not in CLASSICAL:
            raise ValueError(f"gains apply to the classical controllers ({', '.join(CLASSICAL)}), "
                             f"not to {controller!r}")
        options = {} if gains is None else {"gains": gains}
        if controller not in all_controllers() and Path(controller).is_dir():
            if not (Path(controller) / DESCRIPTION_FILE).is_file():
                raise ValueError(f"{controller}: a folder without {DESCRIPTION_FILE}, so no finished run (python -m "
                                 f"agents.train RUN writes it for a run that has model.zip)")
            from agents.policies import LearnedController  # as the registry does: only when needed

            policy = LearnedController(controller, Path(controller), sc, len(seeds))
        else:
            policy = make_controller(controller, sc, num_envs=len(seeds), **options)
        name = controller
    else:
        policy, name = controller, str(getattr(controller, "name", type(controller).__name__))
    traces = run_episodes(policy, sc, list(seeds), episode_time, episode_scenarios)
    rows = episode_metrics(traces)
    for row in rows:
        row.update(controller=name, scenario=sc.name)
    return rows, traces
