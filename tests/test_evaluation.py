"""The evaluation harness: metrics, batching, resume, backends, the command line."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

import agents
from evaluation.cli import main
from evaluation.metrics import MEASURED, episode_metrics, settling_time
from evaluation.plots import legend_once, pyplot, save_figure, short_names
from evaluation.results import read_results, traces_of
from evaluation.rollout import Traces
from evaluation.runner import Job, evaluate, run_job
from evaluation.stats import bootstrap_ci, paired, summarize
from evaluation.suites import SuiteScenario, parse_seeds, stress_scenarios, suite_scenarios
from pipe_robot_env.presets import get_preset

SHORT = 0.5  # [s] episodes of the tests


def deterministic(rows: list[dict]) -> list[dict]:
    """Rows without the measured fields, the controller's wall time per tick."""
    return [{k: v for k, v in r.items() if k not in MEASURED} for r in rows]


def synthetic_traces(failed: bool = False) -> Traces:
    """Two ticks of 0.5 s, one env: numbers small enough to check by hand (with ``failed``, a
    third tick that the failure cut)."""
    time = np.array([0.5, 1.0, 1.5])
    q_ref = np.zeros((3, 1, 2))
    q = np.array([[[0.003, 0.0]], [[0.001, -0.02]], [[np.nan, np.nan]]])
    tau = np.array([[[100.0, 6.0]], [[-50.0, 6.0]], [[np.nan, np.nan]]])
    command = np.array([[[300.0, 6.0]], [[-50.0, 6.0]], [[np.nan, np.nan]]])  # the first axial command saturates
    zeros = np.zeros((3, 1, 2))
    if not failed:
        time, q, q_ref, tau, command, zeros = (a[:2] for a in (time, q, q_ref, tau, command, zeros))
    reason = "left_envelope_x" if failed else ""
    return Traces(time, q, q_ref, tau, command, zeros, zeros, zeros, np.array([failed]), [reason], [7],
                  np.full(len(time), 2e-6), (250.0, 12.0), 0.5, (0.25, 1.0), False)


def test_metrics_match_hand_computed_values() -> None:
    row = episode_metrics(synthetic_traces())[0]
    assert row["seed"] == 7 and not row["failed"] and row["failure_time"] is None
    assert row["rmse_x"] == pytest.approx(np.sqrt((0.003**2 + 0.001**2) / 2))
    assert row["rmse_theta"] == pytest.approx(np.sqrt(0.02**2 / 2))
    assert row["max_err_x"] == pytest.approx(0.003) and row["max_err_theta"] == pytest.approx(0.02)
    assert row["iae_x"] == pytest.approx((0.003 + 0.001) * 0.5)
    assert row["itae_x"] == pytest.approx((0.5 * 0.003 + 1.0 * 0.001) * 0.5)
    # energy: sum of (tau / tau_max)^2 dt = ((0.4^2 + 0.5^2) + (0.2^2 + 0.5^2)) * 0.5
    assert row["energy"] == pytest.approx((0.16 + 0.25 + 0.04 + 0.25) * 0.5)
    # chattering: |(-50 - 100) / 250| + 0 over 1 s
    assert row["chattering"] == pytest.approx(0.6) and row["chattering_x"] == pytest.approx(150.0)
    assert row["saturation"] == pytest.approx(0.5)
    assert row["settling_x"] == pytest.approx(1.0)  # inside 2 mm from the second tick on
    assert row["settling_theta"] is None  # outside 10 mrad at the end
    assert row["compute_us_per_tick"] == pytest.approx(2.0)
    assert row["nrmse"] == pytest.approx(0.5 * (row["rmse_x"] / 0.001 + row["rmse_theta"] / 0.005))


def test_a_failed_episode_scores_the_envelope_over_the_whole_horizon() -> None:
    row = episode_metrics(synthetic_traces(failed=True))[0]
    assert row["failed"] and row["termination_reason"] == "left_envelope_x"
    assert row["failure_time"] == pytest.approx(1.0) and row["duration"] == pytest.approx(1.0)
    assert (row["rmse_x"], row["rmse_theta"]) == (0.25, 1.0)
    assert row["max_err_x"] == 0.25 and row["max_err_theta"] == 1.0
    assert row["iae_x"] == pytest.approx(0.25 * 1.5) and row["itae_theta"] == pytest.approx(1.0 * 1.5**2 / 2)
    assert row["settling_x"] is None and row["settling_theta"] is None
    # the lost tick counts with both torques at their limits and saturated
    assert row["energy"] == pytest.approx((0.16 + 0.25 + 0.04 + 0.25 + 2.0) * 0.5)
    assert row["saturation"] == pytest.approx(2 / 3)
    # a completed episode with errors near the envelope still scores below it
    assert row["nrmse"] == pytest.approx(0.5 * (250 + 200))


