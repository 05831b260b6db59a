"""Measured response of the ego car to its controls (open-loop drives on flat ground).

These are the figures ``docs/vehicle.md`` tabulates against what CARLA users report for the
leaderboard's ego car, printed by ``benchmarks/vehicle_response.py`` and checked by the
tests. Every function drives a fresh :class:`EgoVehicle` at the simulation step.
"""
from __future__ import annotations

import math

from letfuser_bench.envs.actors.ego import EgoParams, EgoState, EgoVehicle

__all__ = [
    "CARLA_REFERENCE",
    "SETTLE_TIME_S",
    "steady_speed",
    "time_to_speed",
    "stopping_distance",
    "turning_radius",
    "steering_rate",
]

DT = 0.05  #: step [s] (the simulation's 20 Hz)
SETTLE_TIME_S = 120.0  #: how long a constant throttle is held before its speed counts as steady [s]

#: What CARLA users report for the leaderboard-era cars (throttle → steady speed [km/h]),
#: with the source of each figure; ``docs/vehicle.md`` quotes them.
CARLA_REFERENCE: dict[float, tuple[float, float, str]] = {
    0.2: (0.0, 5.0, "imitation-learning #44: ~0.2 beats the inertia but goes very very slow"),
    0.5: (14.0, 30.0, "imitation-learning #44: ~14 km/h; carla #1316: about 30 km/h"),
    0.7: (50.0, 65.0, "carla #1316: 0.7 accelerates to about 60 km/h"),
}


def _ego(speed: float = 0.0, params: EgoParams | None = None, engine_throttle: float = 0.0) -> EgoVehicle:
    return EgoVehicle(EgoState(0.0, 0.0, 0.0, speed, engine_throttle=engine_throttle), params)


def steady_speed(throttle: float, params: EgoParams | None = None, seconds: float = SETTLE_TIME_S) -> float:
    """Speed [m/s] reached from rest after holding ``throttle`` for ``seconds`` [s], straight ahead."""
    ego = _ego(params=params)
    for _ in range(int(round(seconds / DT))):
        ego.step(0.0, throttle, 0.0, DT)
    return ego.state.speed


def time_to_speed(speed: float, throttle: float = 1.0, params: EgoParams | None = None,
                  limit_s: float = 60.0) -> float:
    """Time [s] from rest to ``speed`` [m/s] under ``throttle``; ``inf`` if not within ``limit_s``."""
    ego = _ego(params=params)
    for k in range(1, int(round(limit_s / DT)) + 1):
        if ego.step(0.0, throttle, 0.0, DT).speed >= speed:
            return k * DT
    return math.inf


def stopping_distance(speed: float, brake: float = 1.0, params: EgoParams | None = None) -> float:
    """Distance [m] from ``speed`` [m/s] (throttle released) to standstill under ``brake``."""
    ego = _ego(speed, params)
    x0 = ego.state.x
    for _ in range(int(round(120.0 / DT))):
        if ego.step(0.0, 0.0, brake, DT).speed <= 0.0:
            break
    return ego.state.x - x0


def turning_radius(speed: float = 2.0, steer: float = 1.0, params: EgoParams | None = None) -> float:
    """Radius [m] of the circle the rear axle settles on at ``steer`` and ``speed`` [m/s] (held)."""
    ego = _ego(speed, params)
    p = ego.params
    for _ in range(int(round(5.0 / DT))):
        s = ego.step(steer, 0.0, 0.0, DT)
        ego.state = EgoState(s.x, s.y, s.yaw, speed, steer_angle=s.steer_angle)
    return p.wheelbase / math.tan(abs(ego.state.steer_angle))


def steering_rate(params: EgoParams | None = None) -> tuple[float, float]:
    """Wheel-angle response to a full-lock step at standstill: (time [s] to 90 % of the final
    angle, peak rate [deg/s])."""
    ego = _ego(params=params)
    final = math.radians(ego.params.max_steer_deg)
    last, peak = 0.0, 0.0
    for k in range(1, int(round(5.0 / DT)) + 1):
        a = ego.step(1.0, 0.0, 0.0, DT).steer_angle
        peak = max(peak, (a - last) / DT)
        last = a
        if a >= 0.9 * final:
            return k * DT, math.degrees(peak)
    return math.inf, math.degrees(peak)
