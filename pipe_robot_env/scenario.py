"""Scenarios: what the true plant is, what the controllers are told, and what disturbs them.

A :class:`Scenario` is a frozen tree of dataclasses. Every random quantity is a
:class:`~pipe_robot_env.config.Range` that says whether it is absolute or relative to the
nominal value, and is drawn once per episode in ``reset()``. The named presets, and the
loading of a scenario from a name, a YAML file or a mapping, are in :mod:`pipe_robot_env.presets`.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import dataclass, field
from typing import Any, Literal

from pipe_robot_env.config import Range, check_range, check_value, show, to_dict
from pipe_robot_env.layout import FRICTION_MODELS, FrictionModel
from pipe_robot_env.params import ROBOT_LIMITS, RobotParams, as_float, validate_robot_params

ReferenceKind = Literal["sinusoid", "multisine", "min_jerk", "scan", "excitation", "mixed"]
REFERENCE_KINDS = ("sinusoid", "multisine", "min_jerk", "scan", "excitation")
"""Every reference kind, in the order of their codes (``info["reference_kind"]``)."""
MIXED_REFERENCE_KINDS = REFERENCE_KINDS[:4]
"""The kinds a ``mixed`` reference draws from: tasks; ``excitation`` is for identification."""
HALF_PI = math.pi / 2

# Limits that keep every config physical and its memory bounded; each field's docstring
# states its own. A value past them is refused at construction, naming the field.
MAX_FORCE = 1e5
"""Largest force of any kind [N]: torque limits, friction levels and disturbance forces."""
MAX_TORQUE = 1e4
"""Largest arm torque of any kind [N m]."""
MAX_FRICTION_GAIN = 1e10
"""Largest viscous, bristle stiffness and bristle damping coefficient [SI]."""
MAX_EPISODE_TIME = 3600.0
"""Longest episode [s]. With ``reference.segment_time`` >= 0.2 s this bounds the reference
table to 18,002 segments (0.9 MB per env)."""
MAX_IMPACT_RATE = 1000.0
"""Highest mean impact rate [1/s]."""
MAX_IMPACTS = 10_000
"""Largest mean number of impacts per episode, ``impact_rate * episode_time`` (the impact
table then holds under 11,000 slots, 0.35 MB per env)."""
MAX_FREQUENCY = 50.0
"""Highest reference or disturbance frequency [Hz]."""


def _check_pair(path: str, pair: Any, low: float, highs: tuple[float, float], low_open: bool = False) -> None:
    """A per-joint pair (axial, arm), each in [low, high_j] (or (low, high_j])."""
    if not isinstance(pair, (tuple, list)) or len(pair) != 2:
        raise ValueError(f"{path} must be a pair (axial, arm) of numbers, got {show(pair)}")
    for j in range(2):
        check_value(f"{path}[{j}]", pair[j], low, highs[j], low_open=low_open)


@dataclass(frozen=True)
class NominalParams:
    """The model the controllers are given (docs/model.md section 3): rigid body plus smooth friction F0."""

    robot: RobotParams = field(default_factory=RobotParams)
    """Nominal masses, inertia, CoM, gravity and inclination (the inclination the controller
    is told is the true drawn one plus ``plant.inclination_error``)."""
    coulomb: tuple[float, float] = (20.0, 0.5)
    """Fc of F0 [N, N m], in [0, 1e5] and [0, 1e4]."""
    viscous: tuple[float, float] = (10.0, 0.1)
    """Fv of F0 [N s/m, N m s/rad], in [0, 1e10]."""
    v_eps: float = 0.01
    """Smoothing velocity of tanh in F0 [m/s or rad/s], in (0, 100]."""

    def __post_init__(self) -> None:
        if not isinstance(self.robot, RobotParams):
            raise ValueError(f"nominal.robot must be a RobotParams, got {type(self.robot).__name__}")
        validate_robot_params(self.robot, "nominal.robot")
        _check_pair("nominal.coulomb", self.coulomb, 0.0, (MAX_FORCE, MAX_TORQUE))
        _check_pair("nominal.viscous", self.viscous, 0.0, (MAX_FRICTION_GAIN, MAX_FRICTION_GAIN))
        check_value("nominal.v_eps", self.v_eps, 0.0, 100.0, low_open=True)


@dataclass(frozen=True)
class PlantConfig:
    """Distribution of the true plant's rigid-body parameters, drawn per episode; every draw
    must stay within ``RobotParams``' limits (e.g. masses >= 0.1 kg and 0.01 kg)."""

    m_body: Range = Range.relative(0.0, 0.0)
    """Body mass [kg], draws in [0.1, 1e4]; relative ranges multiply the nominal by (1 + u)."""
    m_arm: Range = Range.relative(0.0, 0.0)
    """Arm mass [kg], draws in [0.01, 1e3]."""
    inertia_arm: Range = Range.relative(0.0, 0.0)
    """Arm inertia about its centre of mass [kg m^2], draws in [0, 100]."""
    l_com: Range = Range.relative(0.0, 0.0)
    """Pivot to arm centre of mass [m], draws in [1e-3, 10]."""
    inclination: Range = Range.relative(0.0, 0.0)
    """True inclination [rad]; must stay in [-pi/2, pi/2]. Use an absolute range for a sweep."""
    inclination_error: Range = Range.fixed(0.0)
    """Told minus true inclination [rad], absolute, in [-pi/4, pi/4]."""


