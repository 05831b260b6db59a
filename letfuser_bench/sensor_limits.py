"""Sensor-suite validation, as leaderboard 1.0's ``validate_sensor_configuration``.

An agent's ``sensors()`` list is checked once, before its first route; an
invalid list ends the evaluation with the route status ``"Failed - Agent's
sensors were invalid"`` and the entry status ``"Rejected"``.

What is checked (message names the sensor and the field):

* each entry is a dict with a non-empty string ``id``, unique in the list;
* ``type`` is one of :data:`ALLOWED_TYPES`;
* the mount ``x, y, z`` [m] and ``roll, pitch, yaw`` [deg] are finite numbers
  (``sensor.speedometer`` is a pseudo-sensor and needs no mount; a
  ``sensor.other.gnss`` needs no rotation), and the mount lies within 3 m of
  the vehicle origin;
* cameras have integer ``width`` and ``height`` [px] > 0 and ``fov`` [deg] in (0, 180);
* counts: at most 4 cameras, 1 lidar, 1 gnss, 1 imu, 1 speedometer;
* the agent's ``track`` (if given) is ``Track.SENSORS``;
* what the simulator can render: every sensor also passes the environment's own
  spec parser (:func:`letfuser_bench.envs.sensors.specs.parse_sensor_specs`: camera
  resolution at most 4096 px a side, lidar channels, range, points per second,
  rotation and field of view within its bounds), so a sensor the simulator would
  refuse is "invalid sensors" here and never a simulator crash.

The sensors as the leaderboard sets them: on a track with ``overrides``
(``"lb1"``: :data:`LEADERBOARD_1_0_SENSOR_OVERRIDES`) each validated copy
gets the blueprint attributes the leaderboard-1.0 agent wrapper
(``AgentWrapper.setup_sensors``) sets, replacing whatever the agent asked: the
rgb lens, the lidar's range, rate, channels, field of view, attenuation and
drop-off, and GNSS / IMU noise. The environment's sensors model every one of
them (:mod:`letfuser_bench.envs.sensors.specs`). Other tracks keep the
agent's attributes as given.

Deviations from leaderboard 1.0, on purpose:

* leaderboard 1.0 allows ``sensor.camera.rgb`` only (4 of them), plus radar
  and the MAP-track ``sensor.opendrive_map``; this benchmark's simulator
  renders rgb, depth and semantic cameras and has no radar or HD-map sensor,
  so depth and semantic cameras are allowed and share the camera limit, and
  radar / opendrive_map are "invalid sensors".
* the named relaxed track ``"letfuser"`` allows 6 cameras: the LeTFuser rig is
  3 RGB + 3 depth cameras (an RGB-D triple), which the 4-camera rule of
  leaderboard 1.0 would reject. Scores made on that track say so in the
  results file (the harness stores the track name with the run identity).
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

__all__ = [
    "InvalidSensorsError",
    "SensorLimits",
    "SENSOR_TRACKS",
    "DEFAULT_SENSOR_TRACK",
    "CAMERA_TYPES",
    "ALLOWED_TYPES",
    "SENSOR_ICONS",
    "LEADERBOARD_1_0_SENSOR_OVERRIDES",
    "apply_sensor_overrides",
    "get_sensor_limits",
    "validate_sensors",
    "sensor_icons",
]


class InvalidSensorsError(ValueError):
    """The agent's sensor list breaks the limits; the message says which sensor and field."""


CAMERA_TYPES: tuple[str, ...] = (
    "sensor.camera.rgb",
    "sensor.camera.depth",
    "sensor.camera.semantic_segmentation",
)
ALLOWED_TYPES: tuple[str, ...] = CAMERA_TYPES + (
    "sensor.lidar.ray_cast",
    "sensor.other.gnss",
    "sensor.other.imu",
    "sensor.speedometer",
)

SENSOR_ICONS: dict[str, str] = {
    "sensor.camera.rgb": "carla_camera",
    "sensor.camera.depth": "carla_camera",
    "sensor.camera.semantic_segmentation": "carla_camera",
    "sensor.lidar.ray_cast": "carla_lidar",
    "sensor.other.gnss": "carla_gnss",
    "sensor.other.imu": "carla_imu",
    "sensor.speedometer": "carla_speedometer",
}
"""Type → the icon name the leaderboard writes in the results file's ``sensors`` list."""

