"""Learned controllers over training seeds, the shipped agents and their learning curves: docs/learned.md.

Every family (a name and the run folders of its training seeds) is evaluated on the same
held-out test seeds (10_000..; validation and the learning curves use 20_000..) through the one
evaluation path, with antsmc_ndo (tuned gains) on the same seeds. Per metric (normalized RMSE,
RMSE x, RMSE theta, chattering; lower is better; a failure scores the envelope bound) the
scores form a (training seeds x test episodes) matrix, and the page gives:

- the interquartile mean with its 95% stratified-bootstrap interval (training seeds resampled
  within each episode), and antsmc_ndo's IQM beside it;
- the probability that a run of the family scores lower than antsmc_ndo on an episode;
- each seed's means, so the spread shows, and the run with the median mean normalized RMSE
  (the lower middle one for an even count): the one shipped, never the best, which would be
  selection on the test set. A family named after a shipped agent is its sweep: the page checks
  that the agent's weights are that run's. Other names are recipes compared beside them;
- the shipped agents against antsmc_ndo, paired on the test seeds;
- the learning curves (``experiments.learning_curves``): when each run first came within 20% below
  antsmc_ndo's validation nRMSE, in decisions and in wall time, if it ever did.

The shipped sweeps are kept weights only in experiments/runs (``experiments.keep_runs``), so the page
regenerates from a checkout:

    python -m experiments.learned 'residual_sac=experiments/runs/residual_sac/seed_*' \\
        'residual_ppo=experiments/runs/residual_ppo_ensemble/ensemble_*' ... [--seeds 50] \\
        [--curves experiments/results/learning_curves.csv]

A family may be ensembles (``pipe-robot ensemble``: each run the mean of several training runs'
actions); the page names each by its members' training seeds, and finds the members, for their
wall times, among the runs kept in experiments/runs by their weights' hash.

A family given as the shipped agent's own folder (``gains_sac=agents/pretrained/gains_sac``) is
that one run, and the page says so.
"""

from __future__ import annotations

import argparse
import csv
import functools
from pathlib import Path

import numpy as np
import yaml

from agents.policy_format import read_description
from agents.registry import PRETRAINED_DIR
from agents.train import run_config
from agents.weights import DESCRIPTION_FILE
from baselines import default_gains, gains_from_dict, load_gains
from evaluation.episodes import episode_rows
from evaluation.metrics import normalized_rmse
from evaluation.stats import iqm, paired, probability_of_improvement, stratified_bootstrap_ci
from experiments.learning_curves import families_from, seed_span
from experiments.protocol import AGENT_TEST_SEED, CURVE_TARGET, DOCS, RUNS

METRICS = ("nrmse", "rmse_x", "rmse_theta", "chattering")
UNITS = {"nrmse": 1.0, "rmse_x": 1e3, "rmse_theta": 1e3, "chattering": 1.0}  # shown in 1, mm, mrad, 1/s
HEADERS = {"nrmse": "nRMSE", "rmse_x": "RMSE x [mm]", "rmse_theta": "RMSE θ [mrad]", "chattering": "chattering [1/s]"}


def scores(rows: list[dict]) -> dict[str, np.ndarray]:
    """Per-episode metrics and failures (failures already scored at the envelope bound)."""
    out = {key: np.array([r[key] for r in rows], dtype=float) for key in METRICS if key != "nrmse"}
    out["nrmse"] = np.array([normalized_rmse(r["rmse_x"], r["rmse_theta"]) for r in rows])
    out["failed"] = np.array([r["failed"] for r in rows], dtype=float)
    return out


def evaluate_family(folders: list[Path], seeds: list[int]) -> dict[str, np.ndarray]:
    """metric -> (runs x episodes) matrix."""
    per_run = []
    for folder in folders:
        per_run.append(scores(episode_rows(str(folder), "randomized", seeds)[0]))
        print(f"evaluated {folder}")
    return {key: np.stack([run[key] for run in per_run]) for key in per_run[0]}


