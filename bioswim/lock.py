"""One `bioswim run` per study folder at a time: an exclusive lock, released when the process ends (even killed).

Forked workers do not inherit it (`_drop_inherited_locks`), so the lock is the process's that the lock file names.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import time
from collections.abc import Iterator
from pathlib import Path

from bioswim.errors import ConfigError

LOCK = ".bioswim.lock"  # in the study folder; holds the pid of the run that has it
_HELD: set[int] = set()  # the file descriptors of the locks this process holds


def _drop_inherited_locks() -> None:
    """In a child just forked: point the inherited lock descriptors at /dev/null, so only the parent holds a lock.

    A flock belongs to the open file, which a fork shares: a worker that outlived a killed parent would hold
    the study folder for good. The child's copies are replaced, not closed, so that its file objects stay valid.
    """
    if not _HELD:
        return
    null = os.open(os.devnull, os.O_RDWR)
    for fd in _HELD:
        os.dup2(null, fd)
    os.close(null)
    _HELD.clear()


os.register_at_fork(after_in_child=_drop_inherited_locks)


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
        _HELD.add(handle.fileno())
        yield
    finally:
        _HELD.discard(handle.fileno())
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
