"""Sanity baselines: agents that must score low, to show the scoring bites.

* :class:`StillAgent` never moves (full brake): RC ≈ 0, ends "Agent got blocked".
* :class:`ConstantAgent` drives straight on at throttle 0.5, no steering.
* :class:`BlindAgent` follows the route with no perception of anything else
  (AD-MLP-like): GNSS + IMU compass + speedometer only; pure pursuit on the
  route points, PID speed to ~5 m/s; it never brakes for anything.

Frames (CARLA): world x east, y south, z up [m]; yaw [rad] positive from +x
towards +y. The IMU compass is ``yaw + π/2`` wrapped to [0, 2π), 0 = north
(−y). GNSS ``(lat, lon)`` [deg] maps to the world with the exact inverse of
CARLA's Mercator projection with the geo reference at (0, 0), R = 6378137 m:
``x = lon·π·R/180``, ``y = −R·ln(tan((90 + lat)·π/360))``
(:func:`letfuser_bench.envs.sensors.kinematics.location_from_gnss`, the one home of the projection).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from letfuser_bench.agents.base import AutonomousAgent, RoadOption, VehicleControl
from letfuser_bench.envs.sensors.kinematics import EARTH_RADIUS_M, location_from_gnss

__all__ = [
    "EARTH_RADIUS_M",
    "gps_to_world",
    "compass_to_yaw",
    "StillAgent",
    "ConstantAgent",
    "BlindAgent",
]

def gps_to_world(lat: float, lon: float) -> tuple[float, float]:
    """World ``(x, y)`` [m] of a GNSS fix ``(lat, lon)`` [deg]: the exact
    inverse of CARLA's Mercator projection with reference (0, 0)."""
    x, y, _ = location_from_gnss(lat, lon)
    return x, y


def compass_to_yaw(compass: float) -> float:
    """World yaw [rad] (from +x towards +y, in (−π, π]) of an IMU compass
    reading [rad] (0 = north = −y, clockwise). NaN reads as north."""
    if compass is None or not math.isfinite(compass):
        compass = 0.0
    yaw = compass - math.pi / 2.0
    return math.atan2(math.sin(yaw), math.cos(yaw))


class StillAgent(AutonomousAgent):
    """Never moves: full brake every tick, no sensors."""

    def sensors(self) -> list[dict[str, Any]]:
        return []

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        return VehicleControl(steer=0.0, throttle=0.0, brake=1.0)


class ConstantAgent(AutonomousAgent):
    """Fixed throttle 0.5, no steering, no brake, no sensors."""

    throttle: float = 0.5

    def sensors(self) -> list[dict[str, Any]]:
        return []

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        return VehicleControl(steer=0.0, throttle=self.throttle, brake=0.0)


