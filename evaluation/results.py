"""Results on disk: atomic writes, job parts that are checked before they count, results.jsonl.

A results folder holds ``parts/KEY.jsonl`` (one row per episode) and ``parts/KEY.npz`` (the
figure traces) per finished job, and ``results.jsonl``, their concatenation. Files are written
to a temporary name and renamed, with the permissions the user's umask gives.
"""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
from collections import defaultdict
from collections.abc import Callable, Mapping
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
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as err:
        return f"{traces_path}: unreadable ({err})"
    return None


Check = Callable[[Any, str], None]
"""Refuses (a one-line ValueError starting with ``where``) a parsed line that is not a record."""

NUMBER = (int, float)
ROW_FIELDS: dict[str, tuple[type, ...]] = {
    "seed": (int,), "scenario": (str,), "controller": (str,), "failed": (bool,),
    "nrmse": NUMBER, "rmse_x": NUMBER, "rmse_theta": NUMBER, "chattering": NUMBER, "energy": NUMBER,
    "saturation": NUMBER, "max_err_x": NUMBER, "max_err_theta": NUMBER,
}
"""The fields every episode row holds, with their JSON types; other numeric fields, when a row
has them, are numbers or null."""


def check_fields(record: Any, where: str, fields: Mapping[str, tuple[type, ...]], what: str) -> None:
    """Refuse a record that is not a JSON object holding ``fields`` of their types."""
    if not isinstance(record, dict):
        raise ValueError(f"{where}: not a JSON object ({what})")
    for key, kinds in fields.items():
        value = record.get(key)
        if key not in record:
            raise ValueError(f"{where}: no {key!r} field ({what} has one); the file is damaged or not one of "
                             "pipe-robot's")
        if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
            raise ValueError(f"{where}: {key!r} must be {' or '.join(k.__name__ for k in kinds)}, got "
                             f"{type(value).__name__}")


def check_row(row: Any, where: str) -> None:
    """Refuse what is not an episode's row of ``pipe-robot evaluate``."""
    check_fields(row, where, ROW_FIELDS, "an episode's row")
    for key, value in row.items():
        if key not in ROW_FIELDS and (key.startswith(("rmse", "ndo_", "iae", "itae", "settling", "max_err"))
                                      or key in ("failure_time", "severity", "duration")):
            if value is not None and (isinstance(value, bool) or not isinstance(value, NUMBER)):
                raise ValueError(f"{where}: {key!r} must be a number or null, got {type(value).__name__}")


def read_jsonl(path: Path, check: Check | None = None, cut_tail: bool = False) -> list[Any]:
    """The records of a .jsonl file, each passed to ``check`` with its ``file:line``; a damaged
    line is a ValueError naming the file and line. ``cut_tail``: a last line without its newline
    (a write stopped midway) is dropped instead."""
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file of JSON lines") from None
    lines = text.splitlines(keepends=True)
    if cut_tail and lines and not lines[-1].endswith("\n"):
        lines.pop()
    records = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except (json.JSONDecodeError, RecursionError) as err:
            reason = err.msg if isinstance(err, json.JSONDecodeError) else "nested too deeply"
            raise ValueError(f"{path}:{number}: not a complete JSON row ({reason})") from None
        if check is not None:
            check(record, f"{path}:{number}")
        records.append(record)
    return records


def read_results(path: Path) -> list[dict[str, Any]]:
    """The episode rows of a .jsonl file; a damaged line, or one without a row's fields, is a
    ValueError naming the file and line."""
    return read_jsonl(path, check_row)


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
        if npz.name.startswith("."):  # a temporary of write_atomic's, left by a killed run
            continue
        try:
            with np.load(npz) as data:
                # parts written before the name was kept in them are named after their controller
                controller = str(data["controller"]) if "controller" in data.files else npz.stem.split("__", 1)[1]
                found[controller] = {k: data[k] for k in data.files if k != "controller"}
        except (OSError, ValueError, EOFError, zipfile.BadZipFile) as err:
            raise ValueError(f"{npz}: unreadable traces ({' '.join(str(err).split())}); run the evaluation "
                             "again to redo its job") from None
        missing = sorted({"time", "q", "q_ref", "tau", "tau_max", "disturbance", "d_hat", "k_hat"}
                         - set(found[controller]))
        if missing:
            raise ValueError(f"{npz}: traces without {', '.join(missing)}; run the evaluation again to redo its job")
    return found


def safe_name(name: str) -> str:
    """A scenario's or controller's name (a run folder's path) as a part of a file name."""
    return name.replace("/", "_").replace("\\", "_").replace(" ", "_")
