"""Equal-budget tuning of a rung's gains with Optuna: ``pipe-robot tune``.

Every rung gets the same rules: each gain it reads is searched log-uniformly over ``DECADES``
each way of its principled start (the design-rule defaults of ``baselines.gains``), the terminal
exponent uniformly in ``GAMMA_RANGE``, the observer's eps no lower than two control periods. The
start itself is the first trial. A range must not decide the result: when the best trial sits
within ``EDGE_FRACTION`` of a range's edge that is not a hard limit, that side is widened by
``WIDEN_DECADES`` and the search goes on in a new stage of the study, which holds every trial
so far (their values stay valid: the old range lies inside the new one). One trial is one
batched run of the validation seeds through the evaluation path (``episode_rows``). The
objective is the mean normalized RMSE over the seeds (failed episodes scored at the envelope,
so a failure costs about 225 completed episodes' worth) plus ``CHATTER_WEIGHT`` times the mean
chattering. ``pareto`` studies keep the two apart (multi-objective TPE): normalized RMSE
against chattering. ``method="cma"`` runs CMA-ES in the same ranges instead: the second search
that checks the first converged.

The study lives in Optuna's storage (SQLite in the output folder unless a database URL is
given): an interrupted study resumes, and several workers, or machines, can share one. With one
worker, a seeded study is reproducible.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import os
import shutil
import socket
import time
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from numpy.typing import NDArray

from baselines import CONTROLLERS, ControllerGains, gains_from_dict
from baselines.gains import (
    DESIGN_OMEGA,
    DESIGN_ZETA,
    INTEGRATOR_RATE,
    LQR_ZETA_MIN,
    MPC_MAX_HORIZON,
    MpcGains,
    lqr_weights_from_modes,
    pid_from_modes,
)
from evaluation.episodes import episode_rows
from evaluation.plots import pyplot, save_figure
from evaluation.results import write_text_atomic
from pipe_robot_env.config import check_writable
from pipe_robot_env.presets import resolve_scenario
from pipe_robot_env.protocol import TUNING_HOLDOUT_SEEDS, TUNING_SEEDS, TUNING_TRIALS
from pipe_robot_env.scenario import Scenario

CHATTER_WEIGHT = 0.1
"""[s] on the mean chattering [1/s] in the objective: 10 /s of chattering cost as much as one
unit of normalized RMSE (1 mm and 5 mrad)."""
DECADES = 2.0
"""Each gain starts spanning [start / 10^DECADES, start * 10^DECADES]."""
EDGE_FRACTION = 0.05
"""A best value within this fraction of its range's span (in log space) of an edge binds there."""
WIDEN_DECADES = 1.0
"""How far a binding side is widened, each time."""
MAX_WIDENINGS = 3
"""Widenings per side at most: a gain that wants to leave every range (to zero, say) is reported
as binding instead of chased forever."""
GAMMA_RANGE = (0.3, 0.95)
"""The terminal exponent, in (0, 1): searched uniformly in this range."""
ZETA_RANGE = (0.1, 10.0)
"""A pair's damping, searched log-uniformly in this range, never widened (LQR's from
``LQR_ZETA_MIN``): below 0.1 the pair barely damps; above 10 it is two real poles more than
400x apart, which (omega, zeta) reach only by moving both along a ridge, the coupling the poles
are searched to avoid."""
VALIDATION_SEEDS = TUNING_SEEDS
HOLDOUT_SEEDS = TUNING_HOLDOUT_SEEDS
STARTUP_TRIALS = 20
"""Random trials (after the start) before TPE models the objective."""
RUNG_COORDINATES: dict[str, tuple[str, ...]] = {
    "pid": ("observer.eps", "pid.omega", "pid.zeta", "pid.integrator"),
    "ctc": ("observer.eps", "ctc.kp", "ctc.kd"),
    "lqr": ("observer.eps", "lqr.omega", "lqr.zeta", "lqr.integrator"),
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
"""What each rung is searched over (pairs per joint): the gains it reads, except for pid and
lqr, searched over the closed-loop poles their gains place (``MODES``); the rest of
``ControllerGains`` it ignores."""
MODES = ("omega", "zeta", "integrator")
"""The poles pid and lqr are searched over per joint instead of their gains or weights: a pair
of natural frequency omega [1/s] and damping zeta, and for integral action a real pole
-integrator [1/s]. Their gains scale as powers of omega (kp, ki and kd as omega^2, omega^3 and
omega; LQR's weights as omega^4 to omega^6) along one ridge, which a search over them climbs
slowly (both still improved by 13-14% in the last third of 1500 trials over their gains); the
poles are independent knobs. ctc and the MPC rungs keep their gains and weights: searched over
poles (``ctc_from_modes``, ``mpc_from_modes``) under the same rules, they did no better at 1500
trials (the MPC's optimum lies at the damping's hard edge 1/sqrt(2): its velocity weight near
zero)."""


@dataclass(frozen=True)
class Dimension:
    name: str
    """``group.field`` or ``group.field.j`` (j = 0 axial, 1 arm)."""
    low: float
    high: float
    log: bool
    start: float
    hard_low: bool = False
    """The low edge is a limit of the law (a sampling bound, the exponent's interval), never widened."""
    hard_high: bool = False

    def position(self, value: float) -> float:
        """Where ``value`` lies in the range: 0 at the low edge, 1 at the high one (log scale if log)."""
        scale = math.log if self.log else float
        return (scale(value) - scale(self.low)) / (scale(self.high) - scale(self.low))

    def value_at(self, where: float) -> float:
        """The value at ``where`` in [0, 1] of the range (the inverse of ``position``)."""
        if self.log:
            return float(self.low * (self.high / self.low) ** where)
        return float(self.low + (self.high - self.low) * where)

    def edge(self, value: float) -> str | None:
        """``"low"`` or ``"high"`` when ``value`` binds at that edge, else None."""
        where = self.position(value)
        return "low" if where < EDGE_FRACTION else "high" if where > 1.0 - EDGE_FRACTION else None


def search_space(rung: str, scenario: Scenario) -> list[Dimension]:
    """The rung's dimensions under the common rules, with their principled starts."""
    if rung not in RUNG_COORDINATES:
        raise ValueError(f"unknown rung {rung!r}; valid: {', '.join(RUNG_COORDINATES)}")
    defaults = design_start()
    dims = []
    for path in RUNG_COORDINATES[rung]:
        group, key = path.split(".")
        value = defaults[group][key]
        for j, start in (enumerate(value) if isinstance(value, (list, tuple)) else [(None, value)]):
            name = path if j is None else f"{path}.{j}"
            if path == "sliding.gamma":
                dims.append(Dimension(name, GAMMA_RANGE[0], GAMMA_RANGE[1], False, float(start), True, True))
                continue
            if key == "zeta":
                low = LQR_ZETA_MIN if group == "lqr" else ZETA_RANGE[0]
                dims.append(Dimension(name, low, ZETA_RANGE[1], True, float(start), True, True))
                continue
            dims.append(_clamped(Dimension(name, start / 10**DECADES, start * 10**DECADES, True, float(start)),
                                 scenario))
    return dims


def design_start() -> dict[str, dict[str, Any]]:
    """The principled start of every coordinate: the design-rule gains (``ControllerGains``'
    defaults) and, for the rungs searched over poles, the design poles, which give their
    defaults."""
    start = ControllerGains().to_dict()
    poles = {"omega": list(DESIGN_OMEGA), "zeta": list(DESIGN_ZETA), "integrator": list(INTEGRATOR_RATE)}
    for path in {path for paths in RUNG_COORDINATES.values() for path in paths}:
        group, key = path.split(".")
        if group in PLACED_GAINS and key in poles:  # each group gets the poles it is searched over, no others
            start[group][key] = poles[key]
    return start


def _clamped(dim: Dimension, scenario: Scenario) -> Dimension:
    """``dim`` within the law's hard limits, which then mark that side as hard."""
    low, high, hard_low, hard_high = float(dim.low), float(dim.high), False, False
    if dim.name == "observer.eps" and low <= 2.0 * scenario.control_dt:  # explicit Euler: eps >= 2 periods
        low, hard_low = 2.0 * scenario.control_dt, True
    elif dim.name == "ndo.gain" and high >= 0.45 / scenario.control_dt:  # and L < 0.5 / control period
        high, hard_high = 0.45 / scenario.control_dt, True
    elif dim.name == "mpc.horizon":  # at least one solve period, at most the compute budget's
        if low <= MpcGains().solve_period:
            low, hard_low = MpcGains().solve_period, True
        if high >= MPC_MAX_HORIZON:
            high, hard_high = MPC_MAX_HORIZON, True
    return Dimension(dim.name, low, high, dim.log, dim.start, hard_low, hard_high)


def widened(dims: list[Dimension], best: dict[str, float], scenario: Scenario) -> list[Dimension]:
    """The ranges with every side where ``best`` binds (and that may still move) widened by
    ``WIDEN_DECADES``; the same list when nothing binds."""
    factor = 10**WIDEN_DECADES
    widest = 10 ** (DECADES + MAX_WIDENINGS * WIDEN_DECADES) / 1.001  # span from the start, rounding aside
    out = []
    for d in dims:
        edge = d.edge(best[d.name]) if d.log else None
        low, high = d.low, d.high
        if edge == "low" and not d.hard_low and d.start / low < widest:
            low = low / factor
        elif edge == "high" and not d.hard_high and high / d.start < widest:
            high = high * factor
        out.append(d if (low, high) == (d.low, d.high) else _clamped(Dimension(d.name, low, high, d.log, d.start),
                                                                    scenario))
    return out


def containing(dims: list[Dimension], point: dict[str, float], scenario: Scenario) -> list[Dimension]:
    """The ranges widened by whole ``WIDEN_DECADES`` on each side that ``point`` lies beyond, so
    that a search started there samples around it; a value past a hard limit is refused."""
    if sorted(point) != sorted(d.name for d in dims):
        raise ValueError(f"the start has coordinates {', '.join(sorted(point))}, not the rung's "
                         f"{', '.join(d.name for d in dims)}")
    factor = 10**WIDEN_DECADES
    out = []
    for d in dims:
        value, low, high = float(point[d.name]), d.low, d.high
        if not math.isfinite(value) or (d.log and value <= 0.0):
            raise ValueError(f"the start's {d.name} must be a finite{' positive' if d.log else ''} number, got {value}")
        if (value < low and (d.hard_low or not d.log)) or (value > high and (d.hard_high or not d.log)):
            raise ValueError(f"the start's {d.name} = {value:.6g} lies outside its limits [{low:.6g}, {high:.6g}]")
        while value < low:
            low /= factor
        while value > high:
            high *= factor
        out.append(d if (low, high) == (d.low, d.high) else _clamped(Dimension(d.name, low, high, d.log, d.start),
                                                                    scenario))
    return out


def study_best(folder: Path) -> dict[str, float]:
    """The coordinates of the best trial of the study kept in ``folder`` (its summary.json), to
    start another search from."""
    path = folder / "summary.json"
    try:
        summary = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise ValueError(f"--start-from: cannot read {path} ({type(err).__name__}): give the folder of a "
                         "finished pipe-robot tune study") from None
    best = summary.get("best_params") if isinstance(summary, dict) else None
    if not isinstance(best, dict) or not all(isinstance(v, (int, float)) for v in best.values()):
        raise ValueError(f"--start-from: {path} has no best_params; run pipe-robot tune on that study again "
                         "to rewrite its summary")
    return {str(k): float(v) for k, v in best.items()}


def gains_of(params: dict[str, float], rung: str) -> dict[str, Any]:
    """Trial parameters -> the nested gains mapping of the rung's fields (poles turned into the
    gains they place)."""
    nested: dict[str, dict[str, Any]] = {}
    for path in RUNG_COORDINATES[rung]:
        group, key = path.split(".")
        if path in params:
            nested.setdefault(group, {})[key] = float(params[path])
        else:
            nested.setdefault(group, {})[key] = (float(params[f"{path}.0"]), float(params[f"{path}.1"]))
    for group, (place, fields) in PLACED_GAINS.items():
        if group in nested:
            placed = dataclasses.asdict(place(**nested[group]))
            nested[group] = {key: placed[key] for key in fields}
    return {group: {key: list(v) if isinstance(v, tuple) else v for key, v in values.items()}
            for group, values in nested.items()}


PLACED_GAINS: dict[str, tuple[Any, tuple[str, ...]]] = {
    "pid": (pid_from_modes, ("kp", "ki", "kd")),
    "lqr": (lqr_weights_from_modes, ("q_int", "q_pos", "q_vel"))}
"""What places a rung's gains from its poles, and the gains it sets (LQR's R stays 1: only
Q / R matters)."""


def score(rows: list[dict[str, Any]]) -> dict[str, float]:
    """The objectives of one trial's episodes."""
    nrmse = float(np.mean([r["nrmse"] for r in rows]))
    chattering = float(np.mean([r["chattering"] for r in rows]))
    return {"nrmse": nrmse, "chattering": chattering, "objective": nrmse + CHATTER_WEIGHT * chattering,
            "failures": int(sum(r["failed"] for r in rows))}


def episode_objectives(rows: list[dict[str, Any]]) -> NDArray[np.float64]:
    """Each episode's objective; their mean is ``score``'s."""
    return np.array([r["nrmse"] + CHATTER_WEIGHT * r["chattering"] for r in rows])


def evaluate_episodes(rung: str, gains: dict[str, Any] | None, scenario: Scenario,
                      seeds: tuple[int, ...]) -> list[dict[str, Any]]:
    """The episode rows of ``gains`` (over the design-rule defaults; None: the rung's shipped gains)."""
    chosen = None if gains is None else gains_from_dict(gains, ControllerGains())
    rows, _ = episode_rows(rung, scenario, list(seeds), gains=chosen)
    return rows


def evaluate_gains(rung: str, gains: dict[str, Any] | None, scenario: Scenario,
                   seeds: tuple[int, ...]) -> dict[str, float]:
    """The objectives of ``gains`` (over the design-rule defaults; None: the rung's shipped gains)."""
    return score(evaluate_episodes(rung, gains, scenario, seeds))


METHODS = ("tpe", "cma")
"""``tpe``: Optuna's multivariate TPE, the tuning itself. ``cma``: CMA-ES (the ``cma`` library) in
the same ranges, normalized to the unit cube in log space: the second search that checks the
first converged."""
CMA_SIGMA = 0.2
"""CMA-ES's initial step in the unit cube (a fifth of every range)."""


def tune(rung: str, scenario: Scenario | str, out: Path, *, trials: int = TUNING_TRIALS,
         seeds: tuple[int, ...] = VALIDATION_SEEDS, holdout: tuple[int, ...] = HOLDOUT_SEEDS, pareto: bool = False,
         sampler_seed: int = 0, storage: str | None = None, progress: bool = True,
         method: str = "tpe", start_from: dict[str, float] | None = None) -> dict[str, Any]:
    """Run (or resume) the study of ``rung`` into ``out``; returns its summary (also ``summary.json``).

    ``start_from`` (coordinates, as ``study_best`` reads them) is a second start, tried right
    after the design start, with the ranges widened to hold it: a front started from the rung's
    single-objective optimum.

    Writes ``gains.yaml`` (the best trial; for a Pareto study the front's point of least
    single objective), ``trials.csv`` (every trial), ``progress.png`` and, for a Pareto study,
    ``front.csv``. The summary compares the best trial with the rung's shipped gains on the
    held-out seeds (``vs_shipped``)."""
    import optuna

    if rung not in CONTROLLERS or rung not in RUNG_COORDINATES:
        raise ValueError(f"unknown rung {rung!r}; tune one of: {', '.join(RUNG_COORDINATES)}")
    if trials < 1:
        raise ValueError(f"--trials must be >= 1, got {trials}")
    if method not in METHODS:
        raise ValueError(f"--method must be one of {', '.join(METHODS)}, got {method!r}")
    if pareto and method != "tpe":
        raise ValueError("--pareto studies use --method tpe")
    if start_from is not None and method != "tpe":
        raise ValueError("--start-from applies to --method tpe")
    overlap = set(seeds) & set(holdout)
    if overlap:
        raise ValueError(f"the validation and held-out seeds overlap ({len(overlap)} seeds, e.g. {min(overlap)})")
    sc = resolve_scenario(scenario)
    check_writable(out, "--out", folder=True)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    url = storage or f"sqlite:///{(out / 'study.db').resolve()}"
    where = f"--storage {url}" if storage else f"{out / 'study.db'}"
    made = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    with _storage_errors(where, out if made else None):
        rdb = open_storage(url, out)
    recorded: dict[str, Any] = {"scenario": sc.name, "seeds": list(seeds), "chatter_weight": CHATTER_WEIGHT,
                                "decades": DECADES, "method": method}
    initial = search_space(rung, sc)
    if start_from is not None:
        initial = containing(initial, start_from, sc)
        recorded["start_from"] = dict(start_from)

    def evaluate(params: dict[str, float]) -> dict[str, float]:
        return evaluate_gains(rung, gains_of(params, rung), sc, seeds)

    started = time.perf_counter()
    base = f"{rung}-{'cma' if method == 'cma' else 'pareto' if pareto else 'single'}"
    if method == "cma":
        study, dims = _cma_search(rdb, base, initial, trials, evaluate, recorded, where, out, sampler_seed)
    else:
        study, dims = _tpe_search(rdb, base, initial, sc, trials, evaluate, recorded, where, out, pareto,
                                  sampler_seed, progress, start_from)
    wall = time.perf_counter() - started
    return _write_outputs(study, rung, sc, dims, out, seeds, holdout, pareto, trials, wall, *_stages(rdb, base))


def _stage_name(base: str, stage: int) -> str:
    return base if stage == 0 else f"{base}-wider{stage}"


def _latest_stage(rdb: Any, base: str) -> int:
    import optuna

    names = set(optuna.study.get_all_study_names(storage=rdb))
    stage = 0
    while _stage_name(base, stage + 1) in names:
        stage += 1
    return stage


def _open_stage(rdb: Any, name: str, directions: list[Any], sampler: Any, recorded: dict[str, Any],
                where: str, out: Path, initial: list[Dimension] | None = None, held: bool = False,
                start_from: dict[str, float] | None = None) -> Any:
    """The study ``name``, created if new, checked to be of this setup; a first stage
    (``initial``: its ranges) gets the design-rule start as its first trial, and ``start_from``
    as its second when given. Workers that start
    together take turns here (a lock on ``out``, unless the caller ``held`` it already): one
    creates it, the others load it."""
    import optuna

    with _storage_errors(where, None), (contextlib.nullcontext() if held else _locked(out)):
        study = optuna.create_study(study_name=name, storage=rdb, sampler=sampler, load_if_exists=True,
                                    directions=directions)
        stored = study.user_attrs.get("setup")
        if stored is not None and stored != recorded:
            raise ValueError(f"{where}: study {name!r} was run with other settings ({stored}); "
                             "use another --out or --storage")
        study.set_user_attr("setup", recorded)
        if initial is not None and "ranges" not in study.user_attrs:
            study.enqueue_trial({d.name: d.start for d in initial})
            if start_from is not None:
                study.enqueue_trial(start_from)
            study.set_user_attr("first_trial", 0)
            study.set_user_attr("ranges", _ranges_attr(initial))
    return study


def _check_coordinates(where: str, name: str, stored: list[str], dims: list[Dimension]) -> None:
    """Refuse a study kept from a version that searched the rung over other coordinates."""
    if sorted(stored) != sorted(d.name for d in dims):
        raise ValueError(f"{where}: study {name!r} searches {', '.join(sorted(stored))}, not this version's "
                         f"{', '.join(sorted(d.name for d in dims))}; use another --out or --storage")


def _ranges_attr(dims: list[Dimension]) -> list[list[Any]]:
    return [list(dataclasses.astuple(d)) for d in dims]


def _distributions(dims: list[Dimension]) -> dict[str, Any]:
    import optuna

    return {d.name: optuna.distributions.FloatDistribution(d.low, d.high, log=d.log) for d in dims}


def _tpe_search(rdb: Any, base: str, initial: list[Dimension], sc: Scenario, trials: int, evaluate: Any,
                recorded: dict[str, Any], where: str, out: Path, pareto: bool, sampler_seed: int,
                progress: bool, start_from: dict[str, float] | None = None) -> tuple[Any, list[Dimension]]:
    """The TPE study in stages: each stage's ranges are the last one's, widened where its best
    trial bound; a new stage starts with every finished trial of the last. Workers of one study
    follow the latest stage."""
    import optuna

    complete = optuna.trial.TrialState.COMPLETE
    directions: list[Literal["minimize", "maximize"]] = ["minimize", "minimize"] if pareto else ["minimize"]
    stage = _latest_stage(rdb, base)
    while True:
        # TPE for both: at a budget of a few generations it finds more of the front than NSGA-II; a
        # sampler serves one study, so each stage has its own, seeded from the stage
        sampler = optuna.samplers.TPESampler(seed=sampler_seed + stage, multivariate=True,
                                             n_startup_trials=STARTUP_TRIALS)
        study = _open_stage(rdb, _stage_name(base, stage), list(directions), sampler, recorded, where, out,
                            initial if stage == 0 else None, start_from=start_from)
        dims = [Dimension(*row) for row in study.user_attrs["ranges"]]
        _check_coordinates(where, _stage_name(base, stage), [d.name for d in dims], initial)
        moved: list[list[Dimension]] = []

        def objective(trial: Any, dims: list[Dimension] = dims) -> Any:
            params = {d.name: trial.suggest_float(d.name, d.low, d.high, log=d.log) for d in dims}
            # recorded once the parameters are: a trial redone by its worker is redone whole (one
            # killed while sampling is left to the heartbeat's retry)
            trial.set_user_attr("worker", WORKER)
            s = evaluate(params)
            for key, value in s.items():
                trial.set_user_attr(key, value)
            return (s["nrmse"], s["chattering"]) if pareto else s["objective"]

        def follow(study: Any, trial: Any, dims: list[Dimension] = dims, stage: int = stage,
                   moved: list[list[Dimension]] = moved) -> None:
            finished = study.get_trials(deepcopy=False, states=(complete,))
            if len(finished) >= trials:
                return
            if _latest_stage(rdb, base) > stage:  # another worker widened the ranges
                study.stop()
                return
            if len(finished) <= STARTUP_TRIALS:
                return
            wider = widened(dims, min(finished, key=lambda t: t.user_attrs["objective"]).params, sc)
            if wider != dims:
                moved.append(wider)
                study.stop()

        redo_dead_trials(study)
        if len(study.get_trials(deepcopy=False, states=(complete,))) < trials:
            # MaxTrialsCallback shares the budget between the workers of one study
            study.optimize(objective, callbacks=[optuna.study.MaxTrialsCallback(trials, states=(complete,)), follow],
                           show_progress_bar=progress)
        if moved:
            _next_stage(rdb, base, stage, study, moved[0], list(directions), recorded, where, out)
        elif _latest_stage(rdb, base) == stage:
            return study, dims
        stage += 1


def _next_stage(rdb: Any, base: str, stage: int, study: Any, dims: list[Dimension], directions: list[Any],
                recorded: dict[str, Any], where: str, out: Path) -> None:
    """Open stage ``stage + 1`` with the ranges ``dims`` and a copy of every finished trial,
    unless another worker opened it first (its ranges then stand)."""
    import optuna

    with _locked(out):
        nxt = _open_stage(rdb, _stage_name(base, stage + 1), directions, None, recorded, where, out, held=True)
        if "ranges" in nxt.user_attrs:
            return
        finished = sorted(study.get_trials(states=(optuna.trial.TrialState.COMPLETE,)), key=lambda t: t.number)
        dists = _distributions(dims)
        nxt.add_trials([optuna.trial.create_trial(params=t.params, distributions=dists, values=t.values,
                                                  user_attrs=t.user_attrs) for t in finished])
        nxt.set_user_attr("first_trial", len(finished))
        nxt.set_user_attr("ranges", _ranges_attr(dims))  # last: a stage with ranges holds its trials


def _cma_search(rdb: Any, name: str, dims: list[Dimension], trials: int, evaluate: Any, recorded: dict[str, Any],
                where: str, out: Path, sampler_seed: int) -> tuple[Any, list[Dimension]]:
    """CMA-ES over the ranges mapped to the unit cube, each evaluation stored as a trial of the
    study. A resumed search replays the stored evaluations into a CMA-ES of the same seed, which
    then asks the same points: it ends where an uninterrupted one does. One worker per search."""
    import cma
    import optuna

    study = _open_stage(rdb, name, ["minimize"], optuna.samplers.RandomSampler(seed=sampler_seed), recorded, where,
                        out)
    stored = sorted(study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,)),
                    key=lambda t: t.number)
    if stored:
        _check_coordinates(where, name, list(stored[0].params), dims)
    dists = _distributions(dims)
    es = cma.CMAEvolutionStrategy([d.position(d.start) for d in dims], CMA_SIGMA,
                                  {"bounds": [0.0, 1.0], "seed": sampler_seed + 1, "verbose": -9})
    n = 0
    while n < trials:
        points = es.ask()
        values = []
        for x in points[: trials - n]:
            params = {d.name: d.value_at(float(xi)) for d, xi in zip(dims, x, strict=True)}
            if n < len(stored):
                values.append(float(stored[n].values[0]))
            else:
                s = evaluate(params)
                study.add_trial(optuna.trial.create_trial(params=params, distributions=dists, value=s["objective"],
                                                          user_attrs=s))
                values.append(s["objective"])
            n += 1
        if len(values) == len(points):
            es.tell(points, values)
    return study, dims