@dataclass(frozen=True)
class FrictionConfig:
    """True friction per joint (axial, arm), docs/model.md section 2. Parameters are (axial [N..], arm [N m..])."""

    model: FrictionModel = "coulomb_viscous"
    """One of ``pipe_robot_env.layout.FRICTION_MODELS``: none, coulomb_viscous, stribeck, lugre."""
    coulomb: tuple[float, float] = (20.0, 0.5)
    """Fc, Coulomb level [N, N m], in [0, 1e5] and [0, 1e4]."""
    static: tuple[float, float] = (30.0, 0.75)
    """Fs, static (break-away) level [N, N m], in [coulomb, 1e5] and [coulomb, 1e4] (Stribeck
    and LuGre)."""
    stribeck_velocity: tuple[float, float] = (1e-3, 1e-3)
    """vs [m/s, rad/s], in (0, 100]."""
    viscous: tuple[float, float] = (10.0, 0.1)
    """Fv = sigma2 [N s/m, N m s/rad], in [0, 1e10]."""
    bristle_stiffness: tuple[float, float] = (2.0e6, 5.0e4)
    """sigma0 [N/m, N m/rad], in (0, 1e10] (LuGre): the classic 1e5 per unit of Coulomb force."""
    bristle_damping: tuple[float, float] = (5.4e3, 47.0)
    """sigma1 [N s/m, N m s/rad], in [0, 1e10] (LuGre): damping ratio 0.5 of the bristle mode."""
    v_eps: float = 5e-3
    """Smoothing of sign(v) for the static models [m/s, rad/s], in (0, 100]. Sharper values make
    the friction's slope near v = 0 too stiff for the default substep on a light arm."""
    scale: Range = Range.relative(0.0, 0.0)
    """Factor on coulomb, static and viscous, relative to the values above; draws in (0, 100]."""

    def __post_init__(self) -> None:
        if self.model not in FRICTION_MODELS:
            raise ValueError(f"friction.model must be one of {', '.join(FRICTION_MODELS)}; got {self.model!r}")
        gains = (MAX_FRICTION_GAIN, MAX_FRICTION_GAIN)
        _check_pair("friction.coulomb", self.coulomb, 0.0, (MAX_FORCE, MAX_TORQUE))
        _check_pair("friction.stribeck_velocity", self.stribeck_velocity, 0.0, (100.0, 100.0), low_open=True)
        _check_pair("friction.viscous", self.viscous, 0.0, gains)
        _check_pair("friction.bristle_stiffness", self.bristle_stiffness, 0.0, gains, low_open=True)
        _check_pair("friction.bristle_damping", self.bristle_damping, 0.0, gains)
        _check_pair("friction.static", self.static, 0.0, (MAX_FORCE, MAX_TORQUE))
        for j in range(2):
            check_value(f"friction.static[{j}]", self.static[j], self.coulomb[j], (MAX_FORCE, MAX_TORQUE)[j])
        check_value("friction.v_eps", self.v_eps, 0.0, 100.0, low_open=True)
        check_range("friction.scale", self.scale, 0.0, 100.0, nominal=1.0, low_open=True)


