"""Equal-budget tuning of a rung's gains with Optuna: ``pipe-robot tune``.

Every rung gets the same rules: each gain it reads is searched log-uniformly over a decade each
way of its principled start (the design-rule defaults of ``baselines.gains``), the terminal
exponent uniformly in ``GAMMA_RANGE``, the observer's eps no lower than two control periods. The
start itself is the first trial. One trial is one batched run of the validation seeds through
the evaluation path (``episode_rows``). The objective is the mean normalized RMSE over the
seeds (failed episodes scored at the envelope, so a failure costs about 225 completed
episodes' worth) plus ``CHATTER_WEIGHT`` times the mean chattering. ``pareto`` studies keep the
two apart (multi-objective TPE): normalized RMSE against chattering.

The study lives in Optuna's storage (SQLite in the output folder unless a database URL is
given): an interrupted study resumes, and several workers, or machines, can share one. With one
worker, a seeded study is reproducible.
"""

from __future__ import annotations

import json
import time
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml

from baselines import CONTROLLERS, ControllerGains, gains_from_dict
from baselines.gains import MPC_MAX_HORIZON, MpcGains
from evaluation.episodes import episode_rows
from evaluation.plots import pyplot, save_figure
from evaluation.results import write_text_atomic
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.protocol import TUNING_HOLDOUT_SEEDS, TUNING_SEEDS
from pipe_robot_env.scenario import Scenario

CHATTER_WEIGHT = 0.1
"""[s] on the mean chattering [1/s] in the objective: 10 /s of chattering cost as much as one
unit of normalized RMSE (1 mm and 5 mrad)."""
DECADES = 1.0
"""Each gain spans [start / 10^DECADES, start * 10^DECADES]."""
GAMMA_RANGE = (0.3, 0.95)
"""The terminal exponent, in (0, 1): searched uniformly in this range."""
VALIDATION_SEEDS = TUNING_SEEDS
HOLDOUT_SEEDS = TUNING_HOLDOUT_SEEDS
STARTUP_TRIALS = 20
"""Random trials (after the start) before TPE models the objective."""
RUNG_GAINS: dict[str, tuple[str, ...]] = {
    "pid": ("observer.eps", "pid.kp", "pid.ki", "pid.kd"),
    "ctc": ("observer.eps", "ctc.kp", "ctc.kd"),
    "smc": ("observer.eps", "sliding.k1", "sliding.reaching", "sliding.phi", "sliding.switching"),
    "ntsmc": ("observer.eps", "sliding.k1", "sliding.k2", "sliding.gamma", "sliding.mu", "sliding.reaching",
              "sliding.phi", "sliding.switching"),
    "ntsmc_ndo": ("observer.eps", "ndo.gain", "sliding.k1", "sliding.k2", "sliding.gamma", "sliding.mu",
                  "sliding.reaching", "sliding.phi", "sliding.switching"),
    "antsmc_ndo": ("observer.eps", "ndo.gain", "sliding.k1", "sliding.k2", "sliding.gamma", "sliding.mu",
                   "sliding.reaching", "sliding.phi", "adaptive.eta"),
    "mpc": ("observer.eps", "mpc.horizon", "mpc.position", "mpc.velocity", "mpc.torque"),
    "mpc_ndo": ("observer.eps", "ndo.gain", "mpc.horizon", "mpc.position", "mpc.velocity", "mpc.torque"),
}
"""The gains each rung reads (pairs are tuned per joint); the rest of ``ControllerGains`` it ignores."""


@dataclass(frozen=True)
class Dimension:
    name: str
    """``group.field`` or ``group.field.j`` (j = 0 axial, 1 arm)."""
    low: float
    high: float
    log: bool
    start: float


