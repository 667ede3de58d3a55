"""Typed, validated gain sets of the observers and controllers (docs/model.md sections 4-8).

Every field is per joint ``(axial, arm)`` where it is a pair. Gains are frozen dataclasses,
loadable from YAML (:func:`load_gains`); an invalid value is refused at construction with
the parameter's name and its valid range.

The field defaults are the design rules' gains: the principled start of the tuning. Each rung
ships its own tuned gains in ``baselines/tuned/RUNG.yaml`` (:func:`default_gains`), found by
``pipe-robot tune`` under one budget for every rung (docs/TUNING.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from pipe_robot_env.config import check_value, from_dict, read_yaml, to_dict
from pipe_robot_env.params import RobotParams, as_float

Pair = tuple[float, float]


def _positive_pair(path: str, pair: Pair, allow_zero: bool = False) -> None:
    for j, value in enumerate(pair):
        check_value(f"{path}[{j}]", value, 0.0, math.inf, low_open=not allow_zero)


@dataclass(frozen=True)
class ObserverGains:
    """High-gain observer (docs/model.md section 4): poles at the roots of s^2 + a1 s + a2, divided by eps."""

    a1: float = 2.0
    """> 0; with a2 > 0, s^2 + a1 s + a2 is Hurwitz."""
    a2: float = 1.0
    """> 0."""
    eps: float = 0.01
    """[s], > 0 and at least 2 control periods (explicit Euler stability of the observer)."""

    def __post_init__(self) -> None:
        if not (self.a1 > 0 and self.a2 > 0):
            raise ValueError(
                f"observer.a1 and observer.a2 must be > 0 so that s^2 + a1 s + a2 is Hurwitz, "
                f"got a1={self.a1}, a2={self.a2}")
        check_value("observer.eps", self.eps, 0.0, math.inf, low_open=True)


@dataclass(frozen=True)
class DisturbanceObserverGains:
    """Nonlinear disturbance observer (docs/model.md section 5): estimate dynamics dh' = L (d - dh)."""

    gain: float = 40.0
    """L [1/s], > 0 and below 1 / control period."""

    def __post_init__(self) -> None:
        check_value("ndo.gain", self.gain, 0.0, math.inf, low_open=True)


@dataclass(frozen=True)
class SlidingGains:
    """Sliding surface and reaching law (docs/model.md section 6): s = ed + K1 e + K2 beta(e)."""

    k1: Pair = (8.0, 10.0)
    """K1 [1/s], > 0: the surface's linear rate (also lambda of the linear SMC surface)."""
    k2: Pair = (2.0, 2.0)
    """K2, >= 0: weight of the terminal term (0 gives the linear surface)."""
    gamma: float = 0.6
    """Terminal exponent g, in (0, 1)."""
    mu: float = 1e-3
    """Radius of the singularity-free patch of beta [m or rad], > 0."""
    reaching: Pair = (10.0, 15.0)
    """K [1/s], > 0: proportional reaching rate."""
    phi: Pair = (0.05, 0.1)
    """Boundary layer [m/s or rad/s], > 0."""
    switching: Pair = (3.0, 25.0)
    """Fixed switching gain k [m/s^2 or rad/s^2], >= 0 (smc, ntsmc, ntsmc_ndo)."""

    def __post_init__(self) -> None:
        _positive_pair("sliding.k1", self.k1)
        _positive_pair("sliding.k2", self.k2, allow_zero=True)
        check_value("sliding.gamma", self.gamma, 0.0, 1.0, low_open=True)
        if self.gamma >= 1.0:
            raise ValueError(f"sliding.gamma must be in (0, 1), got {self.gamma}")
        check_value("sliding.mu", self.mu, 0.0, math.inf, low_open=True)
        _positive_pair("sliding.reaching", self.reaching)
        _positive_pair("sliding.phi", self.phi)
        _positive_pair("sliding.switching", self.switching, allow_zero=True)


