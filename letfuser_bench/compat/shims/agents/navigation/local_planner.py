"""``agents.navigation.local_planner.RoadOption``: the navigation commands with CARLA's values."""
from __future__ import annotations

from letfuser_bench.envs.world.commands import RoadOption

__all__ = ["RoadOption"]
