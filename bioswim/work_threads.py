"""Threads that share out a range of indices: each takes the next index not yet taken, until none is left.

For MuJoCo work whose `mj_step` releases the GIL: the calling thread works beside `threads − 1` pool workers,
so no thread only waits, and an index that takes long (a robot with many contacts costs more than a light
one) holds up no queue of others behind it. Each index is worked on by one thread a call.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor


class WorkThreads:
    """The calling thread and `threads − 1` workers, calling one function on every index of a range."""

    def __init__(self, threads: int, name: str) -> None:
        if threads < 1:
            raise ValueError(f"threads must be ≥ 1, got {threads}")
        self.threads = threads
        self._pool = ThreadPoolExecutor(threads - 1, thread_name_prefix=name) if threads > 1 else None

    def each(self, work: Callable[[int], None], count: int) -> None:
        """Call `work(i)` for every i in range(count); return when every call is done, re-raising a call's error."""
        untaken = iter(range(count))  # shared: next() on it is one call under the GIL, so no index is taken twice

        def drain() -> None:
            for index in untaken:
                work(index)

        others = [self._pool.submit(drain) for _ in range(self.threads - 1)] if self._pool else []
        try:
            drain()
        finally:
            for done in others:
                done.result()  # waits for every worker (so none still works), re-raising a worker's error here

    def close(self) -> None:
        """Stop the workers."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
