"""``pipe-robot``: the project's command line. ``pipe-robot COMMAND --help`` shows examples."""

from __future__ import annotations

import argparse
import importlib.util
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from agents.signals import sigterm_interrupts
from pipe_robot_env.protocol import TUNING_HOLDOUT_SEEDS, TUNING_SEEDS, TUNING_TRIALS

EXAMPLES = {
    "benchmark": "examples:\n  pipe-robot benchmark                 # the standard suite, every controller, 20 seeds\n"
                 "  pipe-robot benchmark --quick --out results/smoke",
    "evaluate": "examples:\n"
                "  pipe-robot evaluate --suite standard --controllers pid,antsmc_ndo --seeds 20 --out results/a\n"
                "  pipe-robot evaluate --suite stress --seeds 10 --out results/stress --backend ray\n"
                "  pipe-robot evaluate --scenario my.yaml --controllers antsmc_ndo,residual_sac --seeds 9000-9049 "
                "--out results/b\n"
                "  pipe-robot evaluate --scenario randomized --controllers antsmc_ndo,runs/mine/seed_0 --out results/c",
    "plot": "example:\n  pipe-robot plot results/benchmark",
    "render": "examples:\n  pipe-robot render --controller antsmc_ndo --scenario paper --out rollout.gif\n"
              "  pipe-robot render --controller residual_sac --scenario randomized --seed 3 --seconds 5",
    "train": "examples:\n  pipe-robot train --algo sac --env residual --out runs/residual_sac --seed 0\n"
             "  pipe-robot train --algo ppo --env pure --timesteps 200000 --out runs/ppo\n"
             "  pipe-robot train --out runs/residual_sac --resume\n"
             "  pipe-robot train --out runs/residual_sac_seeds --seeds 0-4  # OUT/seed_0 ... OUT/seed_4, resumable",
    "tune": "examples:\n"
            "  pipe-robot tune pid --scenario randomized --seeds 30000-30019 --trials 300 --out results/tune/pid\n"
            "  pipe-robot tune pid --method cma --seeds 32000-32019 --holdout-seeds 33000-33199 --out results/check/pid"
            "  # the second search\n"
            "  pipe-robot tune antsmc_ndo --pareto --out results/tune/antsmc_ndo-pareto\n"
            "  pipe-robot tune smc --out results/tune/smc --storage postgresql://user@host/db  # workers share it\n"
            "  pipe-robot evaluate --suite standard --controllers pid --gains pid=results/tune/pid/gains.yaml "
            "--out results/pid",
    "falsify": "examples:\n"
               "  pipe-robot falsify antsmc_ndo --scenario randomized --budget 300 --out results/falsify/antsmc_ndo\n"
               "  pipe-robot evaluate --scenario results/falsify/antsmc_ndo/worst.yaml --controllers antsmc_ndo "
               "--seeds 0-0 --out results/replay  # the worst case again\n"
               "  pipe-robot falsify pid,antsmc_ndo,residual_sac --budget 300 --out results/falsify  # OUT/NAME each",
    "ensemble": "examples:\n  pipe-robot ensemble runs/residual_ppo/seed_0 runs/residual_ppo/seed_1 "
                "runs/residual_ppo/seed_2 --out runs/residual_ppo/ensemble\n"
                "  pipe-robot evaluate --scenario randomized --controllers antsmc_ndo,runs/residual_ppo/ensemble "
                "--out results/ensemble",
    "record": "examples:\n"
              "  pipe-robot record antsmc_ndo --scenario nominal --seeds 0-5 --out logs/robot --reference excitation\n"
              "  pipe-robot identify logs/robot --out results/robot_plant.yaml --arm-mass 2.5  # that robot's scenario",
    "identify": "examples:\n"
                "  pipe-robot identify logs/robot --out results/robot_plant.yaml --arm-mass 2.5\n"
                "  pipe-robot identify my_robot/*.npz --out my_robot.yaml --friction coulomb_viscous "
                "--base randomized\n"
                "  pipe-robot evaluate --scenario my_robot.yaml --controllers pid,antsmc_ndo --out results/mine\n"
                "  pipe-robot tune antsmc_ndo --scenario my_robot.yaml --trials 50 --out results/tune/mine",
    "scenarios": "example:\n  pipe-robot scenarios",
    "controllers": "example:\n  pipe-robot controllers",
}


