"""stable-baselines3 algorithms set up for residual learning.

Residual-learning practice (Johannink et al. 2019; Silver et al. 2018): the policy starts as
exactly the base controller (its output layer is zero, so the residual is zero), and the
warm-up before learning collects data with that small-noise policy rather than with uniform
random actions over the whole box, which would throw the base controller's good behaviour
away. Pure RL keeps SB3's defaults.

The zero start is a callback, :class:`ZeroResidualStart`, so that ``pipe-robot train`` and
rl-zoo3 (``callback: agents.algos.ZeroResidualStart`` in ``agents/hyperparams``) start from
the same policy. The warm-up with the policy needs the classes below, which rl-zoo3 cannot
pick: under rl-zoo3 the warm-up samples uniform actions, as plain SB3 does.

SAC and PPO here also take CAPS (Mysore et al. 2021, "Regularizing action policies for smooth
control"): the policy's loss gains ``caps_temporal * |mu(s) - mu(s')|`` (successive decisions)
and ``caps_spatial * |mu(s) - mu(s~)|``, s~ ~ N(s, caps_sigma^2) (nearby states), on the
deterministic action mu. With both weights 0 (the default) they are SB3's SAC and PPO.
"""

from __future__ import annotations

import math
from typing import Any, TypeVar

import numpy as np
import torch
from stable_baselines3 import PPO, SAC, TD3
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback

INITIAL_RESIDUAL_STD = 0.1
"""Standard deviation of the residual policy's exploration at the start (in action units)."""


class _PolicyWarmup:
    """Off-policy warm-up with the current (zero-initialized) policy instead of uniform actions."""

    def _sample_action(self, learning_starts: int, action_noise: Any = None, n_envs: int = 1
                       ) -> tuple[np.ndarray, np.ndarray]:
        return super()._sample_action(0, action_noise, n_envs)  # type: ignore[misc]


class SmoothSAC(SAC):
    """SAC with the CAPS terms on its actor's loss (see the module docstring)."""

    def __init__(self, *args: Any, caps_temporal: float = 0.0, caps_spatial: float = 0.0, caps_sigma: float = 0.05,
                 **kwargs: Any) -> None:
        self.caps_temporal, self.caps_spatial, self.caps_sigma = caps_temporal, caps_spatial, caps_sigma
        super().__init__(*args, **kwargs)

    def caps_penalty(self, observations: torch.Tensor, next_observations: torch.Tensor) -> torch.Tensor:
        mu = self.actor(observations, deterministic=True)
        penalty = torch.zeros((), device=mu.device)
        if self.caps_temporal:
            successor = self.actor(next_observations, deterministic=True)
            penalty = penalty + self.caps_temporal * torch.linalg.vector_norm(mu - successor, dim=1).mean()
        if self.caps_spatial:
            near = self.actor(observations + self.caps_sigma * torch.randn_like(observations), deterministic=True)
            penalty = penalty + self.caps_spatial * torch.linalg.vector_norm(mu - near, dim=1).mean()
        return penalty

    def train(self, gradient_steps: int, batch_size: int = 64) -> None:
        if not (self.caps_temporal or self.caps_spatial):
            super().train(gradient_steps, batch_size)
            return
        # SB3's SAC.train samples a batch, backpropagates the actor's loss and steps the actor's
        # optimizer; the penalty's gradient, on the same batch, is added just before that step
        # (the gradient of the summed loss) rather than by copying SB3's training loop.
        buffer, optimizer = self.replay_buffer, self.actor.optimizer
        sample, step = buffer.sample, optimizer.step  # type: ignore[union-attr]
        batch: list[Any] = []

        def sample_and_keep(*args: Any, **kwargs: Any) -> Any:
            batch[:] = [sample(*args, **kwargs)]
            return batch[0]

        def step_with_penalty(*args: Any, **kwargs: Any) -> Any:
            self.caps_penalty(batch[0].observations, batch[0].next_observations).backward()
            return step(*args, **kwargs)

        buffer.sample, optimizer.step = sample_and_keep, step_with_penalty  # type: ignore[union-attr,method-assign]
        try:
            super().train(gradient_steps, batch_size)
        finally:
            del buffer.sample, optimizer.step  # type: ignore[union-attr]