WORKER = f"{socket.gethostname()}:{os.getpid()}"
"""Who runs a trial (recorded with it): a later worker on the same host redoes the trials of a
worker that died (``redo_dead_trials``)."""
SQLITE_TIMEOUT = 120.0
"""[s] a worker waits for a SQLite study locked by another's write: two workers on a loaded
machine have held it past SQLite's default 5 s and died with 'database is locked'."""
HEARTBEAT_SECONDS = 60
"""A running trial's heartbeat: a trial whose heartbeat stopped for ``3 x`` this (a worker on
another machine killed) is failed and redone by the next worker to start a trial."""


def open_storage(url: str, out: Path) -> Any:
    """Optuna's storage at ``url``, its tables created if new. Workers that start together take
    turns here (a lock on ``out``): one creates the tables, the others find them. Running trials
    beat a heartbeat, so a worker on another machine that died has its trial failed and redone."""
    import optuna

    with _locked(out), warnings.catch_warnings():
        # the heartbeat (stale trials of a killed worker fail) is "experimental"
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        # workers of one SQLite study wait for each other's writes rather than fail at SQLite's 5 s
        engine = {"connect_args": {"timeout": SQLITE_TIMEOUT}} if url.startswith("sqlite") else None
        return optuna.storages.RDBStorage(
            url, engine_kwargs=engine, heartbeat_interval=HEARTBEAT_SECONDS, grace_period=3 * HEARTBEAT_SECONDS,
            heartbeat_stale_trial_callback=optuna.storages.RetryHeartbeatStaleTrialCallback(max_retry=1))