def test_settling_time_and_statistics() -> None:
    t = np.arange(1, 6) * 0.1
    assert settling_time(t, np.array([5.0, 0.1, 3.0, 0.1, 0.1]), 1.0) == pytest.approx(0.4)
    assert settling_time(t, np.zeros(5), 1.0) == 0.0
    lo, hi = bootstrap_ci([1.0, 2.0, 3.0, 4.0])
    assert 1.0 <= lo < 2.5 < hi <= 4.0
    assert bootstrap_ci([1.0, 2.0, 3.0, 4.0]) == (lo, hi)  # seeded
    s = summarize([1.0, 3.0, float("nan")])
    assert s["n"] == 2 and s["mean"] == 2.0 and s["std"] == pytest.approx(np.sqrt(2))
    p = paired([1.0, 1.0, 4.0], [2.0, 2.0, 2.0])
    assert p["win_rate"] == pytest.approx(2 / 3) and p["relative_median"] == pytest.approx(-0.5)


def test_batched_evaluation_equals_one_episode_at_a_time() -> None:
    sc = get_preset("randomized").replace(episode_time=SHORT)
    batch, _ = run_job(Job("b", sc, None, None, "antsmc_ndo", (3, 4, 5)))
    assert [r["seed"] for r in batch] == [3, 4, 5]
    for seed, row in zip((3, 4, 5), batch, strict=True):
        single, _ = run_job(Job("s", sc, None, None, "antsmc_ndo", (seed,)))
        for key in ("rmse_x", "rmse_theta", "energy", "chattering", "failed"):
            assert single[0][key] == row[key], key


def test_resume_after_an_interruption_gives_the_same_results(tmp_path) -> None:  # type: ignore[no-untyped-def]
    entries = suite_scenarios(scenario="nominal") + suite_scenarios(scenario="lugre")
    out = tmp_path / "run"
    first = evaluate(entries, ["pid", "antsmc_ndo"], [0, 1], out, episode_time=SHORT, progress=False, workers=1)
    complete = read_results(first)
    # an interruption: one job's files and the merged file were never written
    part = sorted((out / "parts").glob("*.jsonl"))[2]
    part.unlink()
    part.with_suffix(".npz").unlink()
    first.unlink()
    untouched = {p.name: p.stat().st_mtime_ns for p in (out / "parts").glob("*.jsonl")}
    again = evaluate(entries, ["pid", "antsmc_ndo"], [0, 1], out, episode_time=SHORT, progress=False, workers=1)
    assert deterministic(read_results(again)) == deterministic(complete)
    # the jobs that had finished were not run again: their rows, timings included, are as they were
    assert [r for r in read_results(again) if r["scenario"] == "nominal"] == [
        r for r in complete if r["scenario"] == "nominal"]
    assert {p.name: p.stat().st_mtime_ns for p in (out / "parts").glob("*.jsonl") if p.name in untouched} == untouched


def test_a_folder_of_other_arguments_is_refused_unless_overwrite(tmp_path) -> None:  # type: ignore[no-untyped-def]
    entries = suite_scenarios(scenario="nominal")
    evaluate(entries, ["pid"], [0], tmp_path, episode_time=SHORT, progress=False, workers=1)
    with pytest.raises(ValueError, match="holds results of different arguments; pass --overwrite"):
        evaluate(entries, ["pid"], [0, 1], tmp_path, episode_time=SHORT, progress=False, workers=1)
    path = evaluate(entries, ["pid"], [0, 1], tmp_path, episode_time=SHORT, progress=False, workers=1, overwrite=True)
    assert len(read_results(path)) == 2