@dataclass(frozen=True)
class DisturbanceConfig:
    """External wrench tau_ext = (axial force [N], arm torque [N m]); all ranges absolute.

    Disturbances are evaluated once per control tick and held over its substeps.
    """

    constant_x: Range = Range.fixed(0.0)
    """Constant axial force [N], in [-1e5, 1e5]."""
    constant_theta: Range = Range.fixed(0.0)
    """Constant arm torque [N m], in [-1e4, 1e4]."""
    step_x: Range = Range.fixed(0.0)
    """Axial force step [N], switched on at ``step_time``, in [-1e5, 1e5]."""
    step_theta: Range = Range.fixed(0.0)
    """Arm torque step [N m], switched on at ``step_time``, in [-1e4, 1e4]."""
    step_time: Range = Range.fixed(2.0)
    """Time of the steps [s], >= 0."""
    sine_x: Range = Range.fixed(0.0)
    """Amplitude of a sinusoidal axial force [N] (random phase), in [0, 1e5]."""
    sine_theta: Range = Range.fixed(0.0)
    """Amplitude of a sinusoidal arm torque [N m] (random phase), in [0, 1e4]."""
    sine_frequency: Range = Range.fixed(1.0)
    """Frequency of the sinusoids [Hz], in [0, 50]."""
    impact_rate: float = 0.0
    """Mean rate of fluid impacts [1/s] (Poisson arrivals), in [0, 1000], and at most 10,000
    impacts per episode on average (``impact_rate * episode_time``)."""
    impact_x: Range = Range.fixed(0.0)
    """Peak axial force of an impact [N], in [0, 1e5]; the sign is random (flow either way)."""
    impact_theta: Range = Range.fixed(0.0)
    """Peak arm torque of an impact [N m], in [0, 1e4]; random sign."""
    impact_duration: Range = Range(0.02, 0.08)
    """Duration of one half-sine impact pulse [s], in (0, 10]."""
    cable_base: Range = Range.fixed(0.0)
    """Cable drag at the start position [N], in [0, 1e5], opposing the crawler's velocity."""
    cable_gain: Range = Range.fixed(0.0)
    """Growth of cable drag with distance from the start [N/m], in [0, 1e5]."""
    seam_force: Range = Range.fixed(0.0)
    """Peak axial force of a weld seam [N], in [0, 1e5] (seams repeat along the pipe)."""
    seam_spacing: Range = Range.fixed(0.3)
    """Distance between seams [m], > 0; their phase along the pipe is random."""
    seam_width: float = 0.005
    """Half-width of a seam bump [m], > 0."""

    def __post_init__(self) -> None:
        for name in ("constant_x", "step_x"):
            check_range(f"disturbances.{name}", getattr(self, name), -MAX_FORCE, MAX_FORCE)
        for name in ("constant_theta", "step_theta"):
            check_range(f"disturbances.{name}", getattr(self, name), -MAX_TORQUE, MAX_TORQUE)
        for name in ("sine_x", "impact_x", "cable_base", "cable_gain", "seam_force"):
            check_range(f"disturbances.{name}", getattr(self, name), 0.0, MAX_FORCE)
        for name in ("sine_theta", "impact_theta"):
            check_range(f"disturbances.{name}", getattr(self, name), 0.0, MAX_TORQUE)
        check_range("disturbances.step_time", self.step_time, 0.0, math.inf)
        check_range("disturbances.sine_frequency", self.sine_frequency, 0.0, MAX_FREQUENCY)
        check_range("disturbances.impact_duration", self.impact_duration, 0.0, 10.0, low_open=True)
        check_range("disturbances.seam_spacing", self.seam_spacing, 0.0, math.inf, low_open=True)
        check_value("disturbances.impact_rate", self.impact_rate, 0.0, MAX_IMPACT_RATE)
        check_value("disturbances.seam_width", self.seam_width, 0.0, math.inf, low_open=True)
        for name in _ABSOLUTE_DISTURBANCES:
            if getattr(self, name).kind != "absolute":
                raise ValueError(f"disturbances.{name}: kind must be 'absolute' (there is no nominal)")


