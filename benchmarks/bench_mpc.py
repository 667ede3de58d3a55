"""Compute of the MPC rungs per control tick, solves included, beside antsmc_ndo's in the same process.

Target: at most 200 us per control tick per env on average over an episode, on one core. Each
figure is the mean of ``predict``'s wall time per tick over an episode (as the evaluation's
compute column measures it) divided by the envs, the best of the repeats. ``--solvers`` also
times the QP solve alone on the same recorded problems (an episode's solves of mpc_ndo): DAQP
through its own package (the rungs' solver) against QP solvers behind CasADi's ``conic``
interface (DAQP among them), the arrays converted as each interface needs, in interleaved
rounds, best of the rounds per problem, and checks that their solutions agree with the
default's (the solver comparison).

    python benchmarks/bench_mpc.py [--quick] [--solvers daqp,qpoases,osqp,proxqp,piqp]
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402

from baselines import make_controller  # noqa: E402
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


def recorded_qps(envs: int, episode_time: float) -> list[tuple[np.ndarray, ...]]:
    """The QPs (H, g, upper, lower bounds) mpc_ndo solves over an episode of the randomized preset."""
    controller = make_controller("mpc_ndo", "randomized", num_envs=envs)
    solver, problems = controller._daqp, []

    class Recording:
        @staticmethod
        def solve(H: np.ndarray, g: np.ndarray, A: np.ndarray, upper: np.ndarray, lower: np.ndarray) -> object:
            problems.append((H.copy(), g.copy(), upper.copy(), lower.copy()))
            return solver.solve(H, g, A, upper, lower)

    controller._daqp = Recording
    run_episodes(controller, "randomized", list(range(envs)), episode_time=episode_time)
    return problems


def casadi_conic(plugin: str, size: int) -> Callable[..., np.ndarray]:
    """A solve through CasADi's ``conic`` interface with ``plugin``, the arrays converted each call."""
    import casadi as ca

    options: dict[str, object] = {"error_on_fail": False}
    if plugin == "qpoases":
        options["printLevel"] = "none"
    elif plugin == "osqp":
        options["osqp"] = {"verbose": False, "eps_abs": 1e-8, "eps_rel": 1e-8}
    qp = ca.conic("qp", plugin, {"h": ca.Sparsity.dense(size, size), "a": ca.Sparsity(0, size)}, options)
    return lambda H, g, upper, lower: np.asarray(qp(h=H, g=g, lbx=lower, ubx=upper)["x"]).ravel()


def compare_solvers(solvers: list[str], envs: int, episode_time: float, rounds: int) -> None:
    """us per QP of each solver on the same problems, and its solutions' distance from the default's."""
    import daqp

    problems = recorded_qps(envs, episode_time)
    size = problems[0][0].shape[0]
    no_rows = np.zeros((0, size))
    default = "daqp (its package)"
    solve: dict[str, Callable[..., np.ndarray]] = {
        default: lambda H, g, upper, lower: daqp.solve(H, g, no_rows, upper, lower)[0],
        **{f"{s} (CasADi conic)": casadi_conic(s, size) for s in solvers}}
    best = {s: np.full(len(problems), np.inf) for s in solve}
    solutions = {s: [f(*p) for p in problems] for s, f in solve.items()}
    for _ in range(rounds):
        for s, f in solve.items():
            for k, p in enumerate(problems):
                start = time.perf_counter()
                f(*p)
                best[s][k] = min(best[s][k], time.perf_counter() - start)
    reference = best[default].sum()
    print(f"\n{len(problems)} QPs of mpc_ndo ({size} torques each), best of {rounds} interleaved rounds")
    print("| QP solver | us per solve | x default | max |solution - default's| |")
    print("|---|---|---|---|")
    for s in solve:
        gap = max(float(np.abs(x - y).max()) for x, y in zip(solutions[s], solutions[default], strict=True))
        print(f"| {s} | {best[s].sum() / len(problems) * 1e6:.0f} | {best[s].sum() / reference:.2f} | {gap:.1e} |")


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
    print(f"randomized, {len(seeds)} envs, {episode_time:g} s episodes, best of {repeats}")
    print("| controller | us per tick per env | x antsmc_ndo | within 200 us | max axial error [mm] |")
    print("|---|---|---|---|---|")
    for name, (us, error) in rows.items():
        within = "yes" if us <= BUDGET_US else "NO"
        print(f"| {name} | {us:.1f} | {us / reference:.1f} | {within} | {error * 1e3:.2f} |")
    if args.solvers:
        compare_solvers([s.strip() for s in args.solvers.split(",") if s.strip()], 4,
                        0.5 if args.quick else 2.0, 2 if args.quick else 5)


if __name__ == "__main__":
    main()
