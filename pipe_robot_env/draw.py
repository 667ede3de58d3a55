"""Per-episode draws: the true plant, disturbances, reference and initial state of one env.

Everything comes from the env's own ``np_random``, in a fixed order, so an env seeded s
draws the same episode whether it runs alone or as member of any batch. The draws are made
in a few array calls (one uniform per scalar range, fixed-size blocks for impacts and the
reference), as a reset costs about as much as a hundred control ticks otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pipe_robot_env import layout as L
from pipe_robot_env.params import as_float
from pipe_robot_env.scenario import MIXED_REFERENCE_KINDS, ReferenceConfig, Scenario

# multisine: frequency ratios and amplitude shares of the components (shares sum to 1)
_MULTISINE_RATIOS = (1.0, 2.3, 3.7)
_MULTISINE_SHARES = (0.6, 0.3, 0.1)
# excitation: incommensurate ratios over a wider band, more weight on the fast components
_EXCITATION_RATIOS = (1.0, 2.7, 6.1)
_EXCITATION_SHARES = (0.5, 0.3, 0.2)
_MOVE_FRACTION = 0.5  # of a point-to-point segment spent moving (the rest dwells)
_SCAN_MOVE_FRACTION = 0.3  # of a scan stage spent advancing (the arm sweeps throughout)
_N_SCALARS = 40  # uniforms drawn per episode for the scalar ranges (some spare)


def reference_width(scenario: Scenario) -> int:
    """Columns of one joint's reference row: enough segments for the shortest segment time."""
    n_segments = math.ceil(scenario.episode_time / scenario.reference.segment_time.low) + 1
    return L.REF_SEGMENTS + 3 * n_segments