_ABSOLUTE_DISTURBANCES = tuple(name for name, hint in typing.get_type_hints(DisturbanceConfig).items()
                               if hint is Range)


@dataclass(frozen=True)
class SensorConfig:
    """Encoders: positions only, q_m = quantize(q + noise). Velocities are not measured."""

    noise_x: Range = Range.fixed(1e-5)
    """Standard deviation of the axial encoder noise [m], in [0, 0.1] (the default tracking
    envelope is 0.25 m: noisier encoders measure nothing)."""
    noise_theta: Range = Range.fixed(1e-5)
    """Standard deviation of the arm encoder noise [rad], in [0, 0.1]."""
    resolution_x: float = 0.0
    """Axial quantization step [m], in [0, 0.1] (0: none)."""
    resolution_theta: float = 0.0
    """Arm quantization step [rad], in [0, 0.1] (0: none)."""

    def __post_init__(self) -> None:
        check_range("sensors.noise_x", self.noise_x, 0.0, 0.1)
        check_range("sensors.noise_theta", self.noise_theta, 0.0, 0.1)
        check_value("sensors.resolution_x", self.resolution_x, 0.0, 0.1)
        check_value("sensors.resolution_theta", self.resolution_theta, 0.0, 0.1)


@dataclass(frozen=True)
class ActuatorConfig:
    """Actuators: the action in [-1, 1] is scaled by ``tau_max``, lagged, then saturated."""

    tau_max: tuple[float, float] = (250.0, 12.0)
    """Torque limits [N, N m], in (0, 1e5] and (0, 1e4]; also the action scale and what the
    controllers are told."""
    time_constant: Range = Range.fixed(0.0)
    """First-order lag of the actuators [s], in [0, 1] (0: none)."""

    def __post_init__(self) -> None:
        _check_pair("actuators.tau_max", self.tau_max, 0.0, (MAX_FORCE, MAX_TORQUE), low_open=True)
        check_range("actuators.time_constant", self.time_constant, 0.0, 1.0)


