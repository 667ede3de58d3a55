"""``PipeRobotResidual-v0``: the paper's controller inside the env, the agent adds a residual.

Every control tick the base controller (``antsmc_ndo`` by default) acts on the newest
measurement; the agent's action in [-1, 1]^2, held for the decision period, is a residual
torque ``a * residual_scale * tau_max`` added before saturation. The base controller's
observers, anti-windup and adaptive-gain freeze all see the saturated sum, which is what the
actuators apply. With a zero action the env reproduces the base controller exactly.
"""

from __future__ import annotations

import functools
import math
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from agents import _kernel
from agents import layout as A
from baselines import layout as B
from baselines.controllers import ClassicalController, kernel_rungs, make_controller
from baselines.gains import ControllerGains, gains_from_dict
from pipe_robot_env.core import PLANT_ACTIONS, BatchCore, CoreFactory
from pipe_robot_env.env import PipeRobotEnv, ScenarioLike, entry_point
from pipe_robot_env.kernel import Plant, bind
from pipe_robot_env.scenario import Scenario
from pipe_robot_env.vector_env import PipeRobotVectorEnv

DEFAULT_RESIDUAL_SCALE = 0.2
"""Residual torque at |a| = 1, as a fraction of tau_max: large enough to correct the base
controller's errors (its steady torques are a few percent of the limits), small enough that a
poor policy cannot take the robot far from what the base controller does."""
MAX_BOUNDARY_LAYER_RANGE = 10.0
"""The largest ``boundary_layer_range``: a tenth of the tuned boundary layer already chatters
several times as much, and ten times it tracks no better than a far weaker controller."""
MAX_BOUNDARY_LAYER_HOLD = 10_000
"""The longest ``boundary_layer_hold`` [decisions]: longer than any episode at 200 Hz decisions."""
BOUNDARY_LAYER_ACTIONS = ("boundary layer x", "boundary layer theta")
"""The action's entries after the residual's with ``boundary_layer_range``: exponents of the
multipliers on the base controller's boundary layers."""
SLIDING_BASES = ("smc", "ntsmc", "ntsmc_ndo", "antsmc_ndo")
"""The base controllers with a sliding surface: those whose gains a gains agent, and whose
boundary layers a residual agent with ``boundary_layer_range``, can scale."""
ESTIMATE_VELOCITY_SCALES = (_kernel.ESTIMATE_VELOCITY_SCALE_X, _kernel.ESTIMATE_VELOCITY_SCALE_THETA)
"""What the observation divides the estimated velocity errors by (with ``estimator``) [m/s, rad/s]."""
BASE_FEATURES = ("error", "sliding", "d_hat", "k_hat", "tau_base")
"""Observation entries after the plant's, each a pair (axial, arm): the base controller's
tracking error on its estimates (scaled like the plant's error), sliding variable / phi,
disturbance estimate / tau_max, adaptive gain / k_max and its own torque / tau_max."""


def decay_per_tick(frequency: float | None, dt: float, name: str) -> float:
    """exp(-2 pi f dt), a first-order filter's decay per tick at ``frequency`` [Hz] (0 for None),
    refused in one line naming the option ``name`` beyond the control rate's Nyquist."""
    if frequency is None:
        return 0.0
    if isinstance(frequency, bool) or not isinstance(frequency, (int, float)) or not 0.0 < frequency <= 0.5 / dt:
        raise ValueError(f"{name} must be None or a frequency in (0, {0.5 / dt:g}] Hz (the control "
                         f"rate's Nyquist), got {frequency!r}")
    return math.exp(-2.0 * math.pi * frequency * dt)


Estimator = Literal["alpha-beta", "observer"]
ESTIMATORS: tuple[str, ...] = typing.get_args(Estimator)
"""State estimators the residual agent can observe: a critically damped alpha-beta filter on
the encoders, aided by the reference's acceleration; or a twin of the base controller's
observers (high-gain and disturbance, on the nominal model, driven by the applied torque) with
the high-gain observer's poles at the estimator's bandwidth."""
POLICY_ENTRIES = ("required", "null")
"""How ``policy.yaml`` holds an option (its field's metadata ``policy``): with a value, for a
residual agent (required); or null when unset, or when the option it needs is unset (null).
Every description holds every entry, null for an agent of another env. An option without one
is a training reward's weight, which a trained agent's actions do not depend on."""