def test_local_processes_and_ray_give_identical_numbers(tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("ray", reason="the ray backend's test needs ray (installed by the dev extra)")
    entries = suite_scenarios(scenario="disturbed")
    local = evaluate(entries, ["smc", "antsmc_ndo"], [0, 1], tmp_path / "local", episode_time=SHORT,
                     progress=False, workers=2)
    remote = evaluate(entries, ["smc", "antsmc_ndo"], [0, 1], tmp_path / "ray", episode_time=SHORT,
                      progress=False, backend="ray")
    assert deterministic(read_results(local)) == deterministic(read_results(remote))


def test_tiny_suite_end_to_end_through_the_cli(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "cli"
    code = main(["evaluate", "--scenario", "paper", "--controllers", "pid,ntsmc_ndo,antsmc_ndo", "--seeds", "2",
                 "--episode-time", str(SHORT), "--out", str(out), "--no-progress", "--workers", "1"])
    assert code == 0
    rows = read_results(out / "results.jsonl")
    assert len(rows) == 6
    required = {"controller", "scenario", "seed", "rmse_x", "rmse_theta", "max_err_x", "max_err_theta", "energy",
                "chattering", "saturation", "failed"}
    assert all(required <= set(r) for r in rows)
    assert {r["controller"] for r in rows} == {"pid", "ntsmc_ndo", "antsmc_ndo"}
    summary = (out / "summary.csv").read_text().splitlines()
    assert summary[0].startswith("scenario,controller") and len(summary) > 6
    report = (out / "report.md").read_text()
    assert "## paper" in report and "Paired against `antsmc_ndo`" in report
    figures = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert figures == ["boxplot_rmse_theta.png", "boxplot_rmse_x.png", "traces_paper.png"]
    from PIL import Image

    for png in (out / "figures").glob("*.png"):
        with Image.open(png) as image:
            pixels = np.asarray(image.convert("RGB"))
        assert pixels.shape[0] > 200 and len(np.unique(pixels.reshape(-1, 3), axis=0)) > 20  # drawn, not blank
    assert json.loads((out / "manifest.json").read_text())["seeds"] == [0, 1]
    shutil.rmtree(out / "figures")
    assert main(["plot", str(out)]) == 0 and (out / "figures" / "traces_paper.png").exists()


def test_evaluate_takes_a_run_folder_beside_registry_names(tmp_path) -> None:  # type: ignore[no-untyped-def]
    run = tmp_path / "runs" / "mine"
    shutil.copytree(Path(agents.__file__).parent / "pretrained" / "residual_ppo", run)
    out = tmp_path / "cli"
    assert main(["evaluate", "--scenario", "paper", "--controllers", f"antsmc_ndo,{run}", "--seeds", "2",
                 "--episode-time", str(SHORT), "--out", str(out), "--no-progress", "--workers", "1"]) == 0
    rows = read_results(out / "results.jsonl")
    assert [r["controller"] for r in rows] == ["antsmc_ndo"] * 2 + [str(run)] * 2
    # the folder's rows are the shipped agent's, whose copy it is
    shipped = read_results(evaluate(suite_scenarios(None, "paper"), ["residual_ppo"], [0, 1], tmp_path / "shipped",
                                    episode_time=SHORT, progress=False))
    assert [r["rmse_x"] for r in rows[2:]] == [r["rmse_x"] for r in shipped]
    assert all("/" not in p.name for p in (out / "parts").iterdir())
    assert set(traces_of(out, "paper")) == {"antsmc_ndo", str(run)}
    assert str(run) in (out / "report.md").read_text()


def test_figures_label_a_run_folder_by_its_last_two_parts_unless_two_would_share_one() -> None:
    assert short_names(["antsmc_ndo", "/home/me/runs/a/seed_1", "runs/b/seed_1"]) == {
        "antsmc_ndo": "antsmc_ndo", "/home/me/runs/a/seed_1": "a/seed_1", "runs/b/seed_1": "b/seed_1"}
    clash = ["one/runs/seed_1", "two/runs/seed_1"]
    assert short_names(clash) == {c: c for c in clash}


@pytest.mark.parametrize("argv, message", [
    (["evaluate", "--scenario", "nominal", "--controllers", "pid,lqg", "--out", "x"],
     "unknown controller(s) lqg; valid: pid, ctc, lqr"),
    (["evaluate", "--scenario", "moon", "--out", "x"], "unknown scenario preset 'moon'; valid presets: nominal"),
    (["evaluate", "--suite", "huge", "--out", "x"], "unknown suite 'huge'; valid: standard, stress"),
    (["evaluate", "--scenario", "nominal", "--seeds", "ten", "--out", "x"], "--seeds must be a count"),
    (["evaluate", "--out", "x"], "give exactly one of --suite"),
    (["plot", "/nonexistent/folder"], "holds no results.jsonl"),
    (["render", "--out", "movie.avi"], "--out must end in .gif or .mp4"),
])
def test_bad_arguments_give_one_clear_line(argv, message: str, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1


def test_malformed_scenario_file_names_the_field(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.yaml"
    path.write_text("plant:\n  m_body: {low: -0.1, high: 0.1, kind: relative}\n  colour: red\n")
    assert main(["evaluate", "--scenario", str(path), "--out", str(tmp_path / "o")]) == 2
    assert "plant: unknown field(s) ['colour']" in capsys.readouterr().err


def test_argparse_errors_are_one_line(capsys) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(SystemExit) as exit_info:
        main(["evaluate", "--backend", "spark", "--out", "x"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert "invalid choice: 'spark'" in err and len(err.splitlines()) == 1


def test_stress_suite_sweeps_each_axis_from_nominal() -> None:
    points = stress_scenarios()
    axes = {p.axis for p in points}
    assert axes == {"mismatch", "inclination", "friction", "impacts", "noise", "torque"}
    incl = [p for p in points if p.axis == "inclination"]
    assert [p.severity for p in incl] == [-90.0, -45.0, 0.0, 45.0, 90.0]
    assert incl[0].scenario.plant.inclination.low == pytest.approx(-np.pi / 2)
    assert [p.scenario.actuators.tau_max[0] for p in points if p.axis == "torque"] == [250.0, 150.0, 100.0, 75.0, 50.0]
    assert all(isinstance(p, SuiteScenario) and p.scenario.name.startswith("stress/") for p in points)
    assert parse_seeds("3") == [0, 1, 2] and parse_seeds("9000-9002") == [9000, 9001, 9002]
    assert parse_seeds("1,5") == [1, 5]


def test_render_writes_an_animated_gif(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from PIL import Image

    out = tmp_path / "roll.gif"
    assert main(["render", "--controller", "antsmc_ndo", "--scenario", "paper", "--seconds", "0.3", "--fps", "10",
                 "--out", str(out)]) == 0
    with Image.open(out) as gif:
        assert gif.n_frames == 4  # the start and one frame per 100 ms


def test_save_figure_writes_into_a_new_folder_and_closes(tmp_path) -> None:
    plt = pyplot()
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    path = save_figure(fig, tmp_path / "new" / "figure.png")
    assert path.read_bytes().startswith(b"\x89PNG")
    assert not plt.fignum_exists(fig.number)


def test_legend_once_lists_each_label_once() -> None:
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2)
    for seed in range(3):
        left.plot([0, 1], [seed, seed], label="family A")
    left.plot([0, 1], [1, 0], label="family B")
    legend_once(left, right)
    assert [t.get_text() for t in right.get_legend().get_texts()] == ["family A", "family B"]
    plt.close(fig)


def _row(scenario: str, controller: str, seed: int, nrmse: float, failed: bool = False) -> dict:
    return {"scenario": scenario, "controller": controller, "seed": seed, "nrmse": nrmse, "failed": failed,
            "rmse_x": nrmse * 1e-3, "rmse_theta": nrmse * 5e-3, "chattering": 2.0}


def test_a_sweep_names_the_least_and_most_sensitive_among_those_that_complete_it() -> None:
    from evaluation.report import verdicts

    growth = {"a": 2.0, "b": 5.0, "c": 1.5}
    rows = [_row(f"s/mismatch/{level}", c, seed, 1.0 + k * (g - 1.0) / 2, failed=c == "c" and k == 2)
            for k, level in enumerate((0, 0.3, 0.6)) for c, g in growth.items() for seed in range(4)]
    rows += [_row("plain", "a", 0, 1.0)]
    sweep = [line for line in verdicts(rows) if line.startswith("- **s/mismatch**")]
    assert sweep == ["- **s/mismatch** (levels 0 to 0.6): the least sensitive a (nRMSE 1 to 2, 2.0x), the most b "
                     "(nRMSE 1 to 5, 5.0x), among the 2 controllers that complete every level."]  # c fails at 0.6


def test_verdicts_crown_no_controller_that_fails_and_no_one_where_all_fail() -> None:
    from evaluation.report import overview, verdicts

    rows = [_row("easy", "a", s, 1.0 + 0.1 * s) for s in range(10)]
    rows += [_row("easy", "b", s, 0.9 if s < 9 else 3.0) for s in range(10)]  # better mean, worse tail
    rows += [_row("easy", "c", s, 0.1, failed=s == 0) for s in range(10)]  # best mean, but fails once
    rows += [_row("hard", c, s, 5.0, failed=s == 0) for c in "abc" for s in range(10)]
    lines = verdicts(rows)
    easy = next(line for line in lines if line.startswith("- **easy**"))
    assert "best on average b (nRMSE 1.11)" in easy and "in the worst tail a (CVaR10 1.9, against 3)" in easy
    assert "c fails episodes" in easy
    hard = next(line for line in lines if line.startswith("- **hard**"))
    assert "every controller fails some episodes" in hard and "no winner" in hard
    table = "\n".join(overview(rows))
    assert "| hard | 5 / 25 ✗ 1/10 | 5 / 25 ✗ 1/10 | 5 / 25 ✗ 1/10 |" in table  # nothing bold
    assert "**1.11 / 5.55**" in table and "**1.9** / 2" in table  # b's mean, a's tail
