"""Route files shipped with LeTFuser bench (data, not code), installed as ``letfuser_bench.route_sets``.

`ROUTES_DIR` is the folder holding the XML route sets and ``verified.json``;
:func:`letfuser_bench.routes.resolve_route_file` maps a short name such as
``"short"`` to its file.
"""
from __future__ import annotations

from pathlib import Path

ROUTES_DIR: Path = Path(__file__).resolve().parent