def search_space(rung: str, scenario: Scenario) -> list[Dimension]:
    """The rung's dimensions under the common rules, with their principled starts."""
    if rung not in RUNG_GAINS:
        raise ValueError(f"unknown rung {rung!r}; valid: {', '.join(RUNG_GAINS)}")
    defaults = ControllerGains().to_dict()
    dims = []
    for path in RUNG_GAINS[rung]:
        group, key = path.split(".")
        value = defaults[group][key]
        for j, start in (enumerate(value) if isinstance(value, (list, tuple)) else [(None, value)]):
            name = path if j is None else f"{path}.{j}"
            if path == "sliding.gamma":
                dims.append(Dimension(name, GAMMA_RANGE[0], GAMMA_RANGE[1], False, float(start)))
                continue
            low, high = start / 10**DECADES, start * 10**DECADES
            if path == "observer.eps":  # the explicit Euler observer needs eps >= 2 control periods
                low = max(low, 2.0 * scenario.control_dt)
            elif path == "ndo.gain":  # and L < 0.5 / control period
                high = min(high, 0.45 / scenario.control_dt)
            elif path == "mpc.horizon":  # at least one solve period, at most the compute budget's
                low, high = max(low, MpcGains().solve_period), min(high, MPC_MAX_HORIZON)
            dims.append(Dimension(name, float(low), float(high), True, float(start)))
    return dims


def gains_of(params: dict[str, float], rung: str) -> dict[str, Any]:
    """Trial parameters -> the nested gains mapping of the rung's fields."""
    nested: dict[str, dict[str, Any]] = {}
    for path in RUNG_GAINS[rung]:
        group, key = path.split(".")
        if path in params:
            nested.setdefault(group, {})[key] = float(params[path])
        else:
            nested.setdefault(group, {})[key] = [float(params[f"{path}.0"]), float(params[f"{path}.1"])]
    return nested


def score(rows: list[dict[str, Any]]) -> dict[str, float]:
    """The objectives of one trial's episodes."""
    nrmse = float(np.mean([r["nrmse"] for r in rows]))
    chattering = float(np.mean([r["chattering"] for r in rows]))
    return {"nrmse": nrmse, "chattering": chattering, "objective": nrmse + CHATTER_WEIGHT * chattering,
            "failures": int(sum(r["failed"] for r in rows))}


def evaluate_gains(rung: str, gains: dict[str, Any], scenario: Scenario, seeds: tuple[int, ...]) -> dict[str, float]:
    rows, _ = episode_rows(rung, scenario, list(seeds), gains=gains_from_dict(gains, ControllerGains()))
    return score(rows)


def tune(rung: str, scenario: Scenario | str, out: Path, *, trials: int = 100,
         seeds: tuple[int, ...] = VALIDATION_SEEDS, holdout: tuple[int, ...] = HOLDOUT_SEEDS, pareto: bool = False,
         sampler_seed: int = 0,
         storage: str | None = None, progress: bool = True) -> dict[str, Any]:
    """Run (or resume) the study of ``rung`` into ``out``; returns its summary (also ``summary.json``).

    Writes ``gains.yaml`` (the best trial; for a Pareto study the front's point of least
    single objective), ``trials.csv`` (every trial), ``progress.png`` and, for a Pareto study,
    ``front.csv``."""
    import optuna

    if rung not in CONTROLLERS or rung not in RUNG_GAINS:
        raise ValueError(f"unknown rung {rung!r}; tune one of: {', '.join(RUNG_GAINS)}")
    if trials < 1:
        raise ValueError(f"--trials must be >= 1, got {trials}")
    overlap = set(seeds) & set(holdout)
    if overlap:
        raise ValueError(f"the validation and held-out seeds overlap ({len(overlap)} seeds, e.g. {min(overlap)})")
    sc = resolve_scenario(scenario)
    dims = search_space(rung, sc)
    out.mkdir(parents=True, exist_ok=True)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    url = storage or f"sqlite:///{(out / 'study.db').resolve()}"
    with warnings.catch_warnings():  # the heartbeat (stale trials of a killed worker fail) is "experimental"
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        rdb = optuna.storages.RDBStorage(url, heartbeat_interval=60, grace_period=180)
    name = f"{rung}-{'pareto' if pareto else 'single'}"
    # TPE for both: at a budget of a few generations it finds more of the front than NSGA-II
    sampler = optuna.samplers.TPESampler(seed=sampler_seed, multivariate=True, n_startup_trials=STARTUP_TRIALS)
    directions: list[Literal["minimize", "maximize"]] = ["minimize", "minimize"] if pareto else ["minimize"]
    study = optuna.create_study(study_name=name, storage=rdb, sampler=sampler, load_if_exists=True,
                                directions=directions)
    recorded = {"scenario": sc.name, "seeds": list(seeds), "chatter_weight": CHATTER_WEIGHT, "decades": DECADES}
    stored = study.user_attrs.get("setup")
    if stored is not None and stored != recorded:
        raise ValueError(f"{url}: study {name!r} was run with other settings ({stored}); "
                         "use another --out or --storage")
    study.set_user_attr("setup", recorded)
    if not study.trials:
        study.enqueue_trial({d.name: d.start for d in dims})

    def objective(trial: Any) -> Any:
        params = {d.name: trial.suggest_float(d.name, d.low, d.high, log=d.log) for d in dims}
        s = evaluate_gains(rung, gains_of(params, rung), sc, seeds)
        for key, value in s.items():
            trial.set_user_attr(key, value)
        return (s["nrmse"], s["chattering"]) if pareto else s["objective"]

    complete = optuna.trial.TrialState.COMPLETE
    started = time.perf_counter()
    done = len(study.get_trials(states=(complete,)))
    if done < trials:  # MaxTrialsCallback shares the budget between the workers of one study
        callback = optuna.study.MaxTrialsCallback(trials, states=(complete,))
        study.optimize(objective, callbacks=[callback], show_progress_bar=progress)
    wall = time.perf_counter() - started
    return _write_outputs(study, rung, sc, dims, out, seeds, holdout, pareto, trials, wall)


