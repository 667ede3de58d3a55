"""``PipeRobotGains-v0``: a sliding-mode controller inside the env, the agent schedules its gains.

Every control tick the base controller (``antsmc_ndo`` by default) acts on the newest
measurement, as in ``PipeRobotResidual-v0``; the agent adds no torque but scales, per joint,
the base controller's reaching rate, boundary layer and switching gain by ``gain_range ** a``
for ``a`` in [-1, 1], held for the decision period. The torque stays a sliding-mode law with
gains within ``[1 / gain_range, gain_range]`` times the tuned ones, so the agent cannot add
chattering of its own. With a zero action the env reproduces the base controller exactly.
"""

from __future__ import annotations

import functools
from numbers import Real
from typing import Any

import numpy as np
from numpy.typing import NDArray

from agents import _kernel
from agents.residual import BASE_FEATURES, SLIDING_BASES, agent_arrays
from baselines.controllers import ClassicalController, make_controller
from baselines.gains import ControllerGains, gains_from_dict
from pipe_robot_env.core import BatchCore, CoreFactory
from pipe_robot_env.env import PipeRobotEnv, ScenarioLike, entry_point
from pipe_robot_env.kernel import bind
from pipe_robot_env.scenario import Scenario
from pipe_robot_env.vector_env import PipeRobotVectorEnv

DEFAULT_GAIN_RANGE = 3.0
"""The multiplier at a = 1 (its inverse at a = -1). Three times the largest tuned reaching rate
(smc's 68 1/s) is 0.2 per 1 ms tick, still well inside what the tick resolves; the tuned
reaching rates of the rungs differ by a factor of 20, so the default leaves the base
controller's character in place rather than turning one rung into another."""
MAX_GAIN_RANGE = 100.0
GAIN_ACTIONS = ("reaching x", "reaching theta", "boundary layer x", "boundary layer theta",
                "switching x", "switching theta")
"""The entries of the action, in order: the exponent of each multiplier."""


class GainsCore(BatchCore):
    """The plant's batched core with a batched sliding-mode controller inside, whose gains each
    env's action scales."""

    action_entries = GAIN_ACTIONS
    action_meaning = "gain exponents"
    agent: _kernel.Agent
    """The agent's side of the tick (``agents._kernel.Agent``)."""
    gain_arrays: _kernel.Gains
    """The gain-scheduling kernel's own arrays (``agents._kernel.Gains``)."""

    def __init__(self, scenario: Scenario, num_envs: int, full_state: bool = False, base: str = "antsmc_ndo",
                 gain_range: float = DEFAULT_GAIN_RANGE, gains: ControllerGains | None = None,
                 num_threads: int | None = None):
        if base not in SLIDING_BASES:
            raise ValueError(f"base must be one of {', '.join(SLIDING_BASES)} (a sliding-mode controller), "
                             f"got {base!r}")
        if (isinstance(gain_range, bool) or not isinstance(gain_range, Real)
                or not 1.0 < gain_range <= MAX_GAIN_RANGE):
            raise ValueError(f"gain_range must be a number in (1, {MAX_GAIN_RANGE:g}] (the multiplier at a = 1), "
                             f"got {gain_range!r}")
        super().__init__(scenario, num_envs, full_state, num_threads)
        controller = make_controller(base, scenario, num_envs, gains=gains)
        assert isinstance(controller, ClassicalController)  # every sliding base is
        self.base: ClassicalController = controller
        self.gain_range = float(gain_range)
        self.obs_dim = self.plant_obs.shape[1] + 2 * len(BASE_FEATURES)
        self.obs = np.zeros((num_envs, self.obs_dim))
        self.agent = agent_arrays(controller, self.plant_obs.shape[1], gain_range=self.gain_range)
        self.gain_arrays = _kernel.Gains(np.zeros((num_envs, _kernel.N_GAIN_ACTIONS)), self.obs)
        self._bind()

    _BOUND = (*BatchCore._BOUND, "_gains_observe")

    def _bind(self) -> None:
        super()._bind()
        if not hasattr(self, "gain_arrays"):  # the plant's core binds before the gains' arrays exist
            return
        step = _kernel.gains_step_batch_parallel if self.parallel else _kernel.gains_step_batch
        self._bind_step(step, self.plant, self.settings, self.base.arrays, self.agent, self.gain_arrays)
        self._gains_observe = bind(_kernel.observe_env, self.plant, self.base.arrays, self.agent, self.gain_arrays, 0)

    def reset_env(self, i: int, rng: np.random.Generator) -> dict[str, Any]:
        drawn = super().reset_env(i, rng)
        self.base.reset([i])
        self.gain_arrays.previous[i] = 0.0
        _kernel.reset_agent(self.agent, i, self.base.arrays.gains)
        self._gains_observe(self.plant, self.base.arrays, self.agent, self.gain_arrays, i)
        return drawn

    def _extra_fields(self, rows: NDArray[np.int64] | slice | int) -> dict[str, Any]:
        return {"gain_multipliers": self.agent.multipliers[rows].copy()}


