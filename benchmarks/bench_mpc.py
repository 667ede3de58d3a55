"""Compute of the MPC rungs per control tick, solves included, beside antsmc_ndo's in the same process.

Target: at most 200 us per control tick per env on average over an episode, on one core. Each
figure is the mean of ``predict``'s wall time per tick over an episode (as the evaluation's
compute column measures it) divided by the envs, the best of the repeats. ``--solvers`` also
runs mpc_ndo with other QP solvers of CasADi's ``conic`` (the solver comparison).

    python benchmarks/bench_mpc.py [--quick] [--solvers daqp,qpoases,osqp,proxqp]
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from baselines import make_controller  # noqa: E402
from baselines.mpc import QP_SOLVER, MpcController  # noqa: E402
from evaluation.rollout import run_episodes  # noqa: E402

BUDGET_US = 200.0


def per_tick_us(build: object, seeds: list[int], episode_time: float, repeats: int) -> tuple[float, float]:
    """(us per tick per env, the episodes' largest axial |error| [m]: a sanity check that it tracked)."""
    best, worst_error = float("inf"), 0.0
    for _ in range(repeats):
        traces = run_episodes(build(), "randomized", seeds, episode_time=episode_time)  # type: ignore[operator]
        best = min(best, float(np.nanmean(traces.tick_seconds)) / len(seeds) * 1e6)
        worst_error = float(np.nanmax(np.abs(traces.error[..., 0])))
    return best, worst_error


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a short episode, one repeat (a smoke run)")
    parser.add_argument("--solvers", default=None, help="comma-separated CasADi conic plugins to compare on mpc_ndo")
    parser.add_argument("--envs", type=int, default=4, help="envs per batch (default 4)")
    args = parser.parse_args()
    episode_time, repeats = (0.5, 1) if args.quick else (10.0, 3)
    seeds = list(range(args.envs))
    rows = {name: per_tick_us(lambda name=name: make_controller(name, "randomized", num_envs=len(seeds)), seeds,
                              episode_time, repeats)
            for name in ("antsmc_ndo", "mpc", "mpc_ndo")}
    for solver in [s.strip() for s in args.solvers.split(",")] if args.solvers else []:
        def build(solver: str = solver) -> MpcController:
            return MpcController("mpc_ndo", "randomized", len(seeds), use_ndo=True, qp_solver=solver)

        rows[f"mpc_ndo ({solver})"] = per_tick_us(build, seeds, episode_time, repeats)
    reference = rows["antsmc_ndo"][0]
    print(f"randomized, {len(seeds)} envs, {episode_time:g} s episodes, best of {repeats}; "
          f"default QP solver {QP_SOLVER}")
    print("| controller | us per tick per env | x antsmc_ndo | within 200 us | max axial error [mm] |")
    print("|---|---|---|---|---|")
    for name, (us, error) in rows.items():
        within = "yes" if us <= BUDGET_US else "NO"
        print(f"| {name} | {us:.1f} | {us / reference:.1f} | {within} | {error * 1e3:.2f} |")


if __name__ == "__main__":
    main()
