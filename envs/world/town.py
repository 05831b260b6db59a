"""A built town: roads, junctions, sidewalks, scenery; ``make_town(name)``."""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from letfuser_bench.envs.world.network import RoadGraph, build_road_graph
from letfuser_bench.envs.world.sidewalks import Sidewalks, build_sidewalks
from letfuser_bench.envs.world.terrain import Ground, Hill
from letfuser_bench.envs.world.town_specs import TOWN_SPECS, TownSpec, town_plan

__all__ = ["Town", "make_town", "TOWN_NAMES", "TRAIN_TOWNS", "EVAL_TOWN"]

TOWN_NAMES: tuple[str, ...] = tuple(sorted(TOWN_SPECS))
EVAL_TOWN = "town05"
TRAIN_TOWNS: tuple[str, ...] = tuple(n for n in TOWN_NAMES if n != EVAL_TOWN)


@dataclass(frozen=True)
class Town:
    """Everything static about a town. Immutable after construction; shared safely
    between environments in one process.

    Attributes:
        spec: the layout parameters.
        graph: lanes, streets, junctions (the highway-env ``TownRoadNetwork`` its lane table is compiled from).
        sidewalks: blocks, sidewalk loops and crosswalks.
    """

    spec: TownSpec
    graph: RoadGraph
    sidewalks: Sidewalks

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def lanes(self):
        return self.graph.lanes

    @cached_property
    def scenery(self):
        """Static objects (buildings, poles, ...) and the render mesh (built on first use)."""
        from letfuser_bench.envs.world.scenery import build_scenery

        return build_scenery(self)

    @property
    def mesh(self):
        return self.scenery.mesh

    @cached_property
    def ground(self) -> Ground:
        """Ground height [m] over the plane the town is laid out in (its spec's hills; flat if none)."""
        return Ground(tuple(Hill((x, y), r, h) for x, y, r, h in self.spec.hills))

    @cached_property
    def bounds(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of all lanes plus a margin [m]."""
        p = self.graph.lanes.points
        lo, hi = p.min(axis=0) - 40.0, p.max(axis=0) + 40.0
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])


_CACHE: dict[str, Town] = {}


def make_town(name: str) -> Town:
    """Build (or fetch from the per-process cache) the town called ``name``.

    Building is deterministic: the same name always yields the same town.

    Raises:
        ValueError: unknown name (the message lists the valid ones).
    """
    if not isinstance(name, str) or name.lower() not in TOWN_SPECS:
        raise ValueError(f"unknown town {name!r}; valid towns: {', '.join(TOWN_NAMES)}")
    key = name.lower()
    if key not in _CACHE:
        spec = TOWN_SPECS[key]
        nodes, streets = town_plan(spec)
        graph = build_road_graph(nodes, streets)
        _CACHE[key] = Town(spec, graph, build_sidewalks(spec, graph))
    return _CACHE[key]