# the optional dependencies (pyproject.toml's extras) each command needs, checked before it runs
Extra = tuple[str, tuple[str, ...]]
"""(extra's name, the modules it brings)."""
_EVAL: Extra = ("eval", ("matplotlib", "tqdm"))
EXTRAS: dict[str, list[Extra]] = {
    "train": [("rl", ("stable_baselines3", "torch", "tensorboard", "matplotlib", "tqdm", "rich"))],
    "render": [("eval", ("matplotlib",))], "plot": [_EVAL], "evaluate": [_EVAL], "benchmark": [_EVAL],
    "tune": [("eval", ("optuna", "matplotlib"))], "falsify": [("eval", ("cma", "matplotlib"))],
    "identify": [("sysid", ("scipy", "matplotlib"))]}


def _installed(module: str) -> bool:
    if module in sys.modules:
        return sys.modules[module] is not None
    return importlib.util.find_spec(module) is not None


def _named_controllers(args: argparse.Namespace) -> list[str]:
    """The registry names a command will build (every classical rung for benchmark, or an
    evaluate without --controllers)."""
    from baselines import CONTROLLERS

    if args.command == "benchmark" or (args.command == "evaluate" and args.controllers is None):
        return list(CONTROLLERS)
    named = getattr(args, "controllers", None) or getattr(args, "controller", None) or getattr(args, "name", None)
    return [c.strip() for c in named.split(",")] if isinstance(named, str) else []