LEADERBOARD_1_0_SENSOR_OVERRIDES: dict[str, dict[str, float | int]] = {
    "sensor.camera.rgb": {
        "lens_circle_multiplier": 3.0,
        "lens_circle_falloff": 3.0,
        "chromatic_aberration_intensity": 0.5,
        "chromatic_aberration_offset": 0.0,
    },
    "sensor.lidar.ray_cast": {
        "range": 85.0,
        "rotation_frequency": 10.0,
        "channels": 64,
        "upper_fov": 10.0,
        "lower_fov": -30.0,
        "points_per_second": 600000,
        "atmosphere_attenuation_rate": 0.004,
        "dropoff_general_rate": 0.45,
        "dropoff_intensity_limit": 0.8,
        "dropoff_zero_intensity": 0.4,
    },
    "sensor.other.gnss": {
        "noise_alt_stddev": 0.000005,
        "noise_lat_stddev": 0.000005,
        "noise_lon_stddev": 0.000005,
        "noise_alt_bias": 0.0,
        "noise_lat_bias": 0.0,
        "noise_lon_bias": 0.0,
    },
    "sensor.other.imu": {
        "noise_accel_stddev_x": 0.001,
        "noise_accel_stddev_y": 0.001,
        "noise_accel_stddev_z": 0.015,
        "noise_gyro_stddev_x": 0.001,
        "noise_gyro_stddev_y": 0.001,
        "noise_gyro_stddev_z": 0.001,
    },
}
"""Sensor type → the blueprint attributes leaderboard 1.0 forces on it (source:
carla-simulator/leaderboard, branch ``leaderboard-1.0``,
``leaderboard/autoagents/agent_wrapper.py``, ``AgentWrapper.setup_sensors``;
units: m, Hz, deg, points/s, 1/m; GNSS lat/lon noise in deg, alt in m; IMU
accelerometer noise in m/s², gyroscope in rad/s). Depth and semantic cameras
are not leaderboard-1.0 sensors and get nothing."""

_MOUNT_POSITION = ("x", "y", "z")
_MOUNT_ROTATION = ("roll", "pitch", "yaw")


@dataclass(frozen=True)
class SensorLimits:
    """Limits of one track. ``max_per_type`` caps non-camera types; all camera
    types together are capped by ``max_cameras``."""

    name: str
    max_cameras: int
    max_per_type: Mapping[str, int] = field(
        default_factory=lambda: {
            "sensor.lidar.ray_cast": 1,
            "sensor.other.gnss": 1,
            "sensor.other.imu": 1,
            "sensor.speedometer": 1,
        }
    )
    max_mount_radius_m: float = 3.0
    """Largest allowed distance [m] of a mount from the vehicle origin."""
    overrides: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    """Sensor type → attributes forced on every sensor of that type (the agent's values replaced)."""


SENSOR_TRACKS: dict[str, SensorLimits] = {
    "lb1": SensorLimits(name="lb1", max_cameras=4, overrides=LEADERBOARD_1_0_SENSOR_OVERRIDES),
    "letfuser": SensorLimits(name="letfuser", max_cameras=6),
}
"""Named sensor tracks: ``"lb1"`` (leaderboard 1.0 limits and sensor settings) and
``"letfuser"`` (6 cameras, for the LeTFuser 3 RGB + 3 depth rig; the agent's
sensor attributes as given)."""

DEFAULT_SENSOR_TRACK = "lb1"


def get_sensor_limits(track: str | SensorLimits) -> SensorLimits:
    """The limits for ``track`` (a name in :data:`SENSOR_TRACKS` or limits as they are)."""
    if isinstance(track, SensorLimits):
        return track
    try:
        return SENSOR_TRACKS[track]
    except (KeyError, TypeError):
        valid = ", ".join(sorted(SENSOR_TRACKS))
        raise ValueError(f"unknown sensor track {track!r}; valid tracks: {valid}") from None


def _is_number(value: Any) -> bool:
    return (
        isinstance(value, (int, float))
        and not isinstance(value, bool)
        and not math.isnan(float(value))
        and not math.isinf(float(value))
    )


def _label(position: int, sensor: Mapping[str, Any]) -> str:
    sid = sensor.get("id")
    stype = sensor.get("type")
    name = f"sensor {sid!r}" if isinstance(sid, str) and sid else f"sensor #{position}"
    return f"{name} ({stype})" if isinstance(stype, str) else name


