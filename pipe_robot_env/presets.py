"""Named scenarios, and where a scenario comes from: a preset name, a YAML file or a mapping.

:data:`PRESETS` lists the named scenarios (``pipe-robot scenarios`` prints them);
:func:`resolve_scenario` is the one entry point every env, controller and command goes through.
A YAML file or a mapping may start from a preset (``base: NAME``) and override its fields.
The scenario's schema, its fields and their limits, lives in :mod:`pipe_robot_env.scenario`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pipe_robot_env.config import Range, from_dict, read_yaml, show
from pipe_robot_env.scenario import (
    HALF_PI,
    ActuatorConfig,
    DisturbanceConfig,
    FrictionConfig,
    PlantConfig,
    ReferenceConfig,
    Scenario,
    SensorConfig,
)


def _preset(name: str, description: str, **changes: Any) -> Scenario:
    return Scenario(name=name, description=description, **changes)


_DEG = math.pi / 180
_MISMATCH_30 = PlantConfig(
    m_body=Range.relative(-0.3, 0.3), m_arm=Range.relative(-0.3, 0.3),
    inertia_arm=Range.relative(-0.3, 0.3), l_com=Range.relative(-0.3, 0.3),
)
_DISTURBED = DisturbanceConfig(
    constant_x=Range(-15.0, 15.0), constant_theta=Range(-0.5, 0.5),
    step_x=Range(-20.0, 20.0), step_theta=Range(-0.5, 0.5), step_time=Range(1.0, 8.0),
    sine_x=Range(0.0, 10.0), sine_theta=Range(0.0, 0.3), sine_frequency=Range(0.5, 3.0),
    impact_rate=0.5, impact_x=Range(20.0, 60.0), impact_theta=Range(0.5, 2.0),
    cable_base=Range(0.0, 5.0), cable_gain=Range(5.0, 20.0),
    seam_force=Range(5.0, 20.0), seam_spacing=Range(0.2, 0.5),
)
_LUGRE = FrictionConfig(model="lugre", coulomb=(25.0, 0.625), static=(37.5, 0.94), viscous=(10.0, 0.1))

PRESETS: dict[str, Scenario] = {
    s.name: s
    for s in (
        _preset("nominal", "The paper's robot and reference; plant parameters equal the nominal ones, "
                "no disturbance."),
        _preset("inclined", "Inclination drawn in [-90, 90] deg per episode; the controller is told it.",
                plant=PlantConfig(inclination=Range(-HALF_PI, HALF_PI))),
        _preset("mismatch", "Masses, arm inertia and CoM drawn within +-30% of nominal.",
                plant=_MISMATCH_30),
        _preset("lugre", "LuGre friction with Stribeck break-away, 25% more Coulomb than nominal.",
                friction=_LUGRE),
        _preset("disturbed", "Fluid impacts, cable drag, weld seams, constant, step and sinusoidal "
                "wrenches.", disturbances=_DISTURBED),
        _preset("noisy", "Encoder noise 1e-4 m / 1e-3 rad and quantization 2e-5 m / 1.5e-3 rad.",
                sensors=SensorConfig(noise_x=Range.fixed(1e-4), noise_theta=Range.fixed(1e-3),
                                     resolution_x=2e-5, resolution_theta=2 * math.pi / 4096)),
        _preset("saturated", "Torque limits cut to 100 N / 5 N m with a 10 ms actuator lag.",
                actuators=ActuatorConfig(tau_max=(100.0, 5.0), time_constant=Range.fixed(0.01))),
        _preset("paper", "docs/model.md section 8: plant 30% heavier, 25% more Coulomb, wrench (15 N, "
                "0.5 N m).",
                plant=PlantConfig(m_body=Range.relative(0.3, 0.3), m_arm=Range.relative(0.3, 0.3),
                                  inertia_arm=Range.relative(0.3, 0.3)),
                friction=FrictionConfig(coulomb=(25.0, 0.625), static=(37.5, 0.94)),
                disturbances=DisturbanceConfig(constant_x=Range.fixed(15.0), constant_theta=Range.fixed(0.5))),
        _preset("randomized", "Everything drawn per episode (mismatch, inclination, LuGre, disturbances, "
                "noise, lag, reference): the default for training.",
                plant=dataclasses.replace(_MISMATCH_30, inclination=Range(-HALF_PI, HALF_PI),
                                          inclination_error=Range(-2 * _DEG, 2 * _DEG)),
                friction=dataclasses.replace(_LUGRE, scale=Range.relative(-0.3, 0.3)),
                disturbances=_DISTURBED,
                sensors=SensorConfig(noise_x=Range(0.0, 1e-4), noise_theta=Range(0.0, 1e-3)),
                actuators=ActuatorConfig(time_constant=Range(0.0, 0.005)),
                reference=ReferenceConfig(kind="mixed", amplitude_x=Range(0.05, 0.2),
                                          amplitude_theta=Range(0.1, 0.6), frequency_x=Range(0.1, 0.4),
                                          frequency_theta=Range(0.2, 0.8), random_phase=True,
                                          segment_time=Range(1.0, 3.0), scan_step=Range(0.02, 0.1)),
                initial_error_x=Range(-0.005, 0.005), initial_error_theta=Range(-0.05, 0.05)),
        _preset("hard", "Worst case: +-50% mismatch, steep pipe, inclination error, strong LuGre, "
                "disturbances, noise, weak and slow actuators.",
                plant=PlantConfig(m_body=Range.relative(-0.5, 0.5), m_arm=Range.relative(-0.5, 0.5),
                                  inertia_arm=Range.relative(-0.5, 0.5), l_com=Range.relative(-0.5, 0.5),
                                  inclination=Range(60 * _DEG, 90 * _DEG),
                                  inclination_error=Range(-5 * _DEG, 5 * _DEG)),
                friction=dataclasses.replace(_LUGRE, scale=Range.relative(0.0, 0.6)),
                disturbances=dataclasses.replace(_DISTURBED, impact_rate=2.0, impact_x=Range(40.0, 100.0),
                                                 impact_theta=Range(1.0, 3.0)),
                sensors=SensorConfig(noise_x=Range.fixed(1e-4), noise_theta=Range.fixed(1e-3),
                                     resolution_x=2e-5, resolution_theta=2 * math.pi / 4096),
                actuators=ActuatorConfig(tau_max=(220.0, 8.0), time_constant=Range.fixed(0.01)),
                reference=ReferenceConfig(kind="mixed", random_phase=True)),
    )
}


def get_preset(name: str) -> Scenario:
    if name not in PRESETS:
        raise ValueError(f"unknown scenario preset {name!r}; valid presets: {', '.join(PRESETS)}")
    return PRESETS[name]


def scenario_from_dict(data: Mapping[str, Any]) -> Scenario:
    """A scenario from a mapping; ``base: PRESET`` starts from a preset and overrides its fields."""
    if not isinstance(data, Mapping):
        raise ValueError(f"a scenario must be a mapping of fields, got {type(data).__name__}")
    data = dict(data)
    base_name = data.pop("base", None)
    if base_name is not None and not isinstance(base_name, str):
        raise ValueError(f"base must be a preset name ({', '.join(PRESETS)}), got {show(base_name)}")
    base = get_preset(base_name) if base_name is not None else None
    return from_dict(Scenario, data, base=base)


def load_scenario(path: str | Path) -> Scenario:
    """A scenario from a YAML file (see ``scenario_from_dict``); every error is one line that
    starts with the file's name."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"scenario file {str(path)!r} does not exist")
    try:
        data = read_yaml(path)
        if data is None:
            data = {}
        if not isinstance(data, Mapping):
            raise ValueError(f"a scenario file must be a mapping of fields (name: value), "
                             f"got a {type(data).__name__}")
        return scenario_from_dict(data)
    except ValueError as err:
        raise ValueError(f"{path}: {err}") from None


def resolve_scenario(scenario: Scenario | str | Path | Mapping[str, Any]) -> Scenario:
    """A Scenario from a Scenario, a preset name, a YAML path or a mapping."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, Mapping):
        return scenario_from_dict(scenario)
    if not isinstance(scenario, (str, Path)):
        raise ValueError(f"scenario must be a preset name, a YAML path, a mapping or a Scenario, "
                         f"got {show(scenario)}")
    text = str(scenario)
    if text.endswith((".yaml", ".yml")):
        return load_scenario(text)
    return get_preset(text)
