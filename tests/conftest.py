import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotResidual-v0, and through pipe_robot_env PipeRobot-v0)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)
