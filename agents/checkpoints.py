"""A run folder's checkpoints, written so that a run can be trusted to resume.

``checkpoints/model_{step}_steps.zip`` (every one is kept: they are small) and, for off-policy
algorithms, ``checkpoints/model_replay_buffer_{step}_steps.pkl`` (only the newest: each is as
large as the buffer). Every file is written whole under a temporary name and then renamed, so a
kill at any moment leaves the previous checkpoint intact; the replay buffer is written before
its model, and older buffers are deleted only once both are in place.
"""

from __future__ import annotations

import csv
import io
import json
import os
import pickle
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback

MODEL_PATTERN = "model_*_steps.zip"
BUFFER_PATTERN = "model_replay_buffer_*_steps.pkl"


def checkpoint_step(path: Path) -> int:
    """The env step in a checkpoint's name (``model_1200_steps.zip``: 1200)."""
    return int(path.name.split("_")[-2])


def latest_checkpoint(folder: Path) -> Path | None:
    """The checkpoint of the highest step in ``folder``, if any."""
    models = sorted(folder.glob(MODEL_PATTERN), key=checkpoint_step)
    return models[-1] if models else None


def replay_buffer_path(checkpoint: Path) -> Path:
    """Where the replay buffer saved with ``checkpoint`` is."""
    return checkpoint.with_name(f"model_replay_buffer_{checkpoint_step(checkpoint)}_steps.pkl")


POLICY_MODULES = {"stable_baselines3.sac.policies": "sac", "stable_baselines3.td3.policies": "td3",
                  "stable_baselines3.common.policies": "ppo"}
"""The module of each algorithm's policy class, as SB3 records it in a saved model."""


def saved_algorithm(path: Path) -> str | None:
    """The algorithm (sac, td3, ppo) a saved SB3 model is of, from the JSON its zip holds (its
    ``data``: read as text, never unpickled); None if it does not say."""
    try:
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
        module = data["policy_class"]["__module__"]
    except (OSError, KeyError, TypeError, ValueError, zipfile.BadZipFile):
        return None
    return POLICY_MODULES.get(module)


def write_whole(path: Path, write: Callable[[io.BufferedIOBase], Any]) -> None:
    """``write`` into a temporary file beside ``path``, renamed to it once complete."""
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with tmp.open("wb") as f:
            write(f)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def normalizer_path(checkpoint: Path) -> Path:
    """Where the observation and reward statistics saved with ``checkpoint`` are (VecNormalize)."""
    return checkpoint.with_name(f"model_vecnormalize_{checkpoint_step(checkpoint)}_steps.pkl")


def save_checkpoint(model: BaseAlgorithm, folder: Path) -> Path:
    """Save ``model`` (with its replay buffer and its VecNormalize statistics, if it has them) at
    its current step; return the model's path. Only the newest buffer is kept; the statistics,
    a few hundred bytes, stay beside each checkpoint (whose policy needs them)."""
    folder.mkdir(parents=True, exist_ok=True)
    model_path = folder / f"model_{model.num_timesteps}_steps.zip"
    has_buffer = getattr(model, "replay_buffer", None) is not None
    if has_buffer:
        write_whole(replay_buffer_path(model_path), model.save_replay_buffer)  # type: ignore[attr-defined]
    normalizer = model.get_vec_normalize_env()
    if normalizer is not None:
        write_whole(normalizer_path(model_path), lambda f: pickle.dump(normalizer, f))  # as VecNormalize.save
    write_whole(model_path, model.save)
    for old in folder.glob(BUFFER_PATTERN):
        if old != replay_buffer_path(model_path):
            old.unlink()
    return model_path


class Checkpoints(BaseCallback):
    """A checkpoint whenever the env step passes a multiple of ``freq`` (a resumed run keeps the
    grid); ``saved`` is the last one written."""

    def __init__(self, folder: Path, freq: int):
        super().__init__()
        self.folder, self.freq = folder, freq
        self.saved: Path | None = None
        self._next = freq

    def _on_training_start(self) -> None:  # num_timesteps is the checkpoint's from here on
        self._next = (self.num_timesteps // self.freq + 1) * self.freq

    def _on_step(self) -> bool:
        if self.num_timesteps >= self._next:
            self._next = (self.num_timesteps // self.freq + 1) * self.freq
            self.saved = save_checkpoint(self.model, self.folder)
        return True


def keep_evaluations_until(path: Path, step: int) -> tuple[int, float]:
    """Drop the rows of ``evaluations.csv`` after ``step`` (a run killed past its last checkpoint
    went on from there, a resumed run goes on from the checkpoint). Return how many were dropped
    and the wall seconds of the last row kept (0 if none)."""
    if not path.is_file():
        return 0, 0.0
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return 0, 0.0
    header, body = rows[0], rows[1:]
    kept = [row for row in body if int(row[0]) <= step]
    if len(kept) < len(body):
        def write(f: io.BufferedIOBase) -> None:
            f.write("".join(",".join(row) + "\n" for row in [header, *kept]).encode())

        write_whole(path, write)
    wall = float(kept[-1][header.index("wall_seconds")]) if kept else 0.0
    return len(body) - len(kept), wall
