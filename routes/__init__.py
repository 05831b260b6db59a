"""Route files shipped with LeTFuser bench (data, not code).

`ROUTES_DIR` is the folder holding the XML route sets; `route_file(name)` maps a
short name such as ``"short"`` to its file.
"""
from __future__ import annotations

from pathlib import Path

ROUTES_DIR: Path = Path(__file__).resolve().parent