@contextmanager
def _storage_errors(where: str, made: Path | None) -> Iterator[None]:
    """A storage that cannot be opened or read becomes a one-line ValueError naming it; ``made``,
    a folder this run created for it, is removed (a refused storage leaves nothing behind)."""
    try:
        yield
    except Exception as err:
        if made is not None:
            shutil.rmtree(made, ignore_errors=True)
        if isinstance(err, ImportError):  # a server URL whose driver is not installed
            raise ValueError(f"{where}: {err} (a driver for its database, e.g. psycopg2 for postgresql)") from None
        if type(err).__module__.split(".")[0] not in ("sqlalchemy", "optuna", "sqlite3"):
            raise
        cause = getattr(err, "orig", None) or err  # the database's own message, without SQLAlchemy's
        reason = " ".join(str(cause).split("(Background on this error")[0].split())
        raise ValueError(f"{where}: not a usable Optuna storage ({reason}); give another --storage, or "
                         "another --out to start a new study") from None


@contextmanager
def _locked(folder: Path) -> Iterator[None]:
    """An exclusive lock on ``folder`` for the block, between processes (on the folder itself:
    no lock file is left in it)."""
    import fcntl

    fd = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def redo_dead_trials(study: Any) -> list[int]:
    """Fail the study's running trials whose worker, on this host, is no longer alive (killed,
    even by ``kill -9``) and queue each one's parameters again, so the budget counts finished
    trials only and the dead one is redone; return their numbers. Of workers starting together,
    only the one whose update succeeds queues a trial again."""
    import optuna

    host = socket.gethostname()
    redone = []
    for trial in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        worker_host, _, pid = str(trial.user_attrs.get("worker", "")).rpartition(":")
        if worker_host != host or not pid.isdigit() or _alive(int(pid)):
            continue
        try:
            study.tell(trial.number, state=optuna.trial.TrialState.FAIL)
        except (ValueError, RuntimeError):  # finished meanwhile: another worker got there first
            continue
        study.enqueue_trial(trial.params or trial.system_attrs.get("fixed_params", {}),
                            user_attrs={"redo_of": trial.number})
        redone.append(trial.number)
    return redone


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def pareto_front(trials: list[Any]) -> list[Any]:
    """The trials no other trial dominates on (normalized RMSE, chattering), by RMSE."""
    points = np.array([[t.user_attrs["nrmse"], t.user_attrs["chattering"]] for t in trials])
    front = [t for t, p in zip(trials, points, strict=True)
             if not ((points <= p).all(axis=1) & (points < p).any(axis=1)).any()]
    return sorted(front, key=lambda t: t.user_attrs["nrmse"])


