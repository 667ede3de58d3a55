"""Equal-budget tuning: the search-space rules, studies that resume and reproduce, --gains."""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
import sqlite3
from datetime import datetime

import numpy as np
import pytest

from baselines import ControllerGains, make_controller
from baselines.gains import (
    LQR_ZETA_MIN,
    MPC_MAX_HORIZON,
    CtcGains,
    MpcGains,
    lqr_weights_from_modes,
    pid_from_modes,
)
from evaluation.cli import main
from evaluation.results import read_results
from evaluation.tuning import (
    DECADES,
    GAMMA_RANGE,
    MAX_WIDENINGS,
    MODES,
    RUNG_COORDINATES,
    ZETA_RANGE,
    Dimension,
    binding,
    containing,
    design_start,
    gains_of,
    last_third_improvement,
    plot_fronts,
    search_space,
    study_best,
    tune,
    widened,
)
from pipe_robot_env.presets import get_preset

TINY = get_preset("randomized").replace(episode_time=0.3)


@pytest.mark.parametrize("rung", list(RUNG_COORDINATES))
def test_every_coordinate_starts_spanning_two_decades_each_way_of_its_design_rule_start(rung: str) -> None:
    defaults = design_start()
    span = 10**DECADES
    assert span == 100.0
    for dim in search_space(rung, TINY):
        group, key, *joint = dim.name.split(".")
        value = defaults[group][key]
        assert dim.start == (value[int(joint[0])] if joint else value)
        assert dim.low <= dim.start <= dim.high
        if key == "gamma":
            assert (dim.low, dim.high, dim.log, dim.hard_low, dim.hard_high) == (*GAMMA_RANGE, False, True, True)
        elif key == "eps":
            assert dim.low == pytest.approx(max(dim.start / span, 2 * TINY.control_dt)) and dim.high == dim.start * span
            assert dim.hard_low and not dim.hard_high
        elif key == "gain":
            assert dim.low == dim.start / span
            assert dim.high == pytest.approx(min(dim.start * span, 0.45 / TINY.control_dt)) and dim.hard_high
        elif key == "horizon":  # at least a solve period, at most the compute budget's
            assert (dim.low, dim.high) == (max(dim.start / span, MpcGains().solve_period),
                                           min(dim.start * span, MPC_MAX_HORIZON))
            assert dim.hard_low and dim.hard_high
        elif key == "zeta":  # fixed; LQR's and MPC's weights stay positive for any integrator pole
            low = LQR_ZETA_MIN if group == "lqr" else ZETA_RANGE[0]
            assert (dim.low, dim.high, dim.log, dim.hard_low, dim.hard_high) == (low, ZETA_RANGE[1], True, True, True)
        else:
            assert dim.log and math.isclose(dim.high / dim.low, span**2) and not (dim.hard_low or dim.hard_high)


def test_the_start_gives_each_group_searched_over_poles_only_the_poles_it_is_searched_over() -> None:
    start = design_start()
    for group, gains in (("pid", {"kp", "ki", "kd"}), ("lqr", {"q_int", "q_pos", "q_vel", "r"})):
        assert set(start[group]) - gains == set(MODES)
    assert set(start["ctc"]) == {"kp", "kd"}  # searched over its gains
    assert set(start["mpc"]) == {f.name for f in dataclasses.fields(MpcGains)}  # searched over its weights


@pytest.mark.parametrize("rung", ["pid", "lqr"])
def test_a_rung_searched_over_poles_starts_at_its_design_rule_gains_and_its_poles_place_the_gains(rung: str) -> None:
    dims = search_space(rung, TINY)
    start = gains_of({d.name: d.start for d in dims}, rung)
    defaults = ControllerGains().to_dict()
    for key, value in start[rung].items():
        np.testing.assert_allclose(value, defaults[rung][key], rtol=1e-12)
    # away from the start: the gains are the rung's own placing of the same poles
    params = {d.name: d.value_at(0.3 + 0.1 * k) for k, d in enumerate(dims)}
    placed = gains_of(params, rung)[rung]
    poles = {key: tuple(params[f"{rung}.{key}.{j}"] for j in range(2)) for key in MODES
             if f"{rung}.{key}.0" in params}
    place = {"pid": pid_from_modes, "lqr": lqr_weights_from_modes}[rung]
    assert placed == {key: list(value) for key, value in dataclasses.asdict(place(**poles)).items() if key in placed}
    assert set(placed) == set(start[rung])


