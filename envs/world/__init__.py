"""Towns on highway-env lanes: network, junctions, sidewalks, props, lights, routes.

``from letfuser_bench.envs.world import make_town`` builds (and caches) a town by name;
the submodules load on first use, so importing a light one (``semantics``,
``commands``) does not build the road network.
"""
from __future__ import annotations

from typing import Any

__all__ = ["make_town", "Town"]


def __getattr__(name: str) -> Any:
    if name in ("make_town", "Town"):
        from letfuser_bench.envs.world import town

        return getattr(town, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
