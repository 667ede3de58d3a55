"""Compute of the MPC rungs per control tick, solves included, beside antsmc_ndo's in the same process.

Target: at most 200 us per control tick per env on average over an episode, on one core. Each
figure is the mean of ``predict``'s wall time per tick over an episode (as the evaluation's
compute column measures it) divided by the envs, the best of the repeats. ``--solvers`` also
times one RTI solve of mpc_ndo with other QP solvers of CasADi's ``conic`` on the same recorded
problems (an episode's solves), in interleaved rounds, best of the rounds per problem, and
checks that their plans agree with the default's (the solver comparison).

    python benchmarks/bench_mpc.py [--quick] [--solvers qpoases,osqp,proxqp,piqp]
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402

from baselines import make_controller  # noqa: E402
from baselines.mpc import QP_SOLVER, build_rti  # noqa: E402
from evaluation.rollout import run_episodes  # noqa: E402
from pipe_robot_env.presets import resolve_scenario  # noqa: E402

BUDGET_US = 200.0


def per_tick_us(build: object, seeds: list[int], episode_time: float, repeats: int) -> tuple[float, float]:
    """(us per tick per env, the episodes' largest axial |error| [m]: a sanity check that it tracked)."""
    best, worst_error = float("inf"), 0.0
    for _ in range(repeats):
        traces = run_episodes(build(), "randomized", seeds, episode_time=episode_time)  # type: ignore[operator]
        best = min(best, float(np.nanmean(traces.tick_seconds)) / len(seeds) * 1e6)
        worst_error = float(np.nanmax(np.abs(traces.error[..., 0])))
    return best, worst_error


def recorded_solves(envs: int, episode_time: float) -> list[tuple[np.ndarray, ...]]:
    """The arguments of every batched solve of mpc_ndo over an episode of the randomized preset."""
    controller = make_controller("mpc_ndo", "randomized", num_envs=envs)
    solve, calls = controller._rti_all, []

    def record(*args: np.ndarray) -> object:
        calls.append(tuple(np.array(a) for a in args))
        return solve(*args)

    controller._rti_all = record
    run_episodes(controller, "randomized", list(range(envs)), episode_time=episode_time)
    return calls


def compare_solvers(solvers: list[str], envs: int, episode_time: float, rounds: int) -> None:
    """us per env and solve of each solver on the same problems, and its plans' distance from the default's."""
    calls = recorded_solves(envs, episode_time)
    gains = make_controller("mpc_ndo", "randomized").gains
    mapped = {s: build_rti(resolve_scenario("randomized"), gains, 1e-3, s).map(envs) for s in [QP_SOLVER, *solvers]}
    best = {s: np.full(len(calls), np.inf) for s in mapped}
    plans = {s: [np.asarray(f(*c)[0]) for c in calls] for s, f in mapped.items()}
    for _ in range(rounds):
        for s, f in mapped.items():
            for k, c in enumerate(calls):
                start = time.perf_counter()
                f(*c)
                best[s][k] = min(best[s][k], time.perf_counter() - start)
    reference = best[QP_SOLVER].sum()
    print(f"\n{len(calls)} solves of mpc_ndo ({envs} envs each), best of {rounds} interleaved rounds")
    print("| QP solver | us per env and solve | x default | max |plan - default's| |")
    print("|---|---|---|---|")
    for s in mapped:
        gap = max(float(np.abs(p - q).max()) for p, q in zip(plans[s], plans[QP_SOLVER], strict=True))
        print(f"| {s} | {best[s].sum() / len(calls) / envs * 1e6:.0f} | {best[s].sum() / reference:.2f} | {gap:.1e} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a short episode, one repeat (a smoke run)")
    parser.add_argument("--solvers", default=None, help="comma-separated CasADi conic plugins to compare on mpc_ndo")
    parser.add_argument("--envs", type=int, default=None,
                        help="envs per batch (default 20, as the tuning's; 4 with --quick)")
    args = parser.parse_args()
    episode_time, repeats = (0.5, 1) if args.quick else (10.0, 2)
    args.envs = args.envs or (4 if args.quick else 20)
    seeds = list(range(args.envs))
    rows = {name: per_tick_us(lambda name=name: make_controller(name, "randomized", num_envs=len(seeds)), seeds,
                              episode_time, repeats)
            for name in ("antsmc_ndo", "mpc", "mpc_ndo")}
    reference = rows["antsmc_ndo"][0]
    print(f"randomized, {len(seeds)} envs, {episode_time:g} s episodes, best of {repeats}; "
          f"default QP solver {QP_SOLVER}")
    print("| controller | us per tick per env | x antsmc_ndo | within 200 us | max axial error [mm] |")
    print("|---|---|---|---|---|")
    for name, (us, error) in rows.items():
        within = "yes" if us <= BUDGET_US else "NO"
        print(f"| {name} | {us:.1f} | {us / reference:.1f} | {within} | {error * 1e3:.2f} |")
    if args.solvers:
        compare_solvers([s.strip() for s in args.solvers.split(",") if s.strip() != QP_SOLVER], 4,
                        0.5 if args.quick else 2.0, 2 if args.quick else 5)


if __name__ == "__main__":
    main()
