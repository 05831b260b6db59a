"""Sanity baselines: valid controls on synthetic input; the blind agent follows a route."""
import math

import numpy as np
import pytest

from letfuser_bench.agents.base import RoadOption, VehicleControl
from letfuser_bench.agents.baselines import (
    EARTH_RADIUS_M,
    BlindAgent,
    ConstantAgent,
    StillAgent,
    compass_to_yaw,
    gps_to_world,
)
from letfuser_bench.sensor_limits import validate_sensors


def world_to_gps(x, y):
    """CARLA's forward Mercator with reference (0, 0)."""
    lon = x * 180.0 / (math.pi * EARTH_RADIUS_M)
    lat = 360.0 / math.pi * math.atan(math.exp(-y / EARTH_RADIUS_M)) - 90.0
    return lat, lon


def yaw_to_compass(yaw):
    return (yaw + math.pi / 2.0) % (2.0 * math.pi)


def inputs(x, y, yaw, speed, frame=0):
    lat, lon = world_to_gps(x, y)
    return {
        "gps": (frame, np.array([lat, lon, 0.0])),
        "imu": (frame, np.array([0.0, 0.0, 9.81, 0.0, 0.0, 0.0, yaw_to_compass(yaw)])),
        "speed": (frame, {"speed": speed}),
    }


def plan(points):
    gps = [({"lat": world_to_gps(x, y)[0], "lon": world_to_gps(x, y)[1], "z": 0.0}, RoadOption.LANEFOLLOW)
           for x, y in points]
    return gps, []


@pytest.mark.parametrize("x, y", [(0.0, 0.0), (123.4, -56.7), (-2500.0, 3100.0)])
def test_gps_round_trip(x, y):
    assert gps_to_world(*world_to_gps(x, y)) == pytest.approx((x, y), abs=1e-6)


def test_compass_convention():
    assert compass_to_yaw(0.0) == pytest.approx(-math.pi / 2)      # north = -y
    assert compass_to_yaw(math.pi / 2) == pytest.approx(0.0)        # east = +x
    assert compass_to_yaw(math.pi) == pytest.approx(math.pi / 2)    # south = +y
    assert compass_to_yaw(float("nan")) == pytest.approx(-math.pi / 2)


def test_still_and_constant():
    still, const = StillAgent(""), ConstantAgent("")
    assert still.sensors() == [] and const.sensors() == []
    c = still.run_step({}, 0.0)
    assert (c.throttle, c.brake, c.steer) == (0.0, 1.0, 0.0) and c.validation_error() is None
    c = const.run_step({}, 0.0)
    assert (c.throttle, c.brake, c.steer) == (0.5, 0.0, 0.0) and c.validation_error() is None


def test_blind_sensors_are_valid_and_blind():
    sensors = BlindAgent("").sensors()
    validate_sensors(sensors, "lb1")
    assert {s["type"] for s in sensors} == {"sensor.other.gnss", "sensor.other.imu", "sensor.speedometer"}


def test_blind_steers_towards_the_route_and_never_brakes():
    agent = BlindAgent("")
    agent.set_global_plan(*plan([(0.0, 0.0), (100.0, 0.0)]))
    # 2 m south of an eastward route, heading east: the route is to the left -> steer < 0
    c = agent.run_step(inputs(5.0, 2.0, 0.0, 0.0), 0.0)
    assert c.steer < 0 and c.throttle > 0 and c.brake == 0.0 and c.validation_error() is None
    agent2 = BlindAgent("")
    agent2.set_global_plan(*plan([(0.0, 0.0), (100.0, 0.0)]))
    c = agent2.run_step(inputs(5.0, -2.0, 0.0, 8.0), 0.0)
    assert c.steer > 0 and c.throttle == 0.0 and c.brake == 0.0  # too fast: coast, never brake


def test_blind_survives_bad_input():
    agent = BlindAgent("")
    assert agent.run_step(inputs(0, 0, 0, 0), 0.0).validation_error() is None  # no plan yet
    agent.set_global_plan(*plan([(0.0, 0.0), (50.0, 0.0)]))
    assert agent.run_step({}, 0.0).validation_error() is None
    bad = inputs(0, 0, 0, 0)
    bad["imu"] = (0, np.array([0, 0, 0, 0, 0, 0, float("nan")]))
    bad["speed"] = (0, {"speed": float("nan")})
    assert agent.run_step(bad, 0.05).validation_error() is None


def test_blind_follows_an_l_shaped_route_closed_loop():
    """Kinematic bicycle (CARLA frame, steer +1 = 70 deg right), 20 Hz."""
    route = [(0.0, 0.0), (60.0, 0.0), (60.0, 60.0)]  # east, then a right turn to the south
    agent = BlindAgent("")
    agent.set_global_plan(*plan(route))
    x, y, yaw, v, dt, wheelbase = 0.0, 1.0, 0.0, 0.0, 0.05, 2.9
    max_error, closest_to_end, coasting = 0.0, float("inf"), []
    for step in range(700):
        c = agent.run_step(inputs(x, y, yaw, v, step), step * dt)
        assert isinstance(c, VehicleControl) and c.validation_error() is None and c.brake == 0.0
        delta = c.steer * math.radians(70.0)
        v = max(0.0, v + (4.0 * c.throttle - 0.1 * v) * dt)
        x += v * math.cos(yaw) * dt
        y += v * math.sin(yaw) * dt
        yaw += v / wheelbase * math.tan(delta) * dt
        closest_to_end = min(closest_to_end, math.hypot(x - 60.0, y - 60.0))
        if step > 40 and y < 60.0:
            on_first = math.hypot(x - min(max(x, 0.0), 60.0), y)
            on_second = math.hypot(x - 60.0, y - min(max(y, 0.0), 60.0))
            max_error = max(max_error, min(on_first, on_second))
        if y > 62.0:
            coasting.append(c.throttle)
    assert max_error < 2.0  # stays on the route (cuts the 90° corner by ~1.2 m)
    assert closest_to_end < 2.0  # reaches the end
    assert coasting and max(coasting) == 0.0  # past the end it coasts
