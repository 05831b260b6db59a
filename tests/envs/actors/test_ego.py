"""Ego dynamics: CARLA-style controls on a kinematic bicycle."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors.ego import EgoParams, EgoState, EgoVehicle


def _run(steer: float, throttle: float, brake: float, seconds: float, speed: float = 0.0) -> list[EgoState]:
    ego = EgoVehicle(EgoState(0.0, 0.0, 0.0, speed))
    return [ego.step(steer, throttle, brake, 0.05) for _ in range(int(seconds / 0.05))]


def test_throttle_accelerates_within_bounds_and_drag_limits_speed() -> None:
    p = EgoParams()
    states = _run(0.0, 1.0, 0.0, 60.0)
    acc = np.array([s.accel for s in states])
    assert acc.max() <= p.max_drive_accel + 1e-9
    assert states[20].speed > 3.0  # about 4 m/s² from standstill
    assert states[-1].speed < p.max_speed
    assert abs(states[-1].speed - states[-100].speed) < 0.5  # settles where drive meets drag


def test_brake_decelerates_about_8_and_never_reverses() -> None:
    states = _run(0.0, 0.0, 1.0, 3.0, speed=10.0)
    acc = [s.accel for s in states[:10]]
    assert min(acc) == pytest.approx(-8.0 - EgoParams().rolling - EgoParams().engine_brake - 0.03, abs=0.2)
    assert states[-1].speed == 0.0
    assert all(s.speed >= 0.0 for s in states)
    assert states[-1].x > 0.0 and abs(states[-1].x - states[-10].x) < 1e-9


def test_positive_steer_turns_right_towards_plus_y_with_bicycle_radius() -> None:
    ego = EgoVehicle(EgoState(0.0, 0.0, 0.0, 5.0))
    p = ego.params
    for _ in range(400):
        s = ego.step(0.1, 0.0, 0.0, 0.05)
        ego.state = EgoState(s.x, s.y, s.yaw, 5.0, steer_angle=s.steer_angle)  # hold the speed
    assert ego.state.yaw_rate > 0 or ego.state.y > 0
    delta = math.radians(p.max_steer_deg) * 0.1 / (1.0 + (5.0 / p.steer_fade_speed) ** 2)
    expected_rate = 5.0 * math.tan(delta) / p.wheelbase
    assert ego.state.steer_angle == pytest.approx(delta, rel=1e-3)
    s = ego.step(0.1, 0.0, 0.0, 0.05)
    assert s.yaw_rate == pytest.approx(expected_rate * (s.speed + 5.0) / 10.0, rel=0.05)


def test_controls_are_clipped() -> None:
    a = _run(5.0, 3.0, 0.0, 2.0)[-1]
    b = _run(1.0, 1.0, 0.0, 2.0)[-1]
    assert a == b
