"""Sensor dict validation: every bad case names the sensor and the field."""
from __future__ import annotations

import dataclasses

import pytest

from letfuser_bench.envs.sensors.letfuser_rig import LETFUSER_RIG, LETFUSER_RIG_DICTS
from letfuser_bench.envs.sensors.specs import (
    CameraSpec,
    GnssSpec,
    ImuSpec,
    LidarSpec,
    SensorSpecError,
    SpeedometerSpec,
    check_sensor_limits,
    parse_sensor_spec,
    parse_sensor_specs,
    spec_to_dict,
)
from letfuser_bench.envs.sensors.transforms import Mount


def cam(**over):
    d = {"type": "sensor.camera.rgb", "id": "rgb_front", "x": 1.3, "y": 0.0, "z": 2.3,
         "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "width": 320, "height": 160, "fov": 60}
    d.update(over)
    return d


def without(d, key):
    d = dict(d)
    del d[key]
    return d


def test_camera_dict_parses_to_a_frozen_spec():
    s = parse_sensor_spec(cam())
    assert isinstance(s, CameraSpec) and s.kind == "rgb"
    assert s.mount == Mount(1.3, 0.0, 2.3, 0.0, 0.0, 0.0) and (s.width, s.height, s.fov) == (320, 160, 60.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.width = 10  # frozen
    assert spec_to_dict(s) == {**cam(), "fov": 60.0}


def test_other_sensor_types_parse():
    gnss = parse_sensor_spec({"type": "sensor.other.gnss", "id": "gps", "x": 0, "y": 0, "z": 0,
                              "roll": 0, "pitch": 0, "yaw": 0, "sensor_tick": 0.01})
    imu = parse_sensor_spec({"type": "sensor.other.imu", "id": "imu", "x": 0, "y": 0, "z": 0,
                             "roll": 0, "pitch": 0, "yaw": 0})
    speed = parse_sensor_spec({"type": "sensor.speedometer", "reading_frequency": 20, "id": "speed"})
    lidar = parse_sensor_spec({"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 1.3, "y": 0, "z": 2.5,
                               "roll": 0, "pitch": 0, "yaw": -90, "rotation_frequency": 20,
                               "points_per_second": 600000, "range": 85, "channels": 64})
    assert isinstance(gnss, GnssSpec) and dict(gnss.extra) == {"sensor_tick": 0.01}
    assert isinstance(imu, ImuSpec) and isinstance(speed, SpeedometerSpec) and speed.mount == Mount()
    assert isinstance(lidar, LidarSpec) and lidar.channels == 64 and lidar.upper_fov == 10.0


def test_camera_types():
    for t, kind in (("sensor.camera.depth", "depth"), ("sensor.camera.semantic_segmentation", "semantic_segmentation")):
        assert parse_sensor_spec(cam(type=t)).kind == kind


BAD = [
    (cam(type="sensor.camera.fisheye"), "type", "unknown"),
    (without(cam(), "type"), "type", "missing"),
    (cam(type=3), "type", "string"),
    (without(cam(), "width"), "width", "missing"),
    (without(cam(), "height"), "height", "missing"),
    (without(cam(), "fov"), "fov", "missing"),
    (without(cam(), "x"), "x", "missing"),
    (without(cam(), "yaw"), "yaw", "missing"),
    (cam(width="320"), "width", "integer"),
    (cam(width=320.0), "width", "integer"),
    (cam(height=True), "height", "integer"),
    (cam(fov="60"), "fov", "number"),
    (cam(x=None), "x", "number"),
    (cam(pitch=float("nan")), "pitch", "finite"),
    (cam(width=0), "width", "[1, 4096]"),
    (cam(height=0), "height", "[1, 4096]"),
    (cam(width=4097), "width", "[1, 4096]"),
    (cam(height=5000), "height", "[1, 4096]"),
    (cam(fov=0), "fov", "(0, 180)"),
    (cam(fov=180), "fov", "(0, 180)"),
    (cam(fov=-5.0), "fov", "(0, 180)"),
    ({"type": "sensor.other.gnss", "id": "rgb_front", "x": 0, "y": 0, "z": 0, "roll": 0, "pitch": 0}, "yaw", "missing"),
    ({"type": "sensor.lidar.ray_cast", "id": "rgb_front", "x": 0, "y": 0, "z": 2, "roll": 0, "pitch": 0, "yaw": 0,
      "channels": 0}, "channels", "integer"),
    ({"type": "sensor.lidar.ray_cast", "id": "rgb_front", "x": 0, "y": 0, "z": 2, "roll": 0, "pitch": 0, "yaw": 0,
      "upper_fov": -40}, "upper_fov", "lower_fov"),
    ({"type": "sensor.speedometer", "id": "rgb_front", "reading_frequency": "fast"}, "reading_frequency", "number"),
]


@pytest.mark.parametrize("d, fieldname, hint", BAD, ids=[f"{b[1]}-{k}" for k, b in enumerate(BAD)])
def test_bad_sensor_dicts_raise_naming_the_sensor_and_field(d, fieldname, hint):
    with pytest.raises(SensorSpecError) as e:
        parse_sensor_specs([d])
    msg = str(e.value)
    assert "'rgb_front'" in msg, msg
    assert f"'{fieldname}'" in msg, msg
    assert hint in msg, msg
    assert isinstance(e.value, ValueError)


def test_bad_or_missing_id():
    with pytest.raises(SensorSpecError, match=r"#0.*'id' is missing"):
        parse_sensor_specs([without(cam(), "id")])
    with pytest.raises(SensorSpecError, match=r"#1.*'id' must be a non-empty string"):
        parse_sensor_specs([cam(), cam(id="")])
    with pytest.raises(SensorSpecError, match="must be a dict"):
        parse_sensor_specs(["rgb"])
    with pytest.raises(SensorSpecError, match="list"):
        parse_sensor_specs(cam())


def test_duplicate_id():
    with pytest.raises(SensorSpecError) as e:
        parse_sensor_specs([cam(), cam(type="sensor.camera.depth")])
    assert "'rgb_front'" in str(e.value) and "'id'" in str(e.value) and "duplicate" in str(e.value)


def test_letfuser_rig_is_valid_and_round_trips():
    assert parse_sensor_specs(LETFUSER_RIG_DICTS) == LETFUSER_RIG
    assert parse_sensor_specs([spec_to_dict(s) for s in LETFUSER_RIG]) == LETFUSER_RIG
    cams = [s for s in LETFUSER_RIG if isinstance(s, CameraSpec)]
    assert len(cams) == 6 and len({c.render_key for c in cams}) == 3
    assert {c.mount.yaw for c in cams} == {-60.0, 0.0, 60.0}


def test_limits():
    check_sensor_limits(LETFUSER_RIG)
    with pytest.raises(SensorSpecError, match="too many sensor.camera.rgb"):
        check_sensor_limits(parse_sensor_specs([cam(id=f"c{k}") for k in range(5)]))
    with pytest.raises(SensorSpecError, match="'far'.*3.0 m"):
        check_sensor_limits(parse_sensor_specs([cam(id="far", z=5.0)]))
