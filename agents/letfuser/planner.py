"""Route following for the agent: GPS → metres, the next route point and its
command (TransFuser's ``RoutePlanner``), and the target point in the ego frame.

Positions here are in the TransFuser "GPS metres" frame,
``(lat · 111324.60662786, lon · 111319.490945)``: the first axis points north
(≈ −y of the CARLA world), the second east (≈ +x).
"""
from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from letfuser_bench.agents.base import RoadOption

GPS_SCALE = np.array([111324.60662786, 111319.490945])
"""Metres per degree of (lat, lon) as TransFuser uses them (CARLA 0.9.10, reference 0, 0)."""


def gps_to_metres(lat: float, lon: float) -> np.ndarray:
    """``(lat, lon)`` [deg] → position [m] in the GPS-metres frame (north, east)."""
    return np.array([lat, lon], dtype=np.float64) * GPS_SCALE


def target_to_local(target: np.ndarray, position: np.ndarray, compass: float) -> np.ndarray:
    """A GPS-metres point in the ego frame of the code: x right, y = −forward [m].

    ``compass`` [rad] is the IMU heading (0 = north, clockwise); NaN counts as 0.
    ``local = Rᵀ (target − position)`` with ``R`` the rotation by ``compass + π/2``.
    """
    if not math.isfinite(compass):
        compass = 0.0
    theta = compass + math.pi / 2.0
    c, s = math.cos(theta), math.sin(theta)
    dx, dy = float(target[0] - position[0]), float(target[1] - position[1])
    return np.array([c * dx + s * dy, -s * dx + c * dy])


class RoutePlanner:
    """TransFuser's route planner over the downsampled global plan.

    :meth:`run_step` drops the route points already reached (the farthest
    point within ``min_distance`` of the ego, looking ``max_distance`` along the
    route, and all before it, always keeping two) and returns the next one and
    its command.
    """

    def __init__(self, min_distance: float = 4.0, max_distance: float = 50.0) -> None:
        self.min_distance = float(min_distance)
        self.max_distance = float(max_distance)
        self.route: deque[tuple[np.ndarray, RoadOption]] = deque()

    def set_route(self, plan: Iterable[tuple[Mapping[str, Any], RoadOption | int]]) -> None:
        """Load a GPS plan: ``[({'lat', 'lon', ...}, command), ...]``."""
        self.route.clear()
        for point, cmd in plan:
            self.route.append((gps_to_metres(point["lat"], point["lon"]), RoadOption(int(cmd))))
        if not self.route:
            raise ValueError("the global plan is empty")

    def run_step(self, position: np.ndarray) -> tuple[np.ndarray, RoadOption]:
        """The next route point [GPS metres] and its command, given the ego position."""
        if not self.route:
            raise RuntimeError("RoutePlanner.run_step called before set_route")
        if len(self.route) == 1:
            return self.route[0]
        to_pop = 0
        farthest_in_range = -np.inf
        cumulative = 0.0
        for i in range(1, len(self.route)):
            if cumulative > self.max_distance:
                break
            cumulative += float(np.linalg.norm(self.route[i][0] - self.route[i - 1][0]))
            distance = float(np.linalg.norm(self.route[i][0] - position))
            if self.min_distance >= distance > farthest_in_range:
                farthest_in_range = distance
                to_pop = i
        for _ in range(to_pop):
            if len(self.route) > 2:
                self.route.popleft()
        return self.route[1]
