"""The blueprint attributes the leaderboard sets: parsed, bounded, round-tripped; absent ones keep the old specs."""
from __future__ import annotations

import pytest

from letfuser_bench.envs.sensors.specs import (
    GNSS_NOISE_FIELDS,
    IMU_NOISE_FIELDS,
    LENS_FIELDS,
    LIDAR_MODEL_FIELDS,
    CameraSpec,
    GnssSpec,
    ImuSpec,
    LidarSpec,
    SensorSpecError,
    parse_sensor_spec,
    parse_sensor_specs,
    spec_to_dict,
)
from letfuser_bench.sensor_limits import validate_sensors

POSE = {"x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
SENSORS = [
    {**POSE, "type": "sensor.camera.rgb", "id": "rgb", "width": 320, "height": 160, "fov": 60},
    {**POSE, "type": "sensor.lidar.ray_cast", "id": "lidar"},
    {**POSE, "type": "sensor.other.gnss", "id": "gps"},
    {**POSE, "type": "sensor.other.imu", "id": "imu"},
]


def test_lb1_specs_round_trip_and_other_specs_are_unchanged():
    lb1 = parse_sensor_specs(validate_sensors(SENSORS, "lb1"))
    assert parse_sensor_specs([spec_to_dict(s) for s in lb1]) == lb1
    assert spec_to_dict(lb1[1])["dropoff_general_rate"] == 0.45
    plain = parse_sensor_specs(SENSORS)
    assert plain[0] == CameraSpec("rgb", "sensor.camera.rgb", plain[0].mount, 320, 160, 60.0)
    assert (plain[1].dropoff_general_rate, plain[1].dropoff_zero_intensity, plain[1].atmosphere_attenuation_rate) \
        == (0.0, 0.0, 0.004)
    assert plain[2] == GnssSpec("gps", plain[2].mount) and plain[3] == ImuSpec("imu", plain[3].mount)
    new_keys = {*LENS_FIELDS, *LIDAR_MODEL_FIELDS, *GNSS_NOISE_FIELDS, *IMU_NOISE_FIELDS}
    assert not any(new_keys & set(spec_to_dict(s)) for s in plain)  # the dicts of default specs are as before
    assert isinstance(plain[1], LidarSpec)


def test_lens_attributes_of_depth_cameras_stay_unmodelled_extras():
    d = parse_sensor_spec({**POSE, "type": "sensor.camera.depth", "id": "d", "width": 8, "height": 8, "fov": 90,
                           "lens_circle_multiplier": 3.0})
    assert d.lens_circle_multiplier == 0.0 and dict(d.extra) == {"lens_circle_multiplier": 3.0}


@pytest.mark.parametrize("sensor, field, value", [
    (SENSORS[0], "lens_circle_multiplier", 11.0),
    (SENSORS[0], "lens_circle_falloff", -1.0),
    (SENSORS[0], "chromatic_aberration_offset", 1.5),
    (SENSORS[1], "dropoff_general_rate", 1.2),
    (SENSORS[1], "dropoff_intensity_limit", -0.1),
    (SENSORS[1], "atmosphere_attenuation_rate", -0.004),
    (SENSORS[2], "noise_lat_stddev", -1e-6),
    (SENSORS[3], "noise_accel_stddev_z", "0.015"),
])
def test_bad_attribute_values_name_the_field(sensor, field, value):
    with pytest.raises(SensorSpecError, match=f"'{sensor['id']}'.*'{field}'"):
        parse_sensor_spec({**sensor, field: value})