def _write_outputs(study: Any, rung: str, sc: Scenario, dims: list[Dimension], out: Path, seeds: tuple[int, ...],
                   holdout: tuple[int, ...], pareto: bool, trials: int, wall: float,
                   widened_at: list[int], earlier_seconds: float = 0.0) -> dict[str, Any]:
    import optuna

    # the budget: the first ``trials`` complete trials (a study may hold more: another run's, or
    # those that workers sharing it finished at once)
    finished = sorted(study.get_trials(states=(optuna.trial.TrialState.COMPLETE,)), key=lambda t: t.number)[:trials]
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
    objective = np.array([t.user_attrs["objective"] for t in finished])
    start_trial = next((t for t in finished if t.params == {d.name: d.start for d in dims}), None)
    shipped = _shipped_holdout(study, rung, sc, holdout)
    tuned = evaluate_gains(rung, gains, sc, holdout) if holdout else None
    summary: dict[str, Any] = {
        "rung": rung, "scenario": sc.name, "pareto": pareto, "trials": len(finished), "budget": trials,
        "method": study.user_attrs["setup"]["method"],
        "validation_seeds": [seeds[0], seeds[-1]], "holdout_seeds": [holdout[0], holdout[-1]] if holdout else None,
        "chatter_weight": CHATTER_WEIGHT, "wall_seconds_this_run": wall,
        "trial_seconds": earlier_seconds + _seconds(finished),
        "ranges": {d.name: [d.low, d.high, "log" if d.log else "linear"] for d in dims},
        "widened_at": widened_at,
        "binding": binding(dims, best.params),
        "last_third_improvement": last_third_improvement(objective),
        "start": start, "best": gains, "best_trial": best.number,
        "start_params": {d.name: d.start for d in dims}, "best_params": dict(best.params),
        "validation": {k: best.user_attrs[k] for k in ("objective", "nrmse", "chattering", "failures")},
        "start_validation": None if start_trial is None else {
            k: start_trial.user_attrs[k] for k in ("objective", "nrmse", "chattering", "failures")},
        "holdout": tuned,
        "start_holdout": evaluate_gains(rung, start, sc, holdout) if holdout else None,
        "shipped_holdout": shipped,
        "vs_shipped": None if shipped is None or tuned is None else tuned["objective"] / shipped["objective"] - 1.0,
    }
    if pareto:
        summary["front"] = [{"trial": t.number, "nrmse": t.user_attrs["nrmse"],
                             "chattering": t.user_attrs["chattering"]} for t in front]
        lines = ["trial,nrmse,chattering,failures"] + [
            f"{t.number},{t.user_attrs['nrmse']:.6g},{t.user_attrs['chattering']:.6g},{t.user_attrs['failures']}"
            for t in front]
        write_text_atomic(out / "front.csv", "\n".join(lines) + "\n")
    write_text_atomic(out / "summary.json", json.dumps(summary, indent=1))
    plot_progress(finished, pareto, rung, out / "progress.png", widened_at)
    return summary


