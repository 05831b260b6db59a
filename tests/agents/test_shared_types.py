"""Agents take the environment's shared types (rig, codecs, GNSS, RoadOption, tags) from envs: one object each."""
from __future__ import annotations

import math

import numpy as np
import pytest

import letfuser_bench.agents.base as agent_base
import letfuser_bench.agents.letfuser.sensors as agent_sensors
from letfuser_bench.agents.baselines import EARTH_RADIUS_M, gps_to_world
from letfuser_bench.agents.letfuser import config as letfuser_config
from letfuser_bench.agents.letfuser.synthetic import synthetic_input_data, world_to_gnss
from letfuser_bench.envs.sensors import carla_format, kinematics, letfuser_rig
from letfuser_bench.envs.world import commands, routing, semantics


def test_rig_and_codec_are_the_env_objects() -> None:
    assert agent_sensors.CameraRig is letfuser_rig.CameraRig
    assert agent_sensors.DEFAULT_RIG is letfuser_rig.DEFAULT_RIG
    assert agent_sensors.CAMERA_POSITIONS is letfuser_rig.CAMERA_POSITIONS
    assert agent_sensors.decode_depth is carla_format.decode_depth
    assert agent_sensors.encode_depth is carla_format.encode_depth


def test_agent_sensor_list_is_the_rig() -> None:
    assert agent_sensors.letfuser_sensors() == list(letfuser_rig.LETFUSER_RIG_DICTS)
    assert agent_sensors.letfuser_sensors() is not agent_sensors.letfuser_sensors()  # fresh copies


def test_rig_geometry() -> None:
    rig = letfuser_rig.DEFAULT_RIG
    assert (rig.width, rig.height, rig.fov, rig.strip_width) == (320, 160, 60.0, 768)
    assert rig.side_keep == 224 and letfuser_rig.strip_crop() == rig.width - rig.side_keep
    assert rig.sides() == letfuser_rig.LETFUSER_SIDES == (("left", -60.0), ("front", 0.0), ("right", 60.0))
    assert rig.focal_length == pytest.approx(160.0 / math.tan(math.radians(30.0)))
    assert letfuser_config.IMAGE_HEIGHT == rig.height and letfuser_config.IMAGE_WIDTH == rig.strip_width
    sdc = letfuser_config.SDCConfig()
    assert (sdc.camera_width, sdc.camera_fov_deg, sdc.side_crop_width) == (rig.width, rig.fov, rig.side_keep)


def test_agent_strips_are_the_env_strips() -> None:
    data = synthetic_input_data(seed=4)
    cams = [data[f"rgb_{p}"][1] for p in letfuser_rig.CAMERA_POSITIONS]
    np.testing.assert_array_equal(agent_sensors.rgb_strip(data), letfuser_rig.rgb_strip(*cams))
    depth = [data[f"depth_{p}"][1] for p in letfuser_rig.CAMERA_POSITIONS]
    np.testing.assert_array_equal(agent_sensors.depth_strip(data), letfuser_rig.depth_strip(*depth))
    strips = letfuser_rig.strips_from_input_data(data)
    np.testing.assert_array_equal(strips["depth"], agent_sensors.depth_strip(data))


def test_rig_cameras_names_the_bad_sensor() -> None:
    data = synthetic_input_data()
    del data["depth_left"]
    with pytest.raises(KeyError, match="depth_left"):
        agent_sensors.depth_strip(data)
    data = synthetic_input_data()
    data["rgb_right"] = (0, data["rgb_right"][1][:, :100])
    with pytest.raises(ValueError, match="rgb_right"):
        agent_sensors.rgb_strip(data)


def test_depth_decoder_is_one_float32_product() -> None:
    codes = np.arange(0, 256**3, 997, dtype=np.int64)
    img = np.stack([codes >> 16, (codes >> 8) & 255, codes & 255, np.full_like(codes, 255)], -1).astype(np.uint8)
    expected = codes.astype(np.float32) * np.float32(1000.0 / (256**3 - 1))
    np.testing.assert_array_equal(carla_format.decode_depth(img[None])[0], expected)  # njit (H, W, 4) path
    np.testing.assert_array_equal(carla_format.decode_depth(img[None, None])[0, 0], expected)  # numpy path


def test_gnss_projection_is_the_env_one() -> None:
    assert EARTH_RADIUS_M is kinematics.EARTH_RADIUS_M
    for x, y in ((0.0, 0.0), (123.4, -567.8), (-2000.0, 1500.0)):
        lat, lon, _ = kinematics.gnss_from_location(x, y, 0.0)
        assert world_to_gnss(x, y) == (lat, lon)
        assert gps_to_world(lat, lon) == kinematics.location_from_gnss(lat, lon)[:2]
        assert gps_to_world(lat, lon) == pytest.approx((x, y), abs=1e-6)


def test_road_option_has_one_home() -> None:
    assert agent_base.RoadOption is commands.RoadOption is routing.RoadOption
    assert routing.LANEFOLLOW is commands.RoadOption.LANEFOLLOW
    assert [commands.command_index(o) for o in commands.RoadOption] == [3, 0, 1, 2, 3, 4, 5]
    assert commands.N_COMMANDS == letfuser_config.N_COMMANDS == 6
    with pytest.raises(ValueError):
        commands.command_index(0)


def test_semantic_class_count_has_one_home() -> None:
    assert letfuser_config.N_CLASSES == semantics.N_CLASSES == len(semantics.Tag) == len(semantics.PALETTE)