@dataclass(frozen=True)
class AdaptiveGains:
    """Adaptive switching gain (docs/model.md section 6): kh' = eta |s| outside the boundary layer, unsaturated."""

    eta: float = 100.0
    """Adaptation rate, >= 0 (the paper starts from 20, docs/model.md section 11; docs/TUNING.md chose 100)."""
    k_min: float = 0.0
    """Lower bound of kh, >= 0."""
    k_max: float = 200.0
    """Upper bound of kh, >= k_min."""
    k_init: Pair = (0.0, 0.0)
    """kh at the start of an episode, in [k_min, k_max]."""

    def __post_init__(self) -> None:
        check_value("adaptive.eta", self.eta, 0.0, math.inf)
        check_value("adaptive.k_min", self.k_min, 0.0, math.inf)
        check_value("adaptive.k_max", self.k_max, self.k_min, math.inf)
        for j in range(2):
            check_value(f"adaptive.k_init[{j}]", self.k_init[j], self.k_min, self.k_max)


# The ladder shares one linear error design (docs/TUNING.md): per joint, poles at -K1 (the
# surface) and -K (the reaching law); PID adds a slow integrator pole, on the nominal inertia.
_SURFACE_RATE = SlidingGains().k1
_REACHING_RATE = SlidingGains().reaching
INTEGRATOR_RATE = (2.0, 2.0)
"""[1/s]: the PID's third pole, slow beside the others so it only removes steady offsets."""


def nominal_inertia() -> Pair:
    """The nominal model's inertia per joint: total mass [kg], arm inertia about the pivot [kg m^2]."""
    robot = RobotParams()
    return as_float(robot.total_mass), as_float(robot.inertia_pivot)


def modes_from_poles(surface: Pair, reaching: Pair) -> tuple[Pair, Pair]:
    """(omega, zeta) per joint of the pair of real poles -surface, -reaching: the factor
    s^2 + 2 zeta omega s + omega^2 = (s + surface)(s + reaching)."""
    omega = tuple(math.sqrt(a * b) for a, b in zip(surface, reaching, strict=True))
    zeta = tuple((a + b) / (2.0 * w) for a, b, w in zip(surface, reaching, omega, strict=True))
    return (omega[0], omega[1]), (zeta[0], zeta[1])


DESIGN_OMEGA, DESIGN_ZETA = modes_from_poles(_SURFACE_RATE, _REACHING_RATE)
"""The design rule's linear poles as a natural frequency [1/s] and a damping per joint (real
poles: zeta >= 1): where the tuning of the rungs searched over poles starts."""


def _cubic(omega: float, zeta: float, integrator: float) -> tuple[float, float, float]:
    """(a2, a1, a0) of (s^2 + 2 zeta omega s + omega^2)(s + integrator) = s^3 + a2 s^2 + a1 s + a0."""
    return 2.0 * zeta * omega + integrator, omega * omega + 2.0 * zeta * omega * integrator, omega * omega * integrator


def _check_modes(group: str, omega: Pair, zeta: Pair, integrator: Pair | None = None, zeta_min: float = 0.0) -> None:
    _positive_pair(f"{group}.omega", omega)
    for j, z in enumerate(zeta):
        check_value(f"{group}.zeta[{j}]", z, zeta_min, math.inf, low_open=zeta_min == 0.0)
    if integrator is not None:
        _positive_pair(f"{group}.integrator", integrator)


def pid_from_modes(omega: Pair, zeta: Pair, integrator: Pair, inertia: Pair | None = None) -> PidGains:
    """kp, ki, kd giving M s^3 + kd s^2 + kp s + ki the poles of the pair (omega, zeta) and the
    real pole -integrator, on the nominal inertia M unless ``inertia`` is given."""
    _check_modes("pid", omega, zeta, integrator)
    kp, ki, kd = [], [], []
    for m, w, z, c in zip(inertia or nominal_inertia(), omega, zeta, integrator, strict=True):
        a2, a1, a0 = _cubic(w, z, c)
        kd.append(m * a2)
        kp.append(m * a1)
        ki.append(m * a0)
    return PidGains(kp=(kp[0], kp[1]), ki=(ki[0], ki[1]), kd=(kd[0], kd[1]))


def pid_from_poles(inertia: Pair, surface: Pair, reaching: Pair, integrator: Pair) -> PidGains:
    """kp, ki, kd placing the poles of M s^3 + kd s^2 + kp s + ki at -surface, -reaching, -integrator."""
    return pid_from_modes(*modes_from_poles(surface, reaching), integrator, inertia)