def _shipped_holdout(study: Any, rung: str, sc: Scenario, holdout: tuple[int, ...]) -> dict[str, float] | None:
    """The rung's shipped gains on the held-out seeds, as shipped when the study first reported:
    the study keeps them, so a report written again after the tuned gains are installed still
    compares with what came before."""
    if not holdout:
        return None
    kept = study.user_attrs.get("shipped_holdout")
    if kept is not None and kept["seeds"] == list(holdout):
        return kept["score"]  # type: ignore[no-any-return]
    score = evaluate_gains(rung, None, sc, holdout)
    study.set_user_attr("shipped_holdout", {"seeds": list(holdout), "score": score})
    return score


def last_third_improvement(objective: NDArray[np.float64]) -> float:
    """How much the last third of the trials improved the best objective, as a fraction of the
    best after the first two thirds (0 when they found nothing better)."""
    best = np.minimum.accumulate(objective)
    before = best[max(int(np.ceil(2 * len(best) / 3)) - 1, 0)]
    return float((before - best[-1]) / before)


def _seconds(trials: list[Any]) -> float:
    """The trials' running time; a trial copied into a later stage has none, so each counts once."""
    return float(sum(t.duration.total_seconds() for t in trials if t.duration is not None))


def _stages(rdb: Any, base: str) -> tuple[list[int], float]:
    """The trial numbers where the search's ranges were widened (one per later stage), and the
    running time of the trials the stages before the last one ran (each widening starts a stage
    holding copies of the trials before it)."""
    import optuna

    widened_at, earlier_seconds = [], 0.0
    last = _latest_stage(rdb, base)
    for stage in range(last + 1):
        study = optuna.load_study(study_name=_stage_name(base, stage), storage=rdb)
        if stage > 0:
            widened_at.append(int(study.user_attrs["first_trial"]))
        if stage < last:
            earlier_seconds += _seconds(study.get_trials(states=(optuna.trial.TrialState.COMPLETE,)))
    return widened_at, earlier_seconds


