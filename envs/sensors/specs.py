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

Beyond type, pose and size, the specs model the CARLA blueprint attributes
the leaderboard-1.0 agent wrapper sets (see
:data:`letfuser_bench.sensor_limits.LEADERBOARD_1_0_SENSOR_OVERRIDES`): the
rgb lens (``lens_circle_multiplier``, ``lens_circle_falloff``,
``chromatic_aberration_intensity``, ``chromatic_aberration_offset``), the
lidar's ``atmosphere_attenuation_rate`` and ``dropoff_*`` model, and the GNSS
and IMU ``noise_*`` attributes. Their defaults are CARLA's blueprint defaults,
except the lidar drop-off, which defaults to off (CARLA's blueprint: 0.45,
0.8, 0.4) so that a lidar given without those attributes keeps its
drop-off-free output; the ``lb1`` track sets CARLA's values.
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields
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
#: rgb-camera lens attributes (CARLA ``sensor.camera.rgb``); on depth / semantic cameras they stay unmodelled extras
LENS_FIELDS = ("lens_circle_multiplier", "lens_circle_falloff", "chromatic_aberration_intensity",
               "chromatic_aberration_offset")
LIDAR_MODEL_FIELDS = ("atmosphere_attenuation_rate", "dropoff_general_rate", "dropoff_intensity_limit",
                      "dropoff_zero_intensity")
GNSS_NOISE_FIELDS = ("noise_lat_stddev", "noise_lon_stddev", "noise_alt_stddev",
                     "noise_lat_bias", "noise_lon_bias", "noise_alt_bias")
IMU_NOISE_FIELDS = ("noise_accel_stddev_x", "noise_accel_stddev_y", "noise_accel_stddev_z",
                    "noise_gyro_stddev_x", "noise_gyro_stddev_y", "noise_gyro_stddev_z",
                    "noise_gyro_bias_x", "noise_gyro_bias_y", "noise_gyro_bias_z")
