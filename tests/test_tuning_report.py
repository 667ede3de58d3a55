"""The tuning page's convergence by budget: what a study stopped at each budget had."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from experiments import tuning


def test_each_budget_reads_only_its_first_trials(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(tuning, "BUDGET_STEP", 3)
    objective = [5.0, 4.0, 4.0, 4.0, 4.0, 2.0, 2.0, 1.9]  # improves late: at 6 trials, and a little at 8
    folder = tmp_path / "rung"
    folder.mkdir()
    (folder / "trials.csv").write_text("trial,objective\n" + "".join(f"{k},{v}\n" for k, v in enumerate(objective)))
    table = tuning.best_by_budget(tuning.objectives({"rung": folder}), trials=8)["rung"]
    assert [b for b, _, _ in table] == [3, 6, 8]
    assert [best for _, best, _ in table] == [4.0, 2.0, 1.9]
    # 3 trials: the best after two (4.0) is the best after three; 6: 4.0 after four, then 2.0; 8: 2.0 after six
    assert [gain for _, _, gain in table] == pytest.approx([0.0, 0.5, 0.05])


SUMMARY = {"validation": {"objective": 1.5, "nrmse": 1.0, "chattering": 5.0, "failures": 0},
           "holdout": {"objective": 1.5, "nrmse": 1.0, "chattering": 5.0, "failures": 0},
           "start_validation": {"objective": 3.0}, "shipped_holdout": {"objective": 2.0},
           "binding": {}, "ranges": {"pid.omega.0": [0.09, 900.0, "log"]}, "last_third_improvement": 0.004,
           "widened_at": [], "trial_seconds": 60.0, "validation_seeds": [0, 19], "holdout_seeds": [20, 39],
           "start_params": {"pid.omega.0": 9.0}, "best_params": {"pid.omega.0": 30.0},
           "best": {"pid": {"kp": [1.0, 2.0], "ki": [3.0, 4.0], "kd": [5.0, 6.0]}}}
"""A pid study's summary as ``tune`` writes it, cut to what the page reads."""


def test_the_page_marks_the_converged_budgets() -> None:
    row = [(300, 1.6, 0.08), (600, 1.5, 0.004)]
    single = {"pid": SUMMARY}
    page = tuning.report(single, {}, {}, 600, 0, by_budget={"pid": row})
    assert "| rung | 300 trials | 600 trials |" in page
    assert "| pid | 1.6, 8% | 1.5, **0.4%** |" in page
    # a linear rung's table holds the poles searched, then the gains they place
    assert "| pid.omega.0 | 9 | [0.09, 900] log | 30 |" in page
    assert "The gains these poles place: pid.kp = (1, 2), pid.ki = (3, 4), pid.kd = (5, 6)." in page


def test_a_rung_that_passes_then_fails_the_test_is_named() -> None:
    by_budget = {"lqr": [(300, 1.6, 0.02), (600, 1.55, 0.009), (900, 1.45, 0.066)],
                 "smc": [(300, 1.9, 0.003), (600, 1.9, 0.0), (900, 1.9, 0.0)],
                 "pid": [(300, 1.7, 0.04), (600, 1.69, 0.016), (900, 1.53, 0.097)]}
    assert tuning.relapses(by_budget) == {"lqr": (600, 900)}


def test_the_page_sets_the_search_over_gains_beside_the_one_over_poles(tmp_path: Path,
                                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    for name, folder in (("OVER_GAINS", "over_gains"), ("OVER_POLES", "over_poles")):
        monkeypatch.setattr(tuning, name, tmp_path / folder)
        (tmp_path / folder).mkdir()
    (tmp_path / "over_gains" / "pid.csv").write_text("trial,objective\n0,4.0\n1,3.0\n2,2.0\n3,1.0\n")
    (tmp_path / "over_poles" / "mpc.csv").write_text("trial,objective\n0,4.0\n1,3.5\n2,3.5\n3,3.0\n")
    folders = {}
    for rung in ("pid", "mpc", "smc"):  # smc kept no study over other coordinates: it is left out
        folders[rung] = tmp_path / rung
        folders[rung].mkdir()
        (folders[rung] / "trials.csv").write_text("trial,objective\n0,4.0\n1,1.0\n2,1.0\n3,1.0\n")
    both = tuning.gains_and_poles(tuning.other_coordinates(list(folders)), tuning.objectives(folders))
    assert list(both) == ["pid", "mpc"]
    table = tuning.over_gains_or_poles(both, trials=3)  # the first 3 trials of each
    # pid ships its poles (the study's trials), mpc its gains (the study's trials)
    assert table == {"pid": pytest.approx((3, 2.0, 1 / 3, 1.0, 0.0)), "mpc": pytest.approx((3, 1.0, 0.0, 3.5, 0.0))}
    page = tuning.report({"pid": {**SUMMARY, "ranges": {}}}, {}, {}, 3, 0, coordinates=table)
    assert "| pid | 3 | 2, 33% | 1, **0%** | poles |" in page
    assert "| mpc | 3 | 1, **0%** | 3.5, **0%** | gains |" in page
    # a study resumed past the other search compares at the other's budget, not with its later trials
    (folders["mpc"] / "trials.csv").write_text("trial,objective\n" + "".join(f"{k},{4.0 if k < 4 else 0.5}\n"
                                                                             for k in range(6)))
    both = tuning.gains_and_poles(tuning.other_coordinates(list(folders)), tuning.objectives(folders))
    assert tuning.over_gains_or_poles(both, trials=6)["mpc"] == pytest.approx((4, 4.0, 0.0, 3.0, 1 - 3.0 / 3.5))
    tuning.plot_over_gains_or_poles(both, 3, tmp_path / "figure.png")
    assert (tmp_path / "figure.png").stat().st_size > 0


def test_the_second_search_is_compared_episode_by_episode() -> None:
    rng = np.random.default_rng(1)
    before = rng.lognormal(0.0, 1.0, 200)  # episodes that differ far more than the two gains do
    low, high = tuning.change_interval(before, 0.95 * before)
    # paired by seed, a uniform 5% gain is known exactly, whatever the spread between episodes
    assert low == pytest.approx(-0.05) and high == pytest.approx(-0.05)
    # one episode near failure among 50 (objective 14 against about 1) leaves a 5% bar undecided
    calm = np.ones(50)
    one_bad = calm.copy()
    one_bad[7] = 14.0
    low, high = tuning.change_interval(one_bad, calm)
    assert low < -0.15 < -tuning.BEATEN < high


def test_the_check_compares_with_the_gains_installed_now(monkeypatch: pytest.MonkeyPatch) -> None:
    rows = {None: [{"nrmse": 1.0, "chattering": 10.0, "failed": False}] * 4,
            "found": [{"nrmse": 0.5, "chattering": 10.0, "failed": False}] * 4}
    monkeypatch.setattr(tuning, "evaluate_episodes", lambda rung, gains, sc, seeds: rows[gains and "found"])
    check = tuning.with_installed("pid", {"best": {"pid": {}}, "trials": 150,
                                          "holdout": {"objective": 9.0}})  # as the check study first scored it
    assert check["shipped_holdout"]["objective"] == pytest.approx(2.0)
    assert check["holdout"]["objective"] == pytest.approx(1.5)
    assert check["vs_shipped"] == pytest.approx(-0.25)
    page = tuning.report({"pid": SUMMARY}, {}, {"pid": check}, 600, 0)
    assert "| pid | 2 | 1.5 | -25.0% | -25.0% to -25.0% | **fails**: beaten by 25.0% |" in page