def validate_sensors(
    sensors: Sequence[Mapping[str, Any]],
    track: str | SensorLimits = DEFAULT_SENSOR_TRACK,
    *,
    agent_track: Any = None,
) -> list[dict[str, Any]]:
    """Check ``sensors`` against ``track``'s limits; return validated copies.

    The copies fill the optional mount fields the leaderboard does not need
    (a speedometer's mount, a gnss's rotation) with 0.0, take the track's
    ``overrides`` (:func:`apply_sensor_overrides`) and keep every other key
    as given. ``agent_track`` is the agent's ``track`` attribute
    (``letfuser_bench.agents.base.Track``); anything but ``SENSORS`` is rejected, as this
    benchmark has no MAP track. Raises :class:`InvalidSensorsError`.
    """
    limits = get_sensor_limits(track)
    if agent_track is not None:
        value = getattr(agent_track, "value", agent_track)
        if value != "SENSORS":
            raise InvalidSensorsError(
                f"agent track {value!r} is not supported: only the SENSORS track exists here"
            )
    if isinstance(sensors, (str, bytes, Mapping)) or not isinstance(sensors, Sequence):
        raise InvalidSensorsError(f"sensors() must return a list of dicts, got {type(sensors).__name__}")

    seen_ids: dict[str, int] = {}
    counts: dict[str, list[str]] = {}
    validated: list[dict[str, Any]] = []
    for position, sensor in enumerate(sensors):
        if not isinstance(sensor, Mapping):
            raise InvalidSensorsError(f"sensor #{position}: must be a dict, got {type(sensor).__name__}")
        label = _label(position, sensor)
        sid = sensor.get("id")
        if not isinstance(sid, str) or not sid:
            raise InvalidSensorsError(f"{label}: field 'id' must be a non-empty string, got {sid!r}")
        if sid in seen_ids:
            raise InvalidSensorsError(
                f"{label}: field 'id' duplicates sensor #{seen_ids[sid]}; sensor ids must be unique"
            )
        seen_ids[sid] = position
        stype = sensor.get("type")
        if stype not in ALLOWED_TYPES:
            raise InvalidSensorsError(
                f"{label}: field 'type' {stype!r} is not allowed; allowed types: {', '.join(ALLOWED_TYPES)}"
            )

        copy = dict(sensor)
        if stype == "sensor.speedometer":
            required: tuple[str, ...] = ()
            optional = _MOUNT_POSITION + _MOUNT_ROTATION
        elif stype == "sensor.other.gnss":
            required, optional = _MOUNT_POSITION, _MOUNT_ROTATION
        else:
            required, optional = _MOUNT_POSITION + _MOUNT_ROTATION, ()
        for key in required:
            if key not in sensor:
                raise InvalidSensorsError(f"{label}: missing mount field '{key}' [{_unit(key)}]")
        for key in required + optional:
            if key in sensor and not _is_number(sensor[key]):
                raise InvalidSensorsError(
                    f"{label}: field '{key}' must be a finite number [{_unit(key)}], got {sensor[key]!r}"
                )
            copy.setdefault(key, 0.0)
        radius = math.sqrt(sum(float(copy[k]) ** 2 for k in _MOUNT_POSITION))
        if radius > limits.max_mount_radius_m:
            raise InvalidSensorsError(
                f"{label}: mount (x, y, z) is {radius:.2f} m from the vehicle origin; "
                f"at most {limits.max_mount_radius_m:g} m allowed"
            )

        if stype in CAMERA_TYPES:
            for key in ("width", "height"):
                value = sensor.get(key)
                if not _is_number(value) or float(value) != int(value) or int(value) <= 0:
                    raise InvalidSensorsError(f"{label}: field '{key}' must be a positive integer [px], got {value!r}")
                copy[key] = int(value)
            fov = sensor.get("fov")
            if not _is_number(fov) or not 0.0 < float(fov) < 180.0:
                raise InvalidSensorsError(f"{label}: field 'fov' must be a number in (0, 180) [deg], got {fov!r}")
            counts.setdefault("camera", []).append(sid)
        else:
            counts.setdefault(stype, []).append(sid)
        validated.append(apply_sensor_overrides(copy, limits))

    cameras = counts.get("camera", [])
    if len(cameras) > limits.max_cameras:
        relaxed = [t.name for t in SENSOR_TRACKS.values() if t.max_cameras >= len(cameras)]
        hint = f" (track {relaxed[0]!r} allows {SENSOR_TRACKS[relaxed[0]].max_cameras})" if relaxed else ""
        raise InvalidSensorsError(
            f"too many cameras: {len(cameras)} requested ({', '.join(cameras)}); "
            f"track {limits.name!r} allows at most {limits.max_cameras}{hint}"
        )
    for stype, ids in counts.items():
        if stype == "camera":
            continue
        cap = limits.max_per_type.get(stype)
        if cap is not None and len(ids) > cap:
            raise InvalidSensorsError(
                f"too many {stype}: {len(ids)} requested ({', '.join(ids)}); at most {cap} allowed"
            )
    _check_renderable(validated)
    return validated


def apply_sensor_overrides(sensor: Mapping[str, Any], track: str | SensorLimits) -> dict[str, Any]:
    """A copy of ``sensor`` with ``track``'s forced attributes for its type (as the leaderboard's wrapper)."""
    limits = get_sensor_limits(track)
    return {**sensor, **limits.overrides.get(str(sensor.get("type")), {})}


def _check_renderable(sensors: Sequence[Mapping[str, Any]]) -> None:
    """InvalidSensorsError if the simulator's spec parser refuses a sensor (size, channels, rates)."""
    from letfuser_bench.envs.sensors.specs import SensorSpecError, parse_sensor_specs

    try:
        parse_sensor_specs(sensors)
    except SensorSpecError as exc:
        raise InvalidSensorsError(f"the simulator cannot provide it: {exc}") from None


def _unit(key: str) -> str:
    return "m" if key in _MOUNT_POSITION else "deg"


def sensor_icons(sensors: Sequence[Mapping[str, Any]]) -> list[str]:
    """The results file's ``sensors`` entry: one leaderboard icon name per sensor."""
    return [SENSOR_ICONS[str(s["type"])] for s in sensors]
