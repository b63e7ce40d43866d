"""Shared timing helper of the benchmark scripts (best of several repeats)."""

from __future__ import annotations

import functools
import time
from collections.abc import Callable


def best_time(func: Callable[[], object], repeat: int = 3) -> float:
    """Smallest wall time in s of ``repeat`` calls of ``func``."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def report(name: str, fast: float, baseline: float, note: str = "") -> None:
    """Print one benchmark line: both times and their ratio."""
    print(f"{name:<40s} fast {fast * 1e3:10.2f} ms   baseline {baseline * 1e3:12.1f} ms   "
          f"ratio {baseline / fast:8.1f}x {note}")


# glibc's mallopt parameters (malloc.h)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3


@functools.cache
def _libc():
    """glibc's handle, or None (another C library, or no ``malloc_trim``)."""
    import ctypes
    import ctypes.util

    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        libc.mallopt, libc.malloc_trim
    except (OSError, AttributeError):
        return None
    return libc


def keep_pages() -> bool:
    """Tell glibc's allocator to keep freed memory mapped; False off glibc.

    Whether a call of a kernel that allocates some MB finds its memory already mapped or
    page-faults it in again depends, under glibc's default (dynamic) thresholds, on the
    heap's history: identical runs of one benchmark gave 1.65 and 3.41 ms, with 0 and about
    1200 minor faults per call. From this call on, blocks below 32 MiB come from the heap
    and freed memory stays mapped, so repeated calls time the kernels, not page faults.
    """
    libc = _libc()
    return libc is not None and bool(libc.mallopt(_M_MMAP_THRESHOLD, 32 * 1024 * 1024)
                                     and libc.mallopt(_M_TRIM_THRESHOLD, 1 << 30))


def release_pages() -> bool:
    """Return every free page of the heap to the system (glibc's ``malloc_trim``), so that
    the next call faults in all the memory it writes, as a single call in a new process does;
    False off glibc."""
    libc = _libc()
    if libc is None:
        return False
    libc.malloc_trim(0)
    return True


def minor_faults() -> int:
    """Minor page faults of this process so far (0 where ``resource`` is missing)."""
    try:
        import resource
    except ImportError:
        return 0
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt
