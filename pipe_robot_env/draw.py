"""Per-episode draws: the true plant, disturbances, reference and initial state of one env.

Everything comes from the env's own ``np_random``, in a fixed order, so an env seeded s
draws the same episode whether it runs alone or as member of any batch.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pipe_robot_env import _layout as L
from pipe_robot_env.config import Range
from pipe_robot_env.scenario import REFERENCE_KINDS, ReferenceConfig, Scenario

# multisine: frequency ratios and amplitude shares of the components (shares sum to 1)
_MULTISINE_RATIOS = (1.0, 2.3, 3.7)
_MULTISINE_SHARES = (0.6, 0.3, 0.1)
_MOVE_FRACTION = 0.5  # of a point-to-point segment spent moving (the rest dwells)
_SCAN_MOVE_FRACTION = 0.3  # of a scan stage spent advancing (the arm sweeps throughout)


def reference_width(scenario: Scenario) -> int:
    """Columns of one joint's reference row: enough segments for the shortest segment time."""
    n_segments = math.ceil(scenario.episode_time / scenario.reference.segment_time.low) + 1
    return L.REF_SEGMENTS + 3 * n_segments


def max_impacts(scenario: Scenario) -> int:
    """Impact slots per env: the Poisson count's mean plus 8 standard deviations."""
    mean = scenario.disturbances.impact_rate * scenario.episode_time
    return int(math.ceil(mean + 8.0 * math.sqrt(mean) + 1.0)) if mean > 0 else 1


def _pair(rng: np.random.Generator, a: Range, b: Range) -> tuple[float, float]:
    return a.draw(rng), b.draw(rng)


def draw_episode(
    scenario: Scenario,
    rng: np.random.Generator,
    params: NDArray[np.float64],
    state: NDArray[np.float64],
    ref: NDArray[np.float64],
    impacts: NDArray[np.float64],
) -> tuple[int, dict[str, Any]]:
    """Fill one env's rows in place; return its kernel seed and the drawn values (for ``info``)."""
    sc = scenario
    nominal = sc.nominal.robot
    plant = sc.plant
    true = {
        name: getattr(plant, name).draw(rng, float(getattr(nominal, name)))
        for name in ("m_body", "m_arm", "inertia_arm", "l_com", "inclination")
    }
    told_inclination = true["inclination"] + plant.inclination_error.draw(rng)
    p = params
    p[:] = 0.0
    p[L.P_M_BODY], p[L.P_M_ARM], p[L.P_INERTIA] = true["m_body"], true["m_arm"], true["inertia_arm"]
    p[L.P_L_COM], p[L.P_GRAVITY], p[L.P_ALPHA] = true["l_com"], float(nominal.gravity), true["inclination"]
    p[L.N_M_BODY], p[L.N_M_ARM], p[L.N_INERTIA] = nominal.m_body, nominal.m_arm, nominal.inertia_arm
    p[L.N_L_COM], p[L.N_GRAVITY], p[L.N_ALPHA] = nominal.l_com, nominal.gravity, told_inclination
    p[L.N_COULOMB : L.N_COULOMB + 2] = sc.nominal.coulomb
    p[L.N_VISCOUS : L.N_VISCOUS + 2] = sc.nominal.viscous
    p[L.N_V_EPS] = sc.nominal.v_eps

    fr = sc.friction
    friction_scale = fr.scale.draw(rng, 1.0)
    p[L.F_COULOMB : L.F_COULOMB + 2] = np.multiply(fr.coulomb, friction_scale)
    p[L.F_STATIC : L.F_STATIC + 2] = np.multiply(fr.static, friction_scale)
    p[L.F_VISCOUS : L.F_VISCOUS + 2] = np.multiply(fr.viscous, friction_scale)
    p[L.F_VS : L.F_VS + 2] = fr.stribeck_velocity
    p[L.F_SIGMA0 : L.F_SIGMA0 + 2] = fr.bristle_stiffness
    p[L.F_SIGMA1 : L.F_SIGMA1 + 2] = fr.bristle_damping
    p[L.F_V_EPS] = fr.v_eps

    p[L.A_TAU_MAX : L.A_TAU_MAX + 2] = sc.actuators.tau_max
    p[L.A_LAG] = sc.actuators.time_constant.draw(rng)
    p[L.S_NOISE : L.S_NOISE + 2] = _pair(rng, sc.sensors.noise_x, sc.sensors.noise_theta)
    p[L.S_RES : L.S_RES + 2] = sc.sensors.resolution_x, sc.sensors.resolution_theta

    d = sc.disturbances
    p[L.D_CONST : L.D_CONST + 2] = _pair(rng, d.constant_x, d.constant_theta)
    p[L.D_STEP : L.D_STEP + 2] = _pair(rng, d.step_x, d.step_theta)
    p[L.D_STEP_TIME] = d.step_time.draw(rng)
    p[L.D_SINE : L.D_SINE + 2] = _pair(rng, d.sine_x, d.sine_theta)
    p[L.D_SINE_OMEGA] = 2.0 * math.pi * d.sine_frequency.draw(rng)
    if p[L.D_SINE] != 0.0 or p[L.D_SINE + 1] != 0.0:
        p[L.D_SINE_PHASE : L.D_SINE_PHASE + 2] = rng.uniform(0.0, 2.0 * math.pi, 2)
    n_impacts = _draw_impacts(sc, rng, impacts)
    p[L.D_CABLE_BASE] = d.cable_base.draw(rng)
    p[L.D_CABLE_GAIN] = d.cable_gain.draw(rng)
    p[L.D_SEAM_FORCE] = d.seam_force.draw(rng)
    p[L.D_SEAM_SPACING] = d.seam_spacing.draw(rng)
    p[L.D_SEAM_WIDTH] = d.seam_width
    if p[L.D_SEAM_FORCE] > 0.0:
        p[L.D_SEAM_PHASE] = rng.uniform(0.0, p[L.D_SEAM_SPACING])

    p[L.C_COS_ALPHA], p[L.C_SIN_ALPHA] = math.cos(p[L.P_ALPHA]), math.sin(p[L.P_ALPHA])
    p[L.C_COS_TOLD], p[L.C_SIN_TOLD] = math.cos(p[L.N_ALPHA]), math.sin(p[L.N_ALPHA])
    p[L.C_LAG_KEEP] = math.exp(-sc.control_dt / p[L.A_LAG]) if p[L.A_LAG] > 0.0 else 0.0
    p[L.E_ENV : L.E_ENV + 2] = sc.envelope_x, sc.envelope_theta
    p[L.R_SCALE : L.R_SCALE + 2] = sc.reward.scale_x, sc.reward.scale_theta
    p[L.R_W_EFFORT], p[L.R_W_SMOOTH] = sc.reward.effort_weight, sc.reward.smoothness_weight

    kind = _draw_reference(sc.reference, sc.episode_time, rng, ref)
    q0 = np.array([_reference_start(ref[0]), _reference_start(ref[1])])
    q0 += _pair(rng, sc.initial_error_x, sc.initial_error_theta)
    p[L.D_X_START] = q0[0]
    state[:] = 0.0
    state[L.X_POS], state[L.X_TH] = q0
    seed = int(rng.integers(0, 2**63))

    drawn = {
        "params": dict(true, gravity=float(nominal.gravity)),
        "inclination_told": told_inclination,
        "friction_scale": friction_scale,
        "actuator_lag": float(p[L.A_LAG]),
        "encoder_noise": (float(p[L.S_NOISE]), float(p[L.S_NOISE + 1])),
        "reference_kind": kind,
        "n_impacts": n_impacts,
    }
    return seed, drawn