def binding(dims: list[Dimension], params: dict[str, float]) -> dict[str, str]:
    """The dimensions where ``params`` sit at an edge: ``low``/``high``, marked where that edge
    is a hard limit of the law (which no widening moves)."""
    out = {}
    for d in dims:
        edge = d.edge(params[d.name])
        if edge is not None:
            out[d.name] = edge + (" (hard limit)" if (d.hard_low if edge == "low" else d.hard_high) else "")
    return out


def _write_trials(finished: list[Any], dims: list[Dimension], path: Path) -> None:
    keys = ("objective", "nrmse", "chattering", "failures")
    lines = [",".join(["trial", *keys, *(d.name for d in dims)])]
    for t in finished:
        lines.append(",".join([str(t.number), *(f"{t.user_attrs[k]:.6g}" for k in keys),
                               *(f"{t.params[d.name]:.6g}" for d in dims)]))
    write_text_atomic(path, "\n".join(lines) + "\n")


def plot_progress(finished: list[Any], pareto: bool, rung: str, path: Path, widened_at: list[int]) -> None:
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
        ax.axhline(objective[0], color="C3", ls="--", lw=0.8, label="first trial")
        for k, at in enumerate(widened_at):
            ax.axvline(at, color="C2", ls=":", lw=1, label="ranges widened" if k == 0 else None)
        gain = last_third_improvement(objective)
        ax.set(xlabel="trial", ylabel="objective (log)", yscale="log",
               title=f"{rung}: tuning progress (the last third improved the best by {100 * gain:.2g}%)")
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
           title=f"RMSE against chattering: the fronts of the {len(studies)} rungs (validation seeds, no failures)")
    ax.title.set_fontsize(9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, ncol=2)
    save_figure(fig, path, dpi=100)

