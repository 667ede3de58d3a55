"""Where a residual agent's chattering comes from: each joint's applied torque (over its limit)
split at 10 Hz by a zero-phase second-order Butterworth filter, total variation per second of
each part, for antsmc_ndo alone, the agent's applied torque and its residual torque alone, in
the quietest fifth of the validation episodes (by antsmc_ndo's own chattering) and over all, of the
episodes both complete.
The table of docs/levers.md ("Where the CAPS recipe's chattering comes from").

    python -m experiments.chattering_split [--seeds 50] [AGENT]   # AGENT: residual_ppo or a run folder
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np
from scipy.signal import butter, sosfiltfilt

from agents.policies import LearnedController
from agents.registry import PRETRAINED_DIR
from evaluation.episodes import episode_rows
from experiments.protocol import AGENT_VALIDATION_SEED
from pipe_robot_env.presets import resolve_scenario

SPLIT = 10.0  # [Hz]


class RecordingResidual(LearnedController):
    """The agent, keeping the residual torque it added at every tick."""

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        self.added: list[np.ndarray] = []

    def predict(self, *args: Any, **kwargs: Any) -> Any:
        out = super().predict(*args, **kwargs)
        self.added.append(self.residual_torque)
        return out


def variation(torque: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) total variation per second below and above ``SPLIT`` of ``torque`` (ticks, N, 2)."""
    slow = sosfiltfilt(butter(2, SPLIT, fs=1.0 / dt, output="sos"), torque, axis=0)
    seconds = len(torque) * dt
    return (np.abs(np.diff(slow, axis=0)).sum(axis=0) / seconds,
            np.abs(np.diff(torque - slow, axis=0)).sum(axis=0) / seconds)


def main(agent: str, seeds: list[int]) -> None:
    scenario = resolve_scenario("randomized").replace(decision_period=1)
    folder = PRETRAINED_DIR / agent if (PRETRAINED_DIR / agent).is_dir() else agent
    policy = RecordingResidual(agent, folder, scenario, len(seeds))
    if policy.env_kind != "residual":
        raise SystemExit(f"{agent}: a {policy.env_kind} agent, not a residual one")
    base_rows, base = episode_rows("antsmc_ndo", scenario, seeds)
    _, mine = episode_rows(policy, scenario, seeds)
    limit = np.asarray(mine.tau_max)
    residual = np.array(policy.added[-len(mine.time):]) / limit
    completed = np.flatnonzero(~(base.failed | mine.failed))  # a failed episode's traces stop (NaN)
    if completed.size == 0:
        raise SystemExit("every episode failed for one of the two controllers: nothing to split")
    by_quiet = completed[np.argsort([base_rows[k]["chattering"] for k in completed])]
    quiet = by_quiet[: max(1, len(completed) // 5)]
    print(f"total variation per second of torque / tau_max, x / theta, split at {SPLIT:g} Hz ({len(completed)} "
          f"of {len(seeds)} validation episodes completed by both; the quietest fifth by antsmc_ndo's chattering: "
          f"{len(quiet)})")
    print("| | quietest fifth: below | quietest fifth: above | quietest fifth: all | all episodes |")
    for label, torque, dt in (("antsmc_ndo alone", base.tau / limit, base.dt),
                              (f"{agent}, applied torque", mine.tau / limit, mine.dt),
                              (f"{agent}, its residual alone", residual, mine.dt)):
        slow, fast = variation(torque, dt)
        whole = np.abs(np.diff(torque, axis=0)).sum(axis=0) / (len(torque) * dt)
        cells = [slow[quiet].mean(0), fast[quiet].mean(0), whole[quiet].mean(0), whole[completed].mean(0)]
        print(f"| {label} | " + " | ".join(f"{c[0]:.2f} / {c[1]:.2f}" for c in cells) + " |")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("agent", nargs="?", default="residual_ppo", help="a shipped residual agent or a run folder")
    parser.add_argument("--seeds", type=int, default=50, help="validation episodes, seeds 20000.. (default 50)")
    args = parser.parse_args()
    if args.seeds < 1:
        parser.error(f"--seeds must be >= 1, got {args.seeds}")
    main(args.agent, list(range(AGENT_VALIDATION_SEED, AGENT_VALIDATION_SEED + args.seeds)))
