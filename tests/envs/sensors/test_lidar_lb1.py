"""The lidar as leaderboard 1.0 sets it: CARLA's ray count, 85 m, intensity and drop-off, seeded."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from letfuser_bench.envs.sensors.kinematics import EgoKinematics
from letfuser_bench.envs.sensors.lidar import LidarRenderer, points_per_channel
from letfuser_bench.envs.sensors.renderer import PreparedScene
from letfuser_bench.envs.sensors.specs import LidarSpec, parse_sensor_spec
from letfuser_bench.envs.sensors.suite import SensorSuite
from letfuser_bench.envs.sensors.testing_scene import add_ground_grid
from letfuser_bench.envs.world.geometry import MeshBuilder
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.sensor_limits import apply_sensor_overrides

DECLARED = {"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 0.0, "y": 0.0, "z": 2.5,
            "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
EGO = EgoKinematics(0.0, 0.0, 0.0, 0.0)
WALL_X = 84.0  # inside the leaderboard's 85 m
FAR_WALL_Y = 95.0  # beyond it


@pytest.fixture(scope="module")
def walled_scene() -> PreparedScene:
    """Flat ground, a wall 84 m ahead (x) and one 95 m to the right (y), 20 m high."""
    mb = MeshBuilder()
    add_ground_grid(mb, half=200.0)
    mb.add_box(WALL_X + 0.25, 0.0, 0.0, 0.5, 120.0, 20.0, 0.0, Tag.WALL, (100, 100, 100))
    mb.add_box(0.0, FAR_WALL_Y + 0.25, 0.0, 120.0, 0.5, 20.0, 0.0, Tag.WALL, (100, 100, 100))
    return PreparedScene(mb.build())


def lb1_spec(**changes) -> LidarSpec:
    return dataclasses.replace(parse_sensor_spec(apply_sensor_overrides(DECLARED, "lb1")), **changes)


def ranges(pts: np.ndarray) -> np.ndarray:
    return np.linalg.norm(pts[:, :3].astype(np.float64), axis=1)


def test_lb1_lidar_casts_carlas_ray_count_out_to_85_m(walled_scene):
    spec = lb1_spec()
    assert (spec.channels, spec.range, spec.points_per_second, spec.rotation_frequency) == (64, 85.0, 600000, 10.0)
    lidar = LidarRenderer(walled_scene, spec, fps=20.0)
    # RoundHalfFromZero(600000 / 20 / 64 = 468.75) = 469 per channel: 30,016 rays per tick, half a turn
    assert points_per_channel(spec, 20.0) == 469 and lidar.rays_per_tick == 30016
    assert lidar.sector_deg == 180.0
    pts = lidar.read(EGO, None, 0, seed=7)
    assert pts.dtype == np.float32 and pts.shape[1] == 4
    r = ranges(pts)
    assert r.max() <= 85.0 + 1e-3
    wall = np.abs(pts[:, 0] - WALL_X) < 0.05
    assert wall.sum() > 100 and r[wall].max() > 84.0  # the 84 m wall is seen (within 85 m of the sensor)
    np.testing.assert_allclose(pts[:, 3], np.exp(-0.004 * r), rtol=1e-5)  # CARLA's intensity
    # frame 1 sweeps the other half: the wall at 95 m to the right (+y) is out of range, its ground is not
    other = lidar.read(EGO, None, 1, seed=7)
    assert np.all(np.abs(other[:, 1]) < FAR_WALL_Y - 1.0)
    assert (np.degrees(np.arctan2(other[:, 1], other[:, 0])) % 360.0).min() > 179.9  # azimuths in [180, 360)


def test_general_drop_off_keeps_55_percent_of_near_hits(walled_scene):
    full = LidarRenderer(walled_scene, lb1_spec(dropoff_general_rate=0.0, dropoff_zero_intensity=0.0))
    dropped = LidarRenderer(walled_scene, lb1_spec(dropoff_zero_intensity=0.0))
    a, b = full.read(EGO, None, 0), dropped.read(EGO, None, 0, seed=3)
    near = 55.0  # intensity above the 0.8 limit: only the general rate acts
    ratio = (ranges(b) < near).sum() / (ranges(a) < near).sum()
    assert ratio == pytest.approx(1.0 - 0.45, abs=0.02)
    assert len(a) > 20000  # ground and walls: most rays hit in this scene


def test_intensity_drop_off_follows_carlas_rule(walled_scene):
    # zero intensity 1, limit 1: a hit is kept with probability alpha*I + beta = I
    full = LidarRenderer(walled_scene, lb1_spec(dropoff_general_rate=0.0, dropoff_zero_intensity=0.0))
    rule = LidarRenderer(walled_scene, lb1_spec(dropoff_general_rate=0.0, dropoff_intensity_limit=1.0,
                                                dropoff_zero_intensity=1.0))
    a, b = full.read(EGO, None, 0), rule.read(EGO, None, 0, seed=11)
    on_wall = lambda p: np.abs(p[:, 0] - WALL_X) < 0.05  # noqa: E731
    expected = np.exp(-0.004 * ranges(a[on_wall(a)])).mean()  # about 0.71
    assert on_wall(b).sum() / on_wall(a).sum() == pytest.approx(expected, abs=0.04)
    # the leaderboard's rule: above intensity 0.8 (nearer than 55.8 m) no hit is dropped
    lb = LidarRenderer(walled_scene, lb1_spec(dropoff_general_rate=0.0))
    c = lb.read(EGO, None, 0, seed=11)
    limit_m = -math.log(0.8) / 0.004
    assert (ranges(c) < limit_m - 0.5).sum() == (ranges(a) < limit_m - 0.5).sum()
    keep = (0.4 / 0.8) * np.exp(-0.004 * ranges(a[on_wall(a)])) + (1.0 - 0.4)
    assert on_wall(c).sum() / on_wall(a).sum() == pytest.approx(keep.mean(), abs=0.04)


def test_drop_off_is_seeded_bit_for_bit(walled_scene):
    spec = lb1_spec()
    one = LidarRenderer(walled_scene, spec).read(EGO, None, 5, seed=123)
    two = LidarRenderer(walled_scene, spec).read(EGO, None, 5, seed=123)
    assert one.tobytes() == two.tobytes()
    assert one.tobytes() != LidarRenderer(walled_scene, spec).read(EGO, None, 5, seed=124).tobytes()
    assert one.tobytes() != LidarRenderer(walled_scene, spec).read(EGO, None, 7, seed=123)[: len(one)].tobytes()


def test_suite_passes_the_route_seed_and_other_tracks_keep_the_declared_lidar(walled_scene):
    lb1 = SensorSuite([apply_sensor_overrides(DECLARED, "lb1")], walled_scene)
    p1 = lb1.read(EGO, None, 2, noise_seed=9)["lidar"][1]
    assert p1.tobytes() == lb1.read(EGO, None, 2, noise_seed=9)["lidar"][1].tobytes()
    assert p1.tobytes() != lb1.read(EGO, None, 2, noise_seed=10)["lidar"][1].tobytes()
    declared = SensorSuite([apply_sensor_overrides(DECLARED, "letfuser")], walled_scene)
    spec = declared.specs[0]
    assert (spec.channels, spec.range, spec.points_per_second, spec.dropoff_general_rate) == (32, 10.0, 56000, 0.0)
    p = declared.read(EGO, None, 2, noise_seed=9)["lidar"][1]
    assert ranges(p).max() <= 10.0 + 1e-3
    # no drop-off: the seed does not matter
    assert p.tobytes() == declared.read(EGO, None, 2, noise_seed=10)["lidar"][1].tobytes()
