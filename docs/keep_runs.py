"""Keep training sweeps in the repository, weights only, so that docs/learned.py regenerates its
page from a checkout instead of from run folders that live on one machine.

Each run of ``NAME=GLOB`` is copied to ``docs/sweeps/NAME/seed_K/``: its config.yaml (the
command that reproduces it), evaluations.csv, and the weights-only policy.yaml and
policy.safetensors, about 35 kB a run. Checkpoints, replay buffers and model.zip (pickles, and
large) stay behind; the learning curves are kept as figures/learning_curves.csv instead.

    python docs/keep_runs.py residual_sac='runs/residual_sac/seed_*' [--out docs/sweeps]
"""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

from learning_curves import families_from

from agents.train import run_config
from evaluation.sweep import is_finished

KEPT = ("config.yaml", "evaluations.csv", "policy.yaml", "policy.safetensors")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("families", nargs="+", metavar="NAME=GLOB", help="a family and its run folders")
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("sweeps"))
    args = parser.parse_args()
    families = families_from(parser, args.families)
    for folders in families.values():
        for folder in folders:
            if not is_finished(folder):
                parser.error(f"{folder}: not a finished run (no weights-only policy); finish or export it first")
    for name, folders in families.items():
        target = args.out / name
        if target.exists():
            shutil.rmtree(target)  # the family's sweep is replaced whole, never mixed with an older one
        for folder in folders:
            kept = target / f"seed_{run_config(folder).seed}"
            kept.mkdir(parents=True)
            for file in KEPT:
                shutil.copy2(folder / file, kept / file)
        print(f"kept {len(folders)} runs of {name} in {target}")


if __name__ == "__main__":
    main()
