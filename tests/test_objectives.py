"""The two searches' objectives pinned to values worked by hand, so that a plausible slip (the
tuning objective losing its chattering term, the falsification minimizing its cost) fails."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from evaluation.episodes import episode_rows
from evaluation.falsify import falsify
from evaluation.tuning import evaluate_gains, gains_of, score, search_space
from pipe_robot_env.presets import get_preset


def test_the_tuning_objective_of_hand_made_rows_failures_included() -> None:
    rows = [{"nrmse": 2.0, "chattering": 30.0, "failed": False},
            {"nrmse": 225.0, "chattering": 4.0, "failed": True},  # a failure, scored at the envelope
            {"nrmse": 1.0, "chattering": 0.0, "failed": False}]
    # mean nRMSE 228 / 3 = 76, mean chattering 34 / 3; 0.1 s on each unit of chattering
    assert score(rows) == pytest.approx({"nrmse": 76.0, "chattering": 34 / 3, "objective": 76.0 + 3.4 / 3,
                                         "failures": 1}, rel=1e-12)
    assert score(rows[2:]) == {"nrmse": 1.0, "chattering": 0.0, "objective": 1.0, "failures": 0}
    assert score(rows[:1])["objective"] == pytest.approx(5.0)  # 2 + 0.1 x 30: chattering counts


def test_a_trial_scores_its_episodes_as_the_hand_made_rule_says() -> None:
    sc = get_preset("randomized").replace(episode_time=0.5)
    start = gains_of({d.name: d.start for d in search_space("smc", sc)}, "smc")
    rows, _ = episode_rows("smc", sc, [0, 1, 2], gains=start)
    nrmse, chattering = np.mean([r["nrmse"] for r in rows]), np.mean([r["chattering"] for r in rows])
    assert chattering > 1.0  # the term is not negligible on these episodes
    assert evaluate_gains("smc", start, sc, (0, 1, 2))["objective"] == pytest.approx(nrmse + 0.1 * chattering,
                                                                                     rel=1e-12)


def _generation_costs(path: Path) -> list[float]:
    return [float(np.mean([r["cost"] for r in json.loads(line)["rows"]])) for line in path.read_text().splitlines()]


@pytest.mark.parametrize("controller", ["pid", "antsmc_ndo"])
def test_a_short_falsification_ends_costlier_than_random_episodes_of_its_budget(tmp_path: Path,
                                                                                controller: str) -> None:
    """Six generations of six: the later half of the search's episodes cost more on average than
    as many random ones. (Its single worst need not beat the random worst on so small a budget;
    a search that minimized would end below the random mean, about 3.9 against 4.6 for pid.)"""
    summary = falsify(controller, "randomized", 36, tmp_path, popsize=6, episode_time=1.0, log=lambda _: None)
    search, random = _generation_costs(tmp_path / "search.jsonl"), _generation_costs(tmp_path / "random.jsonl")
    assert len(search) == len(random) == 6 and summary["episodes"] == 36
    assert np.mean(search[3:]) > 1.1 * np.mean(random)
    assert search[-1] > search[0]  # it climbs