def ctc_from_modes(omega: Pair, zeta: Pair) -> CtcGains:
    """kp, kd giving s^2 + kd s + kp the poles of the pair (omega, zeta)."""
    _check_modes("ctc", omega, zeta)
    return CtcGains(kp=(omega[0] ** 2, omega[1] ** 2), kd=(2 * zeta[0] * omega[0], 2 * zeta[1] * omega[1]))


def ctc_from_poles(surface: Pair, reaching: Pair) -> CtcGains:
    """kp, kd placing the poles of s^2 + kd s + kp at -surface and -reaching."""
    return CtcGains(kp=(surface[0] * reaching[0], surface[1] * reaching[1]),
                    kd=(surface[0] + reaching[0], surface[1] + reaching[1]))


@dataclass(frozen=True)
class PidGains:
    """Joint PID on the observer's estimates: tau = -(kp e + ki int(e) + kd ed), with the
    integrator frozen while the joint saturates (anti-windup)."""

    kp: Pair = (1682.0, 10.2)
    """[N/m, N m/rad], > 0."""
    ki: Pair = (2320.0, 15.3)
    """[N/(m s), N m/(rad s)], >= 0."""
    kd: Pair = (290.0, 1.377)
    """[N s/m, N m s/rad], >= 0."""

    def __post_init__(self) -> None:
        _positive_pair("pid.kp", self.kp)
        _positive_pair("pid.ki", self.ki, allow_zero=True)
        _positive_pair("pid.kd", self.kd, allow_zero=True)


@dataclass(frozen=True)
class CtcGains:
    """Computed torque: v = qdd_d - kd ed - kp e through the nominal model."""

    kp: Pair = (80.0, 150.0)
    """[1/s^2], > 0."""
    kd: Pair = (18.0, 25.0)
    """[1/s], > 0 (with kp > 0: a Hurwitz error polynomial)."""

    def __post_init__(self) -> None:
        _positive_pair("ctc.kp", self.kp)
        _positive_pair("ctc.kd", self.kd)


LQR_ZETA_MIN = 1.0 / math.sqrt(2.0)
"""The least damping of a pair that state weights place (``lqr_weights_from_modes``,
``mpc_weights_from_modes``): at or above it every integrator pole gives positive weights.
(Below it only an integrator pole about as fast as the pair does, which the tuning leaves out.)"""


def lqr_weights_from_modes(omega: Pair, zeta: Pair, integrator: Pair) -> LqrGains:
    """The state weights (R = 1) whose LQR on (int e, e, ed) places the closed-loop poles at the
    pair (omega, zeta) and at -integrator: with p(s) = s^3 + a2 s^2 + a1 s + a0, the return
    difference identity gives p(s) p(-s) = -s^6 + q_vel s^4 - q_pos s^2 + q_int, so q_int = a0^2,
    q_pos = omega^4 + (4 zeta^2 - 2) omega^2 c^2 and q_vel = (4 zeta^2 - 2) omega^2 + c^2 (c the
    integrator pole), positive for zeta >= ``LQR_ZETA_MIN``."""
    _check_modes("lqr", omega, zeta, integrator, LQR_ZETA_MIN)
    weights = []
    for w, z, c in zip(omega, zeta, integrator, strict=True):
        spread = max(4.0 * z * z - 2.0, 0.0)  # >= 0 at zeta >= 1/sqrt(2); max() only drops the rounding
        weights.append(((w * w * c) ** 2, w**4 + spread * w * w * c * c, spread * w * w + c * c))
    (i0, p0, v0), (i1, p1, v1) = weights
    return LqrGains(q_int=(i0, i1), q_pos=(p0, p1), q_vel=(v0, v1))


def lqr_weights_from_poles(surface: Pair, reaching: Pair, integrator: Pair) -> LqrGains:
    """The state weights (R = 1) whose LQR on (int e, e, ed) places the closed-loop poles at
    -surface, -reaching and -integrator (``lqr_weights_from_modes``)."""
    return lqr_weights_from_modes(*modes_from_poles(surface, reaching), integrator)