class BlindAgent(AutonomousAgent):
    """Route follower without perception.

    The sparse GNSS plan is converted to metres and densified to 1 m; each
    tick the progress index moves to the nearest dense point in a window
    ahead, and the steering aims (pure pursuit, bicycle model) at the first
    point at least ``lookahead_m`` ahead. Throttle comes from a PID on speed
    towards ``target_speed_mps``; the brake is never used.
    """

    target_speed_mps = 5.0
    """Cruise speed [m/s]."""
    lookahead_m = 4.0
    """Minimum pure-pursuit look-ahead distance [m]; grows with speed (1 s)."""
    wheelbase_m = 2.9
    """Ego wheelbase [m] of the bicycle model."""
    max_steer_deg = 70.0
    """Front-wheel angle [deg] that steer = ±1 commands."""
    max_throttle = 0.75
    kp, ki, kd = 0.5, 0.05, 0.0
    """Speed PID gains [throttle per m/s, per m, per m/s²]."""
    search_window_points = 30
    """Dense points ahead searched for the progress index [points at 1 m]."""

    def setup(self, path_to_conf_file: str) -> None:
        self._route_xy = np.zeros((0, 2))
        self._progress = 0
        self._integral = 0.0
        self._last_error: float | None = None
        self._last_time: float | None = None

    def sensors(self) -> list[dict[str, Any]]:
        return [
            {"type": "sensor.other.gnss", "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0,
             "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "sensor_tick": 0.05},
            {"type": "sensor.other.imu", "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0,
             "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "sensor_tick": 0.05},
            {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20},
        ]

    def set_global_plan(
        self,
        global_plan_gps: list[tuple[dict[str, float], RoadOption]],
        global_plan_world_coord: list[tuple[Any, RoadOption]],
    ) -> None:
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        points = [gps_to_world(float(p["lat"]), float(p["lon"])) for p, _ in global_plan_gps]
        self._route_xy = _densify(np.asarray(points, dtype=float).reshape(-1, 2), 1.0)
        self._progress = 0

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        try:
            lat, lon = float(input_data["gps"][1][0]), float(input_data["gps"][1][1])
            compass = float(input_data["imu"][1][6])
            speed = float(input_data["speed"][1]["speed"])
        except (KeyError, IndexError, TypeError, ValueError):
            return VehicleControl(steer=0.0, throttle=0.0, brake=0.0)
        if not (math.isfinite(lat) and math.isfinite(lon)) or len(self._route_xy) == 0:
            return VehicleControl(steer=0.0, throttle=0.0, brake=0.0)
        if not math.isfinite(speed):
            speed = 0.0
        ego = np.array(gps_to_world(lat, lon))
        yaw = compass_to_yaw(compass)

        steer, at_end = self._steer(ego, yaw, speed)
        throttle = 0.0 if at_end else self._throttle(speed, timestamp)
        return VehicleControl(steer=steer, throttle=throttle, brake=0.0)

    def _steer(self, ego: np.ndarray, yaw: float, speed: float) -> tuple[float, bool]:
        route = self._route_xy
        hi = min(len(route), self._progress + self.search_window_points)
        window = route[self._progress:hi]
        self._progress += int(np.argmin(np.linalg.norm(window - ego, axis=1)))
        if self._progress >= len(route) - 1:
            return 0.0, True  # past the last route point: coast straight on
        lookahead = max(self.lookahead_m, speed * 1.0)
        dist = np.linalg.norm(route[self._progress:] - ego, axis=1)
        ahead = np.nonzero(dist >= lookahead)[0]
        at_end = len(ahead) == 0
        target = route[-1] if at_end else route[self._progress + int(ahead[0])]
        dx, dy = target - ego
        forward = math.cos(yaw) * dx + math.sin(yaw) * dy
        lateral = -math.sin(yaw) * dx + math.cos(yaw) * dy  # + = to the right (y south)
        distance = math.hypot(forward, lateral)
        if distance < 1e-3:
            return 0.0, at_end
        alpha = math.atan2(lateral, forward)
        delta = math.atan2(2.0 * self.wheelbase_m * math.sin(alpha), max(distance, 1e-3))
        steer = delta / math.radians(self.max_steer_deg)
        return float(np.clip(steer, -1.0, 1.0)), at_end

    def _throttle(self, speed: float, timestamp: float) -> float:
        dt = 0.05
        if self._last_time is not None and timestamp > self._last_time:
            dt = timestamp - self._last_time
        self._last_time = timestamp
        error = self.target_speed_mps - speed
        self._integral = float(np.clip(self._integral + error * dt, -10.0, 10.0))
        derivative = 0.0 if self._last_error is None else (error - self._last_error) / dt
        self._last_error = error
        value = self.kp * error + self.ki * self._integral + self.kd * derivative
        return float(np.clip(value, 0.0, self.max_throttle))


def _densify(points: np.ndarray, spacing_m: float) -> np.ndarray:
    """Points every ``spacing_m`` [m] along the polyline ``points`` (N×2), ends kept."""
    if len(points) < 2:
        return points.copy()
    out = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        length = float(np.linalg.norm(b - a))
        if length < 1e-9:
            continue
        n = max(int(math.ceil(length / spacing_m)), 1)
        t = np.arange(1, n + 1, dtype=float)[:, None] / n
        out.append(a + (b - a) * t)
    return np.concatenate(out, axis=0)
