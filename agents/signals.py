"""Stopping on a signal: SIGTERM handled as Ctrl-C, in a module that imports neither torch nor
stable-baselines3 (the command line uses it for every command)."""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any


@contextmanager
def sigterm_interrupts() -> Iterator[None]:
    """Within the block, SIGTERM (``kill``, a batch scheduler's stop, a sweep stopping its
    workers) raises KeyboardInterrupt as Ctrl-C does, so training saves its final checkpoint;
    a second SIGTERM, while that is saved, is ignored. Outside the main thread, where signals
    cannot be handled, nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame: Any) -> None:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
