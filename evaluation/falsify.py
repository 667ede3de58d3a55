"""Falsification: search a scenario's uncertainty set for the episode a controller does worst on.

**The uncertainty set.** Every random quantity a scenario draws from a range (masses, inertia,
CoM, inclination and its error, friction scale, actuator lag, encoder noise levels, every
disturbance magnitude and the step's time, the reference's amplitudes, frequencies, segment
time and scan step, the initial errors), and the reference's kind when it is ``mixed``. One
point of the set pins each of them: a ``Range`` with ``low == high``. The episode seed fixes
what no field pins (the impacts' arrival times and signs, the sinusoids' phases, the
point-to-point targets, the encoder noise's samples), so a pinned scenario and its seed replay
one episode exactly.

**The cost** is the episode's ``nrmse`` (``evaluation.metrics``). A failed episode scores as its
error at the envelope over the whole horizon (``FAILED_NRMSE`` = 225 on the default envelope,
more than any completed episode can) plus the fraction of the horizon it lost, so an earlier
failure is worse.

**The search.** CMA-ES (the ``cma`` library) over the quantiles u in [0, 1] of the set's
dimensions, started at the centre with step 0.3. A generation is one batch of episodes (one
kernel call per tick for the whole population, each env drawn from its own pinned scenario).
The baseline is the same number of plain random episodes of the scenario (seeds
``seed + 1 ...``). Both are written generation by generation, so a search resumes where it
stopped and, being seeded, ends where an uninterrupted one would.

    falsify("antsmc_ndo", "randomized", budget=300, out="results/falsify/antsmc_ndo")
"""

from __future__ import annotations

import dataclasses
import json
import math
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from baselines import CONTROLLERS as CLASSICAL
from baselines import default_gains, load_gains
from evaluation.episodes import GainsLike, check_controllers, episode_rows
from evaluation.results import NUMBER, check_fields, read_jsonl, write_text_atomic
from pipe_robot_env.config import Range
from pipe_robot_env.presets import load_scenario, resolve_scenario
from pipe_robot_env.scenario import MIXED_REFERENCE_KINDS, Scenario

SIGMA0 = 0.3
"""CMA-ES's initial step, in quantiles (the set is the unit cube)."""
MIN_GENERATIONS = 2
"""The smallest budget is this many generations: one generation is a random search."""
KEPT_FIELDS = ("nrmse", "rmse_x", "rmse_theta", "chattering", "failed", "failure_time", "termination_reason")
"""The fields of each episode's row kept in the search's record."""


@dataclass(frozen=True)
class Dimension:
    """One random quantity of a scenario: a range (``path`` names its field) or the reference kind."""

    path: str
    range: Range | None
    """None for ``reference.kind`` (a ``mixed`` reference draws one of ``MIXED_REFERENCE_KINDS``)."""

    def value(self, u: float) -> float | str:
        """The quantity at quantile ``u`` in [0, 1]: the range's own parameter (relative ones stay relative)."""
        u = min(max(float(u), 0.0), 1.0)
        if self.range is None:
            return MIXED_REFERENCE_KINDS[min(int(u * len(MIXED_REFERENCE_KINDS)), len(MIXED_REFERENCE_KINDS) - 1)]
        low, high = self.range.low, self.range.high
        return min(max(low + (high - low) * u, low), high)

    def pinned(self, u: float) -> Range | str:
        value = self.value(u)
        return value if isinstance(value, str) else Range(value, value, self.range.kind)  # type: ignore[union-attr]


IMPACT_RANGES = ("disturbances.impact_x", "disturbances.impact_theta", "disturbances.impact_duration")
"""Drawn per impact: without impacts (``impact_rate`` 0) nothing is drawn from them."""


