"""Results on disk: atomic writes, job parts that are checked before they count, results.jsonl.

A results folder holds ``parts/KEY.jsonl`` (one row per episode) and ``parts/KEY.npz`` (the
figure traces) per finished job, and ``results.jsonl``, their concatenation. Files are written
to a temporary name and renamed, with the permissions the user's umask gives.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


FILE_MODE = 0o666 & ~_umask()
"""What ``open()`` would give a new file: mkstemp's private 0600 is widened to it."""


def write_atomic(path: Path, write: Callable[[Path], object]) -> None:
    """Write ``path`` through ``write(tmp)`` (its return value is ignored) and a rename: a crash
    never leaves it half-written."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        write(Path(tmp))
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_text_atomic(path: Path, text: str) -> None:
    write_atomic(path, lambda p: p.write_text(text))


def save_part(parts: Path, key: str, rows: list[dict[str, Any]], traces: dict[str, np.ndarray]) -> None:
    write_atomic(parts / f"{key}.npz", lambda p: _save_npz(p, traces))
    # the rows last: a job counts as done when its .jsonl exists and checks out
    write_text_atomic(parts / f"{key}.jsonl", "".join(json.dumps(r) + "\n" for r in rows))


def _save_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    with path.open("wb") as f:  # a file, so numpy appends no suffix to the temporary's name
        np.savez_compressed(f, allow_pickle=False, **arrays)


def part_problem(parts: Path, key: str, controller: str, seeds: tuple[int, ...]) -> str | None:
    """Why the part of a job cannot be taken as finished work (None: it can): missing, empty,
    truncated, or not one row per seed of this controller."""
    rows_path, traces_path = parts / f"{key}.jsonl", parts / f"{key}.npz"
    if not rows_path.exists():
        return "missing"
    try:
        rows = read_results(rows_path)
    except ValueError as err:
        return str(err)
    if [r.get("seed") for r in rows] != list(seeds) or any(r.get("controller") != controller for r in rows):
        return f"{rows_path}: holds {len(rows)} rows, not one per seed of {controller}"
    try:
        with np.load(traces_path) as data:
            data.files  # noqa: B018  (reads the archive's directory: a truncated file fails here)
    except (OSError, ValueError, EOFError) as err:
        return f"{traces_path}: unreadable ({err})"
    return None


def read_results(path: Path) -> list[dict[str, Any]]:
    """The rows of a .jsonl file; a damaged line is a ValueError naming the file and line."""
    rows = []
    with path.open() as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as err:
                raise ValueError(f"{path}:{number}: not a complete JSON row ({err.msg})") from None
    return rows


def group(rows: list[dict[str, Any]]) -> dict[tuple[str, str], list[dict[str, Any]]]:
    groups: dict[tuple[str, str], list[dict[str, Any]]] = defaultdict(list)
    for row in rows:
        groups[row["scenario"], row["controller"]].append(row)
    return groups


def traces_of(out: Path, scenario: str) -> dict[str, dict[str, np.ndarray]]:
    """The figure traces of every controller on ``scenario`` in a results folder."""
    safe = safe_name(scenario)
    found = {}
    for npz in sorted((out / "parts").glob(f"*_{safe}__*.npz")):
        with np.load(npz) as data:
            # parts written before the name was kept in them are named after their controller
            controller = str(data["controller"]) if "controller" in data.files else npz.stem.split("__", 1)[1]
            found[controller] = {k: data[k] for k in data.files if k != "controller"}
    return found


def safe_name(name: str) -> str:
    """A scenario's or controller's name (a run folder's path) as a part of a file name."""
    return name.replace("/", "_").replace("\\", "_").replace(" ", "_")
