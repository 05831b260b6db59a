"""SensorSuite: leaderboard input_data, shared render passes, the LeTFuser rig, lidar."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.sensors.carla_format import decode_depth, decode_semantic
from letfuser_bench.envs.sensors.kinematics import EgoKinematics, location_from_gnss
from letfuser_bench.envs.sensors.letfuser_rig import (
    LETFUSER_RIG,
    LETFUSER_RIG_WITH_SEMANTICS_DICTS,
    depth_strip,
    rgb_strip,
    semantic_strip,
    strips_from_input_data,
)
from letfuser_bench.envs.sensors.renderer import PreparedScene
from letfuser_bench.envs.sensors.specs import SensorSpecError
from letfuser_bench.envs.sensors.suite import SensorSuite
from letfuser_bench.envs.sensors.testing_scene import add_ground_grid
from letfuser_bench.envs.world.geometry import MeshBuilder
from letfuser_bench.envs.world.semantics import Tag


def test_letfuser_rig_reads_in_leaderboard_format(town, town_scene):
    suite = SensorSuite(LETFUSER_RIG_WITH_SEMANTICS_DICTS, town_scene)
    assert suite.n_render_passes == 3  # rgb + depth + semantic at each mount render once
    ego = EgoKinematics(town.ego.x, town.ego.y, 0.0, town.ego.yaw, speed=4.0)
    data, frames = suite.read_with_frames(ego, town.boxes, frame=42)
    assert list(data) == [d["id"] for d in LETFUSER_RIG_WITH_SEMANTICS_DICTS]
    for sid, (frame, value) in data.items():
        assert frame == 42
        if sid.startswith(("rgb", "depth", "semantics")):
            assert value.shape == (160, 320, 4) and value.dtype == np.uint8
    # camera data decodes back to the raw pass, pixel for pixel
    for side in ("left", "front", "right"):
        f = frames[f"rgb_{side}"]
        assert frames[f"depth_{side}"] is f and frames[f"semantics_{side}"] is f
        np.testing.assert_array_equal(data[f"rgb_{side}"][1], f.bgra)
        assert np.abs(decode_depth(data[f"depth_{side}"][1]) - f.depth).max() < 1e-3
        np.testing.assert_array_equal(decode_semantic(data[f"semantics_{side}"][1]), f.semantic)
    assert data["speed"][1] == {"speed": 4.0}
    x, y, _ = location_from_gnss(*data["gps"][1])
    assert (x, y) == pytest.approx((town.ego.x, town.ego.y), abs=1e-6)
    assert data["imu"][1][6] == pytest.approx(math.pi / 2)
    # strips: 160 x 768, paper crop
    strips = strips_from_input_data(data)
    assert strips["rgb"].shape == (160, 768, 3) and strips["depth"].shape == (160, 768)
    assert strips["semantic"].dtype == np.uint8
    raw = [frames[f"rgb_{s}"] for s in ("left", "front", "right")]
    np.testing.assert_array_equal(strips["rgb"], rgb_strip(*(f.bgra for f in raw)))
    np.testing.assert_array_equal(strips["semantic"], semantic_strip(*(f.semantic for f in raw)))
    assert np.abs(strips["depth"] - depth_strip(*(f.depth for f in raw))).max() < 1e-3
    np.testing.assert_array_equal(strips["semantic"][:, :224], raw[0].semantic[:, 96:])


def test_suite_is_deterministic(town, town_scene):
    ego = EgoKinematics(town.ego.x + 3.0, town.ego.y, 0.0, 0.1)
    a = SensorSuite(LETFUSER_RIG, town_scene).read(ego, town.boxes, 1)
    b = SensorSuite(LETFUSER_RIG, town_scene).read(ego, town.boxes, 1)
    for k in a:
        if isinstance(a[k][1], np.ndarray):
            np.testing.assert_array_equal(a[k][1], b[k][1])


def test_suite_rejects_bad_lists(town_scene):
    with pytest.raises(SensorSpecError, match="'cam'.*'fov'"):
        SensorSuite([{"type": "sensor.camera.rgb", "id": "cam", "x": 0, "y": 0, "z": 2, "roll": 0, "pitch": 0,
                      "yaw": 0, "width": 64, "height": 32, "fov": 200}], town_scene)


def test_lidar_hits_a_wall_at_its_distance():
    mb = MeshBuilder()
    add_ground_grid(mb, half=200.0)
    mb.add_box(10.25, 0.0, 0.0, 0.5, 40.0, 10.0, 0.0, Tag.WALL, (100, 100, 100))
    scene = PreparedScene(mb.build())
    lidar = {"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 0.0, "y": 0.0, "z": 2.0, "roll": 0.0,
             "pitch": 0.0, "yaw": 0.0, "channels": 16, "range": 50.0, "points_per_second": 16 * 360 * 20,
             "rotation_frequency": 20.0, "upper_fov": 10.0, "lower_fov": -30.0}
    suite = SensorSuite([lidar], scene)
    pts = suite.read(EgoKinematics(0.0, 0.0, 0.0, 0.0), None, 0)["lidar"][1]
    assert pts.dtype == np.float32 and pts.shape[1] == 4
    rng = np.linalg.norm(pts[:, :3], axis=1)
    assert rng.max() <= 50.0 + 1e-3
    np.testing.assert_allclose(pts[:, 3], np.exp(-0.004 * rng), rtol=1e-5)
    ahead = (np.abs(np.arctan2(pts[:, 1], pts[:, 0])) < math.radians(40)) & (pts[:, 2] > -1.5)
    assert ahead.sum() > 100
    np.testing.assert_allclose(pts[ahead, 0], 10.0, atol=0.01)  # wall face at x = 10
    ground = (pts[:, 2] < -1.0) & ((pts[:, 0] < 9.5) | (np.abs(pts[:, 1]) > 20.5))
    assert ground.sum() > 1000
    np.testing.assert_allclose(pts[ground, 2], -2.0, atol=0.05)  # ground 2 m below the sensor
    assert np.mean(np.abs(pts[ground, 2] + 2.0) < 0.005) > 0.99  # exact but at depth edges (nearest pixel)
    # a quarter-turn per tick at 5 Hz: one tick covers 90 deg, the next continues
    suite5 = SensorSuite([{**lidar, "rotation_frequency": 5.0}], scene)
    a0 = np.degrees(np.arctan2(*suite5.read(EgoKinematics(0, 0, 0, 0), None, 0)["lidar"][1][:, 1::-1].T)) % 360
    a1 = np.degrees(np.arctan2(*suite5.read(EgoKinematics(0, 0, 0, 0), None, 1)["lidar"][1][:, 1::-1].T)) % 360
    assert a0.max() < 90.5 and a1.min() > 89.5 and a1.max() < 180.5


def test_cameras_share_passes_by_mount_and_intrinsics(town_scene):
    base = {"x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "width": 64, "height": 32, "fov": 90}
    specs = [
        {**base, "type": "sensor.camera.rgb", "id": "a"},
        {**base, "type": "sensor.camera.depth", "id": "b"},
        {**base, "type": "sensor.camera.semantic_segmentation", "id": "c"},
        {**base, "type": "sensor.camera.rgb", "id": "d", "yaw": 90.0},
        {**base, "type": "sensor.camera.rgb", "id": "e", "width": 128},
    ]
    suite = SensorSuite(specs, town_scene)
    assert suite.n_render_passes == 3
    data = suite.read(EgoKinematics(250.0, 250.0, 0.0, 0.0), None, 3)
    assert data["e"][1].shape == (32, 128, 4) and data["d"][1].shape == (32, 64, 4)
    assert data["a"][1] is not data["d"][1]
