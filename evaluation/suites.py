"""Suites: scenarios x controllers x seeds.

``standard`` runs each preset once. ``stress`` sweeps one difficulty at a time from the
``nominal`` preset, each point a scenario named ``stress/AXIS/VALUE``; robustness curves plot a
metric against the value.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from pipe_robot_env.config import Range
from pipe_robot_env.presets import PRESETS, get_preset, load_scenario
from pipe_robot_env.scenario import PlantConfig, Scenario


@dataclass(frozen=True)
class SuiteScenario:
    scenario: Scenario
    axis: str | None = None
    """The stress axis this point belongs to (None in the standard suite)."""
    severity: float | None = None
    """The value of the axis at this point (its unit in ``STRESS_AXES``)."""


def _mismatch(s: float) -> Scenario:
    r = Range.relative(-s, s)
    return get_preset("nominal").replace(plant=PlantConfig(m_body=r, m_arm=r, inertia_arm=r, l_com=r))


def _inclination(deg: float) -> Scenario:
    return get_preset("nominal").replace(plant=PlantConfig(inclination=Range.fixed(math.radians(deg))))


def _friction(scale: float) -> Scenario:
    lugre = get_preset("lugre").friction
    factor = Range.relative(scale - 1, scale - 1)
    return get_preset("nominal").replace(friction=dataclasses.replace(lugre, scale=factor))


def _impacts(amplitude: float) -> Scenario:
    d = get_preset("disturbed").disturbances
    return get_preset("nominal").replace(disturbances=dataclasses.replace(
        d, impact_x=Range(amplitude, amplitude), impact_theta=Range(amplitude / 30, amplitude / 30)))


def _noise(std: float) -> Scenario:
    sensors = get_preset("nominal").sensors
    return get_preset("nominal").replace(sensors=dataclasses.replace(
        sensors, noise_x=Range.fixed(std), noise_theta=Range.fixed(10 * std)))


def _torque_limit(fraction: float) -> Scenario:
    nominal = get_preset("nominal")
    tau = nominal.actuators.tau_max
    limits = (fraction * tau[0], fraction * tau[1])
    return nominal.replace(actuators=dataclasses.replace(nominal.actuators, tau_max=limits))


StressAxis = tuple[str, tuple[float, ...], Callable[[float], Scenario]]
STRESS_AXES: dict[str, StressAxis] = {
    "mismatch": ("mass, inertia and CoM mismatch, +- fraction of nominal", (0.0, 0.15, 0.3, 0.45, 0.6), _mismatch),
    "inclination": ("pipe inclination [deg]", (-90.0, -45.0, 0.0, 45.0, 90.0), _inclination),
    "friction": ("LuGre friction, factor on Coulomb and static levels", (0.5, 1.0, 1.5, 2.0, 3.0), _friction),
    "impacts": ("fluid impact peak force [N] (0.5 impacts/s; arm torque /30)", (0.0, 50.0, 100.0, 200.0, 400.0),
                _impacts),
    "noise": ("encoder noise std [m] (arm: x10 in rad)", (0.0, 1e-5, 1e-4, 3e-4, 1e-3), _noise),
    "torque": ("torque limit, fraction of (250 N, 12 N m)", (1.0, 0.6, 0.4, 0.3, 0.2), _torque_limit),
}
ERROR_BOUND = (0.005, 0.05)
"""[m, rad] RMSE bound of the robustness margin: a controller 'holds' a stress point while it
fails no episode and its mean RMSE stays within the bound on both joints."""


def stress_scenarios(axes: list[str] | None = None) -> list[SuiteScenario]:
    points = []
    for axis in axes or list(STRESS_AXES):
        if axis not in STRESS_AXES:
            raise ValueError(f"unknown stress axis {axis!r}; valid: {', '.join(STRESS_AXES)}")
        _, values, build = STRESS_AXES[axis]
        for value in values:
            sc = build(value).replace(name=f"stress/{axis}/{value:g}",
                                      description=f"{STRESS_AXES[axis][0]} = {value:g}")
            points.append(SuiteScenario(sc, axis, value))
    return points


SUITES = {
    "standard": "every preset once: " + ", ".join(PRESETS),
    "stress": "severity sweeps from the nominal preset: " + ", ".join(STRESS_AXES),
}


def suite_scenarios(suite: str | None = None, scenario: str | None = None) -> list[SuiteScenario]:
    """The scenarios of a named suite, or one scenario (a preset name or a YAML file)."""
    if scenario is not None:
        if scenario.endswith((".yaml", ".yml")):
            return [SuiteScenario(load_scenario(Path(scenario)))]
        return [SuiteScenario(get_preset(scenario))]
    if suite == "standard":
        return [SuiteScenario(sc) for sc in PRESETS.values()]
    if suite == "stress":
        return stress_scenarios()
    raise ValueError(f"unknown suite {suite!r}; valid: {', '.join(SUITES)}")


MAX_SEEDS = 1_000_000
"""The most seeds one flag may name (a million episodes is days of work even batched)."""


def parse_seeds(text: str, flag: str = "--seeds") -> list[int]:
    """'20' -> 0..19; '9000-9049' -> 9000..9049; '1,5,9' -> those. ``flag`` names the option in
    the one-line error."""
    form = f"{flag} must be a count (20), a range (9000-9049) or a list (1,5,9) of seeds >= 0; got {text!r}"
    try:
        if "-" in text:
            lo, hi = (int(p) for p in text.split("-", 1))
            if hi < lo:
                raise ValueError(f"{flag}: the range {text!r} is reversed (its end is below its start); "
                                 f"write it low-high, {hi}-{lo}")
            seeds = list(range(lo, hi + 1)) if hi - lo < MAX_SEEDS else []
        elif "," in text:
            seeds = [int(p) for p in text.split(",")]
            if len(set(seeds)) != len(seeds):
                raise ValueError(f"{flag} names a seed twice: {text!r}")
        else:
            n = int(text)
            if n < 1:
                raise ValueError(form)
            seeds = list(range(min(n, MAX_SEEDS + 1)))
    except ValueError as err:
        if str(err).startswith(flag):
            raise
        raise ValueError(form) from None
    if not 1 <= len(seeds) <= MAX_SEEDS or min(seeds) < 0:
        raise ValueError(form if seeds and min(seeds) < 0 else f"{flag}: at most {MAX_SEEDS} seeds, got {text!r}")
    return seeds
