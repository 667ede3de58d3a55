"""Physical parameters of the 2-DOF in-pipe robot (docs/model.md sections 1 and 8)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class RobotParams:
    """Rigid-body parameters of the crawler and its arm.

    Fields may be floats or arrays that broadcast against a batch (one draw per env).
    Derived quantities (``inertia_pivot``, ``total_mass``) are properties, so a
    randomized draw can never leave them stale.
    """

    m_body: ArrayLike = 12.0
    """Crawler body mass [kg], in [0.1, 1e4]."""
    m_arm: ArrayLike = 2.5
    """Arm mass [kg], in [0.01, 1e3]."""
    inertia_arm: ArrayLike = 0.015
    """Arm inertia about its centre of mass [kg m^2], in [0, 100]."""
    l_com: ArrayLike = 0.12
    """Pivot to arm centre of mass [m], in [1e-3, 10]."""
    gravity: ArrayLike = 9.81
    """Gravitational acceleration [m/s^2], in [0, 100]."""
    inclination: ArrayLike = 0.5
    """Pipe inclination alpha [rad] in [-pi/2, pi/2], uphill positive."""

    def __post_init__(self) -> None:
        validate_robot_params(self)

    @property
    def total_mass(self) -> ArrayLike:
        return np.add(self.m_body, self.m_arm)

    @property
    def inertia_pivot(self) -> ArrayLike:
        """J = inertia_arm + m_arm l_com^2, the arm inertia about the pivot."""
        return np.add(self.inertia_arm, np.multiply(self.m_arm, np.square(self.l_com)))

    def replace(self, **changes: ArrayLike) -> RobotParams:
        return dataclasses.replace(self, **changes)


def as_float(value: ArrayLike) -> float:
    """A scalar field as a float. The fields are typed ArrayLike (a batch holds arrays), which
    also admits strings and nested sequences, so the type checker refuses a bare ``float()``."""
    if isinstance(value, (int, float)):  # the usual case, without an array round trip
        return float(value)
    return float(np.asarray(value, dtype=np.float64))


# closed ranges: lighter bodies or shorter arms than these make the plant too stiff for any
# sensible integration step (the controllers divide by these masses), heavier ones are not a robot
ROBOT_LIMITS = {
    "m_body": (0.1, 1e4, True),
    "m_arm": (0.01, 1e3, True),
    "inertia_arm": (0.0, 100.0, True),
    "l_com": (1e-3, 10.0, True),
    "gravity": (0.0, 100.0, True),
    "inclination": (-math.pi / 2, math.pi / 2, True),
}
"""Allowed (low, high, closed) of each field; the true plant's draws obey them too."""


def validate_robot_params(p: RobotParams, where: str = "RobotParams") -> None:
    """Raise ValueError naming the field and its allowed range if a value is out of range."""
    for name, (low, high, closed) in ROBOT_LIMITS.items():
        raw = getattr(p, name)
        if isinstance(raw, (str, bytes, bool)):
            raise ValueError(f"{where}.{name} must be a number, got {raw!r:.40}")
        try:
            value = np.asarray(raw, dtype=float)
        except (TypeError, ValueError, OverflowError):
            raise ValueError(f"{where}.{name} must be a number or an array of numbers, got {raw!r:.40}") from None
        if not np.all(np.isfinite(value)):
            raise ValueError(f"{where}.{name} must be finite, got {value}")
        below = value < low if closed else value <= low
        if np.any(below) or np.any(value > high):
            bracket = "[" if closed else "("
            raise ValueError(
                f"{where}.{name} must be in {bracket}{low:g}, {high:g}], got {value}"
            )