def median_run(matrix: dict[str, np.ndarray]) -> int:
    """The index of the run with the median mean nRMSE over the episodes (the lower middle one for
    an even count): the run a family ships, never its best, which would be selection on the test set."""
    means = matrix["nrmse"].mean(axis=1)
    return int(np.argsort(means)[(len(means) - 1) // 2])


def fmt(value: float, metric: str) -> str:
    return f"{value * UNITS[metric]:.3g}"




def description(folder: Path) -> dict:
    return read_description(folder / DESCRIPTION_FILE)


def weights_hash(folder: Path) -> str:
    return str(description(folder)["weights"]["sha256"])


def member_records(folder: Path) -> list[dict]:
    """An ensemble's members' training records, in order (empty for a single run)."""
    d = description(folder)
    return list(d["training"]["members"]) if d["ensemble"] else []


@functools.cache
def kept_runs() -> dict[str, Path]:
    """The runs kept in experiments/runs, by their weights' hash."""
    return {weights_hash(path.parent): path.parent for path in RUNS.glob(f"*/seed_*/{DESCRIPTION_FILE}")}


def member_runs(folder: Path) -> list[Path]:
    """An ensemble's members among the runs kept in experiments/runs, by their weights' hash (empty for
    a single run)."""
    records = member_records(folder)
    runs = [kept_runs().get(record["weights_sha256"]) for record in records] if records else []
    missing = [k for k, run in enumerate(runs) if run is None]
    if missing:
        raise ValueError(f"{folder}: members {missing} are not among the runs kept in {RUNS}")
    return [run for run in runs if run is not None]


def training_seeds(folder: Path) -> str:
    """A run's training seed, or an ensemble's members' (a span when consecutive)."""
    records = member_records(folder)
    if not records:
        return str(run_config(folder).seed)
    return seed_span([int(record["seed"]) for record in records])


def seeds_label(folder: Path) -> str:
    """"seed K" for a run, "seeds K-L" for an ensemble."""
    return f"seed{'s' if member_records(folder) else ''} {training_seeds(folder)}"


def recorded_run(folder: Path) -> Path:
    """The run folder whose config.yaml records how ``folder`` was trained: itself, or an
    ensemble's first member."""
    return (member_runs(folder) or [folder])[0]


def is_shipped(family: str) -> bool:
    """A family named after a shipped agent is that agent's sweep."""
    return (PRETRAINED_DIR / family / DESCRIPTION_FILE).is_file()


def family_tables(families: dict[str, list[Path]], matrices: dict[str, dict[str, np.ndarray]],
                  reference: dict[str, np.ndarray]) -> tuple[list[str], dict[str, Path]]:
    """The IQM and per-seed tables, and each family's median run."""
    summary = ["| family | runs | " + " | ".join(f"{HEADERS[m]} IQM" for m in METRICS) + " | failed | "
               + " | ".join(f"P(lower) {HEADERS[m].split(' [')[0]}" for m in METRICS) + " |",
               "|---|---|" + "---|" * (2 * len(METRICS) + 1),
               "| antsmc_ndo | 1 | " + " | ".join(fmt(iqm(reference[m][None]), m) for m in METRICS)
               + f" | {reference['failed'].mean():.0%} |" + " – |" * len(METRICS)]
    per_seed = ["| family | training seed | " + " | ".join(HEADERS[m] for m in METRICS) + " | failed | | run |",
                "|---|---|" + "---|" * (len(METRICS) + 3)]
    medians = {}
    for name, folders in families.items():
        matrix = matrices[name]
        cells = []
        for m in METRICS:
            lo, hi = stratified_bootstrap_ci(matrix[m])
            cells.append(f"{fmt(iqm(matrix[m]), m)} [{fmt(lo, m)}, {fmt(hi, m)}]")
        better = [f"{probability_of_improvement(matrix[m], reference[m][None]):.2f}" for m in METRICS]
        summary.append(f"| {name} | {len(folders)} | " + " | ".join(cells) + f" | {matrix['failed'].mean():.0%} | "
                       + " | ".join(better) + " |")
        median = median_run(matrix)
        medians[name] = folders[median]
        for k, folder in enumerate(folders):
            row = " | ".join(fmt(matrix[m][k].mean(), m) for m in METRICS)
            mark = ("median" + (f": shipped as `{name}`" if is_shipped(name) else "")) if k == median else ""
            per_seed.append(f"| {name} | {training_seeds(folder)} | {row} | {matrix['failed'][k].mean():.0%} "
                            f"| {mark} | {folder} |")
    return summary + ["", "### Each training seed (means over the test episodes)", "", *per_seed], medians


def shipped_check(medians: dict[str, Path]) -> list[str]:
    """One line per family: is the shipped agent of that name the median run's weights?"""
    lines = []
    for name, folder in medians.items():
        if not is_shipped(name):
            lines.append(f"- {name}: not shipped (a recipe compared beside the shipped ones).")
        elif folder.resolve() == (PRETRAINED_DIR / name).resolve():
            lines.append(f"- `{name}`: the shipped run alone (training {seeds_label(folder)}); no sweep "
                         "of it was evaluated here, so it has no spread over training seeds.")
        elif weights_hash(PRETRAINED_DIR / name) == weights_hash(folder):
            lines.append(f"- `{name}` is the median run, training {seeds_label(folder)} (same weights hash).")
        else:
            lines.append(f"- **`{name}` is not the median run** (its weights differ from {folder}'s).")
    return lines


def shipped_table(agents: list[str], seeds: list[int], reference_rows: list[dict]) -> list[str]:
    keys = METRICS[1:]
    lines = ["| agent | " + " | ".join(HEADERS[k].split(" [")[0] for k in keys)
             + " | failed | RMSE x / θ over antsmc_ndo's, completed episodes |", "|---|" + "---|" * (len(keys) + 2)]
    for agent in agents:
        rows = episode_rows(agent, "randomized", seeds)[0]
        cells = []
        for key in keys:
            p = paired([r[key] for r in rows], [r[key] for r in reference_rows])
            cells.append(f"{p['relative_mean']:+.1%} [{p['relative_ci_low']:+.1%}, {p['relative_ci_high']:+.1%}], "
                         f"lower on {p['win_rate']:.0%}")
        done = [(r, b) for r, b in zip(rows, reference_rows, strict=True) if not r["failed"] and not b["failed"]]
        ratios = " / ".join(f"{np.mean([r[k] for r, _ in done]) / np.mean([b[k] for _, b in done]):.2f}x"
                            for k in ("rmse_x", "rmse_theta")) if done else "–"
        lines.append(f"| {agent} | {' | '.join(cells)} | {sum(r['failed'] for r in rows)}/{len(rows)} | {ratios} |")
    return lines


def first_reaching(points: list[dict], bound: float) -> str:
    """When a run's validation nRMSE first came to ``bound`` or below, with no failure."""
    hit = next((p for p in points if float(p["nrmse"]) <= bound and float(p["failed"]) == 0), None)
    return "no" if hit is None else f"{int(hit['step']):,} ({float(hit['wall_seconds']) / 60:.1f} min)"


def curve_table(path: Path) -> list[str]:
    """Per run: its budget, its last and best validation nRMSE, and when it first matched
    antsmc_ndo and first reached the target."""
    with path.open() as f:
        rows = list(csv.DictReader(f))
    reference = float(next(r["nrmse"] for r in rows if r["family"] == "antsmc_ndo"))
    runs: dict[str, list[dict]] = {}
    for r in rows:
        if r["family"] != "antsmc_ndo":
            runs.setdefault(r["folder"], []).append(r)
    lines = [f"antsmc_ndo's validation nRMSE: {reference:.3g}; the target is {CURVE_TARGET * reference:.3g} "
             f"({CURVE_TARGET - 1:+.0%}). The last two columns give the first evaluated checkpoint at or below "
             "each, with no failed episode: decisions (wall time).", "",
             "| family | training seed | decisions | wall time [min] | last nRMSE | last failed | best nRMSE "
             "| antsmc_ndo matched | target reached |", "|---|---|---|---|---|---|---|---|---|"]
    for points in runs.values():
        points.sort(key=lambda p: int(p["step"]))
        last, best = points[-1], min(float(p["nrmse"]) for p in points)
        lines.append(f"| {last['family']} | {last['seed']} | {int(last['step']):,} | "
                     f"{float(last['wall_seconds']) / 60:.1f} | {float(last['nrmse']):.3g} | "
                     f"{float(last['failed']):.0%} | {best:.3g} | {first_reaching(points, reference)} | "
                     f"{first_reaching(points, CURVE_TARGET * reference)} |")
    return lines


def run_wall_seconds(folder: Path) -> float:
    """The run's training wall time over all its resumed parts: the last row of its evaluations.csv."""
    with (folder / "evaluations.csv").open() as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1]["wall_seconds"]) if rows else float("nan")


