"""Ego dynamics: CARLA-style controls on a kinematic bicycle, calibrated to CARLA's MKZ response."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors.ego import EgoParams, EgoState, EgoVehicle
from letfuser_bench.envs.actors.ego_response import (
    CARLA_REFERENCE,
    steady_speed,
    steering_rate,
    stopping_distance,
    time_to_speed,
    turning_radius,
)

KMH = 3.6


def _run(steer: float, throttle: float, brake: float, seconds: float, speed: float = 0.0) -> list[EgoState]:
    ego = EgoVehicle(EgoState(0.0, 0.0, 0.0, speed))
    return [ego.step(steer, throttle, brake, 0.05) for _ in range(int(seconds / 0.05))]


@pytest.mark.parametrize("throttle", sorted(CARLA_REFERENCE))
def test_steady_speed_falls_in_the_range_carla_users_report(throttle: float) -> None:
    lo, hi, _source = CARLA_REFERENCE[throttle]
    assert lo <= steady_speed(throttle) * KMH <= hi


def test_steady_speed_against_throttle_is_steep_and_monotonic() -> None:
    speeds = [steady_speed(t) for t in (0.1, 0.3, 0.5, 0.7, 0.9, 1.0)]
    assert speeds[0] == 0.0  # below the drivetrain losses the car does not move
    assert np.all(np.diff(speeds) > 0)
    assert 3.5 < speeds[2] / speeds[1] < 5.0  # 0.3 → 0.5 roughly quadruples the speed
    assert 2.0 < speeds[3] / speeds[2] < 3.5
    assert speeds[-1] * KMH > 130.0


def test_the_speed_is_steady_after_the_settling_time() -> None:
    states = _run(0.0, 0.5, 0.0, 120.0)
    assert abs(states[-1].speed - states[-200].speed) < 0.01


def test_full_throttle_from_rest_reaches_20_and_40_kmh_as_a_saloon_does() -> None:
    t20, t40 = time_to_speed(20.0 / KMH), time_to_speed(40.0 / KMH)
    assert 1.5 < t20 < 2.2 and 3.0 < t40 < 4.2
    states = _run(0.0, 1.0, 0.0, 5.0)
    assert max(s.accel for s in states) <= EgoParams().drive_accel - EgoParams().drivetrain_loss + 1e-9


def test_the_engine_lags_the_throttle() -> None:
    p = EgoParams()
    states = _run(0.0, 1.0, 0.0, 2.0)
    k = int(round(p.throttle_time_constant / 0.05)) - 1
    assert states[k].engine_throttle == pytest.approx(1.0 - math.exp(-1.0), abs=1e-9)
    assert states[0].accel < 0.5 * states[20].accel


def test_full_brake_stops_at_8_m_s2_and_never_reverses() -> None:
    for kmh in (20.0, 40.0, 60.0):
        v = kmh / KMH
        assert stopping_distance(v) == pytest.approx(v * v / (2 * EgoParams().max_decel), rel=0.02)
    states = _run(0.0, 0.0, 1.0, 3.0, speed=10.0)
    assert states[0].accel == pytest.approx(-8.0)
    assert states[-1].speed == 0.0 and all(s.speed >= 0.0 for s in states)
    assert abs(states[-1].x - states[-10].x) < 1e-9
    assert stopping_distance(10.0, brake=0.5) > 1.1 * stopping_distance(10.0)


def test_released_throttle_engine_brakes_and_low_throttle_does_not_move_the_car() -> None:
    p = EgoParams()
    coast = _run(0.0, 0.0, 0.0, 0.5, speed=10.0)[-1]
    assert -(p.max_engine_brake + p.drivetrain_loss + p.air_drag * 100 + 1e-9) <= coast.accel < -2.0
    assert _run(0.0, 0.1, 0.0, 10.0)[-1].speed == 0.0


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


def test_full_lock_is_70_degrees_at_standstill_and_reached_in_a_quarter_second() -> None:
    p = EgoParams()
    assert turning_radius(0.5) == pytest.approx(p.wheelbase / math.tan(math.radians(70.0)), rel=0.01)
    assert turning_radius(10.0) > turning_radius(1.0)
    t90, rate = steering_rate()
    assert t90 == pytest.approx(0.25, abs=0.051) and rate > 300.0


def test_controls_are_clipped() -> None:
    a = _run(5.0, 3.0, 0.0, 2.0)[-1]
    b = _run(1.0, 1.0, 0.0, 2.0)[-1]
    assert a == b
