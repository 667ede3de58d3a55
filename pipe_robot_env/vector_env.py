"""The native vector env of ``PipeRobot-v0``: N envs stepped by one kernel call.

Seeding follows ``SyncVectorEnv``: ``reset(seed=s)`` seeds env i with ``s + i``, so a batch
reproduces exactly the episodes of N single envs seeded s, s+1, ..., s+N-1. Autoreset is
``NEXT_STEP`` by default (as in ``SyncVectorEnv``); ``SAME_STEP`` is available.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from numpy.typing import NDArray

from pipe_robot_env import _layout as L
from pipe_robot_env.core import BatchCore, check_actions
from pipe_robot_env.env import ACTION_SPACE, ScenarioLike, make_scenario, observation_space
from pipe_robot_env.scenario import Scenario


class PipeRobotVectorEnv(VectorEnv):  # type: ignore[type-arg]
    """``num_envs`` copies of :class:`~pipe_robot_env.env.PipeRobotEnv` over one batched core.

    Same arguments as the single env (``scenario``, ``decision_period``, ``episode_time``,
    ``full_state``), plus ``autoreset_mode`` (``NEXT_STEP`` or ``SAME_STEP``). Infos are
    batched Gymnasium-style: each key holds an array over envs and ``_key`` its mask.
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, scenario: ScenarioLike = "randomized", *,
                 decision_period: int | None = None, episode_time: float | None = None,
                 full_state: bool = False, autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
                 render_mode: str | None = None):
        if render_mode is not None:
            raise ValueError("the native vector env does not render; use a single env with render_mode")
        mode = AutoresetMode(autoreset_mode)
        if mode not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise ValueError(f"autoreset_mode must be NEXT_STEP or SAME_STEP, got {mode}")
        self.scenario = make_scenario(scenario, decision_period, episode_time)
        self.num_envs = int(num_envs)
        self._core = self._make_core(self.scenario, self.num_envs, full_state)
        self.autoreset_mode = mode
        self.metadata = {**self.metadata, "autoreset_mode": mode}
        self.single_observation_space = observation_space(self._core)
        self.single_action_space = ACTION_SPACE
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None
        self._rngs = [seeding.np_random()[0] for _ in range(self.num_envs)]
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._needs_reset = True
        self._closed = False

    def _make_core(self, scenario: Scenario, num_envs: int, full_state: bool) -> BatchCore:
        return BatchCore(scenario, num_envs, full_state=full_state)

    def reset(self, *, seed: int | Sequence[int | None] | None = None, options: dict[str, Any] | None = None
              ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        self._check_open()
        if seed is None:
            seeds: Sequence[int | None] = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed must be an int or a list of {self.num_envs} seeds, got {len(seeds)}")
        infos: dict[str, Any] = {}
        for i, s in enumerate(seeds):
            if s is not None:
                self._rngs[i] = seeding.np_random(s)[0]
            infos = self._add_info(infos, self._reset_info(i), i)
        self._autoreset[:] = False
        self._needs_reset = False
        return self._core.obs.astype(np.float32), infos

    def step(self, actions: NDArray[np.float32]
             ) -> tuple[NDArray[np.float32], NDArray[np.float64], NDArray[np.bool_], NDArray[np.bool_], dict[str, Any]]:
        self._check_open()
        if self._needs_reset:
            raise gym.error.ResetNeeded("call reset() before step()")
        core = self._core
        a = check_actions(actions, self.num_envs)
        active = ~self._autoreset
        core.step(a, active)
        terminated = core.terminated() & active
        truncated = core.truncated() & active
        rewards = np.where(active, core.rewards(), 0.0)
        infos = self._step_infos(active, terminated)
        if self.autoreset_mode == AutoresetMode.NEXT_STEP:
            for i in np.flatnonzero(self._autoreset):
                infos = self._add_info(infos, self._reset_info(i), i)
            self._autoreset = terminated | truncated
            obs = core.obs.astype(np.float32)
        else:
            done = np.flatnonzero(terminated | truncated)
            obs = core.obs.astype(np.float32)
            if done.size:
                final_obs = np.full(self.num_envs, None, dtype=object)
                final_info: dict[str, Any] = {}
                for i in done:
                    final_obs[i] = obs[i].copy()
                    final_info = self._add_info(final_info, self._single_step_info(infos, i), i)
                for i in done:
                    infos = self._add_info(infos, self._reset_info(i), i)
                    obs[i] = core.obs[i]
                mask = np.zeros(self.num_envs, dtype=bool)
                mask[done] = True
                infos.update(final_obs=final_obs, _final_obs=mask, final_info=final_info, _final_info=mask)
        return obs, rewards, terminated, truncated, infos

    def close_extras(self, **kwargs: Any) -> None:
        self._closed = True

    def _reset_info(self, i: int) -> dict[str, Any]:
        return {"time": 0.0, **self._core.reset_env(i, self._rngs[i])}

    def _step_infos(self, active: NDArray[np.bool_], terminated: NDArray[np.bool_]) -> dict[str, Any]:
        core = self._core
        infos: dict[str, Any] = dict(core.info_arrays(slice(None)))
        for key in list(infos):
            infos[f"_{key}"] = active.copy()
        if terminated.any():
            reasons = np.array([L.TERMINATION_REASONS[f] for f in core.flags], dtype=object)
            infos["termination_reason"] = np.where(terminated, reasons, "")
            infos["_termination_reason"] = terminated.copy()
        return infos

    @staticmethod
    def _single_step_info(infos: dict[str, Any], i: int) -> dict[str, Any]:
        return {k: v[i] for k, v in infos.items() if not k.startswith("_") and infos[f"_{k}"][i]}

    def _check_open(self) -> None:
        if self._closed:
            raise gym.error.ClosedEnvironmentError("this PipeRobotVectorEnv was closed; make a new one")