def _draw_impacts(sc: Scenario, rng: np.random.Generator, impacts: NDArray[np.float64]) -> int:
    """Poisson arrivals over the episode, sorted; unused slots never fire (start at +inf)."""
    d = sc.disturbances
    impacts[:] = 0.0
    impacts[:, L.IMP_T0] = math.inf
    impacts[:, L.IMP_DUR] = 1.0
    if d.impact_rate <= 0.0:
        return 0
    t = 0.0
    n = 0
    while n < impacts.shape[0]:
        t += float(rng.exponential(1.0 / d.impact_rate))
        if t >= sc.episode_time:
            break
        sign = 1.0 if rng.random() < 0.5 else -1.0
        impacts[n] = (t, d.impact_duration.draw(rng), sign * d.impact_x.draw(rng), sign * d.impact_theta.draw(rng))
        n += 1
    return n


def _reference_start(row: NDArray[np.float64]) -> float:
    """q_d(0): the offset plus each sinusoid's value at t = 0 (segments start from zero)."""
    sines = row[L.REF_SINES : L.REF_SEGMENTS].reshape(L.N_SINES, 3)
    return float(row[L.REF_OFFSET] + np.sum(sines[:, 0] * np.sin(sines[:, 2])))


def _draw_reference(cfg: ReferenceConfig, episode_time: float, rng: np.random.Generator,
                    ref: NDArray[np.float64]) -> str:
    kind = cfg.kind
    if kind == "mixed":
        kind = REFERENCE_KINDS[int(rng.integers(len(REFERENCE_KINDS)))]
    ref[:] = 0.0
    segments = ref[:, L.REF_SEGMENTS :].reshape(2, -1, 3)
    segments[:, :, 0] = math.inf  # unused segments never start
    segments[:, :, 1] = 1.0
    amplitudes = (cfg.amplitude_x.draw(rng), cfg.amplitude_theta.draw(rng))
    frequencies = (cfg.frequency_x.draw(rng), cfg.frequency_theta.draw(rng))

    def phase() -> float:
        return float(rng.uniform(0.0, 2.0 * math.pi)) if cfg.random_phase else 0.0

    def sine(joint: int, k: int, amplitude: float, frequency: float) -> None:
        ref[joint, L.REF_SINES + 3 * k : L.REF_SINES + 3 * k + 3] = (
            amplitude, 2.0 * math.pi * frequency, phase())

    if kind == "sinusoid":
        for j in range(2):
            sine(j, 0, amplitudes[j], frequencies[j])
    elif kind == "multisine":
        for j in range(2):
            for k, (ratio, share) in enumerate(zip(_MULTISINE_RATIOS, _MULTISINE_SHARES)):
                sine(j, k, share * amplitudes[j], ratio * frequencies[j])
    elif kind == "min_jerk":
        period = cfg.segment_time.draw(rng)
        n = min(math.ceil(episode_time / period), segments.shape[1])
        for j in range(2):
            targets = rng.uniform(-amplitudes[j], amplitudes[j], n)
            segments[j, :n, 0] = period * np.arange(n)
            segments[j, :n, 1] = _MOVE_FRACTION * period
            segments[j, :n, 2] = np.diff(targets, prepend=0.0)
    else:  # scan: the crawler advances stage by stage while the arm sweeps
        period = cfg.segment_time.draw(rng)
        step = cfg.scan_step.draw(rng)
        n = min(math.ceil(episode_time / period), segments.shape[1])
        segments[0, :n, 0] = period * np.arange(n)
        segments[0, :n, 1] = _SCAN_MOVE_FRACTION * period
        segments[0, :n, 2] = step
        sine(1, 0, amplitudes[1], frequencies[1])
    return kind