def pareto_front(trials: list[Any]) -> list[Any]:
    """The trials no other trial dominates on (normalized RMSE, chattering), by RMSE."""
    points = np.array([[t.user_attrs["nrmse"], t.user_attrs["chattering"]] for t in trials])
    front = [t for t, p in zip(trials, points, strict=True)
             if not ((points <= p).all(axis=1) & (points < p).any(axis=1)).any()]
    return sorted(front, key=lambda t: t.user_attrs["nrmse"])


def _write_outputs(study: Any, rung: str, sc: Scenario, dims: list[Dimension], out: Path, seeds: tuple[int, ...],
                   holdout: tuple[int, ...], pareto: bool, trials: int, wall: float) -> dict[str, Any]:
    import optuna

    # the budget: a study that holds more trials (another run's) is read up to its first ``trials``
    finished = [t for t in study.get_trials(states=(optuna.trial.TrialState.COMPLETE,)) if t.number < trials]
    front = pareto_front(finished) if pareto else []
    best = min(front or finished, key=lambda t: t.user_attrs["objective"])
    gains = gains_of(best.params, rung)
    start = gains_of({d.name: d.start for d in dims}, rung)
    header = (f"# {rung} tuned by pipe-robot tune on {sc.name}, seeds {seeds[0]}..{seeds[-1]}: trial {best.number} "
              f"of {len(finished)}, objective {best.user_attrs['objective']:.4g} (normalized RMSE "
              f"{best.user_attrs['nrmse']:.4g} + {CHATTER_WEIGHT:g} x chattering "
              f"{best.user_attrs['chattering']:.4g})\n")
    write_text_atomic(out / "gains.yaml", header + yaml.safe_dump(gains, sort_keys=True))
    _write_trials(finished, dims, out / "trials.csv")
    summary: dict[str, Any] = {
        "rung": rung, "scenario": sc.name, "pareto": pareto, "trials": len(finished), "budget": trials,
        "validation_seeds": [seeds[0], seeds[-1]], "holdout_seeds": [holdout[0], holdout[-1]],
        "chatter_weight": CHATTER_WEIGHT, "wall_seconds_this_run": wall,
        "trial_seconds": float(sum(t.duration.total_seconds() for t in finished if t.duration is not None)),
        "ranges": {d.name: [d.low, d.high, "log" if d.log else "linear"] for d in dims},
        "start": start, "best": gains, "best_trial": best.number,
        "validation": {k: best.user_attrs[k] for k in ("objective", "nrmse", "chattering", "failures")},
        "start_validation": {k: finished[0].user_attrs[k] for k in ("objective", "nrmse", "chattering", "failures")},
        "holdout": evaluate_gains(rung, gains, sc, holdout) if holdout else None,
        "start_holdout": evaluate_gains(rung, start, sc, holdout) if holdout else None,
    }
    if pareto:
        summary["front"] = [{"trial": t.number, "nrmse": t.user_attrs["nrmse"],
                             "chattering": t.user_attrs["chattering"]} for t in front]
        lines = ["trial,nrmse,chattering,failures"] + [
            f"{t.number},{t.user_attrs['nrmse']:.6g},{t.user_attrs['chattering']:.6g},{t.user_attrs['failures']}"
            for t in front]
        write_text_atomic(out / "front.csv", "\n".join(lines) + "\n")
    write_text_atomic(out / "summary.json", json.dumps(summary, indent=1))
    plot_progress(finished, pareto, rung, out / "progress.png")
    return summary


