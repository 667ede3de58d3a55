"""``pipe-robot``: the project's command line.

    pipe-robot scenarios                      list the scenario presets
    pipe-robot controllers                    list the controller registry
    pipe-robot train --algo sac --env residual --out runs/residual_sac
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

EXAMPLES = {
    "train": "examples:\n  pipe-robot train --algo sac --env residual --out runs/residual_sac --seed 0\n"
             "  pipe-robot train --algo ppo --env pure --timesteps 200000 --out runs/ppo\n"
             "  pipe-robot train --out runs/residual_sac --resume",
    "scenarios": "example:\n  pipe-robot scenarios",
    "controllers": "example:\n  pipe-robot controllers",
}


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="pipe-robot", description="pipe-robot-gym: environments, controllers, "
                                     "training and robustness evaluation of a 2-DOF in-pipe robot.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    fmt = argparse.RawDescriptionHelpFormatter
    sub.add_parser("scenarios", help="list the scenario presets", epilog=EXAMPLES["scenarios"], formatter_class=fmt)
    sub.add_parser("controllers", help="list the controller registry", epilog=EXAMPLES["controllers"],
                   formatter_class=fmt)
    train = sub.add_parser("train", help="train an RL agent (stable-baselines3)", epilog=EXAMPLES["train"],
                           formatter_class=fmt)
    train.add_argument("--algo", choices=("sac", "td3", "ppo"), default="sac")
    train.add_argument("--env", choices=("residual", "pure"), default="residual",
                       help="residual: on top of antsmc_ndo; pure: from scratch (default: residual)")
    train.add_argument("--scenario", default="randomized", help="preset name or YAML file (default: randomized)")
    train.add_argument("--out", required=True, help="run folder (model, config, curves, checkpoints, TensorBoard)")
    train.add_argument("--seed", type=int, default=0)
    train.add_argument("--timesteps", type=int, default=None, help="env steps (default: the hyperparameter file's)")
    train.add_argument("--residual-scale", type=float, default=None, help="fraction of tau_max at |a| = 1")
    train.add_argument("--eval-freq", type=int, default=None, help="env steps between held-out evaluations")
    train.add_argument("--smoothness-weight", type=float, default=None,
                       help="weight of the action-change penalty in the training reward (default 1.0)")
    train.add_argument("--resume", action="store_true", help="continue from the newest checkpoint in --out")
    train.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except (ValueError, FileNotFoundError) as err:
        print(f"pipe-robot {args.command}: error: {err}", file=sys.stderr)
        return 2


def _scenarios(args: argparse.Namespace) -> int:
    from pipe_robot_env import PRESETS

    width = max(map(len, PRESETS))
    for name, scenario in PRESETS.items():
        print(f"{name:<{width}}  {scenario.description}")
    return 0


def _controllers(args: argparse.Namespace) -> int:
    from evaluation.registry import all_controllers

    registry = all_controllers()
    width = max(map(len, registry))
    for name, spec in registry.items():
        print(f"{name:<{width}}  {spec.description}")
    return 0


def _train(args: argparse.Namespace) -> int:
    from agents.train import TrainConfig, train

    options = {"algo": args.algo, "env": args.env, "scenario": args.scenario, "out": args.out, "seed": args.seed,
               "total_timesteps": args.timesteps, "resume": args.resume, "progress_bar": not args.no_progress}
    if args.residual_scale is not None:
        options["residual_scale"] = args.residual_scale
    if args.eval_freq is not None:
        options["eval_freq"] = args.eval_freq
    if args.smoothness_weight is not None:
        options["smoothness_weight"] = args.smoothness_weight
    path = train(TrainConfig(**options))
    print(f"saved {path}")
    return 0


COMMANDS = {"scenarios": _scenarios, "controllers": _controllers, "train": _train}

if __name__ == "__main__":
    sys.exit(main())
