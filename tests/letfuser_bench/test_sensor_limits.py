"""Sensor-list validation (leaderboard 1.0 limits, the relaxed 'letfuser' track)."""
import pytest

from letfuser_bench.agents.base import Track
from letfuser_bench.envs.sensors.specs import parse_sensor_specs
from letfuser_bench.sensor_limits import (
    LEADERBOARD_1_0_SENSOR_OVERRIDES,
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


@pytest.mark.parametrize("sensor, needle, track", [
    ({"type": "sensor.camera.rgb", "id": "huge", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0,
      "yaw": 0.0, "width": 20000, "height": 20000, "fov": 90}, "width", "lb1"),
    ({"type": "sensor.lidar.ray_cast", "id": "dense", "x": 0.0, "y": 0.0, "z": 2.5, "roll": 0.0, "pitch": 0.0,
      "yaw": 0.0, "channels": 100000}, "channels", "letfuser"),
    ({"type": "sensor.lidar.ray_cast", "id": "fast", "x": 0.0, "y": 0.0, "z": 2.5, "roll": 0.0, "pitch": 0.0,
      "yaw": 0.0, "points_per_second": 10 ** 9}, "points_per_second", "letfuser"),
])
def test_sensors_the_simulator_cannot_render_are_invalid_not_a_crash(sensor: dict, needle: str, track: str) -> None:
    """A 20000×20000 camera or a 100,000-channel lidar is the agent's invalid sensor list
    (the run is Rejected, exit 2), not a simulator crash retried on every --resume.
    (On lb1 the lidar's own attributes are replaced by the leaderboard's, as the wrapper does.)"""
    with pytest.raises(InvalidSensorsError, match=needle):
        validate_sensors([sensor], track)


def test_lb1_sets_the_sensors_as_the_leaderboard_wrapper_does():
    """leaderboard-1.0 ``AgentWrapper.setup_sensors``: these values replace whatever the agent asks."""
    asked = [cam("front"), {**LIDAR, "range": 10.0, "channels": 16, "points_per_second": 1000}, GNSS, IMU, SPEED,
             cam("d", "depth")]
    front, lidar, gps, imu, speed, depth = validate_sensors(asked, "lb1")
    assert {k: front[k] for k in ("lens_circle_multiplier", "lens_circle_falloff", "chromatic_aberration_intensity",
                                  "chromatic_aberration_offset")} == {
        "lens_circle_multiplier": 3.0, "lens_circle_falloff": 3.0, "chromatic_aberration_intensity": 0.5,
        "chromatic_aberration_offset": 0.0}
    assert (front["width"], front["height"], front["fov"]) == (320, 160, 60)  # the agent's own
    assert {k: lidar[k] for k in LEADERBOARD_1_0_SENSOR_OVERRIDES["sensor.lidar.ray_cast"]} == {
        "range": 85.0, "rotation_frequency": 10.0, "channels": 64, "upper_fov": 10.0, "lower_fov": -30.0,
        "points_per_second": 600000, "atmosphere_attenuation_rate": 0.004, "dropoff_general_rate": 0.45,
        "dropoff_intensity_limit": 0.8, "dropoff_zero_intensity": 0.4}
    assert (lidar["x"], lidar["yaw"]) == (1.3, -90.0)  # the pose stays the agent's
    assert [gps[f"noise_{c}_stddev"] for c in ("lat", "lon", "alt")] == [0.000005] * 3
    assert [gps[f"noise_{c}_bias"] for c in ("lat", "lon", "alt")] == [0.0] * 3
    assert [imu[f"noise_accel_stddev_{a}"] for a in "xyz"] == [0.001, 0.001, 0.015]
    assert [imu[f"noise_gyro_stddev_{a}"] for a in "xyz"] == [0.001] * 3
    assert speed == {**SPEED, "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
    assert depth == cam("d", "depth")  # not a leaderboard sensor: no lens
    # the environment models every attribute: the specs carry them
    specs = parse_sensor_specs([front, lidar, gps, imu])
    assert specs[0].lens_circle_multiplier == 3.0 and specs[0].extra == ()
    assert (specs[1].channels, specs[1].range, specs[1].dropoff_general_rate) == (64, 85.0, 0.45)
    assert specs[2].noise_stddev == (0.000005,) * 3 and specs[3].accel_stddev == (0.001, 0.001, 0.015)
    # the agent's dicts are not modified
    assert asked[1]["range"] == 10.0 and "lens_circle_multiplier" not in asked[0]


def test_other_tracks_keep_the_agents_attributes():
    asked = [cam("front"), {**LIDAR, "range": 10.0}, GNSS, IMU]
    front, lidar, gps, imu = validate_sensors(asked, "letfuser")
    assert "lens_circle_multiplier" not in front and lidar["range"] == 10.0 and "channels" not in lidar
    assert not any(k.startswith("noise_") for k in (*gps, *imu))
    assert SENSOR_TRACKS["letfuser"].overrides == {}
