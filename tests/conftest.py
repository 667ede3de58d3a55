import numpy as np
import pytest

import agents  # noqa: F401  (registers PipeRobotResidual-v0, and through pipe_robot_env PipeRobot-v0)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(12345)


@pytest.fixture
def design_rule_gains(monkeypatch: pytest.MonkeyPatch) -> None:
    """Controllers built with the documented design-rule gains (``ControllerGains()``), not the
    shipped tuned ones, which a new tuning may move: for tests of the control laws."""
    from baselines import ControllerGains

    monkeypatch.setattr("baselines.controllers.default_gains", lambda rung: ControllerGains())
