"""The registry of the kept runs: one ``registry.yaml`` per family folder of experiments/runs/.

Each entry names a kept run (its path), the SHA-256 of its weights (checked against its
policy.yaml), the command that made it (``pipe-robot train ...`` as recorded, or, for an
ensemble, ``pipe-robot ensemble`` over its members among the kept runs) and its headline
figures on the held-out test seeds, as the learned-agents pages give them (docs/learned.md,
and docs/learned_test200.md for the families it scores on 200 seeds):

    python -m experiments.registry [--check]

``--check`` writes nothing and exits 1 if a registry is missing or differs from what the runs
and the pages give.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path

import yaml

from agents.weights import DESCRIPTION_FILE
from evaluation.results import write_text_atomic
from experiments.learned import description, member_runs
from experiments.protocol import DOCS, ROOT, RUNS

PAGES = {"test_50": DOCS / "learned.md", "test_200": DOCS / "learned_test200.md"}
"""Where the headline figures come from: each page's per-training-seed table, by run path."""
COLUMNS = ("nrmse", "rmse_x_mm", "rmse_theta_mrad", "chattering_per_s", "failed")
"""The per-training-seed table's figures, in its column order."""
REGISTRY_FILE = "registry.yaml"


def page_figures(page: Path) -> dict[str, dict[str, float | str]]:
    """{run path: its figures} from a learned-agents page's per-training-seed table."""
    figures: dict[str, dict[str, float | str]] = {}
    for line in page.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 9 and cells[-1].startswith("experiments/runs/"):
            values: list[float | str] = [float(c) for c in cells[2:6]] + [cells[6]]
            figures[cells[-1]] = dict(zip(COLUMNS, values, strict=True))
    return figures


def relative(path: Path) -> str:
    return path.resolve().relative_to(ROOT).as_posix()


def command(run: Path) -> str:
    """How the run was made: its recorded training command, or the ensemble over its members."""
    members = member_runs(run)
    if members:
        return f"pipe-robot ensemble {' '.join(relative(m) for m in members)} --out {relative(run)}"
    record = yaml.safe_load((run / "config.yaml").read_text())
    return str(record["command"]).replace(" --resume", "")


def weights_sha256(run: Path) -> str:
    """The SHA-256 of the run's weights, refused unless its policy.yaml records the same."""
    digest = hashlib.sha256((run / "policy.safetensors").read_bytes()).hexdigest()
    recorded = description(run)["weights"]["sha256"]
    if digest != recorded:
        raise ValueError(f"{run}: its weights hash to {digest}, its {DESCRIPTION_FILE} records {recorded}")
    return digest


def registry(family: Path, figures: dict[str, dict[str, dict[str, float | str]]]) -> str:
    runs = sorted((p.parent for p in family.glob(f"*/{DESCRIPTION_FILE}")),
                  key=lambda p: (len(p.name), p.name))
    entries = []
    for run in runs:
        path = relative(run)
        headline = {seeds: table[path] for seeds, table in figures.items() if path in table}
        entries.append({"path": path, "sha256": weights_sha256(run), "command": command(run),
                        "headline": headline or "not scored on the test seeds"})
    header = (f"# {family.name}: the kept runs, weights only. Written by `python -m experiments.registry`;\n"
              "# headline: means over the held-out test seeds (test_50: docs/learned.md, test_200:\n"
              "# docs/learned_test200.md): nRMSE, RMSE x [mm], RMSE theta [mrad], chattering [1/s], failed.\n")
    return header + yaml.safe_dump({"family": family.name, "runs": entries}, sort_keys=False, width=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a registry is stale")
    args = parser.parse_args()
    figures = {seeds: page_figures(page) for seeds, page in PAGES.items()}
    stale = []
    for family in sorted(p for p in RUNS.iterdir() if p.is_dir()):
        text = registry(family, figures)
        path = family / REGISTRY_FILE
        if args.check:
            if not path.is_file() or path.read_text() != text:
                stale.append(path)
        else:
            write_text_atomic(path, text)
            print(f"wrote {path}")
    if stale:
        print("stale or missing: " + ", ".join(map(str, stale)), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