def uncertainty_set(scenario: Scenario) -> list[Dimension]:
    """Every quantity ``scenario`` draws at random, in field order."""
    dims: list[Dimension] = []
    inert = IMPACT_RANGES if scenario.disturbances.impact_rate == 0.0 else ()

    def walk(obj: Any, prefix: str) -> None:
        for f in dataclasses.fields(obj):
            value = getattr(obj, f.name)
            path = f"{prefix}{f.name}"
            if isinstance(value, Range):
                if value.low < value.high and path not in inert:
                    dims.append(Dimension(path, value))
            elif dataclasses.is_dataclass(value):
                walk(value, f"{path}.")
    walk(scenario, "")
    if scenario.reference.kind == "mixed":
        dims.append(Dimension("reference.kind", None))
    return dims


def pin(scenario: Scenario, dims: list[Dimension], u: Any, name: str | None = None) -> Scenario:
    """``scenario`` with every dimension pinned at its quantile in ``u``."""
    def replace(obj: Any, parts: list[str], value: Any) -> Any:
        if len(parts) == 1:
            return dataclasses.replace(obj, **{parts[0]: value})
        return dataclasses.replace(obj, **{parts[0]: replace(getattr(obj, parts[0]), parts[1:], value)})

    sc = scenario
    for dim, q in zip(dims, u, strict=True):
        sc = replace(sc, dim.path.split("."), dim.pinned(q))
    return sc if name is None else sc.replace(name=name)


def cost(row: dict[str, Any], episode_time: float) -> float:
    """The search's objective: ``nrmse``, plus the lost fraction of the horizon if the episode failed."""
    if row["failed"]:
        return float(row["nrmse"]) + 1.0 - float(row["failure_time"]) / episode_time
    return float(row["nrmse"])