class SmoothPPO(PPO):
    """PPO with the CAPS terms on its policy's loss (see the module docstring)."""

    def __init__(self, *args: Any, caps_temporal: float = 0.0, caps_spatial: float = 0.0, caps_sigma: float = 0.05,
                 **kwargs: Any) -> None:
        self.caps_temporal, self.caps_spatial, self.caps_sigma = caps_temporal, caps_spatial, caps_sigma
        super().__init__(*args, **kwargs)

    def caps_penalty(self, observations: torch.Tensor, next_observations: torch.Tensor) -> torch.Tensor:
        def mu(obs: torch.Tensor) -> torch.Tensor:
            return self.policy.get_distribution(obs).mode()

        here = mu(observations)
        penalty = torch.zeros((), device=here.device)
        if self.caps_temporal:
            successor = mu(next_observations)
            penalty = penalty + self.caps_temporal * torch.linalg.vector_norm(here - successor, dim=1).mean()
        if self.caps_spatial:
            near = mu(observations + self.caps_sigma * torch.randn_like(observations))
            penalty = penalty + self.caps_spatial * torch.linalg.vector_norm(here - near, dim=1).mean()
        return penalty

    def successor_pairs(self, batch_inds: np.ndarray) -> tuple[torch.Tensor, torch.Tensor]:
        """The minibatch's observations that have a successor in the same episode of the rollout,
        and those successors. ``RolloutBuffer.get`` flattens env by env: row i is env
        i // buffer_size at step i % buffer_size."""
        buffer = self.rollout_buffer
        steps, envs = batch_inds % buffer.buffer_size, batch_inds // buffer.buffer_size
        has_successor = steps + 1 < buffer.buffer_size
        has_successor[has_successor] = buffer.episode_starts[steps[has_successor] + 1, envs[has_successor]] == 0
        here = batch_inds[has_successor]
        return (torch.as_tensor(buffer.observations[here], device=self.device),
                torch.as_tensor(buffer.observations[here + 1], device=self.device))

    def train(self) -> None:
        if not (self.caps_temporal or self.caps_spatial):
            super().train()
            return
        # SB3's PPO.train draws minibatches of the rollout, backpropagates their loss, clips the
        # gradient and steps the optimizer; the penalty's gradient, on the same minibatch, is
        # added just before that step (after the clipping) rather than by copying SB3's loop.
        buffer, optimizer = self.rollout_buffer, self.policy.optimizer
        get_samples, step = buffer._get_samples, optimizer.step
        batch: list[np.ndarray] = []

        def samples_and_keep(batch_inds: np.ndarray, *args: Any, **kwargs: Any) -> Any:
            batch[:] = [batch_inds]
            return get_samples(batch_inds, *args, **kwargs)

        def step_with_penalty(*args: Any, **kwargs: Any) -> Any:
            observations, successors = self.successor_pairs(batch[0])
            if len(observations):
                self.caps_penalty(observations, successors).backward()
            return step(*args, **kwargs)

        buffer._get_samples, optimizer.step = samples_and_keep, step_with_penalty  # type: ignore[method-assign]
        try:
            super().train()
        finally:
            del buffer._get_samples, optimizer.step


class ResidualSAC(_PolicyWarmup, SmoothSAC):
    """SAC whose warm-up acts with its policy (see the module docstring)."""


class ResidualTD3(_PolicyWarmup, TD3):
    """TD3 whose warm-up acts with its policy plus its action noise."""


ALGOS: dict[tuple[str, bool], type[BaseAlgorithm]] = {
    ("sac", True): ResidualSAC, ("td3", True): ResidualTD3, ("ppo", True): SmoothPPO,
    ("sac", False): SmoothSAC, ("td3", False): TD3, ("ppo", False): SmoothPPO,
}


def zero_residual(model: BaseAlgorithm) -> None:
    """Make the policy's output exactly zero (the base controller alone) with small exploration."""
    with torch.no_grad():
        if isinstance(model, SAC):
            mu = _submodule(model.actor, "mu", torch.nn.Linear)
            log_std = _submodule(model.actor, "log_std", torch.nn.Linear)
            mu.weight.zero_()
            mu.bias.zero_()
            log_std.weight.zero_()
            log_std.bias.fill_(math.log(INITIAL_RESIDUAL_STD))
        elif isinstance(model, TD3):
            for actor in (model.actor, model.actor_target):
                net = _submodule(actor, "mu", torch.nn.Sequential)
                last = [m for m in net if isinstance(m, torch.nn.Linear)][-1]
                last.weight.zero_()
                last.bias.zero_()
        elif isinstance(model, PPO):
            action_net = _submodule(model.policy, "action_net", torch.nn.Linear)
            action_net.weight.zero_()
            action_net.bias.zero_()
            spread = model.policy.log_std
            assert isinstance(spread, torch.Tensor)  # SB3's PPO policies hold it as a Parameter
            # with gSDE (a (latent, action) matrix) the noise sums over the latent features, each
            # within +-1 under PPO's default Tanh: this bounds its start at INITIAL_RESIDUAL_STD
            features = spread.shape[0] if spread.dim() == 2 else 1
            spread.fill_(math.log(INITIAL_RESIDUAL_STD / math.sqrt(features)))
        else:
            raise TypeError(f"no residual initialization for {type(model).__name__}")


ModuleT = TypeVar("ModuleT", bound=torch.nn.Module)


def _submodule(owner: torch.nn.Module, name: str, cls: type[ModuleT]) -> ModuleT:
    """``owner.name``, checked to be a ``cls``: torch types any submodule as ``Tensor | Module``, and
    SB3 builds other heads under other options (gSDE), which the zero start does not know."""
    module = getattr(owner, name)
    if not isinstance(module, cls):
        raise TypeError(f"no residual initialization for a {type(owner).__name__} whose {name} is a "
                        f"{type(module).__name__} (expected {cls.__name__})")
    return module


class ZeroResidualStart(BaseCallback):
    """At the start of a fresh run (``num_timesteps == 0``), :func:`zero_residual`; a resumed
    run keeps its weights. Used by ``agents.train`` and named by the hyperparameter files for
    rl-zoo3, which builds callbacks from their dotted names."""

    def _on_training_start(self) -> None:
        if self.model.num_timesteps == 0:
            zero_residual(self.model)

    def _on_step(self) -> bool:
        return True
