"""Sensor-list validation (leaderboard 1.0 limits, the relaxed 'letfuser' track)."""
import pytest

from letfuser_bench.agents.base import Track
from letfuser_bench.sensor_limits import (
    SENSOR_TRACKS,
    InvalidSensorsError,
    get_sensor_limits,
    sensor_icons,
    validate_sensors,
)


def cam(sid, kind="rgb", **kw):
    s = {"type": f"sensor.camera.{kind}", "id": sid, "x": 1.3, "y": 0.0, "z": 2.3,
         "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "width": 320, "height": 160, "fov": 60}
    s.update(kw)
    return s


GNSS = {"type": "sensor.other.gnss", "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0}
IMU = {"type": "sensor.other.imu", "id": "imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
SPEED = {"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20}
LIDAR = {"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 1.3, "y": 0.0, "z": 2.5,
         "roll": 0.0, "pitch": 0.0, "yaw": -90.0}

LETFUSER_RIG = [cam(f"rgb_{n}", yaw=y) for n, y in (("left", -60), ("front", 0), ("right", 60))] + \
               [cam(f"depth_{n}", "depth", yaw=y) for n, y in (("left", -60), ("front", 0), ("right", 60))] + \
               [GNSS, IMU, SPEED]


def test_a_leaderboard_suite_is_valid_and_filled():
    out = validate_sensors([cam("front"), LIDAR, GNSS, IMU, SPEED], "lb1", agent_track=Track.SENSORS)
    assert [s["id"] for s in out] == ["front", "lidar", "gps", "imu", "speed"]
    assert out[4]["x"] == 0.0 and out[4]["reading_frequency"] == 20  # speedometer needs no mount
    assert out[2]["yaw"] == 0.0  # gnss needs no rotation
    assert validate_sensors([]) == []


def test_four_cameras_on_lb1_five_is_too_many():
    validate_sensors([cam(f"c{i}") for i in range(4)], "lb1")
    with pytest.raises(InvalidSensorsError, match=r"too many cameras: 5 .*at most 4"):
        validate_sensors([cam(f"c{i}") for i in range(5)], "lb1")


def test_letfuser_rig_needs_the_relaxed_track():
    with pytest.raises(InvalidSensorsError, match=r"too many cameras: 6 .*track 'letfuser' allows 6"):
        validate_sensors(LETFUSER_RIG, "lb1")
    assert len(validate_sensors(LETFUSER_RIG, "letfuser")) == 9
    with pytest.raises(InvalidSensorsError, match="too many cameras: 7"):
        validate_sensors(LETFUSER_RIG + [cam("extra", "semantic_segmentation")], "letfuser")
    assert SENSOR_TRACKS["letfuser"].max_cameras == 6 and SENSOR_TRACKS["lb1"].max_cameras == 4


@pytest.mark.parametrize("extra, pattern", [
    (dict(GNSS, id="gps2"), r"too many sensor.other.gnss: 2"),
    (dict(IMU, id="imu2"), r"too many sensor.other.imu: 2"),
    (dict(SPEED, id="speed2"), r"too many sensor.speedometer: 2"),
    (dict(LIDAR, id="lidar2"), r"too many sensor.lidar.ray_cast: 2"),
])
def test_one_of_each_other_type(extra, pattern):
    with pytest.raises(InvalidSensorsError, match=pattern):
        validate_sensors([GNSS, IMU, SPEED, LIDAR, extra], "letfuser")


@pytest.mark.parametrize("sensor, pattern", [
    (cam("front", x=3.0, z=0.0), None),
    (cam("front", x=2.5, z=2.0), r"sensor 'front' \(sensor.camera.rgb\): mount .* 3.20 m .*at most 3 m"),
    (cam("front", width=0), r"sensor 'front' .*field 'width' must be a positive integer"),
    (cam("front", height=100.5), r"field 'height' must be a positive integer"),
    (cam("front", fov=180), r"field 'fov' must be a number in \(0, 180\)"),
    ({k: v for k, v in cam("front").items() if k != "fov"}, r"field 'fov'"),
    ({k: v for k, v in cam("front").items() if k != "pitch"}, r"sensor 'front' .*missing mount field 'pitch'"),
    (cam("front", x="1.3"), r"field 'x' must be a finite number \[m\]"),
    (cam("front", yaw=True), r"field 'yaw' must be a finite number \[deg\]"),
    (cam("front", z=float("nan")), r"field 'z' must be a finite number"),
    (cam(""), r"sensor #0 .*field 'id' must be a non-empty string"),
    ({"type": "sensor.other.radar", "id": "radar", "x": 0, "y": 0, "z": 0},
     r"sensor 'radar' .*'sensor.other.radar' is not allowed"),
    ({"type": "sensor.opendrive_map", "id": "hd", "reading_frequency": 1}, r"not allowed"),
    ({"id": "nothing"}, r"sensor 'nothing': field 'type' None is not allowed"),
    ("a string", r"sensor #0: must be a dict"),
])
def test_field_errors_name_sensor_and_field(sensor, pattern):
    if pattern is None:
        validate_sensors([sensor])
        return
    with pytest.raises(InvalidSensorsError, match=pattern):
        validate_sensors([sensor])


def test_ids_must_be_unique_and_list_must_be_a_list():
    with pytest.raises(InvalidSensorsError, match=r"sensor 'front' .*duplicates sensor #0"):
        validate_sensors([cam("front"), cam("front", "depth")])
    with pytest.raises(InvalidSensorsError, match="must return a list"):
        validate_sensors({"id": "x"})  # type: ignore[arg-type]


def test_agent_track_and_unknown_track():
    with pytest.raises(InvalidSensorsError, match="only the SENSORS track"):
        validate_sensors([GNSS], agent_track=Track.MAP)
    with pytest.raises(ValueError, match="unknown sensor track 'lb3'.*letfuser"):
        get_sensor_limits("lb3")


def test_icons():
    assert sensor_icons([cam("a"), cam("b", "depth"), LIDAR, GNSS, IMU, SPEED]) == [
        "carla_camera", "carla_camera", "carla_lidar", "carla_gnss", "carla_imu", "carla_speedometer"]


@pytest.mark.parametrize("sensor, needle", [
    ({"type": "sensor.camera.rgb", "id": "huge", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0,
      "yaw": 0.0, "width": 20000, "height": 20000, "fov": 90}, "width"),
    ({"type": "sensor.lidar.ray_cast", "id": "dense", "x": 0.0, "y": 0.0, "z": 2.5, "roll": 0.0, "pitch": 0.0,
      "yaw": 0.0, "channels": 100000}, "channels"),
    ({"type": "sensor.lidar.ray_cast", "id": "fast", "x": 0.0, "y": 0.0, "z": 2.5, "roll": 0.0, "pitch": 0.0,
      "yaw": 0.0, "points_per_second": 10 ** 9}, "points_per_second"),
])
def test_sensors_the_simulator_cannot_render_are_invalid_not_a_crash(sensor: dict, needle: str) -> None:
    """A 20000×20000 camera or a 100,000-channel lidar is the agent's invalid sensor list
    (the run is Rejected, exit 2), not a simulator crash retried on every --resume."""
    with pytest.raises(InvalidSensorsError, match=needle):
        validate_sensors([sensor], "lb1")
