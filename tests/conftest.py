import os
import signal
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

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

    for where in ("baselines.controllers", "baselines.classical"):
        monkeypatch.setattr(f"{where}.default_gains", lambda rung: ControllerGains())


@pytest.fixture
def start_train() -> Callable[..., subprocess.Popen[str]]:
    """Starts ``pipe-robot train ARGS --hyperparams ...`` of this checkout in a subprocess in
    ``cwd``, its output piped, with a terminal's default SIGINT (a CI job run in the background
    may hand its children SIGINT ignored): for tests that stop a run as a user or a scheduler does."""

    def start(cwd: Path, args: list[str], hyperparams: dict[str, Any], **popen: Any) -> subprocess.Popen[str]:
        items = [f"{key}={value!r}" for key, value in hyperparams.items()]
        argv = [sys.executable, "-m", "evaluation.cli", "train", *args, "--hyperparams", *items]
        root = Path(__file__).resolve().parents[1]
        return subprocess.Popen(argv, cwd=cwd, env={**os.environ, "PYTHONPATH": str(root)}, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True,
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), **popen)

    return start
