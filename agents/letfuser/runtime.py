"""Process-level CPU settings that make batch-1 inference fast."""
from __future__ import annotations

import ctypes
import ctypes.util
import sys

_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
_tuned = False


def tune_cpu_allocator(mmap_threshold: int = 256 << 20, trim_threshold: int = 1 << 30) -> bool:
    """Make glibc keep freed memory instead of returning it to the OS.

    The network allocates several 11-MB maps per forward; by default glibc
    serves each from fresh ``mmap`` pages, and the page faults cost more than
    the arithmetic (measured: 12 ms → 1.5 ms for three such tensors). Raising
    ``M_MMAP_THRESHOLD`` [bytes] and ``M_TRIM_THRESHOLD`` [bytes] keeps the pages
    mapped; the process's resident memory stays at its peak instead. Returns
    True if applied (glibc Linux), False elsewhere; safe to call repeatedly.
    """
    global _tuned
    if _tuned:
        return True
    if not sys.platform.startswith("linux"):
        return False
    name = ctypes.util.find_library("c") or "libc.so.6"
    try:
        libc = ctypes.CDLL(name)
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    ok = bool(mallopt(_M_MMAP_THRESHOLD, int(mmap_threshold))) and bool(mallopt(_M_TRIM_THRESHOLD, int(trim_threshold)))
    _tuned = ok
    return ok
