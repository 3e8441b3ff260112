"""WorkThreads: every index of the range is worked on exactly once a call, and a worker's error reaches the caller."""

import threading
from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bioswim.work_threads import WorkThreads


@settings(max_examples=40, deadline=None)
@given(count=st.integers(0, 60), threads=st.integers(1, 4))
def test_each_index_is_worked_on_once(count, threads):
    calls, lock = Counter(), threading.Lock()

    def work(index: int) -> None:
        with lock:
            calls[index] += 1

    pool = WorkThreads(threads, "test")
    pool.each(work, count)
    pool.each(work, count)  # the same threads again, for a second call
    pool.close()
    assert calls == Counter({index: 2 for index in range(count)})


def test_the_workers_share_the_work():
    """With a worker that would take every index, the calling thread still works: no thread only waits."""
    seen, gate = set(), threading.Barrier(2, timeout=10.0)

    def work(index: int) -> None:
        seen.add(threading.current_thread().name)
        if index < 2:
            gate.wait()  # the first two indices are taken by two different threads, or this times out

    pool = WorkThreads(2, "share")
    pool.each(work, 6)
    pool.close()
    assert len(seen) == 2


def test_a_workers_error_reaches_the_caller_after_the_others_finish():
    done = []

    def work(index: int) -> None:
        if index == 3:
            raise ArithmeticError("index 3")
        done.append(index)

    pool = WorkThreads(3, "error")
    with pytest.raises(ArithmeticError, match="index 3"):
        pool.each(work, 8)
    pool.close()
    assert sorted(done) == [0, 1, 2, 4, 5, 6, 7]


def test_threads_must_be_at_least_one():
    with pytest.raises(ValueError, match="threads must be ≥ 1"):
        WorkThreads(0, "none")
