"""How many threads the kernels use: numba's NUMBA_NUM_THREADS unless told otherwise.

The candidate groups run in parallel, each with its own random stream, so the thread
count changes the speed of a run, never its result.
"""
from __future__ import annotations

import contextlib
from typing import Iterator

import numba


def check_threads(threads: "int | None") -> "int | None":
    """ValueError unless threads is None (numba's default) or 1..NUMBA_NUM_THREADS."""
    if threads is None:
        return None
    top = numba.config.NUMBA_NUM_THREADS
    if isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= top:
        raise ValueError(f"--threads = {threads!r} is invalid; allowed: an integer in [1, {top}] "
                         "(at most NUMBA_NUM_THREADS; omit it for all of them)")
    return threads


@contextlib.contextmanager
def use_threads(threads: "int | None") -> Iterator[int]:
    """Run the enclosed kernels on `threads` threads (None: NUMBA_NUM_THREADS)."""
    n = check_threads(threads) or numba.config.NUMBA_NUM_THREADS
    before = numba.get_num_threads()
    numba.set_num_threads(n)
    try:
        yield n
    finally:
        numba.set_num_threads(before)