LENS_CIRCLE_RANGE = (0.0, 10.0)
"""CARLA's documented range of ``lens_circle_multiplier`` and ``lens_circle_falloff``."""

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
    """A pinhole camera: ``width`` × ``height`` px, horizontal ``fov`` [deg].

    The lens attributes (CARLA defaults; applied to rgb images only, see
    :mod:`letfuser_bench.envs.sensors.lens`): ``lens_circle_multiplier`` and
    ``lens_circle_falloff`` (vignetting, both in [0, 10]),
    ``chromatic_aberration_intensity`` (UE ``SceneFringeIntensity``, >= 0) and
    ``chromatic_aberration_offset`` (normalised start radius, [0, 1]).
    """

    id: str
    type: str
    mount: Mount
    width: int
    height: int
    fov: float
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    lens_circle_multiplier: float = 0.0
    lens_circle_falloff: float = 5.0
    chromatic_aberration_intensity: float = 0.0
    chromatic_aberration_offset: float = 0.0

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
    """``sensor.lidar.ray_cast`` with CARLA 0.9.10 defaults (drop-off off, see the module docstring).

    Attributes:
        channels: number of lasers; range: max distance [m];
        points_per_second: total points per second over all lasers;
        rotation_frequency: sweeps per second [Hz];
        upper_fov, lower_fov: elevation of the highest / lowest laser [deg];
        atmosphere_attenuation_rate: intensity = exp(−rate · distance) [1/m];
        dropoff_general_rate: share of rays dropped at random, in [0, 1];
        dropoff_intensity_limit: intensity above which no hit is dropped, in [0, 1];
        dropoff_zero_intensity: probability of dropping a hit of intensity 0, in [0, 1].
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
    atmosphere_attenuation_rate: float = 0.004
    dropoff_general_rate: float = 0.0
    dropoff_intensity_limit: float = 0.8
    dropoff_zero_intensity: float = 0.0


@dataclass(frozen=True)
class GnssSpec:
    """``sensor.other.gnss``: [lat, lon, alt] of the mount point.

    Noise as CARLA's ``AGnssSensor``: each reading adds ``bias + N(0, stddev)``
    per component (lat, lon [deg], alt [m]); CARLA's defaults are all 0.
    """

    id: str
    mount: Mount
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    type: str = GNSS_TYPE
    noise_lat_stddev: float = 0.0
    noise_lon_stddev: float = 0.0
    noise_alt_stddev: float = 0.0
    noise_lat_bias: float = 0.0
    noise_lon_bias: float = 0.0
    noise_alt_bias: float = 0.0

    @property
    def noise_stddev(self) -> tuple[float, float, float]:
        """(lat [deg], lon [deg], alt [m]) standard deviations."""
        return (self.noise_lat_stddev, self.noise_lon_stddev, self.noise_alt_stddev)

    @property
    def noise_bias(self) -> tuple[float, float, float]:
        """(lat [deg], lon [deg], alt [m]) biases."""
        return (self.noise_lat_bias, self.noise_lon_bias, self.noise_alt_bias)


@dataclass(frozen=True)
class ImuSpec:
    """``sensor.other.imu``: [ax, ay, az, gx, gy, gz, compass] in the sensor frame.

    Noise as CARLA's ``AInertialMeasurementUnit``: accelerometer ``+ N(0,
    noise_accel_stddev_*)`` [m/s²], gyroscope ``+ noise_gyro_bias_* + N(0,
    noise_gyro_stddev_*)`` [rad/s], compass noise-free; CARLA's defaults are all 0.
    """

    id: str
    mount: Mount
    extra: tuple[tuple[str, Any], ...] = field(default=(), compare=False)
    type: str = IMU_TYPE
    noise_accel_stddev_x: float = 0.0
    noise_accel_stddev_y: float = 0.0
    noise_accel_stddev_z: float = 0.0
    noise_gyro_stddev_x: float = 0.0
    noise_gyro_stddev_y: float = 0.0
    noise_gyro_stddev_z: float = 0.0
    noise_gyro_bias_x: float = 0.0
    noise_gyro_bias_y: float = 0.0
    noise_gyro_bias_z: float = 0.0

    @property
    def accel_stddev(self) -> tuple[float, float, float]:
        """Accelerometer noise (x, y, z) [m/s²]."""
        return (self.noise_accel_stddev_x, self.noise_accel_stddev_y, self.noise_accel_stddev_z)

    @property
    def gyro_stddev(self) -> tuple[float, float, float]:
        """Gyroscope noise (x, y, z) [rad/s]."""
        return (self.noise_gyro_stddev_x, self.noise_gyro_stddev_y, self.noise_gyro_stddev_z)

    @property
    def gyro_bias(self) -> tuple[float, float, float]:
        """Gyroscope bias (x, y, z) [rad/s]."""
        return (self.noise_gyro_bias_x, self.noise_gyro_bias_y, self.noise_gyro_bias_z)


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
    "sensor.camera.rgb": {"type", "id", *MOUNT_FIELDS, "width", "height", "fov", *LENS_FIELDS},
    LIDAR_TYPE: {"type", "id", *MOUNT_FIELDS, "channels", "range", "points_per_second",
                 "rotation_frequency", "upper_fov", "lower_fov", *LIDAR_MODEL_FIELDS},
    GNSS_TYPE: {"type", "id", *MOUNT_FIELDS, *GNSS_NOISE_FIELDS},
    IMU_TYPE: {"type", "id", *MOUNT_FIELDS, *IMU_NOISE_FIELDS},
    SPEEDOMETER_TYPE: {"type", "id", *MOUNT_FIELDS},
}


def _bounded(d: Mapping, key: str, sid: str, stype: str, default: float, lo: float,
             hi: float = math.inf) -> float:
    """An optional number in [lo, hi] (``default`` when absent)."""
    v = _real(d, key, sid, stype, default)
    if not lo <= v <= hi:
        span = f"in [{lo:g}, {hi:g}]" if math.isfinite(hi) else f">= {lo:g}"
        raise _err(sid, stype, key, f"must be {span}, got {v}")
    return v


def _model_fields(d: Mapping, cls: type, names: tuple[str, ...], sid: str, stype: str,
                  bounds: Mapping[str, tuple[float, float]]) -> dict[str, float]:
    """The modelled optional attributes ``names`` of ``cls``, defaulting to the dataclass defaults."""
    defaults = {f.name: f.default for f in fields(cls)}
    return {k: _bounded(d, k, sid, stype, defaults[k], *bounds.get(k, (-math.inf, math.inf))) for k in names}


_UNIT = (0.0, 1.0)
_NON_NEGATIVE = (0.0, math.inf)
_LENS_BOUNDS = {"lens_circle_multiplier": LENS_CIRCLE_RANGE, "lens_circle_falloff": LENS_CIRCLE_RANGE,
                "chromatic_aberration_intensity": _NON_NEGATIVE, "chromatic_aberration_offset": _UNIT}
_LIDAR_BOUNDS = {"atmosphere_attenuation_rate": _NON_NEGATIVE, "dropoff_general_rate": _UNIT,
                 "dropoff_intensity_limit": _UNIT, "dropoff_zero_intensity": _UNIT}
_NOISE_BOUNDS = {k: _NON_NEGATIVE for k in (*GNSS_NOISE_FIELDS, *IMU_NOISE_FIELDS) if "stddev" in k}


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
        if stype == "sensor.camera.rgb":
            lens = _model_fields(d, CameraSpec, LENS_FIELDS, sid, stype, _LENS_BOUNDS)
            return CameraSpec(sid_raw, stype, mount, width, height, fov, _extra(d, _KNOWN[stype], sid, stype), **lens)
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
        model = _model_fields(d, LidarSpec, LIDAR_MODEL_FIELDS, sid, stype, _LIDAR_BOUNDS)
        return LidarSpec(sid_raw, mount, channels, rng, pps, rot, up, low, _extra(d, _KNOWN[LIDAR_TYPE], sid, stype),
                         **model)
    if stype == GNSS_TYPE:
        noise = _model_fields(d, GnssSpec, GNSS_NOISE_FIELDS, sid, stype, _NOISE_BOUNDS)
        return GnssSpec(sid_raw, _mount(d, sid, stype, True), _extra(d, _KNOWN[GNSS_TYPE], sid, stype), **noise)
    if stype == IMU_TYPE:
        noise = _model_fields(d, ImuSpec, IMU_NOISE_FIELDS, sid, stype, _NOISE_BOUNDS)
        return ImuSpec(sid_raw, _mount(d, sid, stype, True), _extra(d, _KNOWN[IMU_TYPE], sid, stype), **noise)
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
        d.update(_non_default(spec, LENS_FIELDS))
    elif isinstance(spec, LidarSpec):
        d.update(channels=spec.channels, range=spec.range, points_per_second=spec.points_per_second,
                 rotation_frequency=spec.rotation_frequency, upper_fov=spec.upper_fov, lower_fov=spec.lower_fov)
        d.update(_non_default(spec, LIDAR_MODEL_FIELDS))
    elif isinstance(spec, GnssSpec):
        d.update(_non_default(spec, GNSS_NOISE_FIELDS))
    elif isinstance(spec, ImuSpec):
        d.update(_non_default(spec, IMU_NOISE_FIELDS))
    d.update(dict(spec.extra))
    return d


def _non_default(spec: SensorSpec, names: tuple[str, ...]) -> dict[str, float]:
    """The modelled attributes of ``spec`` that differ from their defaults (a default-only spec adds none)."""
    defaults = {f.name: f.default for f in fields(spec)}
    return {k: getattr(spec, k) for k in names if getattr(spec, k) != defaults[k]}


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
