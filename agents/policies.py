"""Trained agents as batched controllers with SB3's ``predict``, on the plain ``PipeRobot-v0``.

The evaluation runs every controller every control tick on ``PipeRobot-v0``; a learned agent
decides every ``decision_period`` ticks (as it was trained) and holds its action in between.
A residual agent carries its base controller (``antsmc_ndo``), which acts every tick with the
held residual added before saturation: exactly what ``PipeRobotResidual-v0`` does inside.
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from agents.residual import base_features
from baselines.controllers import make_controller
from pipe_robot_env.scenario import Scenario, resolve_scenario


def load_model(path: str | Path, env: str) -> Any:
    """A stable-baselines3 model from a file the user names (or the package ships); never a hub."""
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
    """A trained SB3 policy (pure or residual) acting on ``num_envs`` envs of ``scenario``."""

    def __init__(self, name: str, model_path: str | Path, scenario: Scenario | str | Path = "randomized",
                 num_envs: int = 1):
        model_path = Path(model_path)
        run = read_run_config(model_path)["config"]
        self.name = name
        self.env_kind = run["env"]
        self.model = load_model(model_path, self.env_kind)
        self.scenario = resolve_scenario(scenario)
        self.num_envs = num_envs
        self.decision_period = int(run["decision_period"])
        self.residual_scale = float(run.get("residual_scale", 0.0))
        self.tau_max = np.array(self.scenario.actuators.tau_max)
        self.base = make_controller("antsmc_ndo", self.scenario, num_envs) if self.env_kind == "residual" else None
        self._ticks = np.zeros(num_envs, dtype=np.int64)
        self._held = np.zeros((num_envs, 2))
        expected = self.model.observation_space.shape[0]
        plant = 13 if self.base is None else expected - 10
        if plant not in (13, 17):
            raise ValueError(f"{model_path}: observation size {expected} fits no PipeRobot env")

    def reset(self, indices: NDArray[np.int64] | list[int] | None = None) -> None:
        rows = slice(None) if indices is None else np.asarray(indices, dtype=np.int64)
        self._ticks[rows] = 0
        self._held[rows] = 0.0
        if self.base is not None:
            self.base.reset(indices)

    def predict(self, observation: NDArray[Any], state: Any = None, episode_start: NDArray[np.bool_] | None = None,
                deterministic: bool = True) -> tuple[NDArray[np.float32], None]:
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        if single:
            obs = obs[None, :]
        if obs.shape[0] != self.num_envs:
            raise ValueError(f"{self.name}: expected {self.num_envs} observations, got {obs.shape[0]}")
        if episode_start is not None:
            self.reset(np.flatnonzero(np.asarray(episode_start, dtype=bool).reshape(-1)))
        deciding = self._ticks % self.decision_period == 0
        if deciding.any():
            policy_obs = obs if self.base is None else np.concatenate(
                [obs, base_features(self.base._c, obs.astype(np.float64), self.base.gains,
                                    self.scenario).astype(np.float32)], axis=1)
            action, _ = self.model.predict(policy_obs[deciding], deterministic=deterministic)
            self._held[deciding] = np.clip(action, -1.0, 1.0)
        self._ticks += 1
        if self.base is None:
            out = self._held.astype(np.float32)
        else:
            extra = self._held * self.residual_scale * self.tau_max
            out = self.base.act(obs, extra=extra)
        return (out[0] if single else out), None

    @property
    def signals(self) -> dict[str, NDArray[np.float64]]:
        """The base controller's signals (residual agents), else the held action as torque."""
        if self.base is not None:
            return self.base.signals
        tau = self._held * self.tau_max
        zero = np.zeros_like(tau)
        return {"tau": tau, "tau_s": tau, "d_hat": zero, "k_hat": zero, "s": zero, "q_hat": zero, "v_hat": zero}
