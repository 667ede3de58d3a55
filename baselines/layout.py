"""Column layout of the controllers' arrays (the kernels read these as ``B.NAME``, compiled as constants).

Pairs take two consecutive columns: ``COL + 0`` (axial) and ``COL + 1`` (arm).
"""

# controller kinds: each rung adds one layer of the paper's design (docs/model.md section 7);
# LQR is the model-based rival: optimal linear feedback through the same nominal model as CTC
PID, CTC, SMC, NTSMC, NTSMC_NDO, ANTSMC_NDO, LQR = 0, 1, 2, 3, 4, 5, 6

# G: gains and nominal model, one row shared by the batch
G_A1, G_A2, G_EPS, G_NDO = 0, 1, 2, 3
G_K1, G_K2, G_GAMMA, G_MU, G_REACH, G_PHI, G_SWITCH = 4, 6, 8, 9, 10, 12, 14
G_ETA, G_K_MIN, G_K_MAX, G_K_INIT = 16, 17, 18, 19
G_KP, G_KI, G_KD = 21, 23, 25  # PID gains, CTC's kp, kd, or LQR's feedback on (e, int e, ed)
G_M_BODY, G_M_ARM, G_INERTIA, G_L_COM, G_GRAVITY = 27, 28, 29, 30, 31
G_COULOMB, G_VISCOUS, G_V_EPS, G_TAU_MAX, G_DT = 32, 34, 36, 37, 39
# multiplier on the switching gain (k_hat for antsmc_ndo) in the control law only, not in the
# adaptation; 1.0 unless a gain-scheduling agent modulates it
G_K_SCALE = 40
G_SIZE = 42

# C: per-env controller state and signals
C_QH, C_VH, C_Z, C_DH, C_KH, C_INT, C_TAU_S, C_TAU, C_S, C_STARTED, C_EXTRA = 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 19
C_SIZE = 21

PAIRED = frozenset({
    "G_K1", "G_K2", "G_REACH", "G_PHI", "G_SWITCH", "G_K_INIT", "G_KP", "G_KI", "G_KD", "G_COULOMB", "G_VISCOUS",
    "G_TAU_MAX", "G_K_SCALE",
    "C_QH", "C_VH", "C_Z", "C_DH", "C_KH", "C_INT", "C_TAU_S", "C_TAU", "C_S", "C_EXTRA",
})
"""The columns above that hold a pair (axial, arm); every other holds one value."""