def training_lines(families: dict[str, list[Path]]) -> list[str]:
    """Per family: the first seed's command as recorded (not resumed), budget, wall times."""
    lines = []
    for name, folders in families.items():
        record = yaml.safe_load((recorded_run(folders[0]) / "config.yaml").read_text())
        command = record.get("command", "(command not recorded)").replace(" --resume", "")
        walls = ", ".join(f"{sum(map(run_wall_seconds, member_runs(f) or [f])) / 60:.0f}" for f in folders)
        size = len(member_records(folders[0]))
        if size:
            lines += [f"- **{name}**: each run the mean of {size} runs' actions (`pipe-robot ensemble`), each "
                      f"trained with `{command}` (seed K: `--seed K --out .../seed_K`), "
                      f"{record['total_timesteps']:,} decisions per member; wall time per ensemble, the sum of "
                      f"its members' [min]: {walls}."]
        else:
            lines += [f"- **{name}**: `{command}` (seed K: `--seed K --out .../seed_K`; `--seeds 0-4` runs them "
                      f"all), {record['total_timesteps']:,} decisions per seed; wall time per seed [min]: {walls}."]
    return lines


def moved_note(moved: list[str]) -> str:
    """What the page says of the families trained on gains a retuning has moved since."""
    if not moved:
        return ""
    return (f" A retuning has moved antsmc_ndo's gains since {', '.join(moved)} "
            f"{'was' if len(moved) == 1 else 'were'} trained: {'it builds on' if len(moved) == 1 else 'they build on'} "
            f"an earlier antsmc_ndo than the one {'it is' if len(moved) == 1 else 'they are'} compared with here: "
            "the comparison is of the agent a user gets against the controller shipped now.")


