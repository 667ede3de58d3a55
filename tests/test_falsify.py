"""Falsification: the uncertainty set, pinned scenarios in one batch, the search's record and replay."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from evaluation.cli import main
from evaluation.episodes import episode_rows
from evaluation.falsify import cost, falsify, pin, uncertainty_set
from pipe_robot_env.config import Range
from pipe_robot_env.presets import get_preset, load_scenario
from pipe_robot_env.vector_env import PipeRobotVectorEnv

RANDOMIZED = get_preset("randomized")
SMALL = {"popsize": 4, "episode_time": 1.0}


def test_the_uncertainty_set_is_every_range_that_draws_and_the_mixed_kind():
    paths = [d.path for d in uncertainty_set(RANDOMIZED)]
    for path in ("plant.m_body", "plant.inclination_error", "friction.scale", "disturbances.step_time",
                 "sensors.noise_theta", "actuators.time_constant", "reference.segment_time", "initial_error_x",
                 "reference.kind"):
        assert path in paths
    assert "disturbances.impact_duration" in paths and "sensors.resolution_x" not in paths  # a float, not a range
    assert uncertainty_set(get_preset("nominal")) == []
    assert [d.path for d in uncertainty_set(get_preset("inclined"))] == ["plant.inclination"]


def test_pinning_fixes_every_dimension_at_its_quantile():
    dims = uncertainty_set(RANDOMIZED)
    low = pin(RANDOMIZED, dims, np.zeros(len(dims)))
    high = pin(RANDOMIZED, dims, np.ones(len(dims)))
    assert uncertainty_set(low) == [] and uncertainty_set(high) == []
    assert low.plant.m_body == Range.relative(-0.3, -0.3) and high.plant.m_body == Range.relative(0.3, 0.3)
    assert low.disturbances.step_time == Range.fixed(1.0) and high.disturbances.step_time == Range.fixed(8.0)
    assert low.reference.kind == "sinusoid" and high.reference.kind == "scan"
    assert low.actuators.tau_max == RANDOMIZED.actuators.tau_max  # what is not drawn stays


def test_cost_ranks_every_failure_above_every_completed_episode_and_early_failures_highest():
    done = episode_rows("pid", "randomized", [0, 1], episode_time=1.0)[0]
    completed = {"failed": False, "nrmse": max(r["nrmse"] for r in done), "failure_time": None}
    late = {"failed": True, "nrmse": 225.0, "failure_time": 0.9}
    early = {"failed": True, "nrmse": 225.0, "failure_time": 0.1}
    assert cost(early, 1.0) == pytest.approx(225.9) and cost(late, 1.0) == pytest.approx(225.1)
    assert cost(completed, 1.0) < cost(late, 1.0) < cost(early, 1.0)


def test_an_env_of_a_batch_of_pinned_scenarios_runs_the_episode_it_runs_alone():
    dims = uncertainty_set(RANDOMIZED)
    rng = np.random.default_rng(5)
    cases = [pin(RANDOMIZED, dims, rng.random(len(dims))) for _ in range(3)]
    batch = episode_rows("antsmc_ndo", "randomized", [7, 7, 8], episode_time=1.0, episode_scenarios=cases)[0]
    for row, case, seed in zip(batch, cases, (7, 7, 8), strict=True):
        alone = episode_rows("antsmc_ndo", case, [seed], episode_time=1.0)[0][0]
        assert row["nrmse"] == alone["nrmse"] and row["chattering"] == alone["chattering"]
    assert batch[0]["nrmse"] != batch[1]["nrmse"]  # the same seed, another point of the set


@pytest.mark.parametrize("change, field", [({"control_dt": 2e-3}, "control_dt"),
                                           ({"episode_time": 5.0}, "episode_ticks")])
def test_a_batch_refuses_episode_scenarios_of_other_settings(change, field):
    with pytest.raises(ValueError, match=rf"episode_scenarios\[1\]\.{field} must equal"):
        PipeRobotVectorEnv(2, RANDOMIZED, episode_scenarios=[RANDOMIZED, RANDOMIZED.replace(**change)])
    other = RANDOMIZED.replace(disturbances=RANDOMIZED.disturbances.__class__(impact_rate=3.0))
    with pytest.raises(ValueError, match=r"episode_scenarios\[0\]\.disturbances\.impact_rate must equal"):
        PipeRobotVectorEnv(1, RANDOMIZED, episode_scenarios=[other])
    with pytest.raises(ValueError, match="one scenario per env"):
        PipeRobotVectorEnv(2, RANDOMIZED, episode_scenarios=[RANDOMIZED])


def test_the_written_worst_case_replays_its_cost_through_evaluate(tmp_path, capsys):
    summary = falsify("pid", "randomized", 8, tmp_path / "pid", log=lambda _: None, **SMALL)
    searched = [r["cost"] for line in map(json.loads, (tmp_path / "pid" / "search.jsonl").read_text().splitlines())
                for r in line["rows"]]
    assert len(searched) == summary["episodes"] == 8 and summary["search"]["cost"] == max(searched)
    assert summary["replay"]["reproduced"]
    assert main(["evaluate", "--scenario", str(tmp_path / "pid" / "worst.yaml"), "--controllers", "pid",
                 "--seeds", "0-0", "--out", str(tmp_path / "replay"), "--no-progress"]) == 0
    replayed = json.loads((tmp_path / "replay" / "results.jsonl").read_text().splitlines()[0])
    assert cost(replayed, 1.0) == summary["search"]["cost"]
    assert load_scenario(tmp_path / "pid" / "top" / "2.yaml").name == "randomized-worst-2"
    assert (tmp_path / "pid" / "progress.png").stat().st_size > 10_000


@pytest.mark.parametrize("name", ["mpc_ndo"])
def test_an_mpc_rung_is_searched_and_its_worst_case_replays(name, tmp_path):
    pytest.importorskip("daqp")
    summary = falsify(name, "randomized", 8, tmp_path / name, log=lambda _: None, **SMALL)
    assert summary["episodes"] == 8 and summary["replay"]["reproduced"]
    assert main(["evaluate", "--scenario", str(tmp_path / name / "worst.yaml"), "--controllers", name,
                 "--seeds", "0-0", "--out", str(tmp_path / "replay"), "--no-progress"]) == 0
    replayed = json.loads((tmp_path / "replay" / "results.jsonl").read_text().splitlines()[0])
    assert cost(replayed, 1.0) == summary["search"]["cost"]


def test_a_run_folder_is_searched_as_its_registry_entry(tmp_path):
    from agents.registry import PRETRAINED_DIR

    by_name = falsify("residual_sac", "randomized", 8, tmp_path / "name", log=lambda _: None, **SMALL)
    by_folder = falsify(str(PRETRAINED_DIR / "residual_sac"), "randomized", 8, tmp_path / "folder",
                        log=lambda _: None, **SMALL)
    assert by_folder["search"]["cost"] == by_name["search"]["cost"] and by_folder["replay"]["reproduced"]
    assert main(["falsify", str(tmp_path), "--out", str(tmp_path / "e")]) == 2  # no policy there


def test_a_folder_without_a_finished_policy_is_refused_naming_it(tmp_path):
    (tmp_path / "model.zip").write_bytes(b"")
    with pytest.raises(ValueError, match=f"{tmp_path}: a folder without policy.yaml, so no finished run"):
        episode_rows(str(tmp_path), "randomized", [0], episode_time=0.1)


def test_a_stopped_search_resumes_to_the_uninterrupted_result(tmp_path):
    whole = falsify("smc", "randomized", 12, tmp_path / "whole", seed=3, log=lambda _: None, **SMALL)
    record = tmp_path / "cut" / "search.jsonl"
    falsify("smc", "randomized", 12, tmp_path / "cut", seed=3, log=lambda _: None, **SMALL)
    lines = record.read_text().splitlines(keepends=True)
    record.write_text(lines[0] + lines[1][: len(lines[1]) // 2])  # stopped while writing generation 2
    (tmp_path / "cut" / "random.jsonl").unlink()
    logged: list[str] = []
    resumed = falsify("smc", "randomized", 12, tmp_path / "cut", seed=3, log=logged.append, **SMALL)
    assert "resuming the search after generation 1 of 3" in logged[0]
    assert resumed["search"] == whole["search"] | {"seconds": resumed["search"]["seconds"]}
    assert record.read_text().count("\n") == 3
    assert resumed["random"]["cost"] == whole["random"]["cost"]


def test_a_record_states_the_wall_time_the_search_took(tmp_path):
    """Each line's seconds: the search's wall time up to it (never the sum of the lines before)."""
    tic = time.perf_counter()
    summary = falsify("smc", "randomized", 16, tmp_path / "s", seed=3, log=lambda _: None, **SMALL)
    wall = time.perf_counter() - tic
    seconds = [json.loads(line)["seconds"] for line in (tmp_path / "s" / "search.jsonl").read_text().splitlines()]
    assert len(seconds) == 4 and all(b > a > 0 for a, b in zip(seconds, seconds[1:], strict=False))
    assert summary["search"]["seconds"] == seconds[-1]
    assert summary["search"]["seconds"] + summary["random"]["seconds"] <= wall


def test_a_folder_of_another_search_is_refused_and_bad_arguments_named(tmp_path):
    falsify("pid", "randomized", 8, tmp_path, log=lambda _: None, **SMALL)
    with pytest.raises(ValueError, match="holds a search with another budget"):
        falsify("pid", "randomized", 12, tmp_path, log=lambda _: None, **SMALL)
    with pytest.raises(ValueError, match="holds a search with another controller"):
        falsify("smc", "randomized", 8, tmp_path, log=lambda _: None, **SMALL)
    with pytest.raises(ValueError, match=r"budget must be an integer >= 8 episodes \(2 generations of 4\), got 7"):
        falsify("pid", "randomized", 7, tmp_path / "b", **SMALL)
    with pytest.raises(ValueError, match="draws nothing at random"):
        falsify("pid", "nominal", 8, tmp_path / "c", **SMALL)
    with pytest.raises(ValueError, match="popsize must be an integer >= 2"):
        falsify("pid", "randomized", 8, tmp_path / "d", popsize=1)
    record = tmp_path / "search.jsonl"
    first, *rest = record.read_text().splitlines(keepends=True)
    changed = json.loads(first)
    changed["rows"][0]["cost"] += 1e-9  # as if the controller had changed since
    record.write_text(json.dumps(changed) + "\n" + "".join(rest))
    with pytest.raises(ValueError, match="no longer gives the recorded costs"):
        falsify("pid", "randomized", 8, tmp_path, log=lambda _: None, **SMALL)
    assert main(["falsify", "nope", "--out", str(tmp_path / "e")]) == 2
    assert main(["falsify", "pid", "--gains", "smc=x.yaml", "--out", str(tmp_path / "e")]) == 2
