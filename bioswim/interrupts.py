"""Ctrl-C and SIGTERM during a sweep: stop in order, never in the middle of building a run's config.

While a sweep runs (`orderly_signals`), SIGINT and SIGTERM are only noted, except inside a run's own work
(`interruptible`: the robot, the task, the algorithm), where they raise at once, so the run leaves no record.
A run about to start after one was noted raises instead (`stop_if_requested`). SIGINT raises KeyboardInterrupt,
SIGTERM `Terminated`.
"""

from __future__ import annotations

import contextlib
import signal
import threading

from bioswim.errors import Terminated

_state = {"requested": None, "interruptible": False}  # the signal noted (None: none), and where we are


def _exception(signum: int) -> KeyboardInterrupt:
    return Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


def _note(signum: int, frame) -> None:
    del frame
    _state["requested"] = signum
    if _state["interruptible"]:
        raise _exception(signum)


@contextlib.contextmanager
def orderly_signals():
    """Handle SIGINT and SIGTERM as above while the block runs; the old handlers after (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _state["requested"] = None
    previous = {sig: signal.signal(sig, _note) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


@contextlib.contextmanager
def interruptible():
    """A run's own work: a noted signal raises here and now."""
    stop_if_requested()
    _state["interruptible"] = True
    try:
        yield
    finally:
        _state["interruptible"] = False


def stop_if_requested() -> None:
    """Raise the noted signal's exception, if one was noted."""
    if _state["requested"] is not None:
        raise _exception(_state["requested"])
