"""Collision shapes and checks of the actors: re-exported from their home,
:mod:`letfuser_bench.envs.world.footprints` (world geometry, a layer below the actors).
"""
from __future__ import annotations

from letfuser_bench.envs.world.footprints import (
    CollisionClass,
    Footprints,
    StaticFootprints,
    boxes_overlap,
    overlapping_pairs,
    separation_vector,
)

__all__ = ["CollisionClass", "Footprints", "boxes_overlap", "overlapping_pairs", "separation_vector",
           "StaticFootprints"]
