"""One `bioswim run` per study folder at a time: an exclusive lock, released when the process ends (even killed)."""

from __future__ import annotations

import contextlib
import fcntl
import os
import time
from collections.abc import Iterator
from pathlib import Path

from bioswim.errors import ConfigError

LOCK = ".bioswim.lock"  # in the study folder; holds the pid of the run that has it


@contextlib.contextmanager
def study_lock(folder: Path) -> Iterator[None]:
    """Hold the study folder's lock for the block; refuse at once, with a clear message, if another run has it."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        handle = open(folder / LOCK, "a+")  # noqa: SIM115 (held open for the block)
    except OSError as exc:
        raise ConfigError(f"hydra.sweep.dir={folder}: cannot create the folder: {exc.strerror}") from None
    try:
        try:
            take_exclusive(handle)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read().strip() or "another process"
            raise ConfigError(
                f"{folder} is in use by another bioswim run (pid {holder}); wait for it to end, or give another "
                "hydra.sweep.dir"
            ) from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"{os.getpid()}\n")
        handle.flush()
        yield
    finally:
        handle.close()


def take_exclusive(handle) -> None:
    """The exclusive lock at once, or BlockingIOError; tried twice, 50 ms apart.

    So a `lock_holder` probe, which holds a shared lock for an instant, does not refuse a run that starts beside it.
    """
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        time.sleep(0.05)
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)


def lock_holder(folder: Path) -> str | None:
    """The pid of the run that holds the study folder's lock, or None when no run holds it (nothing is taken)."""
    path = Path(folder) / LOCK
    if not path.is_file():
        return None
    with open(path) as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return handle.read().strip() or "unknown"
        fcntl.flock(handle, fcntl.LOCK_UN)
    return None