@dataclass(frozen=True)
class LqrGains:
    """LQR on the feedback-linearized error dynamics of each joint, the triple integrator of
    (int e, e, ed) driven by the acceleration v - qdd_d: v = qdd_d - K (int e, e, ed) through
    the nominal model (gravity and friction fed forward, as CTC), the integrator frozen while
    the joint saturates. K comes from SciPy's Riccati solver; only Q / R matters, so the
    tuning holds R = 1 and searches Q."""

    q_int: Pair = (25600.0, 90000.0)
    """Weight on the integral of the error [1/(m^2 s^2) or 1/(rad^2 s^2) per (m/s^2)^2], > 0.
    The defaults place the PID's design poles (``lqr_weights_from_poles``)."""
    q_pos: Pair = (7056.0, 23800.0)
    """Weight on the error, > 0."""
    q_vel: Pair = (168.0, 329.0)
    """Weight on the error's rate, > 0."""
    r: Pair = (1.0, 1.0)
    """Weight on the acceleration command, > 0."""

    def __post_init__(self) -> None:
        for name in ("q_int", "q_pos", "q_vel", "r"):
            _positive_pair(f"lqr.{name}", getattr(self, name))


def lqr_feedback(gains: LqrGains) -> tuple[Pair, Pair, Pair]:
    """The LQR feedback (on int e, on e, on ed) per joint, from SciPy's continuous Riccati solver."""
    try:
        from scipy.linalg import solve_continuous_are
    except ImportError:
        raise ValueError('the lqr rung needs SciPy: pip install scipy (the [eval] extra brings it)') from None
    import numpy as np

    a = np.diag([1.0, 1.0], k=1)
    b = np.array([[0.0], [0.0], [1.0]])
    rows = []
    for j in range(2):
        q = np.diag([gains.q_int[j], gains.q_pos[j], gains.q_vel[j]])
        r = np.array([[gains.r[j]]])
        p = solve_continuous_are(a, b, q, r)
        rows.append((b.T @ p / gains.r[j]).ravel())
    return (float(rows[0][0]), float(rows[1][0])), (float(rows[0][1]), float(rows[1][1])), \
        (float(rows[0][2]), float(rows[1][2]))


MPC_MAX_HORIZON = 0.5
"""[s]: the longest MPC horizon. A solve's cost grows with the horizon's steps (linearly for the
model's sensitivities, quadratically for condensing): at 0.5 s, 50 steps of 10 ms, it is about
four times the default 0.2 s's, near the budget of 200 us per control tick (benchmarks/bench_mpc.py)."""
MPC_MAX_SOLVE_PERIOD = 0.01
"""[s]: the MPC solves at 100 Hz or faster."""


def _tau_max() -> Pair:
    from pipe_robot_env.scenario import ActuatorConfig

    limits = ActuatorConfig().tau_max
    return float(limits[0]), float(limits[1])


def mpc_weights_from_modes(omega: Pair, zeta: Pair, torque: Pair = (1.0, 1.0)) -> tuple[Pair, Pair]:
    """(position, velocity) weights whose LQR on each joint as a double integrator (the nominal
    inertia, the torque normalized by the default limits and weighted ``torque``) puts the
    closed-loop poles at the pair (omega, zeta): q_p = r omega^4 / u^2 and
    q_v = r (4 zeta^2 - 2) omega^2 / u^2 with u = tau_max / inertia, >= 0 for zeta >= 1/sqrt(2)."""
    _check_modes("mpc", omega, zeta, zeta_min=LQR_ZETA_MIN)
    _positive_pair("mpc.torque", torque)
    position, velocity = [], []
    for m, limit, w, z, r in zip(nominal_inertia(), _tau_max(), omega, zeta, torque, strict=True):
        gain2 = (limit / m) ** 2
        position.append(r * w**4 / gain2)
        velocity.append(r * max(4.0 * z * z - 2.0, 0.0) * w * w / gain2)  # max() only drops the rounding
    return (position[0], position[1]), (velocity[0], velocity[1])


def mpc_from_modes(horizon: float, omega: Pair, zeta: Pair, arm_torque: float) -> MpcGains:
    """The MPC whose weights place the pair (omega, zeta) on each joint, the axis's torque
    weighted 1 and the arm's ``arm_torque``: only the weights' ratios matter, so fixing one
    leaves no direction of the weights that changes nothing."""
    position, velocity = mpc_weights_from_modes(omega, zeta, (1.0, arm_torque))
    return MpcGains(horizon=horizon, position=position, velocity=velocity, torque=(1.0, arm_torque))


