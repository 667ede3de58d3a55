"""Wall time of the main job (``pipe-robot benchmark``) against the same job at a reference commit.

Target: the benchmark with the lqr, mpc and mpc_ndo rungs within 2x of the benchmark before them
(the reference commit, default ``af2e676``), on the same cores. Each round runs the reference's
benchmark and this tree's, taking turns, in fresh processes with the same workers; the figure is
the median over rounds of the ratio within a round, so a change in the computer's speed between
rounds moves both. The reference runs from a temporary git worktree of that commit, on this
environment's packages; a ``--quick`` run of each tree first, untimed, fills its Numba cache.

    python benchmarks/bench_main_job.py [--reference REV] [--rounds 2] [--quick]
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from timing import median_ratio

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = "af2e676"
"""The last commit before the lqr, mpc and mpc_ndo rungs joined the registry."""
BUDGET = 2.0


def run_benchmark(tree: Path, out: Path, quick: bool) -> float:
    """Seconds of one ``pipe-robot benchmark`` run with ``tree``'s code."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    command = [sys.executable, "-m", "evaluation.cli", "benchmark", "--out", str(out), "--no-progress",
               *(["--quick"] if quick else [])]
    start = time.perf_counter()
    subprocess.run(command, cwd=tree, env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference", default=REFERENCE, help=f"the commit to compare with (default {REFERENCE})")
    parser.add_argument("--rounds", type=int, default=2, help="rounds, each one run of both (default 2)")
    parser.add_argument("--quick", action="store_true", help="the benchmark's --quick (2 seeds, 2 s episodes)")
    args = parser.parse_args()
    if args.rounds < 1:
        parser.error(f"--rounds must be >= 1, got {args.rounds}")
    # a terminated run still removes its worktree and temporary folder (the finally below)
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))
    with tempfile.TemporaryDirectory() as tmp:
        reference = Path(tmp) / "reference"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "--quiet", str(reference),
                        args.reference], check=True)
        try:
            for side, tree in (("reference", reference), ("ours", ROOT)):  # untimed: each tree fills its Numba cache
                run_benchmark(tree, Path(tmp) / f"warm-up-{side}", quick=True)
            rounds = []
            for k in range(args.rounds):
                times = {"reference": run_benchmark(reference, Path(tmp) / f"ref{k}", args.quick),
                         "ours": run_benchmark(ROOT, Path(tmp) / f"ours{k}", args.quick)}
                rounds.append(times)
                print(f"round {k + 1}: reference {times['reference']:.1f} s, ours {times['ours']:.1f} s "
                      f"({times['ours'] / times['reference']:.2f}x)")
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(reference)], check=True)
    ratio = median_ratio(rounds, "ours", "reference")
    verdict = "within" if ratio <= BUDGET else "over"
    print(f"benchmark wall time: {ratio:.2f}x the reference {args.reference} (median of {args.rounds} rounds; "
          f"{verdict} the {BUDGET:g}x budget)")


if __name__ == "__main__":
    main()
