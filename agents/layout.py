"""Column layout of the learned agents' own arrays (the kernels read these as ``A.NAME``, compiled
as constants).

Columns are handed out in the order declared (``pipe_robot_env.layout.Columns``). Pairs take two
consecutive columns: ``COL + 0`` (axial) and ``COL + 1`` (arm).
"""

from baselines import layout as B
from pipe_robot_env.layout import Columns

# EST: the alpha-beta state estimator's state; its first columns also lay out any estimated
# state (the observer estimator's, read from its rows)
ESTIMATE_COLUMNS = Columns()
EST_Q = ESTIMATE_COLUMNS.pair()
EST_V = ESTIMATE_COLUMNS.pair()
EST_STARTED = ESTIMATE_COLUMNS.scalar()
EST_SIZE = ESTIMATE_COLUMNS.size

# AG: per env, the agent's own state, shape (N, AG_SIZE)
AGENT_COLUMNS = Columns()
AG_TORQUE = AGENT_COLUMNS.pair()  # the torque a residual agent holds for the decision period
AG_ADDED = AGENT_COLUMNS.pair()  # the torque added at the last tick (the low-pass filter's output)
AG_FIRST_STAGE = AGENT_COLUMNS.pair()  # the filter's first stage's output, with two
AG_VARIATION = AGENT_COLUMNS.scalar()  # the base controller's own torque variation since the episode's start
AG_OWN_TAU = AGENT_COLUMNS.pair()  # the base controller's own torque at the last tick
AG_ESTIMATE = AGENT_COLUMNS.block(EST_SIZE)  # the alpha-beta estimator's state (EST_)
AG_OBSERVER = AGENT_COLUMNS.block(B.C_SIZE)  # the observer estimator's state, as a base controller's row (B.C_)
AG_SIZE = AGENT_COLUMNS.size

# FEAT: the base controller's signals in the agent's observation, after the plant's
# (``agents.residual.BASE_FEATURES``, in that order)
FEATURE_COLUMNS = Columns()
FEAT_ERROR = FEATURE_COLUMNS.pair()
FEAT_SLIDING = FEATURE_COLUMNS.pair()
FEAT_D_HAT = FEATURE_COLUMNS.pair()
FEAT_K_HAT = FEATURE_COLUMNS.pair()
FEAT_TAU_BASE = FEATURE_COLUMNS.pair()
N_FEATURES = FEATURE_COLUMNS.size

# ESTIMATE: the state estimator's entries of the observation, after the features
ESTIMATE_ENTRY_COLUMNS = Columns()
ESTIMATE_ERROR = ESTIMATE_ENTRY_COLUMNS.pair()
ESTIMATE_VELOCITY_ERROR = ESTIMATE_ENTRY_COLUMNS.pair()
N_ESTIMATE = ESTIMATE_ENTRY_COLUMNS.size

# RA: the residual agent's action
RESIDUAL_ACTION_COLUMNS = Columns()
RA_TORQUE = RESIDUAL_ACTION_COLUMNS.pair()  # the residual torque / (scale tau_max)
RA_BOUNDARY_LAYER = RESIDUAL_ACTION_COLUMNS.pair()  # exponents of the boundary layers' multipliers, with a range
RA_SIZE = RESIDUAL_ACTION_COLUMNS.size

# GA: the gain-scheduling agent's action, and the multipliers it sets, in the same order
GAIN_ACTION_COLUMNS = Columns()
GA_REACHING = GAIN_ACTION_COLUMNS.pair()
GA_PHI = GAIN_ACTION_COLUMNS.pair()
GA_SWITCHING = GAIN_ACTION_COLUMNS.pair()
N_GAIN_ACTIONS = GAIN_ACTION_COLUMNS.size