def test_a_study_kept_over_other_coordinates_is_refused_not_resumed(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    tune("smc", TINY, tmp_path, trials=1, seeds=(0,), holdout=(), progress=False)
    monkeypatch.setitem(RUNG_COORDINATES, "smc", tuple(p for p in RUNG_COORDINATES["smc"] if p != "sliding.phi"))
    with pytest.raises(ValueError, match=r"searches .*sliding\.phi\.0.*not this version's"):
        tune("smc", TINY, tmp_path, trials=2, seeds=(0,), holdout=(), progress=False)


def test_a_binding_side_widens_by_a_decade_unless_it_is_a_hard_limit() -> None:
    dims = {d.name: d for d in search_space("ntsmc_ndo", TINY)}
    inside = {name: d.start for name, d in dims.items()}
    assert widened(list(dims.values()), inside, TINY) == list(dims.values())
    assert binding(list(dims.values()), inside) == {}
    at_edges = dict(inside, **{"sliding.k1.0": dims["sliding.k1.0"].low * 1.01,
                               "sliding.phi.1": dims["sliding.phi.1"].high * 0.99,
                               "observer.eps": dims["observer.eps"].low, "ndo.gain": dims["ndo.gain"].high,
                               "sliding.gamma": GAMMA_RANGE[1]})
    wider = {d.name: d for d in widened(list(dims.values()), at_edges, TINY)}
    assert wider["sliding.k1.0"].low == pytest.approx(dims["sliding.k1.0"].low / 10)
    assert wider["sliding.k1.0"].high == dims["sliding.k1.0"].high
    assert wider["sliding.phi.1"].high == pytest.approx(dims["sliding.phi.1"].high * 10)
    for hard in ("observer.eps", "ndo.gain", "sliding.gamma"):  # the law's limits never move
        assert wider[hard] == dims[hard]
    assert sum(wider[n] != dims[n] for n in dims) == 2
    assert binding(list(dims.values()), at_edges) == {
        "sliding.k1.0": "low", "sliding.phi.1": "high", "observer.eps": "low (hard limit)",
        "ndo.gain": "high (hard limit)", "sliding.gamma": "high (hard limit)"}


def test_widening_stops_after_its_limit_and_the_side_is_reported_as_binding() -> None:
    dims = [Dimension("pid.omega.0", 10.0, 1000.0, True, 100.0)]
    for _ in range(MAX_WIDENINGS + 2):
        dims = widened(dims, {"pid.omega.0": dims[0].high}, TINY)
    assert dims[0].high == pytest.approx(100.0 * 10 ** (DECADES + MAX_WIDENINGS))
    assert binding(dims, {"pid.omega.0": dims[0].high}) == {"pid.omega.0": "high"}


def test_the_last_third_improvement_is_read_off_the_best_so_far() -> None:
    # the best of the first 4 trials, then of all 6
    assert last_third_improvement(np.array([4.0, 3.0, 2.0, 1.5, 1.9, 1.0])) == pytest.approx((1.5 - 1.0) / 1.5)
    assert last_third_improvement(np.array([4.0, 1.0, 2.0, 3.0, 5.0, 6.0])) == 0.0
    assert last_third_improvement(np.array([2.0])) == 0.0


def test_the_rungs_share_the_rules_and_differ_only_in_what_they_read() -> None:
    pairs = {name: len(search_space(name, TINY)) for name in RUNG_COORDINATES}
    assert pairs == {"pid": 7, "ctc": 5, "lqr": 7, "smc": 9, "ntsmc": 13, "ntsmc_ndo": 14, "antsmc_ndo": 13,
                     "mpc": 8, "mpc_ndo": 9}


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


def _toward_fast_axial_pair(rung, gains, scenario, seeds):  # type: ignore[no-untyped-def]
    """A stand-in objective whose optimum (CTC's axial kp = 1e8) lies past the initial range's top."""
    kp = (gains or {}).get("ctc", {}).get("kp", [1.0])[0]
    value = abs(0.5 * math.log10(kp) - 4.0) + 0.01
    return {"nrmse": value, "chattering": 0.0, "objective": value, "failures": 0}


def test_a_study_whose_best_binds_widens_that_side_and_keeps_every_trial(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr("evaluation.tuning.evaluate_gains", _toward_fast_axial_pair)
    common = {"seeds": (0,), "holdout": (1,), "progress": False}
    summary = tune("ctc", TINY, tmp_path / "a", trials=60, **common)
    assert summary["trials"] == 60 and len(_trials(tmp_path / "a")) == 61
    # the compute: every stage's own trials (a widening's copies of the trials before it take none)
    with sqlite3.connect(f"file:{tmp_path / 'a' / 'study.db'}?mode=ro", uri=True) as db:
        rows = db.execute("SELECT study_id, datetime_start, datetime_complete FROM trials "
                          "WHERE state = 'COMPLETE' ORDER BY study_id").fetchall()
    # timestamps parsed here, not by SQLite's julianday: its days-as-doubles lose ~50 us a trial
    per_stage = [sum((datetime.fromisoformat(end) - datetime.fromisoformat(start)).total_seconds()
                     for _, start, end in group) for _, group in itertools.groupby(rows, key=lambda r: r[0])]
    assert len(per_stage) >= 2 and summary["trial_seconds"] == pytest.approx(sum(per_stage), rel=1e-9)
    assert summary["widened_at"] and all(21 <= at < 60 for at in summary["widened_at"])  # after the random start
    top = CtcGains().kp[0] * 100
    low, high, _ = summary["ranges"]["ctc.kp.0"]
    decades = round(math.log10(high / top))  # other sides may bind too: the objective ignores them
    assert 1 <= decades <= len(summary["widened_at"]) and high == pytest.approx(top * 10**decades)
    assert summary["best_params"]["ctc.kp.0"] > top  # found past the initial range
    assert summary["best"]["ctc"]["kp"][0] == summary["best_params"]["ctc.kp.0"]
    assert [int(r.split(",")[0]) for r in _trials(tmp_path / "a")[1:]] == list(range(60))
    # a second run of the same study only reads it; a fresh one of the same seed is the same
    again = tune("ctc", TINY, tmp_path / "a", trials=60, **common)
    assert again["best"] == summary["best"] and again["widened_at"] == summary["widened_at"]
    tune("ctc", TINY, tmp_path / "b", trials=60, **common)
    assert _trials(tmp_path / "b") == _trials(tmp_path / "a")


def _toward_fast_axial_pair_chattering(rung, gains, scenario, seeds):  # type: ignore[no-untyped-def]
    """``_toward_fast_axial_pair`` with a chattering of 1/s, which a front's log axes can draw."""
    s = _toward_fast_axial_pair(rung, gains, scenario, seeds)
    return s | {"chattering": 1.0, "objective": s["objective"] + 0.1}


def test_a_front_started_from_an_optimum_past_its_ranges_widens_them_and_reaches_it(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr("evaluation.tuning.evaluate_gains", _toward_fast_axial_pair_chattering)
    single = tmp_path / "single"
    single.mkdir()
    optimum = {d.name: d.start for d in search_space("ctc", TINY)} | {"ctc.kp.0": 1e8}  # past the top 8000
    (single / "summary.json").write_text(json.dumps({"best_params": optimum}))
    common = {"seeds": (0,), "holdout": (1,), "progress": False, "pareto": True}
    summary = tune("ctc", TINY, tmp_path / "front", trials=3, start_from=study_best(single), **common)
    rows = _trials(tmp_path / "front")
    assert float(rows[2].split(",")[5 + list(optimum).index("ctc.kp.0")]) == pytest.approx(1e8, rel=1e-5)
    assert summary["ranges"]["ctc.kp.0"][1] == pytest.approx(CtcGains().kp[0] * 100 * 10**5)  # 5 decades wider
    assert summary["validation"]["objective"] == pytest.approx(0.11)  # the front reaches the optimum
    with pytest.raises(ValueError, match="other settings"):  # a resume from another start is refused
        tune("ctc", TINY, tmp_path / "front", trials=3, start_from=optimum | {"ctc.kp.0": 1e3}, **common)
    with pytest.raises(ValueError, match="applies to --method tpe"):
        tune("ctc", TINY, tmp_path / "cma", trials=3, start_from=optimum, method="cma", seeds=(0,), holdout=())


def test_a_start_outside_the_rungs_coordinates_or_limits_is_refused(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    dims = search_space("pid", TINY)
    optimum = {d.name: d.start for d in dims}
    for bad, message in (({"pid.zeta.0": 20.0}, r"pid\.zeta\.0 = 20 lies outside its limits \[0\.1, 10\]"),
                         ({"pid.omega.1": -1.0}, r"pid\.omega\.1 must be a finite positive number"),
                         ({"pid.kp.0": 1.0}, "not the rung's")):
        with pytest.raises(ValueError, match=message):
            containing(dims, optimum | bad, TINY)
    assert containing(dims, optimum, TINY) == dims
    with pytest.raises(ValueError, match="cannot read .*summary.json"):
        study_best(tmp_path)
    (tmp_path / "summary.json").write_text(json.dumps({"best": {}}))
    with pytest.raises(ValueError, match="has no best_params"):
        study_best(tmp_path)
    assert main(["tune", "ctc", "--start-from", str(tmp_path / "none"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert "--start-from: cannot read" in err and len(err.splitlines()) == 1 and not (tmp_path / "o").exists()


def test_a_cma_search_resumed_ends_where_an_uninterrupted_one_does(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr("evaluation.tuning.evaluate_gains", _toward_fast_axial_pair)
    common = {"seeds": (0,), "holdout": (1,), "progress": False, "method": "cma"}
    whole = tune("ctc", TINY, tmp_path / "whole", trials=25, **common)
    tune("ctc", TINY, tmp_path / "cut", trials=11, **common)  # stopped mid-generation
    resumed = tune("ctc", TINY, tmp_path / "cut", trials=25, **common)
    assert _trials(tmp_path / "cut") == _trials(tmp_path / "whole") and resumed["best"] == whole["best"]
    assert whole["validation"]["objective"] < whole["start_holdout"]["objective"]  # it searched
    assert whole["method"] == "cma" and whole["start_validation"] is None
    with pytest.raises(ValueError, match="--pareto studies use --method tpe"):
        tune("pid", TINY, tmp_path / "p", trials=2, pareto=True, **common)
