"""GNSS, compass, IMU and speedometer as pure functions of the ego state."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.sensors.kinematics import (
    EgoKinematics,
    compass_from_yaw,
    gnss_from_location,
    location_from_gnss,
    read_gnss,
    read_imu,
    read_speedometer,
)
from letfuser_bench.envs.sensors.transforms import Mount


@pytest.mark.parametrize("ref", [(0.0, 0.0), (49.0, 8.0), (-33.9, 151.2)])
def test_gnss_round_trips(ref):
    rng = np.random.default_rng(0)
    for x, y, z in rng.uniform(-5000, 5000, (50, 3)):
        lat, lon, alt = gnss_from_location(x, y, z, *ref)
        bx, by, bz = location_from_gnss(lat, lon, alt, *ref)
        assert (bx, by, bz) == pytest.approx((x, y, z), abs=1e-6)


def test_gnss_follows_the_carla_formula_and_axes():
    assert gnss_from_location(0.0, 0.0, 0.0) == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)
    lat_n, lon_n, _ = gnss_from_location(0.0, -1000.0, 0.0)  # 1 km north (y is south)
    lat_e, lon_e, _ = gnss_from_location(1000.0, 0.0, 0.0)  # 1 km east
    assert lat_n > 0 and lon_n == pytest.approx(0.0) and lon_e > 0 and lat_e == pytest.approx(0.0)
    # the TransFuser family's conversion back to metres
    assert lat_n * 111324.60662786 == pytest.approx(1000.0, rel=1e-3)
    assert lon_e * 111319.490945 == pytest.approx(1000.0, rel=1e-3)
    R = 6378137.0
    assert lon_e == pytest.approx(1000.0 * 180.0 / (math.pi * R))


def test_read_gnss_uses_the_mount_point():
    ego = EgoKinematics(10.0, 20.0, 0.5, math.pi / 2)  # facing south
    lat, lon, alt = read_gnss(ego, Mount(2.0, 0.0, 1.0))
    x, y, z = location_from_gnss(lat, lon, alt)
    assert (x, y, z) == pytest.approx((10.0, 22.0, 1.5), abs=1e-6)


def test_compass_zero_north_quarter_turn_east():
    assert compass_from_yaw(-math.pi / 2) == pytest.approx(0.0, abs=1e-12)
    assert compass_from_yaw(0.0) == pytest.approx(math.pi / 2)
    assert compass_from_yaw(math.pi / 2) == pytest.approx(math.pi)
    assert compass_from_yaw(math.pi) == pytest.approx(3 * math.pi / 2)
    for yaw in np.linspace(-10, 10, 201):
        c = compass_from_yaw(float(yaw))
        assert 0.0 <= c < 2 * math.pi
    assert read_imu(EgoKinematics(0, 0, 0, -math.pi / 2))[6] == pytest.approx(0.0, abs=1e-9)
    assert read_imu(EgoKinematics(0, 0, 0, 0.0))[6] == pytest.approx(math.pi / 2)


def test_imu_at_rest_reads_gravity_up():
    imu = read_imu(EgoKinematics(3.0, 4.0, 0.0, 1.0))
    assert imu.shape == (7,) and imu.dtype == np.float64
    np.testing.assert_allclose(imu[:6], [0.0, 0.0, 9.81, 0.0, 0.0, 0.0], atol=1e-12)


def test_imu_braking_and_turning_right():
    brake = read_imu(EgoKinematics(0, 0, 0, 0.3, speed=10.0, accel_long=-3.0))
    assert brake[0] == pytest.approx(-3.0) and brake[2] == pytest.approx(9.81)
    v, r = 10.0, 0.2  # turning right: yaw increasing, centripetal acceleration to the right
    turn = read_imu(EgoKinematics(0, 0, 0, 0.3, speed=v, accel_lat=v * r, yaw_rate=r))
    assert turn[1] == pytest.approx(v * r) and turn[5] == pytest.approx(r)  # CARLA: gz > 0 turning right


def test_imu_mount_rotation_and_pitch():
    # a sensor yawed 90 deg right sees forward acceleration on its -y axis and faces one quarter later
    imu = read_imu(EgoKinematics(0, 0, 0, 0.0, accel_long=2.0), Mount(yaw=90.0))
    assert imu[0] == pytest.approx(0.0, abs=1e-12) and imu[1] == pytest.approx(-2.0)
    assert imu[6] == pytest.approx(math.pi)
    # nose up 10 deg at rest: gravity has a forward component, as an accelerometer on a slope
    up = read_imu(EgoKinematics(0, 0, 0, 0.0, pitch=math.radians(10.0)))
    assert up[0] == pytest.approx(9.81 * math.sin(math.radians(10.0)))
    assert up[2] == pytest.approx(9.81 * math.cos(math.radians(10.0)))


def test_speedometer():
    assert read_speedometer(EgoKinematics(0, 0, 0, 0, speed=7.5)) == {"speed": 7.5}