@dataclass(frozen=True)
class ReferenceConfig:
    """Reference trajectories q_d(t) for (x [m], theta [rad]), drawn per episode."""

    kind: ReferenceKind = "sinusoid"
    """sinusoid | multisine | min_jerk (smooth point-to-point) | scan (rust removal: the crawler
    advances in stages while the arm sweeps) | excitation (for system identification: in each
    joint a zero-mean multisine of three components at 1, 2.7 and 6.1 times the frequency,
    always with drawn phases, so both joints move both ways at many speeds and accelerations,
    within the amplitude) | mixed (one of the first four, drawn per episode)."""
    amplitude_x: Range = Range.fixed(0.2)
    """Axial amplitude [m] (sinusoids, point-to-point targets), in [0, 10]."""
    amplitude_theta: Range = Range.fixed(0.5)
    """Arm amplitude [rad] (all kinds), in [0, pi/2]."""
    frequency_x: Range = Range.fixed(0.25)
    """Axial frequency [Hz] (lowest component of a multisine), in [0, 50]."""
    frequency_theta: Range = Range.fixed(0.5)
    """Arm frequency [Hz] (also the scan's sweep), in [0, 50]."""
    random_phase: bool = False
    """Draw the sinusoids' phases uniformly (else zero: the reference starts at the origin)."""
    segment_time: Range = Range.fixed(2.0)
    """Duration of one point-to-point move plus dwell, or of one scan stage [s], >= 0.2."""
    scan_step: Range = Range.fixed(0.1)
    """Crawler advance per scan stage [m], in [0, 10]."""

    def __post_init__(self) -> None:
        if not isinstance(self.random_phase, bool):
            raise ValueError(f"reference.random_phase must be true or false, got {show(self.random_phase)}")
        if self.kind not in (*REFERENCE_KINDS, "mixed"):
            raise ValueError(f"reference.kind must be one of {[*REFERENCE_KINDS, 'mixed']}, got {show(self.kind)}")
        for name in ("amplitude_x", "scan_step"):
            check_range(f"reference.{name}", getattr(self, name), 0.0, 10.0)
        for name in ("frequency_x", "frequency_theta"):
            check_range(f"reference.{name}", getattr(self, name), 0.0, MAX_FREQUENCY)
        check_range("reference.amplitude_theta", self.amplitude_theta, 0.0, HALF_PI)
        check_range("reference.segment_time", self.segment_time, 0.2, math.inf)


@dataclass(frozen=True)
class RewardConfig:
    """Reward = tracking - effort - smoothness - torque variation, each term reported in ``info``."""

    scale_x: float = 0.01
    """Axial error scale [m] of the tracking term exp(-(e/scale)^2), > 0."""
    scale_theta: float = 0.05
    """Arm error scale [rad] of the tracking term, > 0."""
    effort_weight: float = 0.01
    """Weight of the mean squared normalized action, in [0, 1000]."""
    smoothness_weight: float = 0.01
    """Weight of the squared change of the normalized action, in [0, 1000]."""
    torque_variation_weight: float = 0.0
    """Weight of the applied torques' total variation over the step's ticks, each joint's
    divided by its limit (the chattering metric's measure, at 1 kHz), in [0, 1000]."""
    quadratic_weight: float = 0.0
    """Weight of the tracking term's bounded quadratic part, 1 - mean_j min((e_j/scale_j)^2,
    R^2) / R^2 with R = 10 scales (``kernel.QUADRATIC_REACH``), in [0, 1000]: where the exp term is flat
    (errors of a few scales, as at an episode's start) it keeps the squared error's slope,
    and it stays in [0, 1], so an early end still never pays."""

    def __post_init__(self) -> None:
        check_value("reward.scale_x", self.scale_x, 0.0, math.inf, low_open=True)
        check_value("reward.scale_theta", self.scale_theta, 0.0, math.inf, low_open=True)
        check_value("reward.effort_weight", self.effort_weight, 0.0, 1000.0)
        check_value("reward.smoothness_weight", self.smoothness_weight, 0.0, 1000.0)
        check_value("reward.torque_variation_weight", self.torque_variation_weight, 0.0, 1000.0)
        check_value("reward.quadratic_weight", self.quadratic_weight, 0.0, 1000.0)