def gains_core(base: str = "antsmc_ndo", gain_range: float = DEFAULT_GAIN_RANGE,
               gains: ControllerGains | dict | None = None) -> CoreFactory:
    """What builds a :class:`GainsCore` over ``base`` with its ``gains`` and ``gain_range``, for a
    shell's ``core``."""
    return functools.partial(GainsCore, base=base, gain_range=gain_range,
                             gains=gains_from_dict(gains) if isinstance(gains, dict) else gains)


@entry_point
def PipeRobotGainsEnv(scenario: ScenarioLike = "randomized", *, base: str = "antsmc_ndo",
                      gain_range: float = DEFAULT_GAIN_RANGE, gains: ControllerGains | dict | None = None,
                      **kwargs: Any) -> PipeRobotEnv:
    """
    ## Description

    ``PipeRobot-v0`` (see its docstring for the plant, the reference and the episode end) with
    a sliding-mode base controller inside, ``antsmc_ndo`` by default, acting every 1 ms control
    tick on the newest measurement, as in ``PipeRobotResidual-v0``. The agent adds no torque:
    it schedules the base controller's gains online, within ``[1 / gain_range, gain_range]``
    times the base ones, so the torque stays the sliding-mode law.

    ## Action Space

    ``Box(-1, 1, (6,), float32)``: exponents; each entry sets a multiplier ``gain_range ** a``
    (default ``gain_range = 3``: from 1/3 to 3) on one gain of the base controller, held for
    ``decision_period`` ticks. A zero action is the base controller alone, bit for bit.

    | Num  | Multiplier on                        | Min            | Max        | Unit |
    |------|--------------------------------------|----------------|------------|------|
    | 0, 1 | reaching rate (x, theta)             | 1 / gain_range | gain_range | 1    |
    | 2, 3 | boundary layer phi (x, theta)        | 1 / gain_range | gain_range | 1    |
    | 4, 5 | switching gain (x, theta)            | 1 / gain_range | gain_range | 1    |

    The boundary layer is also the adaptation's dead zone, so it scales both. For
    ``antsmc_ndo`` the switching gain is the adapted k-hat: the multiplier scales it in the
    control law only, not its adaptation (``baselines.layout.G_K_SCALE``).

    ## Observation Space

    ``Box(-3.4e38, 3.4e38, (23,), float32)`` (27 with ``full_state``): as
    ``PipeRobotResidual-v0``'s, the plant's observation and then the base controller's
    ``BASE_FEATURES`` (tracking error on its estimates, sliding variable, disturbance estimate,
    adaptive gain and torque), scaled by its base gains, not the modulated ones (so an entry
    does not jump when the agent changes a gain). Entries 10, 11 (the previous action) hold
    what the plant was last given: the base torque, saturated, / tau_max. A base controller
    driven to a non-finite torque or signal ends the episode (``termination_reason`` the code
    of ``"diverged"``) with the last finite observation.

    ## Rewards

    As ``PipeRobot-v0``'s tracking term; ``reward_effort`` is ``-effort_weight * mean(a^2)``
    over the six entries (zero for the base controller's gains) and ``reward_smoothness``
    ``-smoothness_weight * |a - a_prev|^2``, both on the agent's action.

    ## Arguments

    Those of ``PipeRobot-v0``, plus ``base`` (one of ``smc``, ``ntsmc``, ``ntsmc_ndo``,
    ``antsmc_ndo``), ``gain_range`` (the multiplier at a = 1, in (1, 100], default 3; a large
    one can push the reaching rate past what the 1 ms tick keeps stable) and ``gains`` (the
    base controller's, a ``ControllerGains`` or a mapping; default its shipped tuned gains).
    Info adds ``gain_multipliers`` (6,), the multipliers in effect, in the action's order.
    The env is a ``PipeRobotEnv`` over ``gains_core(base, gain_range, gains)``.

    ## Version History

    * v0: initial version.
    """
    return PipeRobotEnv(scenario, core=gains_core(base, gain_range, gains), **kwargs)


def PipeRobotGainsVectorEnv(num_envs: int = 1, scenario: ScenarioLike = "randomized", *, base: str = "antsmc_ndo",
                            gain_range: float = DEFAULT_GAIN_RANGE, gains: ControllerGains | dict | None = None,
                            **kwargs: Any) -> PipeRobotVectorEnv:
    """The native vector env of ``PipeRobotGains-v0`` (same seeding as ``PipeRobot-v0``'s)."""
    return PipeRobotVectorEnv(num_envs, scenario, core=gains_core(base, gain_range, gains), **kwargs)