def base_gains_files(families: dict[str, list[Path]]) -> dict[str, str | None]:
    """Per family, the gains file its runs trained on over the tuned ones (``--base-gains``), which
    it ships with; None where there is none."""
    return {name: run_config(recorded_run(folders[0])).base_gains for name, folders in families.items()}


def base_gains_note(files: dict[str, str | None]) -> str:
    """What the page says of the families trained on other base gains over the tuned ones."""
    named = [f"{name} with `{path}` over them, the base it ships with" for name, path in files.items()
             if path is not None]
    return f" ({'; '.join(named)})" if named else ""


def _numbers(tree: object) -> list[float]:
    if isinstance(tree, dict):
        return [x for key in sorted(tree) for x in _numbers(tree[key])]
    if isinstance(tree, (list, tuple)):
        return [x for item in tree for x in _numbers(item)]
    return [float(tree)]  # type: ignore[arg-type]


def on_earlier_gains(families: dict[str, list[Path]], files: dict[str, str | None]) -> list[str]:
    """The families whose base controller's recorded gains are not the shipped ones (with the
    family's own ``--base-gains``, ``files``, over them): trained before a retuning moved them."""
    moved = []
    for name, folders in families.items():
        base = description(folders[0]).get("base_controller")
        if base is None:
            continue
        override = files[name]
        shipped = default_gains(base["name"]) if override is None else load_gains(override, default_gains(base["name"]))
        recorded = gains_from_dict(base["gains"], default_gains(base["name"]))
        if not np.allclose(_numbers(recorded.to_dict()), _numbers(shipped.to_dict()), rtol=1e-9, atol=0.0):
            moved.append(name)
    return moved