def missing_extra(args: argparse.Namespace) -> str | None:
    """A one-line message naming the extra to install, if the command needs one that is missing."""
    from baselines import CONTROLLERS

    needs = list(EXTRAS.get(args.command, []))
    if getattr(args, "backend", None) == "ray":
        needs.append(("ray", ("ray",)))
    if any(name in CONTROLLERS and not CONTROLLERS[name].kernel for name in _named_controllers(args)):
        needs.append(("control", ("daqp",)))  # the mpc rungs' QP solver
    for extra, modules in needs:
        missing = [m for m in modules if not _installed(m)]
        if missing:
            return (f"this command needs the [{extra}] extra ({', '.join(missing)} not installed): "
                    f'pip install "pipe-robot-gym[{extra}]" (or -e ".[{extra}]" in a checkout)')
    return None


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one clear line, no usage dump
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _evaluation_options(p: argparse.ArgumentParser, out_default: str | None) -> None:
    p.add_argument("--out", default=out_default, required=out_default is None, help="results folder")
    p.add_argument("--seeds", default="20", help="a count (20), a range (9000-9049) or a list (1,5,9); default 20")
    p.add_argument("--backend", choices=("local", "ray"), default="local", help="local processes (default) or ray")
    p.add_argument("--address", default=None, help="ray cluster address (default: start a local one)")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: the cores)")
    p.add_argument("--reference", default="antsmc_ndo", help="controller the others are compared with")
    p.add_argument("--overwrite", action="store_true", help="replace results of other arguments in --out")
    p.add_argument("--episode-time", type=float, default=None, help="override every scenario's episode length [s]")
    p.add_argument("--gains", action="append", default=[], metavar="NAME=FILE",
                   help="evaluate classical rung NAME with the gains in FILE (repeatable)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _parser() -> argparse.ArgumentParser:
    from agents.flags import add_flags
    from agents.train_config import TrainConfig

    parser = _Parser(prog="pipe-robot", description="pipe-robot-gym: environments, controllers, training and "
                     "robustness evaluation of a 2-DOF in-pipe robot.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)
    fmt = argparse.RawDescriptionHelpFormatter

    def add(name: str, help_text: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help_text, epilog=EXAMPLES[name], formatter_class=fmt, description=help_text)

    bench = add("benchmark", "the main job: the standard suite on every classical controller and shipped agent")
    _evaluation_options(bench, "results/benchmark")
    bench.add_argument("--quick", action="store_true", help="a smoke run: 2 seeds, 2 s episodes")
    ev = add("evaluate", "evaluate controllers on a suite or a scenario")
    ev.add_argument("--suite", default=None, help="standard or stress (or give --scenario)")
    ev.add_argument("--scenario", default=None, help="a preset name or a scenario YAML file")
    ev.add_argument("--controllers", default=None,
                    help="comma-separated registry names or run folders (their policy.yaml; default: the registry)")
    _evaluation_options(ev, None)
    plot = add("plot", "figures and report from a results folder")
    plot.add_argument("folder")
    plot.add_argument("--reference", default="antsmc_ndo")
    render = add("render", "a short rollout of a controller as an animated GIF or MP4")
    render.add_argument("--controller", default="antsmc_ndo")
    render.add_argument("--scenario", default="paper")
    render.add_argument("--seed", type=int, default=0)
    render.add_argument("--seconds", type=float, default=3.0)
    render.add_argument("--fps", type=int, default=20)
    render.add_argument("--out", default="rollout.gif")
    tune = add("tune", "tune a classical rung's gains on validation seeds (Optuna; the same budget for every rung)")
    tune.add_argument("name", help="the rung (pipe-robot controllers lists the classical ones)")
    tune.add_argument("--scenario", default="randomized", help="preset name or YAML file (default: randomized)")
    seeds, holdout = (f"{block[0]}-{block[-1]}" for block in (TUNING_SEEDS, TUNING_HOLDOUT_SEEDS))
    tune.add_argument("--seeds", default=seeds, help=f"validation seeds (default {seeds})")
    tune.add_argument("--holdout-seeds", default=holdout,
                      help=f"seeds the result is checked on afterwards (default {holdout})")
    tune.add_argument("--trials", type=int, default=TUNING_TRIALS,
                      help=f"the budget: trials, each one batch of the seeds (default {TUNING_TRIALS})")
    tune.add_argument("--method", choices=("tpe", "cma"), default="tpe",
                      help="tpe (the tuning, default) or cma: CMA-ES in the same ranges, the second search that checks "
                           "the first converged (compare it with the shipped gains: summary.json's vs_shipped)")
    tune.add_argument("--pareto", action="store_true", help="two objectives (RMSE, chattering), multi-objective TPE")
    tune.add_argument("--start-from", default=None, metavar="STUDY",
                      help="a finished study's folder: its best trial is tried second, after the design start "
                           "(a front started from the single-objective optimum)")
    tune.add_argument("--sampler-seed", type=int, default=0, help="seed of the sampler (default 0)")
    tune.add_argument("--storage", default=None, help="Optuna storage URL (default: SQLite in --out)")
    tune.add_argument("--out", required=True, help="study folder: gains.yaml, trials.csv, progress.png, summary.json")
    tune.add_argument("--no-progress", action="store_true", help="no progress bar")
    fal = add("falsify", "search a scenario's uncertainty set for a controller's worst episode (CMA-ES), "
              "beside as many random episodes")
    fal.add_argument("controllers", help="a registry name or a run folder (its policy.yaml), or several "
                     "comma-separated (then OUT/NAME each)")
    fal.add_argument("--scenario", default="randomized", help="preset name or YAML file (default: randomized)")
    fal.add_argument("--budget", type=int, default=300,
                     help="episodes of the search, in whole generations; as many random ones (default 300)")
    fal.add_argument("--seed", type=int, default=0, help="the search's seed and its episode seed (default 0)")
    fal.add_argument("--top", type=int, default=5, help="worst cases written to OUT/top/K.yaml (default 5)")
    fal.add_argument("--popsize", type=int, default=None, help="CMA-ES population (default 4 + 3 ln(dimensions))")
    fal.add_argument("--episode-time", type=float, default=None, help="override the scenario's episode length [s]")
    fal.add_argument("--gains", action="append", default=[], metavar="NAME=FILE",
                     help="search classical rung NAME with the gains in FILE (repeatable)")
    fal.add_argument("--out", required=True, help="folder: worst.yaml, top/, summary.json, progress.png, records")
    fal.add_argument("--overwrite", action="store_true", help="start again in an --out holding another search")
    fal.add_argument("--backend", choices=("local", "ray"), default="local", help="local processes (default) or ray")
    fal.add_argument("--address", default=None, help="ray cluster address (default: start a local one)")
    fal.add_argument("--workers", type=int, default=None, help="local worker processes (default: the cores)")
    ens = add("ensemble", "average trained policies of one recipe into one agent (weights only): its action is the "
              "mean of theirs")
    ens.add_argument("runs", nargs="+", help="run or agent folders holding a policy.yaml, 2 or more, trained alike")
    ens.add_argument("--out", required=True, help="folder for the ensemble's policy.yaml and policy.safetensors")
    ens.add_argument("--overwrite", action="store_true", help="replace an ensemble already in --out")
    rec = add("record", "run a controller's episodes and write each as a robot log (what a real robot records: "
              "measured positions, applied torques, told inclination; docs/identify.md)")
    rec.add_argument("controller", help="a registry name or a run folder (its policy.yaml)")
    rec.add_argument("--scenario", default="nominal", help="preset name or YAML file (default: nominal)")
    rec.add_argument("--seeds", default="0-5", help="episode seeds: a range (0-5), a list or a count (default 0-5)")
    rec.add_argument("--reference", default=None,
                     help="replace the scenario's reference kind, e.g. excitation (informative for identify)")
    rec.add_argument("--episode-time", type=float, default=None, help="override the scenario's episode length [s]")
    rec.add_argument("--gains", default=None, metavar="FILE", help="the classical rung's gains (a YAML file)")
    rec.add_argument("--out", required=True, help="folder for the logs, OUT/seed_SEED.npz")
    ide = add("identify", "fit a robot's logs (rigid body by least squares, friction by SciPy) and write a scenario "
              "of that robot: nominal the identified values, plant and friction ranges from a bootstrap")
    ide.add_argument("logs", nargs="+", help="robot logs (.npz, docs/identify.md), or folders of them")
    ide.add_argument("--out", required=True, help="the scenario YAML; its fit report (.md) and figure (.png) beside it")
    ide.add_argument("--friction", default=None, choices=("coulomb_viscous", "stribeck", "lugre"),
                     help="the friction law (default: chosen by the held-out torque error)")
    ide.add_argument("--arm-mass", type=float, default=None,
                     help="the arm's weighed mass [kg]: the logs cannot separate it from l_com and the inertia "
                     "(default: a point-mass arm, the same dynamics)")
    ide.add_argument("--base", default="nominal",
                     help="preset or YAML giving the other sections: reference, disturbances, actuators "
                     "(default nominal)")
    ide.add_argument("--cutoff", type=float, default=40.0, help="derivative filter's cutoff [Hz] (default 40)")
    ide.add_argument("--bootstrap", type=int, default=100, help="bootstrap resamples over logs (default 100)")
    add("scenarios", "list the scenario presets")
    add("controllers", "list the controller registry")
    train = add("train", "train an RL agent (stable-baselines3)")
    add_flags(train, TrainConfig)  # one flag per TrainConfig field, help from its docstring
    sweep = train.add_argument_group("seed sweep (one run folder per seed, OUT/seed_K, each resuming on its own)")
    sweep.add_argument("--seeds", default=None, help="train every seed of 0-4, 0,3,7 or a count (5: 0-4) "
                       "instead of --seed")
    sweep.add_argument("--backend", choices=("local", "ray"), default="local",
                       help="local processes (default) or ray, for --seeds")
    sweep.add_argument("--address", default=None, help="ray cluster address (default: start a local one)")
    sweep.add_argument("--workers", type=int, default=None,
                       help="local worker processes for --seeds (default: the cores)")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command. Bad input of any kind (an argument, a file, an output path) ends in one
    line naming it and exit status 2; Ctrl-C or SIGTERM in exit status 130 with the finished work
    kept (see docs/reliability.md)."""
    args = _parser().parse_args(argv)
    missing = missing_extra(args)
    if missing is None and getattr(args, "workers", None) is not None and args.workers < 1:
        missing = f"--workers must be >= 1, got {args.workers}"
    if missing is not None:
        print(f"pipe-robot {args.command}: error: {missing}", file=sys.stderr)
        return 2
    try:
        with sigterm_interrupts():
            return COMMANDS[args.command](args)
    except ValueError as err:
        print(f"pipe-robot {args.command}: error: {_one_line(str(err))}", file=sys.stderr)
        return 2
    except OSError as err:  # a file that cannot be read or written: its name and the reason
        where = f"{err.filename}: " if err.filename else ""
        print(f"pipe-robot {args.command}: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as err:  # a message (training's) says what was kept and how to go on
        kept = "; finished work is kept: run the same command again to resume" if args.command in RESUMABLE else ""
        print(f"pipe-robot {args.command}: interrupted{f'; {err}' if str(err) else kept}", file=sys.stderr)
        return 130


def _one_line(message: str) -> str:
    return " ".join(message.split())


def _gains_option(items: list[str]) -> dict[str, str]:
    gains = {}
    for item in items:
        name, sep, path = item.partition("=")
        if not sep or not name or not path:
            raise ValueError(f"--gains must be NAME=FILE, got {item!r}")
        if name in gains:
            raise ValueError(f"--gains names {name} twice")
        gains[name.strip()] = path.strip()
    return gains


def _run_suite(args: argparse.Namespace, entries: list, controllers: list[str], label: str, title: str) -> int:
    from evaluation.report import write_outputs
    from evaluation.runner import evaluate
    from evaluation.suites import parse_seeds

    seeds = parse_seeds(args.seeds)
    out = Path(args.out)
    evaluate(entries, controllers, seeds, out, label=label, backend=args.backend, workers=args.workers,
             address=args.address, overwrite=args.overwrite, progress=not args.no_progress,
             episode_time=args.episode_time, gains=_gains_option(args.gains))
    report = write_outputs(out, args.reference, title)
    print(f"wrote {out / 'results.jsonl'}, {out / 'summary.csv'}, {report} and {out / 'figures'}/")
    return 0


def _benchmark(args: argparse.Namespace) -> int:
    from agents.registry import all_controllers
    from evaluation.suites import suite_scenarios

    if args.quick:
        args.seeds, args.episode_time = "2", args.episode_time or 2.0
    return _run_suite(args, suite_scenarios("standard"), list(all_controllers()), "benchmark",
                      "Benchmark: the standard suite")


def _evaluate(args: argparse.Namespace) -> int:
    from agents.registry import all_controllers
    from evaluation.suites import suite_scenarios

    if (args.suite is None) == (args.scenario is None):
        raise ValueError("give exactly one of --suite (standard, stress) and --scenario")
    entries = suite_scenarios(args.suite, args.scenario)
    registry = all_controllers()
    controllers = list(registry) if args.controllers is None else [c.strip() for c in args.controllers.split(",")]
    label = args.suite or f"scenario {args.scenario}"
    return _run_suite(args, entries, controllers, label, f"Evaluation: {label}")


def _plot(args: argparse.Namespace) -> int:
    from evaluation.report import write_outputs

    report = write_outputs(Path(args.folder), args.reference, f"Evaluation: {args.folder}")
    print(f"wrote {report} and {Path(args.folder) / 'figures'}/")
    return 0


def _render(args: argparse.Namespace) -> int:
    from evaluation.render import render_rollout

    path = render_rollout(args.controller, args.scenario, args.seed, args.seconds, args.fps, Path(args.out))
    print(f"wrote {path}")
    return 0


def _tune(args: argparse.Namespace) -> int:
    from evaluation.suites import parse_seeds
    from evaluation.tuning import study_best, tune

    seeds, holdout = tuple(parse_seeds(args.seeds)), tuple(parse_seeds(args.holdout_seeds, "--holdout-seeds"))
    start_from = None if args.start_from is None else study_best(Path(args.start_from))
    summary = tune(args.name, args.scenario, Path(args.out), trials=args.trials, seeds=seeds, holdout=holdout,
                   pareto=args.pareto, sampler_seed=args.sampler_seed, storage=args.storage,
                   progress=not args.no_progress, method=args.method, start_from=start_from)
    val, held, shipped = summary["validation"], summary["holdout"], summary["shipped_holdout"]
    print(f"{args.name}: best of {summary['trials']} trials: objective {val['objective']:.4g} on the validation "
          f"seeds, {held['objective']:.4g} on the held-out seeds (the shipped gains: {shipped['objective']:.4g}, "
          f"{100 * summary['vs_shipped']:+.1f}%); the last third of the trials improved the best by "
          f"{100 * summary['last_third_improvement']:.2g}%; wrote {Path(args.out) / 'gains.yaml'}")
    return 0


def _falsify(args: argparse.Namespace) -> int:
    from evaluation.episodes import check_controllers
    from evaluation.falsify import Search, falsify, falsify_all

    names = [c.strip() for c in args.controllers.split(",")]
    check_controllers(names)
    gains = _gains_option(args.gains)
    for name in gains:
        if name not in names:
            raise ValueError(f"--gains names {name}, which is not searched")
    options = {"seed": args.seed, "top": args.top, "popsize": args.popsize, "episode_time": args.episode_time,
               "overwrite": args.overwrite}
    if len(names) == 1:
        summaries = [falsify(names[0], args.scenario, args.budget, args.out, gains=gains.get(names[0]), **options)]
    else:
        searches = [Search(name, args.scenario, args.budget, str(Path(args.out) / Path(name).name),
                           gains=gains.get(name),
                           **options) for name in names]
        summaries = falsify_all(searches, args.backend, args.workers, args.address)
    for s in summaries:
        search, random = s["search"], s["random"]
        print(f"{s['controller']}: worst of {s['episodes']} searched episodes: cost {search['cost']:.4g}"
              f"{' (failed)' if search['failed'] else ''}; of {s['episodes']} random ones: {random['cost']:.4g}"
              f"{' (failed)' if random['failed'] else ''}; wrote {Path(s['out']) / 'worst.yaml'}"
              f"{'' if s['replay']['reproduced'] else ' (its replay gave ' + format(s['replay']['cost'], '.4g') + ')'}")
    return 0


def _record(args: argparse.Namespace) -> int:
    from evaluation.episodes import check_controllers
    from evaluation.record import record
    from evaluation.suites import parse_seeds

    check_controllers([args.controller])
    written = record(args.controller, args.scenario, parse_seeds(args.seeds), args.out, reference=args.reference,
                     episode_time=args.episode_time, gains=args.gains)
    failed = [w for w in written if w["failed"]]
    print(f"wrote {len(written)} logs to {args.out}/ ({sum(w['samples'] for w in written)} samples)"
          + (f"; {len(failed)} episodes failed early ({', '.join(sorted({w['reason'] for w in failed}))}), their "
             f"logs stop there" if failed else ""))
    return 0


def _identify(args: argparse.Namespace) -> int:
    from evaluation.identify import identify

    result = identify(args.logs, args.out, args.friction, arm_mass=args.arm_mass, base=args.base, cutoff=args.cutoff,
                      bootstrap=args.bootstrap)
    v = result["values"]
    print(f"{result['model']} friction; m_body {v['m_body']:.4g} kg, m_arm {v['m_arm']:.4g} kg, inertia_arm "
          f"{v['inertia_arm']:.4g} kg m^2, l_com {v['l_com']:.4g} m, inclination {v['inclination']:.4g} rad, Coulomb "
          f"({v['coulomb[0]']:.4g} N, {v['coulomb[1]']:.4g} N m); wrote {result['scenario']} and {result['report']}")
    return 0


def _scenarios(args: argparse.Namespace) -> int:
    from pipe_robot_env import PRESETS

    width = max(map(len, PRESETS))
    for name, scenario in PRESETS.items():
        print(f"{name:<{width}}  {scenario.description}")
    return 0


def _controllers(args: argparse.Namespace) -> int:
    from agents.registry import all_controllers

    registry = all_controllers()
    width = max(map(len, registry))
    family = max(len(spec.family) for spec in registry.values())
    for name, spec in registry.items():
        print(f"{name:<{width}}  {spec.family:<{family}}  {spec.description}")
    return 0


def _train(args: argparse.Namespace) -> int:
    from agents.flags import config_from_args
    from agents.train import TrainConfig, train

    config = config_from_args(TrainConfig, args)
    if args.seeds is not None:
        from evaluation.suites import parse_seeds
        from evaluation.sweep import run_sweep

        folders = run_sweep(config, parse_seeds(args.seeds), backend=args.backend, workers=args.workers,
                            address=args.address)
        print(f"saved {len(folders)} runs under {config.out}")
        return 0
    path = train(config)
    print(f"saved {path}")
    return 0


def _ensemble(args: argparse.Namespace) -> int:
    from agents.weights import combine_policies

    path = combine_policies(args.runs, args.out, overwrite=args.overwrite)
    print(f"saved {path}: the mean of {len(args.runs)} policies")
    return 0


COMMANDS = {"benchmark": _benchmark, "evaluate": _evaluate, "tune": _tune, "falsify": _falsify, "plot": _plot,
            "render": _render, "scenarios": _scenarios, "controllers": _controllers, "train": _train,
            "ensemble": _ensemble, "record": _record,
            "identify": _identify}
RESUMABLE = ("benchmark", "evaluate", "tune", "train", "falsify")

if __name__ == "__main__":
    sys.exit(main())