_MPC_POSITION, _MPC_VELOCITY = mpc_weights_from_modes(DESIGN_OMEGA, DESIGN_ZETA)


@dataclass(frozen=True)
class MpcGains:
    """Nonlinear MPC (``baselines.mpc``): over the horizon, the cost sums dt (e' Q e + w' R w)
    with e the state's error from the previewed reference and w = (tau - tau_ff) / tau_max
    the torque's departure from the reference's nominal inverse dynamics, closed by each
    joint's LQR cost-to-go. The defaults' LQR puts the ladder's linear poles on each joint."""

    horizon: float = 0.2
    """[s], in [solve_period, 0.5]; rounded to whole solve periods."""
    solve_period: float = MPC_MAX_SOLVE_PERIOD
    """[s], in [the control period, 0.01]; rounded to whole control periods. The torque is held
    between solves (the prediction's steps are this long)."""
    position: Pair = _MPC_POSITION
    """Q on the position error [1/m^2, 1/rad^2], > 0."""
    velocity: Pair = _MPC_VELOCITY
    """Q on the velocity error [s^2/m^2, s^2/rad^2], >= 0."""
    torque: Pair = (1.0, 1.0)
    """R on (tau - tau_ff) / tau_max, > 0."""

    def __post_init__(self) -> None:
        check_value("mpc.horizon", self.horizon, 0.0, MPC_MAX_HORIZON, low_open=True)
        check_value("mpc.solve_period", self.solve_period, 0.0, MPC_MAX_SOLVE_PERIOD, low_open=True)
        if self.horizon < self.solve_period:
            raise ValueError(f"mpc.horizon must be >= mpc.solve_period ({self.solve_period:g} s), got {self.horizon:g}")
        _positive_pair("mpc.position", self.position)
        _positive_pair("mpc.velocity", self.velocity, allow_zero=True)
        _positive_pair("mpc.torque", self.torque)


@dataclass(frozen=True)
class ControllerGains:
    """All gains; each controller reads the groups it uses."""

    observer: ObserverGains = field(default_factory=ObserverGains)
    ndo: DisturbanceObserverGains = field(default_factory=DisturbanceObserverGains)
    sliding: SlidingGains = field(default_factory=SlidingGains)
    adaptive: AdaptiveGains = field(default_factory=AdaptiveGains)
    pid: PidGains = field(default_factory=PidGains)
    ctc: CtcGains = field(default_factory=CtcGains)
    lqr: LqrGains = field(default_factory=LqrGains)


    mpc: MpcGains = field(default_factory=MpcGains)

    def to_dict(self) -> dict[str, Any]:
        return to_dict(self)  # type: ignore[no-any-return]


def gains_from_dict(data: dict[str, Any], base: ControllerGains | None = None) -> ControllerGains:
    """Gains from a mapping; fields not given keep the values of ``base`` (the defaults)."""
    return from_dict(ControllerGains, data, base=base or ControllerGains())


def load_gains(path: str | Path, base: ControllerGains | None = None) -> ControllerGains:
    """Gains from a YAML file, e.g. ``sliding: {phi: [0.02, 0.05]}``."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"gains file {str(path)!r} does not exist")
    try:
        data = read_yaml(path) or {}
        if not isinstance(data, dict):
            raise ValueError(f"a gains file must be a mapping of groups (sliding: {{phi: [...]}}), "
                             f"got a {type(data).__name__}")
        return gains_from_dict(data, base)
    except ValueError as err:
        raise ValueError(f"{path}: {err}") from None


TUNED_DIR = Path(__file__).with_name("tuned")
"""The shipped tuned gains, one YAML file per rung (written by ``python -m experiments.tuning --install``)."""


@cache
def default_gains(rung: str) -> ControllerGains:
    """The shipped gains of a rung: its tuned file over the design-rule defaults, or the
    design-rule defaults alone when the rung ships no tuned file."""
    path = TUNED_DIR / f"{rung}.yaml"
    return load_gains(path) if path.is_file() else ControllerGains()
