"""The steps that make a release, as commands: install the tuned gains, install a chosen agent.

``gains`` copies the gains that ``python -m experiments.tuning`` tuned (its ``--out`` folder,
``RUNG/single/gains.yaml``) into ``baselines/tuned/``, the gains every classical rung ships with:

    python -m experiments.release gains [--from results/tuning] [--rungs pid,antsmc_ndo]

``agent`` chooses a shipped agent among a family's runs (its training seeds, or its ensembles)
as the learned-agents page does: every run on the held-out test seeds, the one with the median
mean nRMSE (never the best, which would be selection on the test set), and copies that run's
weights-only files into ``agents/pretrained/NAME/``, its ``policy.yaml`` written in the current
format (a run kept in an older one is migrated, so that the shipped agent loads as written):

    python -m experiments.release agent residual_ppo 'experiments/runs/residual_ppo_wide128_ensemble/ensemble_*' \\
        [--seeds 50]

``formats`` rewrites every kept run's ``policy.yaml`` under ``--runs`` in the current format,
once, after the format changes (the weights are untouched; a file already current is left as is):

    python -m experiments.release formats [--runs experiments/runs]

Then regenerate the pages that read them (docs/reproducing.md lists the commands).
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
from pathlib import Path

from agents.policy_format import FORMAT, description_text, read_description
from agents.registry import PRETRAINED_DESCRIPTIONS, PRETRAINED_DIR
from agents.weights import DESCRIPTION_FILE
from baselines.gains import TUNED_DIR, load_gains
from evaluation.results import write_text_atomic
from evaluation.tuning import RUNG_COORDINATES
from experiments.learned import evaluate_family, median_run
from experiments.learning_curves import families_from
from experiments.protocol import AGENT_TEST_SEED, RUNS

AGENT_FILES = ("policy.yaml", "policy.safetensors", "config.yaml", "evaluations.csv", "curve.png")
"""What an installed agent keeps of its run (those the run has): weights-only, never a pickle."""


def install_gains(tuned: Path, rungs: list[str]) -> list[Path]:
    """Copy each rung's tuned gains from ``tuned/RUNG/single/gains.yaml`` into ``baselines/tuned/``;
    every file is read as gains first, so a missing or malformed one installs nothing."""
    sources = {rung: tuned / rung / "single" / "gains.yaml" for rung in rungs}
    for rung, source in sources.items():
        if not source.is_file():
            raise ValueError(f"--from: no tuned gains for {rung} at {source}")
        load_gains(source)
    TUNED_DIR.mkdir(exist_ok=True)
    installed = []
    for rung, source in sources.items():
        shutil.copyfile(source, TUNED_DIR / f"{rung}.yaml")
        installed.append(TUNED_DIR / f"{rung}.yaml")
    return installed


def install_agent(name: str, folders: list[Path], seeds: list[int]) -> Path:
    """Score the family's runs on ``seeds`` and install the median one as the shipped agent ``name``."""
    chosen = folders[median_run(evaluate_family(folders, seeds))]
    target = PRETRAINED_DIR / name
    with tempfile.TemporaryDirectory(dir=PRETRAINED_DIR) as staging:
        staged = Path(staging) / name
        staged.mkdir()
        for file in AGENT_FILES:
            if file == DESCRIPTION_FILE:
                (staged / file).write_text(description_text(read_description(chosen / file), chosen / file))
            elif (chosen / file).is_file():
                shutil.copyfile(chosen / file, staged / file)
        if target.exists():
            shutil.rmtree(target)
        staged.rename(target)  # the agent is replaced whole, never half-written
    return chosen


def rewrite_formats(runs: Path) -> tuple[int, list[Path]]:
    """Rewrite each ``policy.yaml`` under ``runs`` in the current format; every file is read and
    checked first, so one that does not read rewrites none. Returns (files found, files rewritten)."""
    paths = sorted(runs.rglob(DESCRIPTION_FILE))
    texts = {path: description_text(read_description(path), path) for path in paths}
    rewritten = [path for path, text in texts.items() if path.read_text() != text]
    for path in rewritten:
        write_text_atomic(path, texts[path])
    return len(paths), rewritten


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    steps = parser.add_subparsers(dest="step", required=True)
    gains = steps.add_parser("gains", help="install the tuned gains into baselines/tuned/")
    gains.add_argument("--from", dest="tuned", type=Path, default=Path("results/tuning"),
                       help="the tuning's --out folder (default results/tuning)")
    gains.add_argument("--rungs", default=",".join(RUNG_COORDINATES),
                       help=f"comma-separated (default {','.join(RUNG_COORDINATES)})")
    agent = steps.add_parser("agent", help="choose a family's median run on the test seeds and install it")
    agent.add_argument("name", help=f"the shipped agent: {', '.join(PRETRAINED_DESCRIPTIONS)}")
    agent.add_argument("runs", help="a glob of the family's run folders (quoted)")
    agent.add_argument("--seeds", type=int, default=50, help=f"test episodes, seeds {AGENT_TEST_SEED}.. (default 50)")
    formats = steps.add_parser("formats", help="rewrite the kept runs' policy.yaml in the current format")
    formats.add_argument("--runs", type=Path, default=RUNS, help=f"the runs' root (default {RUNS})")
    args = parser.parse_args()
    if args.step == "formats":
        if not args.runs.is_dir():
            parser.error(f"--runs: no folder at {args.runs}")
        try:
            found, rewritten = rewrite_formats(args.runs)
        except ValueError as error:
            parser.error(str(error))
        print(f"rewrote {len(rewritten)} of {found} {DESCRIPTION_FILE} files under {args.runs} in {FORMAT}")
        return
    if args.step == "gains":
        rungs = [r for r in args.rungs.split(",") if r]
        unknown = sorted(set(rungs) - set(RUNG_COORDINATES))
        if unknown or not rungs:
            parser.error(f"--rungs: {', '.join(unknown) or 'none given'}; valid: {', '.join(RUNG_COORDINATES)}")
        try:
            installed = install_gains(args.tuned, rungs)
        except ValueError as error:
            parser.error(str(error))
        print(f"installed {len(installed)} gain files in {TUNED_DIR}")
        return
    if args.name not in PRETRAINED_DESCRIPTIONS:
        parser.error(f"name {args.name!r}: a shipped agent needs a description in agents.registry; "
                     f"known: {', '.join(PRETRAINED_DESCRIPTIONS)}")
    if args.seeds < 1:
        parser.error(f"--seeds must be >= 1, got {args.seeds}")
    folders = families_from(parser, [f"{args.name}={args.runs}"])[args.name]
    unfinished = [f for f in folders if not (f / DESCRIPTION_FILE).is_file()]
    if unfinished:
        parser.error(f"{unfinished[0]}: no weights-only {DESCRIPTION_FILE}; finish or export the run first")
    chosen = install_agent(args.name, folders, list(range(AGENT_TEST_SEED, AGENT_TEST_SEED + args.seeds)))
    print(f"installed {chosen} as {PRETRAINED_DIR / args.name}")


if __name__ == "__main__":
    main()
