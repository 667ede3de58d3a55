"""pipe-robot record and identify: logs from the env as the real robot, and the fit of them."""

from __future__ import annotations

import numpy as np
import pytest

from evaluation.cli import main
from pipe_robot_env import PARAMS
from pipe_robot_env.presets import get_preset
from pipe_robot_env.robot_log import read_log


def test_record_writes_what_a_robot_logs(tmp_path):
    out = tmp_path / "logs"
    assert main(["record", "ctc", "--scenario", "randomized", "--seeds", "3-4", "--episode-time", "0.5",
                 "--reference", "excitation", "--out", str(out)]) == 0
    log = read_log(out / "seed_4.npz")
    assert log.samples == 500 and log.seed == 4 and log.scenario == "randomized" and log.dt == 1e-3
    truth = log.truth
    error = log.q_measured - truth["truth_q"]
    assert np.all(np.abs(error) < 5e-3) and np.any(error != 0.0)  # the drawn encoder noise, at most 1e-3 rad
    told_error = log.inclination_told[0] - truth["truth_params"][PARAMS["inclination"]]
    assert abs(told_error) <= 2 * np.pi / 180 + 1e-12 and told_error != 0.0  # randomized's +-2 deg
    limits = get_preset("randomized").actuators.tau_max
    assert np.all(np.abs(log.tau_applied) <= np.array(limits) + 1e-9) and np.ptp(log.tau_applied[:, 1]) > 0
