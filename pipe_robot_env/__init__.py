"""pipe-robot-gym: a 2-DOF in-pipe robot (crawler + arm) as Gymnasium environments.

Importing this package registers ``PipeRobot-v0`` (with a native vector entry point).
"""

from gymnasium.envs.registration import register, registry

from pipe_robot_env import layout
from pipe_robot_env.params import RobotParams
from pipe_robot_env.presets import PRESETS, get_preset, load_scenario, resolve_scenario
from pipe_robot_env.robot_log import LOG_FORMAT_VERSION, EpisodeLogger, RobotLog, read_log, write_log
from pipe_robot_env.scenario import REFERENCE_KINDS, Scenario

__all__ = ["LOG_FORMAT_VERSION", "OBS", "PARAMS", "PRESETS", "REFERENCE_KINDS", "TERMINATION_REASONS",
           "EpisodeLogger", "RobotLog", "RobotParams", "Scenario", "get_preset", "load_scenario", "read_log",
           "resolve_scenario", "write_log"]

OBS = {
    "q_measured": layout.OBS_Q_MEASURED, "ref": layout.OBS_REF, "ref_vel": layout.OBS_REF_VEL,
    "ref_acc": layout.OBS_REF_ACC, "error": layout.OBS_ERROR, "prev_action": layout.OBS_PREV_ACTION,
    "inclination": layout.OBS_INCLINATION, "true_q": layout.OBS_TRUE_Q, "true_qd": layout.OBS_TRUE_QD,
}
"""Index of the first entry of each observation field (pairs are (axial, arm))."""
PARAMS = {name: i for i, name in enumerate(layout.PARAMS_FIELDS)}
"""Index of each true plant parameter in ``info["params"]`` (e.g. ``PARAMS["inclination"] == 4``)."""
TERMINATION_REASONS = layout.TERMINATION_REASONS
"""``TERMINATION_REASONS[info["termination_reason"]]`` names why an episode ended: ``""`` (it did
not), ``"left_envelope_x"``, ``"left_envelope_theta"`` or ``"diverged"``."""
# REFERENCE_KINDS[info["reference_kind"]] names the episode's reference: sinusoid, multisine,
# min_jerk, scan or excitation
__version__ = "0.1.0"

if "PipeRobot-v0" not in registry:
    register(
        id="PipeRobot-v0",
        entry_point="pipe_robot_env.env:PipeRobotEnv",
        vector_entry_point="pipe_robot_env.vector_env:PipeRobotVectorEnv",
    )
