"""Sensor specifications: parse and validate leaderboard-style sensor dicts.

An agent's ``sensors()`` returns a list of dicts such as::

    {'type': 'sensor.camera.rgb', 'id': 'rgb_front',
     'x': 1.3, 'y': 0.0, 'z': 2.3, 'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0,
     'width': 320, 'height': 160, 'fov': 60}

:func:`parse_sensor_specs` turns such a list into frozen dataclasses, or
raises :class:`SensorSpecError` naming the sensor and the field at fault.
Mounts are in the vehicle frame (x forward, y right, z up [m]; roll, pitch,
yaw [deg]).

Supported types: ``sensor.camera.rgb``, ``sensor.camera.depth``,
``sensor.camera.semantic_segmentation``, ``sensor.lidar.ray_cast`` (rendered
from depth, see :mod:`letfuser_bench.envs.sensors.lidar`), ``sensor.other.gnss``,
``sensor.other.imu``, ``sensor.speedometer``.
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from numbers import Integral, Real
from typing import Any

from letfuser_bench.envs.sensors.transforms import Mount

__all__ = [
    "SensorSpecError",
    "CameraSpec",
    "LidarSpec",
    "GnssSpec",
    "ImuSpec",
    "SpeedometerSpec",
    "SensorSpec",
    "CAMERA_TYPES",
    "SENSOR_TYPES",
    "MAX_RESOLUTION",
    "parse_sensor_spec",
    "parse_sensor_specs",
    "spec_to_dict",
    "check_sensor_limits",
    "LEADERBOARD_1_0_LIMITS",
]

#: camera type → short kind
CAMERA_TYPES: dict[str, str] = {
    "sensor.camera.rgb": "rgb",
    "sensor.camera.depth": "depth",
    "sensor.camera.semantic_segmentation": "semantic_segmentation",
}
LIDAR_TYPE = "sensor.lidar.ray_cast"
GNSS_TYPE = "sensor.other.gnss"
IMU_TYPE = "sensor.other.imu"
SPEEDOMETER_TYPE = "sensor.speedometer"
SENSOR_TYPES: tuple[str, ...] = (*CAMERA_TYPES, LIDAR_TYPE, GNSS_TYPE, IMU_TYPE, SPEEDOMETER_TYPE)
MAX_RESOLUTION = 4096
MOUNT_FIELDS = ("x", "y", "z", "roll", "pitch", "yaw")

#: Per-type instance limits of the CARLA leaderboard 1.0 ``SENSORS_LIMITS``
#: (depth / semantic cameras are not in the official list; TransFuser-family
#: local evaluations allow them and this table counts them like rgb).
LEADERBOARD_1_0_LIMITS: dict[str, int] = {
    "sensor.camera.rgb": 4,
    "sensor.camera.depth": 4,
    "sensor.camera.semantic_segmentation": 4,
    "sensor.lidar.ray_cast": 1,
    "sensor.other.gnss": 1,
    "sensor.other.imu": 1,
    "sensor.speedometer": 1,
}


class SensorSpecError(ValueError):
    """An invalid sensor dict; the message names the sensor id and the field."""


@dataclass(frozen=True)
class CameraSpec:
    """A pinhole camera: ``width`` × ``height`` px, horizontal ``fov`` [deg]."""

    id: str
    type: str
    mount: Mount
    width: int
    height: int
    fov: float
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)

    @property
    def kind(self) -> str:
        """'rgb', 'depth' or 'semantic_segmentation'."""
        return CAMERA_TYPES[self.type]

    @property
    def render_key(self) -> tuple[Mount, int, int, float]:
        """Cameras with equal keys share one render pass."""
        return (self.mount, self.width, self.height, self.fov)


@dataclass(frozen=True)
class LidarSpec:
    """``sensor.lidar.ray_cast`` with CARLA 0.9.10 defaults.

    Attributes:
        channels: number of lasers; range: max distance [m];
        points_per_second: total points per second over all lasers;
        rotation_frequency: sweeps per second [Hz];
        upper_fov, lower_fov: elevation of the highest / lowest laser [deg].
    """

    id: str
    mount: Mount
    channels: int = 32
    range: float = 10.0
    points_per_second: int = 56000
    rotation_frequency: float = 10.0
    upper_fov: float = 10.0
    lower_fov: float = -30.0
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    type: str = LIDAR_TYPE


@dataclass(frozen=True)
class GnssSpec:
    """``sensor.other.gnss``: [lat, lon, alt] of the mount point."""

    id: str
    mount: Mount
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    type: str = GNSS_TYPE


@dataclass(frozen=True)
class ImuSpec:
    """``sensor.other.imu``: [ax, ay, az, gx, gy, gz, compass] in the sensor frame."""

    id: str
    mount: Mount
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    type: str = IMU_TYPE


@dataclass(frozen=True)
class SpeedometerSpec:
    """``sensor.speedometer``: {'speed': forward speed [m/s]} (no mount needed)."""

    id: str
    mount: Mount = Mount()
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    type: str = SPEEDOMETER_TYPE


SensorSpec = CameraSpec | LidarSpec | GnssSpec | ImuSpec | SpeedometerSpec


def _err(sid: str, stype: str | None, fieldname: str, message: str) -> SensorSpecError:
    what = f"sensor {sid}" + (f" ({stype})" if stype else "")
    return SensorSpecError(f"{what}: field '{fieldname}' {message}")


def _real(d: Mapping, key: str, sid: str, stype: str, default: float | None = None) -> float:
    if key not in d:
        if default is None:
            raise _err(sid, stype, key, "is missing")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, Real):
        raise _err(sid, stype, key, f"must be a number, got {type(v).__name__} {v!r}")
    v = float(v)
    if not math.isfinite(v):
        raise _err(sid, stype, key, f"must be finite, got {v!r}")
    return v


def _int(d: Mapping, key: str, sid: str, stype: str, lo: int, hi: int, default: int | None = None) -> int:
    if key not in d:
        if default is None:
            raise _err(sid, stype, key, "is missing")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, Integral):
        raise _err(sid, stype, key, f"must be an integer in [{lo}, {hi}], got {type(v).__name__} {v!r}")
    v = int(v)
    if not lo <= v <= hi:
        raise _err(sid, stype, key, f"must be an integer in [{lo}, {hi}], got {v}")
    return v


def _mount(d: Mapping, sid: str, stype: str, required: bool) -> Mount:
    vals = [_real(d, k, sid, stype, None if required else 0.0) for k in MOUNT_FIELDS]
    return Mount(*vals)


_KNOWN = {
    "camera": {"type", "id", *MOUNT_FIELDS, "width", "height", "fov"},
    LIDAR_TYPE: {"type", "id", *MOUNT_FIELDS, "channels", "range", "points_per_second",
                 "rotation_frequency", "upper_fov", "lower_fov"},
    GNSS_TYPE: {"type", "id", *MOUNT_FIELDS},
    IMU_TYPE: {"type", "id", *MOUNT_FIELDS},
    SPEEDOMETER_TYPE: {"type", "id", *MOUNT_FIELDS},
}


def _extra(d: Mapping, known: set[str], sid: str, stype: str) -> tuple[tuple[str, Any], ...]:
    """Attributes beyond the modelled ones (e.g. ``sensor_tick``, ``reading_frequency``), kept as given."""
    out = []
    for k in sorted(set(d) - known, key=str):
        if not isinstance(k, str):
            raise _err(sid, stype, repr(k), "is not a string key")
        if k in ("sensor_tick", "reading_frequency"):
            v = _real(d, k, sid, stype)
            if v < 0:
                raise _err(sid, stype, k, f"must be >= 0, got {v}")
        out.append((k, d[k]))
    return tuple(out)


def parse_sensor_spec(d: Mapping[str, Any], index: int | None = None) -> SensorSpec:
    """Validate one sensor dict and return its frozen spec.

    Raises:
        SensorSpecError: unknown type, missing field, wrong field type,
            resolution outside [1, 4096], fov outside (0, 180), bad lidar
            parameters. The message names the sensor id (or its position in
            the list when the id itself is bad) and the field.
    """
    where = f"#{index}" if index is not None else "<unnamed>"
    if not isinstance(d, Mapping):
        raise SensorSpecError(f"sensor {where}: must be a dict, got {type(d).__name__}")
    if "id" not in d:
        raise _err(where, None, "id", "is missing")
    sid_raw = d["id"]
    if not isinstance(sid_raw, str) or not sid_raw.strip():
        raise _err(where, None, "id", f"must be a non-empty string, got {sid_raw!r}")
    sid = repr(sid_raw)
    if "type" not in d:
        raise _err(sid, None, "type", "is missing")
    stype = d["type"]
    if not isinstance(stype, str):
        raise _err(sid, None, "type", f"must be a string, got {type(stype).__name__} {stype!r}")
    if stype not in SENSOR_TYPES:
        raise _err(sid, None, "type", f"unknown sensor type {stype!r}; supported: {', '.join(SENSOR_TYPES)}")

    if stype in CAMERA_TYPES:
        mount = _mount(d, sid, stype, required=True)
        width = _int(d, "width", sid, stype, 1, MAX_RESOLUTION)
        height = _int(d, "height", sid, stype, 1, MAX_RESOLUTION)
        fov = _real(d, "fov", sid, stype)
        if not 0.0 < fov < 180.0:
            raise _err(sid, stype, "fov", f"must be in (0, 180) degrees, got {fov}")
        return CameraSpec(sid_raw, stype, mount, width, height, fov, _extra(d, _KNOWN["camera"], sid, stype))
    if stype == LIDAR_TYPE:
        mount = _mount(d, sid, stype, required=True)
        channels = _int(d, "channels", sid, stype, 1, 256, 32)
        rng = _real(d, "range", sid, stype, 10.0)
        if not 0.0 < rng <= 1000.0:
            raise _err(sid, stype, "range", f"must be in (0, 1000] m, got {rng}")
        pps = _int(d, "points_per_second", sid, stype, 1, 10_000_000, 56000)
        rot = _real(d, "rotation_frequency", sid, stype, 10.0)
        if not 0.0 < rot <= 1000.0:
            raise _err(sid, stype, "rotation_frequency", f"must be in (0, 1000] Hz, got {rot}")
        up = _real(d, "upper_fov", sid, stype, 10.0)
        low = _real(d, "lower_fov", sid, stype, -30.0)
        if not -90.0 <= low < up <= 90.0:
            raise _err(sid, stype, "upper_fov", f"needs -90 <= lower_fov < upper_fov <= 90, got {low}, {up}")
        return LidarSpec(sid_raw, mount, channels, rng, pps, rot, up, low, _extra(d, _KNOWN[LIDAR_TYPE], sid, stype))
    if stype == GNSS_TYPE:
        return GnssSpec(sid_raw, _mount(d, sid, stype, True), _extra(d, _KNOWN[GNSS_TYPE], sid, stype))
    if stype == IMU_TYPE:
        return ImuSpec(sid_raw, _mount(d, sid, stype, True), _extra(d, _KNOWN[IMU_TYPE], sid, stype))
    return SpeedometerSpec(sid_raw, _mount(d, sid, stype, False), _extra(d, _KNOWN[SPEEDOMETER_TYPE], sid, stype))


def parse_sensor_specs(dicts: Iterable[Mapping[str, Any] | SensorSpec]) -> tuple[SensorSpec, ...]:
    """Validate a whole sensor list (dicts or already parsed specs); ids must be unique."""
    if isinstance(dicts, (str, bytes, Mapping)):
        raise SensorSpecError(f"the sensor list must be a list of dicts, got {type(dicts).__name__}")
    out: list[SensorSpec] = []
    seen: dict[str, int] = {}
    for k, d in enumerate(dicts):
        spec = d if isinstance(d, (CameraSpec, LidarSpec, GnssSpec, ImuSpec, SpeedometerSpec)) \
            else parse_sensor_spec(d, k)
        if spec.id in seen:
            raise _err(repr(spec.id), spec.type, "id",
                       f"is a duplicate (sensors #{seen[spec.id]} and #{k} share it)")
        seen[spec.id] = k
        out.append(spec)
    return tuple(out)


def spec_to_dict(spec: SensorSpec) -> dict[str, Any]:
    """The leaderboard-style dict of a spec (inverse of :func:`parse_sensor_spec`)."""
    m = spec.mount
    d: dict[str, Any] = {"type": spec.type, "id": spec.id,
                         "x": m.x, "y": m.y, "z": m.z, "roll": m.roll, "pitch": m.pitch, "yaw": m.yaw}
    if isinstance(spec, CameraSpec):
        d.update(width=spec.width, height=spec.height, fov=spec.fov)
    elif isinstance(spec, LidarSpec):
        d.update(channels=spec.channels, range=spec.range, points_per_second=spec.points_per_second,
                 rotation_frequency=spec.rotation_frequency, upper_fov=spec.upper_fov, lower_fov=spec.lower_fov)
    d.update(dict(spec.extra))
    return d


def check_sensor_limits(
    specs: Iterable[SensorSpec],
    max_per_type: Mapping[str, int] = LEADERBOARD_1_0_LIMITS,
    max_mount_radius: float | None = 3.0,
) -> None:
    """Raise :class:`SensorSpecError` if a type exceeds its count or a mount is too far.

    Args:
        specs: parsed specs.
        max_per_type: allowed instances per sensor type (types absent: unlimited).
        max_mount_radius: largest ``sqrt(x² + y² + z²)`` of a mount [m], or None.
    """
    counts: dict[str, int] = {}
    for s in specs:
        counts[s.type] = counts.get(s.type, 0) + 1
        if max_mount_radius is not None and s.type != SPEEDOMETER_TYPE:
            r = math.sqrt(s.mount.x ** 2 + s.mount.y ** 2 + s.mount.z ** 2)
            if r > max_mount_radius:
                raise _err(repr(s.id), s.type, "x",
                           f"mount (x, y, z) is {r:.2f} m from the vehicle origin; "
                           f"at most {max_mount_radius} m allowed")
    for t, n in counts.items():
        if t in max_per_type and n > max_per_type[t]:
            raise SensorSpecError(f"too many {t}: {n} requested, at most {max_per_type[t]} allowed")