def report(families: dict[str, list[Path]], seeds: list[int], curves: Path | None) -> str:
    reference_rows = episode_rows("antsmc_ndo", "randomized", seeds)[0]
    reference = scores(reference_rows)
    matrices = {name: evaluate_family(folders, seeds) for name, folders in families.items()}
    files = base_gains_files(families)
    tables, medians = family_tables(families, matrices, reference)
    lines = ["# Learned controllers on the randomized preset", "",
             f"Generated by `python -m experiments.learned`: {len(seeds)} held-out test seeds "
             f"({seeds[0]}..{seeds[-1]}), "
             "10 s episodes, every controller run every 1 ms tick on PipeRobot-v0 (an agent decides every "
             "decision period of its own, 10 or 5 ticks, and holds its action). A failed episode scores the "
             "envelope bound (250 mm, 1000 mrad) from its failure on. antsmc_ndo runs with the shipped tuned "
             "gains (docs/TUNING.md), and the residual and gains agents "
             f"were trained on top of the gains shipped when they were trained{base_gains_note(files)}."
             f"{moved_note(on_earlier_gains(families, files))} nRMSE is the mean of RMSE x / 1 mm and "
             "RMSE θ / 5 mrad.", "",
             "## Every family over its training seeds", "",
             "IQM over (training seeds x test episodes) [95% stratified-bootstrap interval]. P(lower) is the "
             "probability that a run of the family scores lower than antsmc_ndo on an episode (ties count half).",
             "", *tables, "", "## The shipped agents", "", *shipped_check(medians), "",
             "Paired on the same test seeds against antsmc_ndo (negative: lower): mean relative change "
             "[95% bootstrap interval], and the fraction of seeds where the agent is lower.", "",
             *shipped_table([name for name in medians if is_shipped(name)], seeds, reference_rows), ""]
    recipes = [str(folder) for name, folder in medians.items() if not is_shipped(name)]
    if recipes:
        lines += ["The median runs of the recipes not shipped, paired the same way:", "",
                  *shipped_table(recipes, seeds, reference_rows), ""]
    if curves is not None:
        figure = curves.with_suffix(".png")
        lines += ["## Learning curves", "",
                  "Every checkpoint evaluated on the validation seeds 20000-20019 "
                  "(`python -m experiments.learning_curves RUN ...`). Wall time is the run's own, on the hardware "
                  "that trained it: compare shapes, not minutes.", "",
                  f"![learning curves]({Path('figures') / figure.name})", "", *curve_table(curves), ""]
    lines += ["## Training", "", *training_lines(families), ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("families", nargs="+", metavar="NAME=GLOB", help="a family and its run folders")
    parser.add_argument("--seeds", type=int, default=50, help="test episodes (seeds 10000..)")
    parser.add_argument("--curves", type=Path, default=None,
                        help="the CSV experiments.learning_curves wrote (its figure sits beside it)")
    parser.add_argument("--out", type=Path, default=DOCS / "learned.md")
    args = parser.parse_args()
    families = families_from(parser, args.families)
    if args.curves is not None and not args.curves.is_file():
        parser.error(f"--curves: no file {args.curves}; run experiments.learning_curves first")
    args.out.write_text(report(families, list(range(AGENT_TEST_SEED, AGENT_TEST_SEED + args.seeds)), args.curves))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
