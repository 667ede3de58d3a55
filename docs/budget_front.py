"""Training longer against averaging runs: where each puts a recipe on validation seeds.

Each run folder of ``GLOB`` (one recipe, one folder per training seed) holds its final policy and,
in ``at_<N>m/`` subfolders, weights-only exports of its checkpoints at N million decisions
(``agents.train.export_checkpoint``). Every such point of every run is scored against antsmc_ndo
on the validation seeds 20_000.. (200 unless ``--seeds`` says otherwise; the test seeds are never
read), as docs/select_residual.py scores a run. At each length that every run reached, the runs'
points also make one ensemble (``pipe-robot ensemble``), whose training is the sum of its
members'. Prints the table, writes it as CSV and draws both joints' RMSE against chattering, so
a single run trained K times longer sits beside an ensemble of K runs of the same total budget.

    python docs/budget_front.py 'docs/sweeps/residual_ppo_phi1.25_long/seed_*' [--seeds 200]
"""

from __future__ import annotations

import argparse
import csv
import glob
import tempfile
from pathlib import Path

import yaml
from ensembles import changes
from learning_curves import seed_span
from select_residual import add_validation_seeds, validation_seeds

from agents.train import run_config
from agents.weights import DESCRIPTION_FILE, combine_policies
from evaluation.episodes import episode_rows
from evaluation.plots import pyplot, save_figure

FIGURES = Path(__file__).parent / "figures"
FIELDS = ("kind", "seeds", "members", "decisions_per_member", "decisions", "rmse_x", "rmse_theta", "chattering",
          "failed")


def trained_decisions(policy_folder: Path) -> int:
    """Decisions a weights-only policy was trained for, from its training record, to the million."""
    training = yaml.safe_load((policy_folder / DESCRIPTION_FILE).read_text())["training"]
    return int(round(training["total_timesteps"] / 1e6)) * 1_000_000


def points(run: Path) -> dict[int, Path]:
    """{decisions: policy folder} of a run: its checkpoints' exports and its final policy."""
    found = {trained_decisions(folder): folder for folder in run.glob("at_*m") if (folder / DESCRIPTION_FILE).is_file()}
    found[trained_decisions(run)] = run
    return dict(sorted(found.items()))


def plot(rows: list[dict], seeds: list[int], out: Path) -> Path:
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharex=True)
    singles = sorted({row["seeds"] for row in rows if row["kind"] == "run"}, key=int)
    for ax, key, label in zip(axes, ("rmse_x", "rmse_theta"), ("RMSE x", "RMSE θ"), strict=True):
        for seed in singles:
            line = [r for r in rows if r["kind"] == "run" and r["seeds"] == seed]
            ax.plot([r["chattering"] for r in line], [r[key] for r in line], color="0.6", marker="o", ms=4, lw=1,
                    label="one run, trained longer")
            for end in (line[0], line[-1]):
                ax.annotate(f"{end['decisions'] // 1_000_000}M", (end["chattering"], end[key]),
                            fontsize=7, color="0.35", xytext=(3, 3), textcoords="offset points")
        ensemble = [r for r in rows if r["kind"] == "ensemble"]
        ax.plot([r["chattering"] for r in ensemble], [r[key] for r in ensemble], color="tab:blue", marker="s", lw=2,
                label=f"ensemble of the {len(singles)} runs")
        for r in ensemble:
            ax.annotate(f"{r['members']}x{r['decisions_per_member'] // 1_000_000}M", (r["chattering"], r[key]),
                        fontsize=7, color="tab:blue", xytext=(3, -9), textcoords="offset points")
        ax.axhline(-20.0, color="tab:green", ls="--", lw=1)
        ax.axvline(0.0, color="tab:green", ls="--", lw=1, label="the goal (below and left of both lines)")
        ax.set_xlabel("chattering against antsmc_ndo [%]")
        ax.set_ylabel(f"{label} against antsmc_ndo [%]")
        handles, labels = ax.get_legend_handles_labels()
        unique = dict(zip(labels, handles, strict=True))
        ax.legend(unique.values(), unique.keys(), fontsize=8)
    fig.suptitle(f"Training longer against averaging runs: decisions per run marked, validation seeds "
                 f"{seeds[0]}-{seeds[-1]} (randomized preset)")
    return save_figure(fig, out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", help="a glob of one recipe's run folders, each with at_<N>m/ checkpoint exports")
    parser.add_argument("--out", type=Path, default=FIGURES / "budget_front.png", help="the figure (CSV beside it)")
    add_validation_seeds(parser)
    parser.set_defaults(seeds=200)
    args = parser.parse_args()
    seeds = validation_seeds(parser, args.seeds)
    runs = sorted((Path(p) for p in glob.glob(args.runs)), key=lambda folder: run_config(folder).seed)
    if len(runs) < 2:
        parser.error(f"{args.runs!r} must name at least two run folders")
    base = episode_rows("antsmc_ndo", "randomized", seeds)[0]
    by_run = {run_config(run).seed: points(run) for run in runs}
    shared = sorted(set.intersection(*(set(p) for p in by_run.values())))
    rows: list[dict] = []

    def score(kind: str, label: str, folders: list[Path], decisions: int, policy: Path) -> None:
        rows.append({"kind": kind, "seeds": label, "members": len(folders), "decisions_per_member": decisions,
                     "decisions": decisions * len(folders), **changes(policy, seeds, base)})
        r = rows[-1]
        print(f"| {kind} | {label} | {decisions / 1e6:.0f}M x {len(folders)} | {r['rmse_x']:+.1f} | "
              f"{r['rmse_theta']:+.1f} | {r['chattering']:+.1f} | {r['failed']:.0f} |", flush=True)

    print(f"{len(runs)} runs, {len(seeds)} validation episodes; ensembles at {[d // 1_000_000 for d in shared]}M")
    print("| kind | training seeds | decisions | RMSE x [%] | RMSE θ [%] | chattering [%] | failed |")
    print("|---|---|---|---|---|---|---|")
    for seed, found in by_run.items():
        for decisions, folder in found.items():
            score("run", str(seed), [folder], decisions, folder)
    label = seed_span(list(by_run))
    with tempfile.TemporaryDirectory() as tmp:
        for decisions in shared:
            members = [found[decisions] for found in by_run.values()]
            score("ensemble", label, members, decisions, combine_policies(members, Path(tmp) / str(decisions)).parent)
    table = args.out.with_suffix(".csv")
    table.parent.mkdir(parents=True, exist_ok=True)
    with table.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=FIELDS)
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {table} and {plot(rows, seeds, args.out)}")


if __name__ == "__main__":
    main()
