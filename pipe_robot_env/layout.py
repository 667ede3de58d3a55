"""Column layout of the plant's batched arrays, shared by the Python shells and the kernels.

The kernels read these module-level integers as ``L.NAME``, which Numba compiles as
constants. Per-joint quantities take two consecutive columns: ``COL + 0`` (axial) and
``COL + 1`` (arm). Prefixes name the array: ``P_``/``N_``/``F_``/``A_``/``S_``/``D_``/``E_``/``R_``
and ``K_`` are columns of the parameters (true plant, nominal model, friction, actuators,
sensors, disturbances, envelope, reward, kernel constants), ``X_`` of the state, ``REF_`` of a
reference row, ``IMP_`` of an impact row, ``O_`` of the step outputs, ``OBS_`` of the
observation.
"""

import typing

# P: per-env parameters, shape (N, P_SIZE)
P_M_BODY, P_M_ARM, P_INERTIA, P_L_COM, P_GRAVITY, P_ALPHA = 0, 1, 2, 3, 4, 5
# nominal model, with the told inclination
N_M_BODY, N_M_ARM, N_INERTIA, N_L_COM, N_GRAVITY, N_ALPHA = 6, 7, 8, 9, 10, 11
N_COULOMB, N_VISCOUS, N_V_EPS = 12, 14, 16
# true friction
F_COULOMB, F_STATIC, F_VS, F_VISCOUS, F_SIGMA0, F_SIGMA1, F_V_EPS = 17, 19, 21, 23, 25, 27, 29
A_TAU_MAX, A_LAG = 30, 32
S_NOISE, S_RES = 33, 35
D_CONST, D_STEP, D_STEP_TIME, D_SINE, D_SINE_OMEGA, D_SINE_PHASE = 37, 39, 41, 42, 44, 45
D_CABLE_BASE, D_CABLE_GAIN, D_X_START = 47, 48, 49
D_SEAM_FORCE, D_SEAM_SPACING, D_SEAM_PHASE, D_SEAM_WIDTH = 50, 51, 52, 53
# a wrench set from outside the scenario (an adversary's), added every tick; zero after every
# draw, so an episode that never sets it is the scenario's alone
D_AGENT = 54
E_ENV, R_SCALE, R_W_EFFORT, R_W_SMOOTH, R_W_TORQUE_VARIATION, R_W_QUADRATIC = 56, 58, 60, 61, 62, 63
# kernel constants of the episode, written by draw_episode beside the values they come from
# (so they never outlive a draw): cos/sin of the true and told inclination, and the actuator
# lag's decay per tick exp(-dt / lag)
K_COS_ALPHA, K_SIN_ALPHA, K_COS_TOLD, K_SIN_TOLD, K_LAG_KEEP = 64, 65, 66, 67, 68
P_SIZE = 69

# S: per-env state, shape (N, S_SIZE)
X_POS, X_TH, X_VEL, X_THD, X_Z, X_TAU, X_TICK, X_PREV_A = 0, 1, 2, 3, 4, 6, 8, 9
S_SIZE = 11

# REF: per env and joint, offset then N_SINES (amplitude, omega, phase) then segments (t0, T, delta)
N_SINES = 3
REF_OFFSET, REF_SINES = 0, 1
REF_SEGMENTS = REF_SINES + 3 * N_SINES

# IMP: per env and impact, (start time, duration, peak force, peak torque)
IMP_T0, IMP_DUR, IMP_X, IMP_TH = 0, 1, 2, 3

# OUT: per-env step outputs, shape (N, OUT_SIZE)
O_TRACKING, O_EFFORT, O_SMOOTH = 0, 1, 2
O_TAU, O_EXT, O_DIST, O_FRICTION, O_REF, O_REF_VEL, O_ERR, O_QM = 3, 5, 7, 9, 11, 13, 15, 17
O_TICKS, O_REF_ACC, O_TORQUE_VARIATION = 19, 20, 22
OUT_SIZE = 23

# termination reasons (FLAG)
OK, LEFT_ENVELOPE_X, LEFT_ENVELOPE_THETA, DIVERGED = 0, 1, 2, 3
TERMINATION_REASONS = ("", "left_envelope_x", "left_envelope_theta", "diverged")

FrictionModel = typing.Literal["none", "coulomb_viscous", "stribeck", "lugre"]
FRICTION_MODELS: tuple[str, ...] = typing.get_args(FrictionModel)
"""The friction models by kernel code: ``FRICTION_MODELS[code]`` is the model's name."""
FRICTION_NONE = FRICTION_MODELS.index("none")
FRICTION_COULOMB_VISCOUS = FRICTION_MODELS.index("coulomb_viscous")
FRICTION_STRIBECK = FRICTION_MODELS.index("stribeck")
FRICTION_LUGRE = FRICTION_MODELS.index("lugre")

# observation: pairs (axial, arm) except the told inclination; see PipeRobotEnv's docstring
OBS_Q_MEASURED, OBS_REF, OBS_REF_VEL, OBS_REF_ACC, OBS_ERROR, OBS_PREV_ACTION, OBS_INCLINATION = 0, 2, 4, 6, 8, 10, 12
OBS_BASE = 13
# the observed errors are divided by these fixed scales [m, rad], whatever the reward's
OBS_ERROR_SCALE_X, OBS_ERROR_SCALE_THETA = 0.01, 0.05
OBS_TRUE_Q, OBS_TRUE_QD = 13, 15  # with full_state
OBS_FULL = OBS_BASE + 4

# info["params"]: the true plant's draws, in this order
PARAMS_FIELDS = ("m_body", "m_arm", "inertia_arm", "l_com", "inclination", "gravity")

PAIRED = frozenset({
    "N_COULOMB", "N_VISCOUS", "F_COULOMB", "F_STATIC", "F_VS", "F_VISCOUS", "F_SIGMA0", "F_SIGMA1", "A_TAU_MAX",
    "S_NOISE", "S_RES", "D_CONST", "D_STEP", "D_SINE", "D_SINE_PHASE", "D_AGENT", "E_ENV", "R_SCALE",
    "X_Z", "X_TAU", "X_PREV_A",
    "O_TAU", "O_EXT", "O_DIST", "O_FRICTION", "O_REF", "O_REF_VEL", "O_ERR", "O_QM", "O_REF_ACC",
    "OBS_Q_MEASURED", "OBS_REF", "OBS_REF_VEL", "OBS_REF_ACC", "OBS_ERROR", "OBS_PREV_ACTION", "OBS_TRUE_Q",
    "OBS_TRUE_QD",
})
"""The columns above that hold a pair (axial, arm); every other holds one value."""