def _write_trials(finished: list[Any], dims: list[Dimension], path: Path) -> None:
    keys = ("objective", "nrmse", "chattering", "failures")
    lines = [",".join(["trial", *keys, *(d.name for d in dims)])]
    for t in finished:
        lines.append(",".join([str(t.number), *(f"{t.user_attrs[k]:.6g}" for k in keys),
                               *(f"{t.params[d.name]:.6g}" for d in dims)]))
    write_text_atomic(path, "\n".join(lines) + "\n")


def plot_progress(finished: list[Any], pareto: bool, rung: str, path: Path) -> None:
    plt = pyplot()
    number = np.array([t.number for t in finished])
    if pareto:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        nrmse = np.array([t.user_attrs["nrmse"] for t in finished])
        chat = np.array([t.user_attrs["chattering"] for t in finished])
        points = ax.scatter(chat, nrmse, c=number, cmap="viridis", s=12)
        fig.colorbar(points, ax=ax, label="trial")
        ax.set(xlabel="chattering [1/s]", ylabel="normalized RMSE", xscale="log", yscale="log",
               title=f"{rung}: the two-objective study's trials")
    else:
        fig, ax = plt.subplots(figsize=(7, 4))
        objective = np.array([t.user_attrs["objective"] for t in finished])
        ax.plot(number, objective, ".", color="0.6", ms=4, label="trial")
        ax.plot(number, np.minimum.accumulate(objective), "C0", lw=1.5, label="best so far")
        ax.axhline(objective[0], color="C3", ls="--", lw=0.8, label="start (design rules)")
        ax.set(xlabel="trial", ylabel="objective (log)", yscale="log", title=f"{rung}: tuning progress")
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    save_figure(fig, path, dpi=90)


def plot_fronts(studies: dict[str, Path], operating: dict[str, tuple[float, float]], path: Path) -> None:
    """Every rung's Pareto front (``front.csv`` of its study folder) on one set of axes, with the
    shipped operating points (chattering, normalized RMSE) marked."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    for c, (rung, folder) in enumerate(studies.items()):
        front = np.genfromtxt(folder / "front.csv", delimiter=",", names=True, ndmin=1)
        ok = front["failures"] == 0
        order = np.argsort(front["chattering"][ok])
        ax.step(front["chattering"][ok][order], front["nrmse"][ok][order], where="post", color=f"C{c}", lw=1.2)
        ax.plot(front["chattering"][ok], front["nrmse"][ok], ".", color=f"C{c}", ms=5, label=f"{rung} front")
        if rung in operating:
            x, y = operating[rung]
            ax.plot([x], [y], "*", color=f"C{c}", ms=14, mec="k", mew=0.8)
    ax.plot([], [], "*", color="0.5", ms=12, mec="k", label="shipped gains")
    ax.set(xlabel="chattering: total variation of τ/τmax per second [1/s]",
           ylabel="normalized RMSE (1 = 1 mm and 5 mrad)", xscale="log", yscale="log",
           title="RMSE against chattering: the fronts of the six rungs (validation seeds, no failures)")
    ax.title.set_fontsize(9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, ncol=2)
    save_figure(fig, path, dpi=100)

