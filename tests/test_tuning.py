"""Equal-budget tuning: the search-space rules, studies that resume and reproduce, --gains."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from baselines import ControllerGains, make_controller
from baselines.gains import MPC_MAX_HORIZON, MpcGains
from evaluation.cli import main
from evaluation.results import read_results
from evaluation.tuning import GAMMA_RANGE, RUNG_GAINS, plot_fronts, search_space, tune
from pipe_robot_env.presets import get_preset

TINY = get_preset("randomized").replace(episode_time=0.3)


@pytest.mark.parametrize("rung", list(RUNG_GAINS))
def test_every_gain_spans_a_decade_each_way_of_its_design_rule_start(rung: str) -> None:
    defaults = ControllerGains().to_dict()
    for dim in search_space(rung, TINY):
        group, key, *joint = dim.name.split(".")
        value = defaults[group][key]
        assert dim.start == (value[int(joint[0])] if joint else value)
        assert dim.low <= dim.start <= dim.high
        if key == "gamma":
            assert (dim.low, dim.high, dim.log) == (*GAMMA_RANGE, False)
        elif key == "eps":
            assert dim.low == pytest.approx(max(dim.start / 10, 2 * TINY.control_dt)) and dim.high == dim.start * 10
        elif key == "gain":
            assert dim.low == dim.start / 10 and dim.high == pytest.approx(min(dim.start * 10, 0.45 / TINY.control_dt))
        elif key == "horizon":  # at least a solve period, at most the compute budget's
            assert (dim.low, dim.high) == (max(dim.start / 10, MpcGains().solve_period), min(dim.start * 10,
                                                                                             MPC_MAX_HORIZON))
        else:
            assert dim.log and math.isclose(dim.high / dim.low, 100.0)


def test_the_rungs_share_the_rules_and_differ_only_in_what_they_read() -> None:
    pairs = {name: len(search_space(name, TINY)) for name in RUNG_GAINS}
    assert pairs == {"pid": 7, "ctc": 5, "smc": 9, "ntsmc": 13, "ntsmc_ndo": 14, "antsmc_ndo": 13, "mpc": 8,
                     "mpc_ndo": 9}


def _trials(path) -> list[str]:  # type: ignore[no-untyped-def]
    return (path / "trials.csv").read_text().splitlines()


def test_a_study_starts_at_the_design_rules_resumes_and_reproduces(tmp_path) -> None:  # type: ignore[no-untyped-def]
    common = {"seeds": (0, 1), "holdout": (2,), "progress": False}
    first = tune("smc", TINY, tmp_path / "a", trials=3, **common)
    rows = _trials(tmp_path / "a")
    assert len(rows) == 4 and first["trials"] == 3
    # trial 0 is the principled start
    header, start = rows[0].split(","), rows[1].split(",")
    assert float(start[header.index("sliding.k1.0")]) == ControllerGains().sliding.k1[0]
    assert first["start_validation"]["objective"] == pytest.approx(float(start[header.index("objective")]), rel=1e-5)
    assert first["validation"]["objective"] <= first["start_validation"]["objective"]
    # resuming adds the missing trials only, and the finished ones stay as they were
    again = tune("smc", TINY, tmp_path / "a", trials=4, **common)
    assert again["trials"] == 4 and _trials(tmp_path / "a")[:4] == rows
    # the same seed gives the same study
    tune("smc", TINY, tmp_path / "b", trials=3, **common)
    assert _trials(tmp_path / "b") == rows
    # the gains file is what make_controller loads, and it reproduces the best trial
    controller = make_controller("smc", TINY, gains=tmp_path / "a" / "gains.yaml")
    best = again["best"]["sliding"]
    assert list(controller.gains.sliding.phi) == pytest.approx(best["phi"])
    assert json.loads((tmp_path / "a" / "summary.json").read_text())["holdout"]["objective"] > 0
    assert (tmp_path / "a" / "progress.png").stat().st_size > 10_000


def test_a_study_of_other_settings_is_refused(tmp_path) -> None:  # type: ignore[no-untyped-def]
    tune("pid", TINY, tmp_path, trials=1, seeds=(0,), holdout=(1,), progress=False)
    with pytest.raises(ValueError, match="was run with other settings"):
        tune("pid", TINY, tmp_path, trials=2, seeds=(0, 5), holdout=(1,), progress=False)
    with pytest.raises(ValueError, match="validation and held-out seeds overlap"):
        tune("pid", TINY, tmp_path / "x", trials=2, seeds=(0, 1), holdout=(1,), progress=False)


def test_a_pareto_study_writes_its_front(tmp_path) -> None:  # type: ignore[no-untyped-def]
    summary = tune("ctc", TINY, tmp_path, trials=3, seeds=(0,), holdout=(1,), pareto=True, progress=False)
    front = (tmp_path / "front.csv").read_text().splitlines()
    assert front[0] == "trial,nrmse,chattering,failures" and len(front) - 1 == len(summary["front"]) >= 1
    points = np.array([[p["nrmse"], p["chattering"]] for p in summary["front"]])
    for a in points:  # no point of the front is dominated by another
        assert not any((b <= a).all() and (b < a).any() for b in points)
    # ... and every trial not on it is dominated by one that is
    trials = np.genfromtxt(tmp_path / "trials.csv", delimiter=",", names=True)
    on_front = {p["trial"] for p in summary["front"]}
    for t in trials:
        if int(t["trial"]) not in on_front:
            assert any((p <= (t["nrmse"], t["chattering"])).all() for p in points)
    plot_fronts({"ctc": tmp_path}, {"ctc": (summary["validation"]["chattering"], summary["validation"]["nrmse"])},
                tmp_path / "fronts.png")
    assert (tmp_path / "fronts.png").stat().st_size > 10_000


def test_evaluate_takes_gains_files_per_rung(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    gains = tmp_path / "pid.yaml"
    gains.write_text("pid: {kp: [3000.0, 30.0]}\n")
    common = ["evaluate", "--scenario", "nominal", "--controllers", "pid", "--seeds", "1", "--episode-time", "0.5",
              "--no-progress", "--workers", "1"]
    assert main([*common, "--out", str(tmp_path / "default")]) == 0
    assert main([*common, "--out", str(tmp_path / "tuned"), "--gains", f"pid={gains}"]) == 0
    default, tuned = (read_results(tmp_path / f / "results.jsonl")[0] for f in ("default", "tuned"))
    assert tuned["rmse_theta"] != default["rmse_theta"]
    manifest = json.loads((tmp_path / "tuned" / "manifest.json").read_text())
    assert manifest["gains"]["pid"]["pid"]["kp"] == [3000.0, 30.0]
    capsys.readouterr()
    for bad, message in ((f"sac={gains}", "gains apply to the classical controllers"), ("pid", "must be NAME=FILE"),
                         (f"smc={gains}", "smc is not among the controllers evaluated")):
        assert main([*common, "--out", str(tmp_path / "bad"), "--gains", bad]) == 2
        err = capsys.readouterr().err.strip()
        assert message in err and len(err.splitlines()) == 1