def max_impacts(scenario: Scenario) -> int:
    """Impact slots per env: the Poisson count's mean plus 8 standard deviations."""
    mean = scenario.disturbances.impact_rate * scenario.episode_time
    return int(math.ceil(mean + 8.0 * math.sqrt(mean) + 1.0)) if mean > 0 else 1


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
    u: Iterator[float] = iter(rng.random(_N_SCALARS).tolist())
    nominal = sc.nominal.robot
    plant = sc.plant
    true = {
        name: getattr(plant, name).at(next(u), float(getattr(nominal, name)))
        for name in ("m_body", "m_arm", "inertia_arm", "l_com", "inclination")
    }
    told_inclination = true["inclination"] + plant.inclination_error.at(next(u))
    p = [0.0] * L.P_SIZE  # a list: item assignment is several times cheaper than into the array
    p[L.P_M_BODY], p[L.P_M_ARM], p[L.P_INERTIA] = true["m_body"], true["m_arm"], true["inertia_arm"]
    p[L.P_L_COM], p[L.P_GRAVITY], p[L.P_ALPHA] = true["l_com"], as_float(nominal.gravity), true["inclination"]
    p[L.N_M_BODY], p[L.N_M_ARM] = as_float(nominal.m_body), as_float(nominal.m_arm)
    p[L.N_INERTIA], p[L.N_L_COM] = as_float(nominal.inertia_arm), as_float(nominal.l_com)
    p[L.N_GRAVITY], p[L.N_ALPHA] = as_float(nominal.gravity), told_inclination
    p[L.N_COULOMB : L.N_COULOMB + 2] = sc.nominal.coulomb
    p[L.N_VISCOUS : L.N_VISCOUS + 2] = sc.nominal.viscous
    p[L.N_V_EPS] = sc.nominal.v_eps

    fr = sc.friction
    friction_scale = fr.scale.at(next(u), 1.0)
    p[L.F_COULOMB : L.F_COULOMB + 2] = [friction_scale * f for f in fr.coulomb]
    p[L.F_STATIC : L.F_STATIC + 2] = [friction_scale * f for f in fr.static]
    p[L.F_VISCOUS : L.F_VISCOUS + 2] = [friction_scale * f for f in fr.viscous]
    p[L.F_VS : L.F_VS + 2] = fr.stribeck_velocity
    p[L.F_SIGMA0 : L.F_SIGMA0 + 2] = fr.bristle_stiffness
    p[L.F_SIGMA1 : L.F_SIGMA1 + 2] = fr.bristle_damping
    p[L.F_V_EPS] = fr.v_eps

    p[L.A_TAU_MAX : L.A_TAU_MAX + 2] = sc.actuators.tau_max
    p[L.A_LAG] = sc.actuators.time_constant.at(next(u))
    p[L.S_NOISE : L.S_NOISE + 2] = sc.sensors.noise_x.at(next(u)), sc.sensors.noise_theta.at(next(u))
    p[L.S_RES : L.S_RES + 2] = sc.sensors.resolution_x, sc.sensors.resolution_theta

    d = sc.disturbances
    p[L.D_CONST : L.D_CONST + 2] = d.constant_x.at(next(u)), d.constant_theta.at(next(u))
    p[L.D_STEP : L.D_STEP + 2] = d.step_x.at(next(u)), d.step_theta.at(next(u))
    p[L.D_STEP_TIME] = d.step_time.at(next(u))
    p[L.D_SINE : L.D_SINE + 2] = d.sine_x.at(next(u)), d.sine_theta.at(next(u))
    p[L.D_SINE_OMEGA] = 2.0 * math.pi * d.sine_frequency.at(next(u))
    p[L.D_SINE_PHASE : L.D_SINE_PHASE + 2] = 2.0 * math.pi * next(u), 2.0 * math.pi * next(u)
    p[L.D_CABLE_BASE] = d.cable_base.at(next(u))
    p[L.D_CABLE_GAIN] = d.cable_gain.at(next(u))
    p[L.D_SEAM_FORCE] = d.seam_force.at(next(u))
    p[L.D_SEAM_SPACING] = d.seam_spacing.at(next(u))
    p[L.D_SEAM_PHASE] = p[L.D_SEAM_SPACING] * next(u)
    p[L.D_SEAM_WIDTH] = d.seam_width
    n_impacts = _draw_impacts(sc, rng, impacts)

    p[L.K_COS_ALPHA], p[L.K_SIN_ALPHA] = math.cos(p[L.P_ALPHA]), math.sin(p[L.P_ALPHA])
    p[L.K_COS_TOLD], p[L.K_SIN_TOLD] = math.cos(p[L.N_ALPHA]), math.sin(p[L.N_ALPHA])
    p[L.K_LAG_KEEP] = math.exp(-sc.control_dt / p[L.A_LAG]) if p[L.A_LAG] > 0.0 else 0.0
    p[L.E_ENV : L.E_ENV + 2] = sc.envelope_x, sc.envelope_theta
    p[L.R_SCALE : L.R_SCALE + 2] = sc.reward.scale_x, sc.reward.scale_theta
    p[L.R_W_EFFORT], p[L.R_W_SMOOTH] = sc.reward.effort_weight, sc.reward.smoothness_weight
    p[L.R_W_TORQUE_VARIATION] = sc.reward.torque_variation_weight
    p[L.R_W_QUADRATIC] = sc.reward.quadratic_weight

    kind = _draw_reference(sc.reference, sc.episode_time, rng, u, ref)
    q0 = (_reference_start(ref[0]) + sc.initial_error_x.at(next(u)),
          _reference_start(ref[1]) + sc.initial_error_theta.at(next(u)))
    p[L.D_X_START] = q0[0]
    params[:] = p
    state[:] = 0.0
    state[L.X_POS], state[L.X_TH] = q0
    seed = int(rng.integers(0, 2**63))

    drawn = {
        "params": np.array([true[name] if name in true else as_float(nominal.gravity) for name in L.PARAMS_FIELDS]),
        "inclination_told": told_inclination,
        "friction_scale": friction_scale,
        "actuator_lag": p[L.A_LAG],
        "encoder_noise": np.array([p[L.S_NOISE], p[L.S_NOISE + 1]]),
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
    slots = impacts.shape[0]
    arrivals = np.cumsum(rng.exponential(1.0 / d.impact_rate, slots))
    u = rng.random((slots, 4))
    n = int(np.searchsorted(arrivals, sc.episode_time))
    sign = np.where(u[:n, 0] < 0.5, 1.0, -1.0)
    dur, fx, fth = d.impact_duration, d.impact_x, d.impact_theta
    impacts[:n, L.IMP_T0] = arrivals[:n]
    impacts[:n, L.IMP_DUR] = dur.low + (dur.high - dur.low) * u[:n, 1]
    impacts[:n, L.IMP_X] = sign * (fx.low + (fx.high - fx.low) * u[:n, 2])
    impacts[:n, L.IMP_TH] = sign * (fth.low + (fth.high - fth.low) * u[:n, 3])
    return n


def _reference_start(row: NDArray[np.float64]) -> float:
    """q_d(0): the offset plus each sinusoid's value at t = 0 (segments start from zero)."""
    sines = row[L.REF_SINES : L.REF_SEGMENTS].tolist()
    return row[L.REF_OFFSET] + sum(a * math.sin(phase) for a, phase in zip(sines[0::3], sines[2::3], strict=True))


def _draw_reference(cfg: ReferenceConfig, episode_time: float, rng: np.random.Generator, u: Iterator[float],
                    ref: NDArray[np.float64]) -> str:
    kind: str = cfg.kind  # mixed becomes one of the others
    kind_u = next(u)
    if kind == "mixed":
        kind = MIXED_REFERENCE_KINDS[int(kind_u * len(MIXED_REFERENCE_KINDS))]
    ref[:] = 0.0
    segments = ref[:, L.REF_SEGMENTS :].reshape(2, -1, 3)
    segments[:, :, 0] = math.inf  # unused segments never start
    segments[:, :, 1] = 1.0
    amplitudes = (cfg.amplitude_x.at(next(u)), cfg.amplitude_theta.at(next(u)))
    frequencies = (cfg.frequency_x.at(next(u)), cfg.frequency_theta.at(next(u)))
    period = cfg.segment_time.at(next(u))
    step = cfg.scan_step.at(next(u))
    random_phase = cfg.random_phase or kind == "excitation"
    phases = 2.0 * math.pi * rng.random((2, L.N_SINES)) if random_phase else np.zeros((2, L.N_SINES))
    n = min(math.ceil(episode_time / period), segments.shape[1])

    def sine(joint: int, k: int, amplitude: float, frequency: float) -> None:
        ref[joint, L.REF_SINES + 3 * k : L.REF_SINES + 3 * k + 3] = (
            amplitude, 2.0 * math.pi * frequency, phases[joint, k])

    if kind == "sinusoid":
        for j in range(2):
            sine(j, 0, amplitudes[j], frequencies[j])
    elif kind in ("multisine", "excitation"):
        ratios, shares = ((_MULTISINE_RATIOS, _MULTISINE_SHARES) if kind == "multisine"
                          else (_EXCITATION_RATIOS, _EXCITATION_SHARES))
        for j in range(2):
            for k, (ratio, share) in enumerate(zip(ratios, shares, strict=True)):
                sine(j, k, share * amplitudes[j], ratio * frequencies[j])
    elif kind == "min_jerk":
        targets = np.multiply(np.array(amplitudes)[:, None], 2.0 * rng.random((2, n)) - 1.0)
        segments[:, :n, 0] = period * np.arange(n)
        segments[:, :n, 1] = _MOVE_FRACTION * period
        segments[:, :n, 2] = np.diff(targets, axis=1, prepend=0.0)
    else:  # scan: the crawler advances stage by stage while the arm sweeps
        segments[0, :n, 0] = period * np.arange(n)
        segments[0, :n, 1] = _SCAN_MOVE_FRACTION * period
        segments[0, :n, 2] = step
        sine(1, 0, amplitudes[1], frequencies[1])
    return kind
