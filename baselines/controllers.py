"""The ladder of classical controllers, batched, behind stable-baselines3's ``predict``.

Each rung adds one layer of the paper's design (docs/model.md section 7):

    pid -> ctc -> smc -> ntsmc -> ntsmc_ndo -> antsmc_ndo

beside the model-based rival the field expects, ``lqr`` (optimal linear feedback with integral
action through the same nominal model as ``ctc``).

All of them estimate the velocity with the high-gain observer (velocities are not measured)
and act on N envs at once, keeping their state (observer states, integrators, adaptive gains)
per env. Build one with :func:`make_controller`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from baselines import layout as B
from baselines.classical import ClassicalController, InvalidPolicy
from baselines.gains import ControllerGains, default_gains, gains_from_dict, load_gains
from pipe_robot_env.scenario import Scenario

__all__ = ["CONTROLLERS", "ClassicalController", "ControllerSpec", "InvalidPolicy", "kernel_rungs",
           "make_controller"]

@dataclass(frozen=True)
class ControllerSpec:
    description: str
    build: Callable[..., Any]
    family: str = "classical"
    """classical (a rung of the ladder), or a learned family: residual, gains or pure."""
    kernel: bool = True
    """Whether a classical rung's law runs in the Numba control kernel (``baselines.kernel``), so
    that the residual and gains envs can fuse it with the plant as their ``base``; the MPC rungs'
    QP solves are calls to DAQP, which cannot."""


def _rung(name: str, kind: int, description: str) -> tuple[str, ControllerSpec]:
    def build(scenario: Scenario | str | Path, num_envs: int = 1, gains: ControllerGains | None = None,
              on_invalid: InvalidPolicy = "raise", control_period: float | None = None,
              num_threads: int | None = None) -> ClassicalController:
        return ClassicalController(name, kind, scenario, num_envs, gains, on_invalid, control_period, num_threads)

    return name, ControllerSpec(description, build)


def _mpc(name: str, use_ndo: bool, description: str) -> tuple[str, ControllerSpec]:
    def build(scenario: Scenario | str | Path, num_envs: int = 1, gains: ControllerGains | None = None,
              on_invalid: InvalidPolicy = "raise", control_period: float | None = None,
              num_threads: int | None = None) -> Any:
        from baselines.mpc import MpcController  # DAQP only when an MPC is built (the control extra)

        return MpcController(name, scenario, num_envs, gains, on_invalid, control_period, num_threads,
                             use_ndo=use_ndo)

    return name, ControllerSpec(description, build, kernel=False)


CONTROLLERS: dict[str, ControllerSpec] = dict([
    _rung("pid", B.PID, "Joint PID with anti-windup; velocity from the high-gain observer; no model."),
    _rung("ctc", B.CTC, "Computed torque on the nominal model (same linear poles as the SMC rungs)."),
    _rung("lqr", B.LQR, "LQR with integral action on the feedback-linearized error dynamics; gravity and "
          "friction fed forward through the nominal model."),
    _rung("smc", B.SMC, "Sliding mode: linear surface, fixed switching gain, boundary layer."),
    _rung("ntsmc", B.NTSMC, "Non-singular terminal sliding mode (singularity-free surface), fixed gain."),
    _rung("ntsmc_ndo", B.NTSMC_NDO, "NTSMC plus the nonlinear disturbance observer's compensation."),
    _rung("antsmc_ndo", B.ANTSMC_NDO, "The paper's full design: NTSMC + NDO + adaptive switching gain "
          "(dead zone, frozen while saturated)."),
    _mpc("mpc", False, "Nonlinear MPC on the nominal model (one SQP iteration per 10 ms solve, DAQP), hard "
         "torque limits, reference previewed by extrapolation; velocity from the high-gain observer."),
    _mpc("mpc_ndo", True, "The MPC offset-free: the NDO's estimate as a known disturbance over the horizon."),
])


def kernel_rungs() -> tuple[str, ...]:
    """The classical rungs whose law runs in the Numba control kernel: the possible bases of
    the residual env."""
    return tuple(name for name, spec in CONTROLLERS.items() if spec.kernel)


def make_controller(name: str, scenario: Scenario | str | Path = "nominal", num_envs: int = 1,
                    gains: ControllerGains | dict[str, Any] | str | Path | None = None,
                    on_invalid: InvalidPolicy = "raise", control_period: float | None = None,
                    num_threads: int | None = None) -> Any:
    """A controller from the registry for ``scenario``'s nominal model, control period (its
    tick, unless ``control_period`` is given) and torque limits. ``gains``: a
    ``ControllerGains``, or a mapping or a YAML file overriding the rung's shipped gains
    (:func:`~baselines.gains.default_gains`)."""
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; valid: {', '.join(CONTROLLERS)}")
    if isinstance(gains, dict):
        gains = gains_from_dict(gains, default_gains(name))
    elif isinstance(gains, (str, Path)):
        gains = load_gains(gains, default_gains(name))
    return CONTROLLERS[name].build(scenario, num_envs=num_envs, gains=gains, on_invalid=on_invalid,
                                   control_period=control_period, num_threads=num_threads)