@dataclass(frozen=True)
class Scenario:
    """Everything an episode needs: plant distribution, nominal model, friction, disturbances,
    sensors, actuators, reference, timing, failure envelope and reward."""

    name: str = "custom"
    """Identifier (presets use their key)."""
    description: str = ""
    """One line on what the scenario tests."""
    nominal: NominalParams = field(default_factory=NominalParams)
    plant: PlantConfig = field(default_factory=PlantConfig)
    friction: FrictionConfig = field(default_factory=FrictionConfig)
    disturbances: DisturbanceConfig = field(default_factory=DisturbanceConfig)
    sensors: SensorConfig = field(default_factory=SensorConfig)
    actuators: ActuatorConfig = field(default_factory=ActuatorConfig)
    reference: ReferenceConfig = field(default_factory=ReferenceConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    initial_error_x: Range = Range.fixed(0.0)
    """Initial position error x(0) - x_d(0) [m], absolute, in [-1, 1]; the robot starts at rest."""
    initial_error_theta: Range = Range.fixed(0.0)
    """Initial arm error [rad], absolute, in [-pi, pi]."""
    episode_time: float = 10.0
    """Episode length [s] (truncation), in (0, 3600]: the reference and impact tables grow with
    it (see ``MAX_EPISODE_TIME``)."""
    control_dt: float = 1e-3
    """Control tick [s], in [1e-5, 0.1]."""
    substeps: int = 10
    """Plant integration substeps per control tick, in [1, 1000]."""
    decision_period: int = 10
    """Control ticks an action is held for (10: the agent decides at 100 Hz), >= 1."""
    envelope_x: float = 0.25
    """Tracking envelope on |x - x_d| [m]: leaving it terminates the episode, > 0."""
    envelope_theta: float = 1.0
    """Tracking envelope on |theta - theta_d| [rad], > 0."""

    def __post_init__(self) -> None:
        for name, cls in _SECTIONS.items():
            if not isinstance(getattr(self, name), cls):
                raise ValueError(f"{name} must be a {cls.__name__}, got {show(getattr(self, name))}")
        for name in ("name", "description"):
            if not isinstance(getattr(self, name), str):
                raise ValueError(f"{name} must be a string, got {show(getattr(self, name))}")
        robot = self.nominal.robot
        for name in ("m_body", "m_arm", "inertia_arm", "l_com"):
            low, high, _ = ROBOT_LIMITS[name]
            check_range(f"plant.{name}", getattr(self.plant, name), low, high, nominal=as_float(getattr(robot, name)))
        check_range("plant.inclination", self.plant.inclination, -HALF_PI, HALF_PI,
                    nominal=as_float(robot.inclination))
        check_range("plant.inclination_error", self.plant.inclination_error, -HALF_PI / 2, HALF_PI / 2)
        check_range("initial_error_x", self.initial_error_x, -1.0, 1.0)
        check_range("initial_error_theta", self.initial_error_theta, -math.pi, math.pi)
        check_value("episode_time", self.episode_time, 0.0, MAX_EPISODE_TIME, low_open=True)
        check_value("control_dt", self.control_dt, 1e-5, 0.1)
        check_value("substeps", self.substeps, 1, 1000, integer=True)
        check_value("decision_period", self.decision_period, 1, math.inf, integer=True)
        check_value("envelope_x", self.envelope_x, 0.0, math.inf, low_open=True)
        check_value("envelope_theta", self.envelope_theta, 0.0, math.inf, low_open=True)
        impacts = self.disturbances.impact_rate * self.episode_time
        if impacts > MAX_IMPACTS:
            raise ValueError(
                f"disturbances.impact_rate: at most {MAX_IMPACTS} impacts per episode on average, but "
                f"impact_rate * episode_time = {self.disturbances.impact_rate:g} * {self.episode_time:g} s "
                f"= {impacts:g}"
            )
        if self.episode_ticks < self.decision_period:
            raise ValueError(
                f"episode_time must hold at least one decision period ({self.decision_period} ticks), "
                f"got {self.episode_ticks} ticks"
            )

    @property
    def episode_ticks(self) -> int:
        return int(round(self.episode_time / self.control_dt))

    @property
    def max_episode_steps(self) -> int:
        return -(-self.episode_ticks // self.decision_period)

    def replace(self, **changes: Any) -> Scenario:
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        return to_dict(self)  # type: ignore[no-any-return]


_SECTIONS = {"nominal": NominalParams, "plant": PlantConfig, "friction": FrictionConfig,
             "disturbances": DisturbanceConfig, "sensors": SensorConfig, "actuators": ActuatorConfig,
             "reference": ReferenceConfig, "reward": RewardConfig}