def _option(default: Any, *, within: str | tuple[Any, ...] | None = None, unit: str = "",
            policy: str | None = None, needs: tuple[str, str] | None = None) -> Any:
    """A field of :class:`ResidualOptions`: ``within`` its interval (``"(0, 1]"``; ``inf`` for no
    bound) or choices, ``unit`` said after it in messages, ``policy`` how ``policy.yaml`` holds it
    (``POLICY_ENTRIES``), ``needs`` (another option, why): away from its default it needs that one set."""
    assert policy is None or policy in POLICY_ENTRIES
    return field(default=default, metadata={"within": within, "unit": unit, "policy": policy, "needs": needs})


@dataclass(frozen=True)
class ResidualOptions:
    """The residual agent's options, each defined once: its default and range here, checked when
    made (a one-line ``ValueError`` naming the option and what it may be); ``pipe-robot train``'s
    flags come from the fields (``TrainConfig.residual``, see ``agents.flags``), and
    :meth:`to_description` and :meth:`from_description` write and read their entries of
    ``policy.yaml``. The frequencies are checked against the control rate's Nyquist where the
    rate is known (:meth:`residual_keep`, :meth:`estimator_setup`)."""

    residual_scale: float = _option(DEFAULT_RESIDUAL_SCALE, within="(0, 1]", unit=" (a fraction of tau_max)",
                                    policy="required")
    """Residual torque at |a| = 1 as a fraction of tau_max (residual env only)."""
    residual_cutoff: float | None = _option(None, within="(0, inf)", unit=" [Hz]", policy="null")
    """Low-pass cutoff [Hz] of the residual torque, tick by tick (residual env only; unset: none)."""
    residual_filter_order: int = _option(1, within=(1, 2), policy="null",
                                         needs=("residual_cutoff", "the frequency of both stages"))
    """First-order stages of the residual's low-pass in cascade, 1 or 2, each at residual_cutoff
    (residual env with a cutoff only): 2 falls off at 40 dB a decade above the cutoff."""
    residual_variation_weight: float = _option(0.0, within="[0, 1000]")
    """Weight of the residual torque's own total variation at 1 kHz, each joint / tau_max, in the
    training reward (residual env only): the part of the chattering metric the agent adds, free
    of the base controller's noise-driven chatter that torque_variation_weight also counts."""
    chattering_ratio_weight: float = _option(0.0, within="[0, 1000]")
    """Weight of the chattering ratio in the training reward (residual env only): each decision's
    applied-torque variation over the base controller's rate alone on the same episode (run at
    each reset), so that variation costs more where the base hardly chatters, as in the
    benchmark's per-episode ratio. The agent then also observes the base's running chattering
    rate, to tell a quiet episode from a noisy one."""
    estimator_bandwidth: float | None = _option(None, within="(0, inf)", unit=" [Hz]", policy="null")
    """Bandwidth [Hz] of a state estimator whose estimates the residual agent also observes: an
    alpha-beta filter on the encoders at 1 kHz, aided by the reference's acceleration (residual
    env only; unset: none). Velocities are not measured, and the base controller's high-gain
    observer passes much of the sensor noise through."""
    estimator: Estimator = _option("alpha-beta", within=ESTIMATORS, policy="null",
                                   needs=("estimator_bandwidth", "its poles' frequency"))
    """Which state estimator runs at estimator_bandwidth: the alpha-beta filter, or a twin of the
    base controller's observers (high-gain and disturbance, on the nominal model, driven by the
    applied torque) with the high-gain observer's poles at that bandwidth."""
    boundary_layer_range: float | None = _option(None, within=f"(1, {MAX_BOUNDARY_LAYER_RANGE:g}]",
                                                 unit=" (the multiplier on the base controller's boundary layers "
                                                      "at |a| = 1)", policy="null")
    """The multiplier on the base controller's boundary layers at |a| = 1, in (1, 10] (residual
    env only; unset: none): the action gains two exponents, one a joint, that widen or narrow
    the base's boundary layer by up to this factor, besides the residual torque. A wider layer
    chatters less and tracks less tightly; with a chattering term in the reward the agent can
    trade the two where it pays."""
    boundary_layer_hold: int = _option(1, within=f"[1, {MAX_BOUNDARY_LAYER_HOLD}]", unit=" (decisions)",
                                       policy="null", needs=("boundary_layer_range", "the layers it holds"))
    """Decisions each boundary-layer choice holds, in [1, 10000] (with boundary_layer_range): the
    exponents act at every this-th decision of an episode and are ignored in between, so that
    exploration holds a layer long enough to show what it costs in accuracy."""

    def __post_init__(self) -> None:
        hints = typing.get_type_hints(ResidualOptions)
        for f in fields(self):
            value = getattr(self, f.name)
            _check_option(f.name, value, hints[f.name], f.metadata["within"], f.metadata["unit"])
            if value is not None:  # a float option given as an int is a float: the kernel's types stay the same
                object.__setattr__(self, f.name, _plain(value, hints[f.name]))
        for f in fields(self):
            needs = f.metadata["needs"]
            if needs is not None and getattr(self, f.name) != f.default and getattr(self, needs[0]) is None:
                raise ValueError(f"{f.name} {getattr(self, f.name)} needs {needs[0]} set ({needs[1]})")

    @property
    def observes_chattering_rate(self) -> bool:
        """Whether the agent observes its base controller's running chattering rate (trained with
        the chattering ratio)."""
        return self.chattering_ratio_weight > 0.0

    def changed(self) -> tuple[str, ...]:
        """The options away from their defaults, in field order."""
        return tuple(f.name for f in fields(self) if getattr(self, f.name) != f.default)

    def check_rates(self, dt: float) -> None:
        """Refuse, in one line, a frequency beyond the Nyquist of a control period ``dt``."""
        for name in ("residual_cutoff", "estimator_bandwidth"):
            decay_per_tick(getattr(self, name), dt, name)

    def residual_keep(self, dt: float) -> float:
        """The per-tick decay of the residual torque's low-pass filter at a control period ``dt``
        (0: no filter), refused beyond its Nyquist."""
        return decay_per_tick(self.residual_cutoff, dt, "residual_cutoff")

    def estimator_setup(self, dt: float, base_gains: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
        """The alpha-beta discount per tick (0: none) and the observer estimator's gain row ((0,):
        none) at a control period ``dt`` over a base controller's gain row: its observers' with
        eps = 1 / (2 pi bandwidth), the double pole of s^2 + a1 s + a2 / eps at the default a1 = 2,
        a2 = 1. Refused in one line beyond the control rate's Nyquist."""
        discount = decay_per_tick(self.estimator_bandwidth, dt, "estimator_bandwidth")
        if self.estimator == "alpha-beta" or self.estimator_bandwidth is None:
            return discount, np.empty(0)
        row = np.array(base_gains, dtype=np.float64)
        row[B.G_EPS] = 1.0 / (2.0 * math.pi * self.estimator_bandwidth)
        return 0.0, row

    @classmethod
    def from_kwargs(cls, options: ResidualOptions | None, kwargs: dict[str, Any]) -> ResidualOptions:
        """``options`` (None: the defaults) with the keyword arguments named as its fields taken out
        of ``kwargs`` (a Gymnasium env's flat keywords, as ``gym.make`` and rl-zoo3 give them)."""
        given = {f.name: kwargs.pop(f.name) for f in fields(cls) if f.name in kwargs}
        return replace(options or cls(), **given)

    def to_description(self) -> dict[str, Any]:
        """The entries of a residual agent's ``policy.yaml`` (see ``POLICY_ENTRIES``), in field order."""
        return {f.name: None if f.metadata["needs"] is not None and getattr(self, f.metadata["needs"][0]) is None
                else getattr(self, f.name) for f in fields(self) if f.metadata["policy"] is not None}

    def training_entries(self) -> dict[str, Any]:
        """The options ``policy.yaml`` does not hold (the training reward's weights), for its record
        of the training."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.metadata["policy"] is None}

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """Every option's name, in field order."""
        return tuple(f.name for f in fields(cls))

    @classmethod
    def null_description(cls) -> dict[str, None]:
        """The entries of ``policy.yaml``, all null, as an agent of another env holds them."""
        return dict.fromkeys(cls.policy_entries())

    @classmethod
    def policy_entries(cls) -> tuple[str, ...]:
        """The options ``policy.yaml`` holds."""
        return tuple(f.name for f in fields(cls) if f.metadata["policy"] is not None)

    @classmethod
    def from_description(cls, description: Mapping[str, Any], where: Any = None) -> ResidualOptions:
        """The options a residual agent's ``policy.yaml`` records, each entry present (null: unset,
        or the default of one whose needed option is unset), the training reward's weights at
        their defaults; refused in one line naming the entry (after ``where``, when given)."""
        prefix = "" if where is None else f"{where}: "
        values = {}
        for f in fields(cls):
            if f.metadata["policy"] is None:
                continue
            value = description[f.name]
            if value is None and f.metadata["policy"] == "required":
                raise ValueError(f"{prefix}{f.name} must be given for a residual agent")
            if value is not None:
                values[f.name] = value
        try:
            return cls(**values)
        except ValueError as err:
            raise ValueError(f"{prefix}{err}") from None


def _check_option(name: str, value: Any, hint: Any, within: str | tuple[Any, ...] | None, unit: str) -> None:
    """Refuse ``value`` of option ``name`` outside ``within`` in one line."""
    optional = type(None) in typing.get_args(hint)
    if value is None and optional:
        return
    prefix = "None or " if optional else ""
    if isinstance(within, tuple):
        if isinstance(value, bool) or value not in within:
            raise ValueError(f"{name} must be {prefix}one of {', '.join(map(str, within))}{unit}, got {value!r}")
        return
    assert isinstance(within, str)
    integer = hint is int
    low_text, high_text = within[1:-1].split(", ")
    low, high = float(low_text), float(high_text)
    kinds = (int,) if integer else (int, float)
    if (isinstance(value, bool) or not isinstance(value, kinds)
            or not (low < value if within[0] == "(" else low <= value)
            or not (value < high if within[-1] == ")" else value <= high)):
        kind = "an integer" if integer else "a number"
        where = f"{'>' if within[0] == '(' else '>='} {low_text}" if high == math.inf else f"in {within}"
        raise ValueError(f"{name} must be {prefix}{kind} {where}{unit}, got {value!r}")


def _plain(value: Any, hint: Any) -> Any:
    """``value`` (checked) as its option's type, a float for a float option given as an int."""
    kind = next((t for t in (bool, int, float) if t is hint or t in typing.get_args(hint)), None)
    return value if kind is None else kind(value)


def agent_arrays(base: ClassicalController, plant_obs_dim: int, options: ResidualOptions | None = None, *,
                 gain_range: float = 0.0, chattering_rate: bool = False) -> _kernel.Agent:
    """The arrays of an agent's side of the tick (``agents._kernel.Agent``) over the base
    controller ``base`` (its envs, at its control period) and the plant's observations of
    ``plant_obs_dim`` entries: a residual agent's with ``options`` (the defaults if None; a
    frequency beyond the control rate's Nyquist is refused in one line), or with ``gain_range``
    > 0 a gains agent's. ``chattering_rate``: whether the agent observes its base controller's
    running chattering rate."""
    options = options or ResidualOptions()
    n, dt = base.num_envs, base.dt
    discount, observer_gains = options.estimator_setup(dt, base.arrays.gains)
    return _kernel.Agent(
        scale=0.0 if gain_range else options.residual_scale, keep=options.residual_keep(dt),
        stages=options.residual_filter_order, boundary_layer_range=options.boundary_layer_range or 0.0,
        boundary_layer_hold=options.boundary_layer_hold, gain_range=float(gain_range), estimator_discount=discount,
        dt=dt, observer_gains=observer_gains, observing=observer_gains.size > 0, chattering_rate=chattering_rate,
        state=np.zeros((n, A.AG_SIZE)), rows=np.tile(base.arrays.gains, (n, 1)),
        multipliers=np.ones((n, A.N_GAIN_ACTIONS)), seen=np.zeros((n, plant_obs_dim)))


class ResidualCore(BatchCore):
    """The plant's batched core with a batched base controller inside."""

    def __init__(self, scenario: Scenario, num_envs: int, full_state: bool = False, base: str = "antsmc_ndo",
                 gains: ControllerGains | None = None, num_threads: int | None = None,
                 options: ResidualOptions | None = None):
        if base not in kernel_rungs():
            # the env fuses the base's law with the plant in one Numba kernel: an MPC's QP solve cannot be in it
            raise ValueError(f"base must be one of {', '.join(kernel_rungs())} (a rung of the Numba control kernel), "
                             f"got {base!r}")
        self.options = options or ResidualOptions()
        self.options.check_rates(scenario.control_dt)  # refused before anything is built
        self.boundary_layer_range = self.options.boundary_layer_range
        if self.boundary_layer_range is not None:
            self.action_entries = (*PLANT_ACTIONS, *BOUNDARY_LAYER_ACTIONS)
            self.action_meaning = "residual torques and boundary-layer exponents"
        super().__init__(scenario, num_envs, full_state, num_threads)
        if self.boundary_layer_range is not None and base not in SLIDING_BASES:
            raise ValueError(f"boundary_layer_range needs a base with a boundary layer ({', '.join(SLIDING_BASES)}), "
                             f"got {base!r}")
        controller = make_controller(base, scenario, num_envs, gains=gains)
        assert isinstance(controller, ClassicalController)  # every kernel rung is
        self.base: ClassicalController = controller
        self.obs_dim = (self.plant_obs.shape[1] + 2 * len(BASE_FEATURES)
                        + (_kernel.N_ESTIMATE if self.options.estimator_bandwidth is not None else 0)
                        + (_kernel.N_CHATTER_RATE if self.options.observes_chattering_rate else 0))
        self.obs = np.zeros((num_envs, self.obs_dim))
        self.agent = agent_arrays(controller, self.plant_obs.shape[1], self.options,
                                  chattering_rate=self.options.observes_chattering_rate)
        """The agent's side of the tick (``agents._kernel.Agent``)."""
        self.residual = _kernel.Residual(self.options.residual_variation_weight,
                                         self.options.chattering_ratio_weight, np.zeros((num_envs, 2)),
                                         np.ones(num_envs), self.obs)
        # the chattering ratio's denominator: each episode replayed with the base controller alone
        self._alone: tuple[Plant, Any] | None = None
        if self.options.observes_chattering_rate:
            rows: list[Any] = [np.zeros_like(array[:1]) for array in self.plant]
            self._alone = (Plant(*rows), make_controller(base, scenario, 1, gains=gains))
        self._bind()

    _BOUND = (*BatchCore._BOUND, "_residual_observe")

    def _bind(self) -> None:
        super()._bind()
        if not hasattr(self, "residual"):  # the plant's core binds before the residual's arrays exist
            return
        step = _kernel.residual_step_batch_parallel if self.parallel else _kernel.residual_step_batch
        self._bind_step(step, self.plant, self.settings, self.base.arrays, self.agent, self.residual)
        self._residual_observe = bind(_kernel.observe_env, self.plant, self.base.arrays, self.agent, self.residual, 0)

    def reset_env(self, i: int, rng: np.random.Generator) -> dict[str, Any]:
        drawn = super().reset_env(i, rng)
        self.base.reset([i])
        self.residual.previous[i] = 0.0
        _kernel.reset_agent(self.agent, i, self.base.arrays.gains)
        if self._alone is not None:
            self.residual.base_rate[i] = self._base_alone_rate(i)
        self._residual_observe(self.plant, self.base.arrays, self.agent, self.residual, i)
        return drawn

    def _base_alone_rate(self, i: int) -> float:
        """Env i's freshly drawn episode run to its end with the base controller alone, on a copy
        of its rows (the same noise stream): its applied torque's variation per tick."""
        assert self._alone is not None
        plant, base = self._alone
        for copy, array in zip(plant, self.plant, strict=True):
            copy[0] = array[i]
        base.reset([0])
        first = self.settings._replace(decision_period=1)
        rest = self.settings._replace(decision_period=self.settings.episode_ticks)
        return float(_kernel.base_alone_rate(plant, first, rest, base.arrays))

    def _extra_fields(self, rows: NDArray[np.int64] | slice | int) -> dict[str, Any]:
        c = self.base.state[rows]
        fields = {"tau_residual": np.array(c[..., B.C_EXTRA : B.C_EXTRA + 2]),
                  "tau_base": c[..., B.C_TAU : B.C_TAU + 2] - c[..., B.C_EXTRA : B.C_EXTRA + 2]}
        if self.boundary_layer_range is not None:
            fields["boundary_layer_multipliers"] = boundary_layer_multipliers(self.agent.rows[rows],
                                                                              self.base.arrays.gains)
        return fields


def boundary_layer_multipliers(rows: NDArray[np.float64], base_gains: NDArray[np.float64]) -> NDArray[np.float64]:
    """The multipliers (..., 2) on the boundary layers (x, theta) that gain rows ``rows`` (..., G_SIZE)
    apply to the base controller's gain row ``base_gains``."""
    phi = slice(B.G_PHI, B.G_PHI + 2)
    return rows[..., phi] / base_gains[phi]


def residual_core(base: str = "antsmc_ndo", gains: ControllerGains | dict | None = None,
                  options: ResidualOptions | None = None) -> CoreFactory:
    """What builds a :class:`ResidualCore` over ``base`` with its ``gains`` and ``options``, for a
    shell's ``core``."""
    return functools.partial(ResidualCore, base=base, options=options,
                             gains=gains_from_dict(gains) if isinstance(gains, dict) else gains)


@entry_point
def PipeRobotResidualEnv(scenario: ScenarioLike = "randomized", *, base: str = "antsmc_ndo",
                         gains: ControllerGains | dict | None = None, options: ResidualOptions | None = None,
                         **kwargs: Any) -> PipeRobotEnv:
    """
    ## Description

    ``PipeRobot-v0`` (see its docstring for the plant, the reference and the episode end) with
    a base controller inside, ``antsmc_ndo`` by default, acting every 1 ms control tick on the
    newest measurement. The agent corrects it with a residual torque.

    ## Action Space

    ``Box(-1, 1, (2,), float32)``: the residual ``a * residual_scale * tau_max`` [N, N m],
    held for ``decision_period`` ticks and added to the base torque before saturation. A zero
    action is the base controller alone, bit for bit.

    With ``boundary_layer_range`` (r), ``Box(-1, 1, (4,), float32)``: the residual, then two
    exponents that set the base controller's boundary layers phi (x, theta) to ``r ** a``
    times its own, held for the same period, or for ``boundary_layer_hold`` decisions (the
    exponents then act at every ``boundary_layer_hold``-th decision of the episode, from its
    first, and are ignored in between: a layer held long enough to show what it costs). The
    boundary layer is also the adaptation's dead zone, so it scales both; the observation's
    sliding variable stays scaled by the base's own phi. A sliding-mode law with a wider
    layer chatters less and tracks less tightly: the agent can trade the two episode by
    episode, and win accuracy back with the residual.

    ## Observation Space

    ``Box(-3.4e38, 3.4e38, (23,), float32)`` (27 with ``full_state``; more with the options
    below): the observation of
    ``PipeRobot-v0`` (entries 0-12, or 0-16 with ``full_state``), then the base controller's
    signals as its last tick left them (all zero before its first tick), from index
    ``b = 13`` (``b = 17`` with ``full_state``):

    | Num        | Observation                                        | Scaling            |
    |------------|----------------------------------------------------|--------------------|
    | b, b+1     | tracking error on its estimates, qh - q_d          | / (1 cm, 0.05 rad) |
    | b+2, b+3   | sliding variable s                                 | / phi              |
    | b+4, b+5   | disturbance estimate d-hat                         | / tau_max          |
    | b+6, b+7   | adaptive switching gain k-hat                      | / k_max            |
    | b+8, b+9   | its own torque, before the residual and saturation | / tau_max          |

    With ``estimator_bandwidth``, four entries follow, from ``b + 10``: a state estimator's
    tracking errors (x and theta, scaled as the plant's error) and velocity errors (/ 0.1 m/s,
    / 0.5 rad/s). With ``estimator="alpha-beta"`` (the default) it is a critically damped
    alpha-beta filter on the encoders, run every tick (alpha = 1 - d^2, beta = (1 - d)^2, d =
    exp(-2 pi f dt)), whose prediction follows the reference's acceleration; it starts from the
    first measurement at rest. With ``estimator="observer"`` it is a twin of the base
    controller's observers (the high-gain observer and the disturbance observer, on the nominal
    model, fed the measurement and the applied torque every tick) whose high-gain observer has
    its poles at f (eps = 1 / (2 pi f)) instead of the base's. With
    ``chattering_ratio_weight`` > 0, one entry follows last: the base controller's own torque
    variation per tick in the episode so far (each joint / the tau_max of its gains), with a
    prior worth 0.1 s at antsmc_ndo's median rate, / that rate. It tells the agent how quiet the
    episode is, which the ratio's weighting depends on.

    Entries 10, 11 (the previous action) hold what the plant was last given: the base torque
    plus the residual, saturated, / tau_max. A base controller driven to a non-finite torque
    or signal ends the episode
    (``termination_reason`` the code of ``"diverged"``) with the last finite observation.

    ## Rewards

    As ``PipeRobot-v0``'s tracking term; the effort and smoothness terms are on the residual
    (not on the boundary-layer exponents, whose cost is what they do to the torque: the
    chattering ratio below measures it).
    The smoothness term also takes ``residual_variation_weight`` times the residual torque's
    total variation over the decision's ticks (each joint / tau_max): the chattering metric's
    measure of what the agent adds, without the base controller's own chatter in it. And it
    takes ``chattering_ratio_weight`` times the decision's chattering ratio: the applied torque's
    total variation per tick over the decision, divided by the base controller's alone over
    the same episode. The benchmark compares chattering as a ratio per episode, so a given
    variation counts for more in an episode where the base controller hardly chatters. At each
    reset the env runs the drawn episode to its end with the base controller alone, on a copy
    (the same noise), for that denominator: the benchmark's chattering of the base on that
    episode, / 1000, which the agent cannot change.

    ## Arguments

    Those of ``PipeRobot-v0``, plus ``base`` (a classical controller's registry name), ``gains``
    (the base controller's, a ``ControllerGains`` or a mapping) and ``options``, a
    :class:`ResidualOptions` (default: its defaults), whose fields may also be given as keywords
    of their own (over ``options``'s): ``residual_scale`` (fraction of tau_max at |a| = 1, in
    (0, 1], default 0.2), ``residual_cutoff`` (None, the default, or a frequency [Hz] up to the
    control rate's Nyquist: the residual torque then follows the held action through a
    first-order low-pass, tick by tick, so the agent's decisions reach the actuators as ramps
    rather than steps), ``residual_filter_order`` (1, the default, or 2: two such stages in
    cascade, each at ``residual_cutoff``, a critically damped filter that falls off at 40 dB a
    decade instead of 20), ``residual_variation_weight`` and ``chattering_ratio_weight`` (each
    in [0, 1000], default 0: see Rewards) and ``estimator_bandwidth`` (None, the default, or a
    frequency [Hz] up to the control rate's Nyquist) and ``estimator`` (``"alpha-beta"`` or
    ``"observer"``): see Observation Space; ``boundary_layer_range`` (None, the default, or a
    number in (1, 10]) and ``boundary_layer_hold`` (1, the default, up to 10000 decisions): see
    Action Space. Info adds ``tau_base`` and ``tau_residual`` (the torque added at the last
    tick), and with ``boundary_layer_range`` ``boundary_layer_multipliers`` (2,), the
    multipliers on the base's boundary layers in effect. The env is a ``PipeRobotEnv`` over
    ``residual_core(base, gains, options)``.

    ## Version History

    * v0: initial version.
    """
    options = ResidualOptions.from_kwargs(options, kwargs)  # the options' own keywords, taken out of kwargs
    return PipeRobotEnv(scenario, core=residual_core(base, gains, options), **kwargs)


def PipeRobotResidualVectorEnv(num_envs: int = 1, scenario: ScenarioLike = "randomized", *, base: str = "antsmc_ndo",
                               gains: ControllerGains | dict | None = None, options: ResidualOptions | None = None,
                               **kwargs: Any) -> PipeRobotVectorEnv:
    """The native vector env of ``PipeRobotResidual-v0`` (same seeding as ``PipeRobot-v0``'s)."""
    options = ResidualOptions.from_kwargs(options, kwargs)
    return PipeRobotVectorEnv(num_envs, scenario, core=residual_core(base, gains, options), **kwargs)

