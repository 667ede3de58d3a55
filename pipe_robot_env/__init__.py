"""pipe-robot-gym: a 2-DOF in-pipe robot (crawler + arm) as Gymnasium environments.

Importing this package registers ``PipeRobot-v0`` (with a native vector entry point).
"""

from gymnasium.envs.registration import register, registry

from pipe_robot_env.params import RobotParams
from pipe_robot_env.scenario import PRESETS, Scenario, get_preset, load_scenario, resolve_scenario

__all__ = ["PRESETS", "RobotParams", "Scenario", "get_preset", "load_scenario", "resolve_scenario"]
__version__ = "0.1.0"

if "PipeRobot-v0" not in registry:
    register(
        id="PipeRobot-v0",
        entry_point="pipe_robot_env.env:PipeRobotEnv",
        vector_entry_point="pipe_robot_env.vector_env:PipeRobotVectorEnv",
    )