def falsify(controller: str, scenario: Scenario | str, budget: int, out: str | Path, *, seed: int = 0,
            top: int = 5, popsize: int | None = None, gains: GainsLike = None, episode_time: float | None = None,
            overwrite: bool = False, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Search ``scenario``'s uncertainty set for ``controller``'s worst episode in ``budget`` episodes
    (``controller``: a registry name, or a folder holding a weights-only policy, such as a run's)
    (whole generations), beside as many random episodes; write the results under ``out`` and
    return the summary (also in ``out/summary.json``)."""
    check_controllers([controller])
    if gains is not None:  # a bad gains file is refused here, before the folder is written
        if controller not in CLASSICAL:
            raise ValueError(f"--gains applies to the classical controllers ({', '.join(CLASSICAL)}), not to "
                             f"{controller!r}")
        if isinstance(gains, (str, Path)):
            load_gains(gains, default_gains(controller))
    sc = resolve_scenario(scenario)
    if episode_time is not None:
        sc = sc.replace(episode_time=float(episode_time))
    dims = uncertainty_set(sc)
    if not dims:
        raise ValueError(f"scenario {sc.name!r} draws nothing at random: there is no uncertainty set to search")
    pop = popsize if popsize is not None else 4 + int(3 * math.log(len(dims)))
    if not isinstance(pop, int) or pop < 2:
        raise ValueError(f"popsize must be an integer >= 2, got {pop!r}")
    if not isinstance(budget, int) or budget < MIN_GENERATIONS * pop:
        raise ValueError(f"budget must be an integer >= {MIN_GENERATIONS * pop} episodes ({MIN_GENERATIONS} "
                         f"generations of {pop}), got {budget!r}")
    if not isinstance(top, int) or top < 1:
        raise ValueError(f"top must be an integer >= 1, got {top!r}")
    generations = budget // pop
    out = Path(out)
    settings = {"controller": controller, "scenario": sc.to_dict(), "budget": budget, "seed": seed,
                "popsize": pop, "gains": _describe(gains), "dimensions": [d.path for d in dims]}
    _claim(out, settings, overwrite)
    T = sc.episode_time

    def evaluate(seeds: list[int], scenarios: list[Scenario] | None) -> list[dict[str, Any]]:
        rows = episode_rows(controller, sc, seeds, gains=gains, episode_scenarios=scenarios)[0]
        return [{k: r[k] for k in KEPT_FIELDS} | {"cost": cost(r, T)} for r in rows]

    es = _strategy(len(dims), pop, seed)
    search = _Record(out / "search.jsonl", "u")
    if search.lines:  # a changed controller (new weights, gains) or plant would resume another search
        first = search.lines[0]
        again = evaluate([seed] * pop, [pin(sc, dims, u) for u in first["u"]])
        if [r["cost"] for r in again] != [r["cost"] for r in first["rows"]]:
            raise ValueError(f"{search.path}: its first generation no longer gives the recorded costs (the "
                             "controller or the code changed since); start again with --overwrite")
    for g, done in enumerate(search.lines):
        asked = np.array(es.ask())
        if not np.array_equal(asked, np.array(done["u"])):
            raise ValueError(f"{search.path}: generation {g} is not what this search asks; the record comes from "
                             "another version of the search (start again with --overwrite)")
        es.tell(list(asked), [-r["cost"] for r in done["rows"]])
    if search.lines:
        log(f"{controller}: resuming the search after generation {len(search.lines)} of {generations}")
    # each line's seconds: the search's wall time so far, this run's added to the runs' before it
    tic, before = time.perf_counter(), search.seconds
    for g in range(len(search.lines), generations):
        asked = np.array(es.ask())
        rows = evaluate([seed] * pop, [pin(sc, dims, u) for u in asked])
        es.tell(list(asked), [-r["cost"] for r in rows])
        search.append({"generation": g, "u": asked.tolist(), "rows": rows,
                       "seconds": before + time.perf_counter() - tic})
        log(f"{controller}: generation {g + 1}/{generations}, worst cost so far {search.worst_cost:.4g}")
    random = _Record(out / "random.jsonl", "seeds")
    tic, before = time.perf_counter(), random.seconds
    for g in range(len(random.lines), generations):
        seeds = list(range(seed + 1 + g * pop, seed + 1 + (g + 1) * pop))
        random.append({"generation": g, "seeds": seeds, "rows": evaluate(seeds, None),
                       "seconds": before + time.perf_counter() - tic})
    log(f"{controller}: {generations * pop} random episodes, worst cost {random.worst_cost:.4g}")
    return _finish(controller, sc, dims, seed, top, gains, out, settings, search, random)


@dataclass(frozen=True)
class Search:
    """One search of ``falsify_all``: a controller and where it writes."""

    controller: str
    scenario: Any
    budget: int
    out: str
    seed: int = 0
    top: int = 5
    popsize: int | None = None
    gains: str | None = None
    episode_time: float | None = None
    overwrite: bool = False


def run_search(search: Search) -> dict[str, Any]:
    return falsify(search.controller, search.scenario, search.budget, search.out, seed=search.seed, top=search.top,
                   popsize=search.popsize, gains=search.gains, episode_time=search.episode_time,
                   overwrite=search.overwrite, log=lambda _: None)


def falsify_all(searches: list[Search], backend: str = "local", workers: int | None = None,
                address: str | None = None) -> list[dict[str, Any]]:
    """Several searches (controllers, scenarios), in worker processes or as Ray tasks, as ``evaluate`` runs."""
    from evaluation.runner import parallel_map

    order = {s.out: k for k, s in enumerate(searches)}
    done = list(parallel_map(run_search, searches, backend, workers, address))
    return sorted(done, key=lambda summary: order[summary["out"]])


def _strategy(dim: int, pop: int, seed: int) -> Any:
    """A CMA-ES on the unit cube whose samples come from its own Generator (``cma`` would use
    NumPy's global one), so a replayed record reproduces it exactly."""
    import cma

    gen = np.random.default_rng(seed)
    options = {"seed": np.nan, "randn": lambda lam, n: gen.standard_normal((lam, n)), "bounds": [0.0, 1.0],
               "popsize": pop, "verbose": -9}
    return cma.CMAEvolutionStrategy(np.full(dim, 0.5), SIGMA0, options)


def _describe(gains: GainsLike) -> Any:
    if gains is None or isinstance(gains, (str, Path)):
        return None if gains is None else str(gains)
    return gains if isinstance(gains, dict) else dataclasses.asdict(gains)


def _claim(out: Path, settings: dict[str, Any], overwrite: bool) -> None:
    """Start ``out``, or check that its record is this search's (then it resumes)."""
    path = out / "falsify.json"
    if path.is_file() and not overwrite:
        try:
            before = json.loads(path.read_text())
        except (ValueError, RecursionError):
            before = None
        if not isinstance(before, dict):
            raise ValueError(f"{path}: not a search's settings (damaged); give another --out, or --overwrite to "
                             "start again")
        for key, value in settings.items():
            if json.loads(json.dumps(value)) != before.get(key):
                raise ValueError(f"{out} holds a search with another {key}; give another --out, or --overwrite "
                                 "to start again")
        return
    out.mkdir(parents=True, exist_ok=True)
    for name in ("search.jsonl", "random.jsonl", "summary.json", "worst.yaml", "progress.png"):
        (out / name).unlink(missing_ok=True)
    shutil.rmtree(out / "top", ignore_errors=True)
    _write_atomic(path, json.dumps(settings, indent=1))


ROW_FIELDS = {"cost": NUMBER, "nrmse": NUMBER, "chattering": NUMBER, "failed": (bool,)}
"""The fields of a recorded episode that the search reads back."""


def _check_generation(line: Any, where: str, kind: str) -> None:
    """Refuse a record's line that is not one whole generation: its number, ``kind`` (``u``, the
    points asked, or ``seeds``) and one row per episode."""
    check_fields(line, where, {"generation": (int,), kind: (list,), "rows": (list,), "seconds": NUMBER},
                 "a generation of the search")
    if len(line[kind]) != len(line["rows"]) or not line["rows"]:
        raise ValueError(f"{where}: {len(line[kind])} {kind} for {len(line['rows'])} rows; the record is damaged")
    for k, row in enumerate(line["rows"]):
        check_fields(row, f"{where}: rows[{k}]", ROW_FIELDS, "an episode of the search")
    if kind == "u" and not all(isinstance(u, list) and all(isinstance(v, NUMBER) for v in u) for u in line["u"]):
        raise ValueError(f"{where}: u must be lists of numbers (the quantiles asked)")


class _Record:
    """One JSON line per finished generation. A line cut short by a stop is dropped on reading."""

    def __init__(self, path: Path, kind: str):
        self.path = path
        self.lines: list[dict[str, Any]] = []
        if path.is_file():
            self.lines = read_jsonl(path, lambda line, where: _check_generation(line, where, kind), cut_tail=True)
        # a cut line is dropped from the file when the next generation is appended (not before:
        # a search refused after reading its records leaves them as they were)
        self._whole = not path.is_file() or path.read_text().endswith("\n") or not path.stat().st_size

    def append(self, line: dict[str, Any]) -> None:
        if not self._whole:
            write_text_atomic(self.path, "".join(json.dumps(x) + "\n" for x in self.lines))
            self._whole = True
        with self.path.open("a") as f:
            f.write(json.dumps(line) + "\n")
        self.lines.append(line)

    @property
    def seconds(self) -> float:
        return float(self.lines[-1]["seconds"]) if self.lines else 0.0

    @property
    def costs(self) -> list[float]:
        return [r["cost"] for line in self.lines for r in line["rows"]]

    @property
    def worst_cost(self) -> float:
        return max(self.costs)


def _finish(controller: str, sc: Scenario, dims: list[Dimension], seed: int, top: int, gains: GainsLike,
            out: Path, settings: dict[str, Any], search: _Record, random: _Record) -> dict[str, Any]:
    """Write the top cases (``worst.yaml`` is the first), replay the worst as ``evaluate`` does, plot."""
    cases = [(r, u) for line in search.lines for r, u in zip(line["rows"], line["u"], strict=True)]
    ranked = sorted(cases, key=lambda c: -c[0]["cost"])[:top]
    (out / "top").mkdir(exist_ok=True)
    title = f"worst case of {controller} on {sc.name}"
    for k, (_, u) in enumerate(ranked, 1):
        case = pin(sc, dims, u, name=f"{sc.name}-worst-{k}")
        case = case.replace(description=f"{title}: rank {k} (episode seed {seed})")
        _write_atomic(out / "top" / f"{k}.yaml", yaml.safe_dump(case.to_dict(), sort_keys=False))
    worst_row, worst_u = ranked[0]
    worst = out / "worst.yaml"
    _write_atomic(worst, (out / "top" / "1.yaml").read_text())
    replayed = episode_rows(controller, load_scenario(worst), [seed], gains=gains)[0][0]
    replay_cost = cost(replayed, sc.episode_time)
    random_cases = [(r, s) for line in random.lines for r, s in zip(line["rows"], line["seeds"], strict=True)]
    random_row, random_seed = max(random_cases, key=lambda c: c[0]["cost"])
    gains_flag = f" --gains {controller}={gains}" if isinstance(gains, (str, Path)) else ""
    summary = {
        "controller": controller, "scenario": sc.name, "out": str(out), "episodes": len(cases),
        "popsize": settings["popsize"], "generations": len(search.lines), "seed": seed, "dimensions": len(dims),
        "search": {"cost": worst_row["cost"], **{k: worst_row[k] for k in KEPT_FIELDS},
                   "parameters": {d.path: d.value(q) for d, q in zip(dims, worst_u, strict=True)},
                   "seconds": search.seconds},
        "random": {"cost": random_row["cost"], **{k: random_row[k] for k in KEPT_FIELDS}, "episode_seed": random_seed,
                   "seconds": random.seconds},
        "replay": {"command": _replay_command(controller, worst, seed, gains_flag, out),
                   "cost": replay_cost, "reproduced": replay_cost == worst_row["cost"]},
    }
    _write_atomic(out / "summary.json", json.dumps(summary, indent=1))
    _plot_progress(out / "progress.png", title, search, random, settings["popsize"])
    return summary


def _replay_command(controller: str, worst: Path, seed: int, gains_flag: str, out: Path) -> str:
    if not (Path(controller) / "policy.yaml").is_file():
        return (f"pipe-robot evaluate --scenario {worst} --controllers {controller} --seeds {seed}-{seed}{gains_flag} "
                f"--out {out / 'replay'}")
    return (f"python -c \"from agents.policies import LearnedController; from evaluation.episodes import episode_rows; "
            f"print(episode_rows(LearnedController('{Path(controller).name}', '{controller}', '{worst}'), '{worst}', "
            f"[{seed}])[0][0]['nrmse'])\"")


def _plot_progress(path: Path, title: str, search: _Record, random: _Record, pop: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for record, label, color in ((search, "CMA-ES search", "C3"), (random, "random episodes", "C0")):
        costs = np.array(record.costs)
        n = np.arange(1, len(costs) + 1)
        ax.scatter(n, costs, s=6, color=color, alpha=0.35)
        ax.step(n, np.maximum.accumulate(costs), where="post", color=color, label=f"{label}: worst so far")
    failed = min((r["nrmse"] for rec in (search, random) for line in rec.lines for r in line["rows"] if r["failed"]),
                 default=None)
    if failed is not None:
        ax.axhline(failed, color="k", ls=":", lw=1, label="failure (error at the envelope)")
    ax.set_yscale("log")
    ax.set_xlabel(f"episodes (generations of {pop})")
    ax.set_ylabel("cost: nRMSE (failure: at the envelope)")
    ax.set_title(title)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
