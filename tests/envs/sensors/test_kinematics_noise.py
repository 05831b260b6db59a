"""GNSS and IMU noise as leaderboard 1.0 sets it: CARLA's model, the right sigma, seeded per route."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.sensors.kinematics import EgoKinematics, add_gnss_noise, add_imu_noise, read_gnss, read_imu
from letfuser_bench.envs.sensors.suite import SensorSuite
from letfuser_bench.sensor_limits import validate_sensors

GNSS = {"type": "sensor.other.gnss", "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0}
IMU = {"type": "sensor.other.imu", "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
EGO = EgoKinematics(120.0, -40.0, 0.0, 0.3, speed=5.0, accel_long=0.5, accel_lat=0.2, yaw_rate=0.1)
TICKS = 3000


def readings(suite: SensorSuite, sid: str, seed: int, ticks: int = TICKS) -> np.ndarray:
    return np.array([suite.read(EGO, None, k, noise_seed=seed)[sid][1] for k in range(ticks)])


def test_lb1_noise_has_the_leaderboards_sigma(ground_scene):
    suite = SensorSuite(validate_sensors([GNSS, IMU], "lb1"), ground_scene)
    ticks = [suite.read(EGO, None, k, noise_seed=5) for k in range(TICKS)]
    gps = np.array([t["gps"][1] for t in ticks]) - read_gnss(EGO)
    imu = np.array([t["imu"][1] for t in ticks]) - read_imu(EGO)
    sigma = np.array([5e-6, 5e-6, 5e-6, 0.001, 0.001, 0.015, 0.001, 0.001, 0.001])
    err = np.column_stack([gps, imu[:, :6]])
    # sample std within 5 % (its relative spread is 1/sqrt(2n) = 1.3 %), mean within 4 standard errors of 0
    np.testing.assert_allclose(err.std(axis=0), sigma, rtol=0.05)
    assert np.all(np.abs(err.mean(axis=0)) < 4 * sigma / np.sqrt(TICKS))
    assert np.all(imu[:, 6] == 0.0)  # the compass is noise-free
    # normal, not uniform: about 68.3 % within one sigma
    assert np.mean(np.abs(err) < sigma) == pytest.approx(0.683, abs=0.02)


def test_noise_is_identical_for_the_same_seed_and_per_sensor(ground_scene):
    both = SensorSuite(validate_sensors([GNSS, IMU], "lb1"), ground_scene)
    alone = SensorSuite(validate_sensors([GNSS], "lb1"), ground_scene)
    a = readings(both, "gps", seed=42, ticks=50)
    assert a.tobytes() == readings(both, "gps", seed=42, ticks=50).tobytes()
    assert a.tobytes() == readings(alone, "gps", seed=42, ticks=50).tobytes()  # other sensors do not shift it
    assert a.tobytes() != readings(both, "gps", seed=43, ticks=50).tobytes()
    # a tick reads the same however often and in whatever order it is read
    assert np.array_equal(both.read(EGO, None, 17, noise_seed=42)["gps"][1], a[17])


def test_other_tracks_read_noise_free(ground_scene):
    suite = SensorSuite(validate_sensors([GNSS, IMU], "letfuser"), ground_scene)
    data = suite.read(EGO, None, 3, noise_seed=5)
    np.testing.assert_array_equal(data["gps"][1], read_gnss(EGO))
    np.testing.assert_array_equal(data["imu"][1], read_imu(EGO))


def test_noise_functions_add_bias_and_draw_in_carlas_order():
    rng = np.random.default_rng(0)
    g = add_gnss_noise(np.array([1.0, 2.0, 3.0]), (0.0, 0.0, 0.0), (0.1, -0.2, 0.5), rng)
    np.testing.assert_allclose(g, [1.1, 1.8, 3.5])
    imu = np.arange(7.0)
    out = add_imu_noise(imu, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.01, 0.02, 0.03), rng)
    np.testing.assert_allclose(out, [0, 1, 2, 3.01, 4.02, 5.03, 6])
    a = add_imu_noise(imu, (1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (0.0, 0.0, 0.0), np.random.default_rng(3))
    draws = np.random.default_rng(3).normal(0.0, 1.0, 6)  # accelerometer x, y, z then gyroscope x, y, z
    np.testing.assert_allclose(a[:6] - imu[:6], draws)


def test_the_environment_seeds_the_noise_from_the_route_seed():
    """Through DrivingEnv, as the evaluator runs a route: ``reset(seed)`` fixes every noisy reading."""
    from letfuser_bench.envs.driving_env import DrivingEnv

    def drive(seed: int, track: str = "lb1") -> np.ndarray:
        env = DrivingEnv(town="town05", sensors=validate_sensors([GNSS, IMU], track), observation="sensors",
                         density="none")
        _, info = env.reset(seed=seed)
        out = [np.r_[info["input_data"]["gps"][1], info["input_data"]["imu"][1]]]
        for _ in range(3):
            *_, info = env.step(np.array([0.0, 0.5, 0.0]))
            out.append(np.r_[info["input_data"]["gps"][1], info["input_data"]["imu"][1]])
        return np.array(out)

    a = drive(3)
    assert a.tobytes() == drive(3).tobytes()
    assert not np.array_equal(a, drive(4))
    clean = drive(3, "letfuser")
    assert 0 < np.abs(a[:, :2] - clean[:, :2]).max() < 5e-5  # lat / lon off by a few sigma at most
