"""Are two results files the same run's output? Every field but the wall-clock ones.

What a backend or a worker count may change is only wall-clock time: each record's and the
global record's ``meta.duration_system`` [s]. Everything else (records, scores, infractions,
simulated durations, entry status, identity, checksum) must be equal, bit for bit.
"""
from __future__ import annotations

from typing import Any

__all__ = ["WALL_CLOCK_KEYS", "same_results"]

WALL_CLOCK_KEYS: frozenset[str] = frozenset({"duration_system"})
"""Keys whose values are wall-clock measurements (the same ones ``results.records_sha256`` leaves out)."""


def _diff(a: Any, b: Any, where: str, out: list[str]) -> None:
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b), key=str):
            if key in WALL_CLOCK_KEYS:
                continue
            if key not in a or key not in b:
                out.append(f"{where}.{key}: only in {'the second' if key not in a else 'the first'}")
            else:
                _diff(a[key], b[key], f"{where}.{key}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{where}: {len(a)} items against {len(b)}")
        for k, (x, y) in enumerate(zip(a, b)):
            _diff(x, y, f"{where}[{k}]", out)
    elif type(a) is not type(b) or a != b:
        out.append(f"{where}: {a!r} != {b!r}")


def same_results(a: dict[str, Any], b: dict[str, Any]) -> list[str]:
    """The paths (``$._checkpoint.records[0].status: ...``) where two loaded results files
    differ, :data:`WALL_CLOCK_KEYS` aside; empty when they are the same."""
    out: list[str] = []
    _diff(a, b, "$", out)
    return out
