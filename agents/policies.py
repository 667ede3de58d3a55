"""Trained agents as batched controllers with SB3's ``predict``, on the plain ``PipeRobot-v0``.

The evaluation runs every controller every control tick on ``PipeRobot-v0``; a learned agent
decides every ``decision_period`` ticks (as it was trained) and holds its action in between.
A residual or gains agent carries its base controller, rebuilt with the name and gains recorded
in its description, and runs its side of each tick with the functions its training env runs
inside (``agents._kernel``: ``agent_ticks`` calls ``decide`` and ``agent_tick``,
``agent_observations`` ``agent_entries``), so that it acts exactly as in ``PipeRobotResidual-v0``
or ``PipeRobotGains-v0``.

Agents load from their weights-only files (``agents.weights``: safetensors and YAML, no
pickle), so a shipped or downloaded agent cannot run code and needs neither torch nor
stable-baselines3. :func:`load_model` reads an SB3 ``model.zip``, which unpickles: it is for
resuming training on run folders you trust, never for files from elsewhere.
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import Any

import numba
import numpy as np
import yaml
from numpy.typing import NDArray

from agents import layout as A
from agents._kernel import (
    N_CHATTER_RATE,
    N_ESTIMATE,
    agent_observations,
    agent_ticks,
    agent_ticks_parallel,
    reset_agent,
)
from agents.residual import BASE_FEATURES, ResidualOptions, agent_arrays, boundary_layer_multipliers
from agents.weights import load_policy
from baselines.controllers import ClassicalController, make_controller
from pipe_robot_env import OBS
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.scenario import Scenario

PLANT_OBS_DIM = {False: OBS["true_q"], True: OBS["true_qd"] + 2}
"""Size of PipeRobot-v0's observation without and with ``full_state`` (the true state follows
the plain entries)."""
BASE_OBS_DIM = 2 * len(BASE_FEATURES)
"""Entries the residual env adds after the plant's (pairs of the base controller's signals)."""


def load_model(path: str | Path, env: str) -> Any:
    """A stable-baselines3 model from a run folder's ``model.zip``, to resume training.

    Loading unpickles the zip's ``data`` entry, so a tampered file runs code: use it on run
    folders you trust only. Agents for evaluation load weights-only (:class:`LearnedController`).
    """
    from agents.algos import ALGOS

    path = Path(path)
    if not path.is_file():
        raise ValueError(f"model file {str(path)!r} does not exist")
    config = read_run_config(path)
    algo = config["config"]["algo"]
    cls = ALGOS[algo, env == "residual"]
    try:
        return cls.load(path, device="cpu")
    except (zipfile.BadZipFile, KeyError, ValueError, RuntimeError, EOFError) as err:
        raise ValueError(f"{path}: not a readable stable-baselines3 {algo.upper()} model ({err})") from None


def read_run_config(model_path: Path) -> dict[str, Any]:
    """The ``config.yaml`` saved beside a model by ``agents.train``."""
    config_path = model_path.with_name("config.yaml")
    if not config_path.is_file():
        raise ValueError(f"{model_path}: no config.yaml beside it (a model needs the run config it was trained with)")
    try:
        config = yaml.safe_load(config_path.read_text())
        config["config"]["algo"], config["config"]["env"]  # noqa: B018  (the fields the loader needs)
    except (yaml.YAMLError, KeyError, TypeError) as err:
        raise ValueError(f"{config_path}: malformed run config ({err})") from None
    return config


class LearnedController:
    """A trained policy (pure, residual or gains) acting on ``num_envs`` envs of ``scenario``.

    ``path``: the agent's ``policy.yaml``, its folder, or any file in that folder (a run's
    ``model.zip``): the weights-only description is what loads.
    """

    def __init__(self, name: str, path: str | Path, scenario: Scenario | str | Path = "randomized",
                 num_envs: int = 1):
        self.policy = load_policy(path)
        if self.policy.env == "adversary":
            raise ValueError(f"{path}: an adversary's policy chooses external wrenches, it is no controller (drive "
                             f"it on PipeRobotAdversary-v0 with agents.weights.load_policy)")
        description = self.policy.description
        self.name = name
        self.env_kind = self.policy.env
        self.scenario = resolve_scenario(scenario)
        self.num_envs = num_envs
        self.decision_period = int(description["decision_period"])
        self.residual: ResidualOptions | None = (ResidualOptions.from_description(description)
                                                 if self.env_kind == "residual" else None)
        """A residual agent's options, as its description records them (None for other agents)."""
        options = self.residual or ResidualOptions()  # another agent's: none of them acts
        self.gain_range: float | None = description["gain_range"]
        """A gains agent's multiplier at |a| = 1 (None for other agents)."""
        self.tau_max = np.array(self.scenario.actuators.tau_max)
        self.base: ClassicalController | None = None
        base = self.policy.base_controller
        if base is not None:
            self.base = make_controller(base["name"], self.scenario, num_envs, gains=base["gains"])
        self.full_state: bool = description["observation"]["full_state"]
        """Whether the policy observes the true state (an oracle): its env must be made with full_state."""
        self.plant_obs_dim = PLANT_OBS_DIM[self.full_state]
        self.history: int = description["observation"]["history"]
        self._estimating = options.estimator_bandwidth is not None
        self.chattering_rate_observed: bool = description["observation"]["chattering_rate"]
        """Whether the policy observes its base controller's running chattering rate."""
        step_dim = (self.plant_obs_dim + (0 if self.base is None else BASE_OBS_DIM)
                    + (N_ESTIMATE if self._estimating else 0)
                    + (N_CHATTER_RATE if self.chattering_rate_observed else 0))
        if self.policy.observation_dim != self.history * step_dim:
            raise ValueError(f"{path}: observation size {self.policy.observation_dim} fits no {self.env_kind} "
                             f"PipeRobot env (expected {self.history} x {step_dim})")
        # the last `history` decisions' observations, oldest first; zeros before an episode's
        # first, as SB3's VecFrameStack builds them
        self._stack = np.zeros((num_envs, self.history * step_dim), np.float32)
        self._ticks = np.zeros(num_envs, dtype=np.int64)
        self._held = np.zeros((num_envs, int(description["action"]["shape"][0])))
        self._agent = None if self.base is None else agent_arrays(
            self.base, self.plant_obs_dim, self.residual, chattering_rate=self.chattering_rate_observed,
            gain_range=self.gain_range if self.env_kind == "gains" else 0.0)

    def reset(self, indices: NDArray[np.int64] | list[int] | None = None) -> None:
        rows = slice(None) if indices is None else np.asarray(indices, dtype=np.int64)
        self._ticks[rows] = 0
        self._held[rows] = 0.0
        self._stack[rows] = 0.0
        if self.base is not None and self._agent is not None:
            self.base.reset(indices)
            reset_agent(self._agent, rows, self.base.arrays.gains)

    def predict(self, observation: NDArray[Any], state: Any = None, episode_start: NDArray[np.bool_] | None = None,
                deterministic: bool = True) -> tuple[NDArray[np.float32], None]:
        """SB3's policy protocol; the policy is deterministic whatever ``deterministic`` says."""
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        if single:
            obs = obs[None, :]
        if obs.shape != (self.num_envs, self.plant_obs_dim):
            raise ValueError(f"{self.name}: expected observations of shape ({self.num_envs}, {self.plant_obs_dim}), "
                             f"got {obs.shape}")
        if episode_start is not None:
            self.reset(np.flatnonzero(np.asarray(episode_start, dtype=bool).reshape(-1)))
        deciding = self._ticks % self.decision_period == 0
        plant_obs = obs.astype(np.float64)
        if self.base is not None:
            self.base.invalid(plant_obs)  # raises on a non-finite entry the base controller reads
        failed = self._decide(obs, plant_obs, deciding) if deciding.any() else None
        if self.base is None or self._agent is None:
            out = self._held.astype(np.float32)
        else:
            actions = np.empty((self.num_envs, 2))
            tick = agent_ticks_parallel if self.base.parallel else agent_ticks
            if self.base.parallel:
                numba.set_num_threads(self.base.num_threads)
            tick(self._agent, self.base.arrays, plant_obs, self._held, self._ticks // self.decision_period, deciding,
                 actions)
            out = actions.astype(np.float32)
        self._ticks += 1
        if failed is not None:
            out[failed] = np.nan  # the env ends such an episode as diverged
        return (out[0] if single else out), None

    def _decide(self, obs: NDArray[np.float32], plant_obs: NDArray[np.float64], deciding: NDArray[np.bool_]
                ) -> NDArray[np.bool_]:
        """The deciding envs' observations onto their stacks and the policy's actions held (taken
        by the agent's side at this tick); returns the envs whose entries overflowed."""
        policy_obs, failed = obs, np.zeros(self.num_envs, dtype=bool)
        if self.base is not None and self._agent is not None:
            entries = np.zeros((self.num_envs, self._stack.shape[1] // self.history - self.plant_obs_dim))
            finite = np.ones(self.num_envs, dtype=bool)
            agent_observations(self._agent, self.base.arrays, plant_obs, self._ticks, deciding, entries, finite)
            policy_obs, failed = np.concatenate([obs, entries.astype(np.float32)], axis=1), deciding & ~finite
        step_dim = policy_obs.shape[1]
        self._stack[deciding] = np.concatenate([self._stack[deciding, step_dim:], policy_obs[deciding]], axis=1)
        # a diverging plant's large entries may take the network to a non-finite action, which
        # fails the episode: nothing to warn about
        with np.errstate(over="ignore", invalid="ignore"):
            self._held[deciding] = np.clip(self.policy.act(self._stack[deciding]), -1.0, 1.0)
        return failed

    @property
    def boundary_layer_multipliers(self) -> NDArray[np.float64]:
        """(N, 2): the multipliers on the base controller's boundary layers (x, theta) in effect,
        ones for an agent that does not scale them."""
        if self._agent is None or self.base is None or not self._agent.boundary_layer_range:
            return np.ones((self.num_envs, 2))
        return boundary_layer_multipliers(self._agent.rows, self.base.arrays.gains)

    @property
    def residual_torque(self) -> NDArray[np.float64]:
        """(N, 2) [N, N m]: the torque a residual agent added at the last tick, after its low-pass
        (zero for other agents)."""
        if self._agent is None:
            return np.zeros((self.num_envs, 2))
        return self._agent.state[:, A.AG_ADDED : A.AG_ADDED + 2].copy()

    @property
    def has_disturbance_observer(self) -> bool:
        """A residual agent estimates the disturbance when its base controller does."""
        return self.base is not None and self.base.has_disturbance_observer

    @property
    def signals(self) -> dict[str, NDArray[np.float64]]:
        """The base controller's signals (residual and gains agents), else the held action as torque."""
        if self.base is not None:
            return self.base.signals
        tau = self._held * self.tau_max
        zero = np.zeros_like(tau)
        return {"tau": tau, "tau_s": tau, "d_hat": zero, "k_hat": zero, "s": zero, "q_hat": zero, "v_hat": zero}
