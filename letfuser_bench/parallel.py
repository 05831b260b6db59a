"""Moved: route jobs run in :mod:`letfuser_bench.backends` (supervised local processes, Ray).
``run_jobs`` stays importable from here for older callers."""
from __future__ import annotations

from letfuser_bench.backends import run_jobs

__all__ = ["run_jobs"]
