"""LeTFuser's sensor rig and its 160×768 left | front | right strip: the one home of both.

The rig (``x13_agent.sensors()`` in ``pagand/e2etransfuser``): rgb and depth
cameras at (1.3, 0, 2.3) m, yaw −60 / 0 / +60 deg, 320×160 px, fov 60, plus
gnss, imu and speedometer. The 960-px strip of the three cameras is
centre-cropped to 768 px: the left camera keeps its right 224 columns, the
front all 320, the right camera its left 224.

:class:`CameraRig` holds that geometry; the LeTFuser agent
(``letfuser_bench.agents.letfuser``), the environment's default observation and
the data collection all read it from here, and build their strips with
:func:`rgb_strip`, :func:`depth_strip` and :func:`semantic_strip`.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from letfuser_bench.envs.sensors.carla_format import decode_depth, decode_semantic
from letfuser_bench.envs.sensors.specs import SensorSpec, parse_sensor_specs

__all__ = [
    "CameraRig",
    "DEFAULT_RIG",
    "CAMERA_POSITIONS",
    "LETFUSER_CAMERA_WIDTH",
    "LETFUSER_CAMERA_HEIGHT",
    "LETFUSER_FOV",
    "LETFUSER_STRIP_WIDTH",
    "LETFUSER_SIDES",
    "LETFUSER_RIG_DICTS",
    "LETFUSER_RIG",
    "LETFUSER_RIG_WITH_SEMANTICS_DICTS",
    "LETFUSER_RIG_WITH_SEMANTICS",
    "letfuser_camera_dicts",
    "letfuser_sensor_dicts",
    "rig_cameras",
    "strip_crop",
    "strip_columns",
    "rgb_strip",
    "depth_strip",
    "semantic_strip",
    "build_strip",
    "strips_from_input_data",
]

CAMERA_POSITIONS: tuple[str, ...] = ("left", "front", "right")
"""Camera order in the strip."""


@dataclass(frozen=True)
class CameraRig:
    """Geometry of the three-camera rig.

    Attributes:
        x, y, z: camera mount in the vehicle frame [m] (x forward, y right, z up).
        yaw: yaw of the side cameras [deg]; left −yaw, front 0, right +yaw.
        width, height: camera image size [px].
        fov: horizontal field of view [deg].
        strip_width: width of the centre-cropped left | front | right strip [px].
    """

    x: float = 1.3
    y: float = 0.0
    z: float = 2.3
    yaw: float = 60.0
    width: int = 320
    height: int = 160
    fov: float = 60.0
    strip_width: int = 768

    @property
    def focal_length(self) -> float:
        """Focal length of each camera [px] (square pixels): ``width / (2 tan(fov / 2))``."""
        return self.width / (2.0 * math.tan(math.radians(self.fov) / 2.0))

    @property
    def side_keep(self) -> int:
        """Columns kept from each side camera [px] (224 for the default rig)."""
        return self.width - strip_crop(self.width, self.strip_width)

    def yaw_of(self, position: str) -> float:
        """Yaw of a camera [deg]: left −yaw, front 0, right +yaw."""
        return {"left": -self.yaw, "front": 0.0, "right": self.yaw}[position]

    def sides(self) -> tuple[tuple[str, float], ...]:
        """(position, yaw [deg]) of each camera in strip order."""
        return tuple((p, self.yaw_of(p)) for p in CAMERA_POSITIONS)


DEFAULT_RIG = CameraRig()
"""The published rig."""

LETFUSER_CAMERA_WIDTH: int = DEFAULT_RIG.width
LETFUSER_CAMERA_HEIGHT: int = DEFAULT_RIG.height
LETFUSER_FOV: float = DEFAULT_RIG.fov
LETFUSER_STRIP_WIDTH: int = DEFAULT_RIG.strip_width
#: (side name, yaw [deg]) in strip order
LETFUSER_SIDES: tuple[tuple[str, float], ...] = DEFAULT_RIG.sides()
_PREFIXES = {"rgb": "rgb", "depth": "depth", "semantic_segmentation": "semantics"}


def letfuser_camera_dicts(kind: str, prefix: str | None = None, rig: CameraRig = DEFAULT_RIG) -> list[dict[str, Any]]:
    """The three cameras of one kind ('rgb', 'depth', 'semantic_segmentation'), ids ``<prefix>_<side>``."""
    prefix = prefix or _PREFIXES[kind]
    return [
        {"type": f"sensor.camera.{kind}", "x": rig.x, "y": rig.y, "z": rig.z, "roll": 0.0, "pitch": 0.0,
         "yaw": yaw, "width": rig.width, "height": rig.height, "fov": rig.fov, "id": f"{prefix}_{side}"}
        for side, yaw in rig.sides()
    ]


_OTHERS: tuple[dict[str, Any], ...] = (
    {"type": "sensor.other.gnss", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
     "sensor_tick": 0.01, "id": "gps"},
    {"type": "sensor.other.imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
     "sensor_tick": 0.05, "id": "imu"},
    {"type": "sensor.speedometer", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
     "reading_frequency": 20, "id": "speed"},
)


def letfuser_sensor_dicts(rig: CameraRig = DEFAULT_RIG, semantics: bool = False) -> list[dict[str, Any]]:
    """The rig as leaderboard sensor dicts (fresh copies): 3 rgb + 3 depth cameras
    (+ 3 semantic cameras ``semantics_<side>`` with ``semantics``), then gps, imu, speed.

    Six cameras exceed leaderboard 1.0's limit of four; the benchmark admits them
    through a relaxed track limit.
    """
    kinds = ("rgb", "depth", "semantic_segmentation") if semantics else ("rgb", "depth")
    cameras = [d for kind in kinds for d in letfuser_camera_dicts(kind, rig=rig)]
    return cameras + [dict(d) for d in _OTHERS]


#: What the LeTFuser agent's ``sensors()`` returns: 3 rgb + 3 depth cameras, gps, imu, speed.
LETFUSER_RIG_DICTS: tuple[dict[str, Any], ...] = tuple(letfuser_sensor_dicts())
LETFUSER_RIG: tuple[SensorSpec, ...] = parse_sensor_specs(LETFUSER_RIG_DICTS)
#: Data-collection variant: adds 3 semantic cameras ``semantics_<side>`` (same render passes).
LETFUSER_RIG_WITH_SEMANTICS_DICTS: tuple[dict[str, Any], ...] = tuple(letfuser_sensor_dicts(semantics=True))
LETFUSER_RIG_WITH_SEMANTICS: tuple[SensorSpec, ...] = parse_sensor_specs(LETFUSER_RIG_WITH_SEMANTICS_DICTS)


def strip_crop(width: int = LETFUSER_CAMERA_WIDTH, strip_width: int = LETFUSER_STRIP_WIDTH) -> int:
    """Columns dropped from the outer side of each side camera (96 for 3×320 → 768)."""
    excess = 3 * width - strip_width
    if excess < 0 or excess % 2 or excess // 2 > width:
        raise ValueError(f"cannot centre-crop 3 x {width} px to {strip_width}")
    return excess // 2


def strip_columns(rig: CameraRig = DEFAULT_RIG, prefixes: tuple[str, ...] = ("rgb", "depth", "semantics")
                  ) -> dict[str, tuple[int, int]]:
    """The pixel columns ``(lo, hi)`` (``hi`` excluded) of each ``<prefix>_<side>`` camera that
    the strip keeps: the left camera's right part, all of the front, the right camera's left part
    (for :meth:`SensorSuite.render_cameras`, which then draws only those)."""
    c = strip_crop(rig.width, rig.strip_width)
    keep = {"left": (c, rig.width), "front": (0, rig.width), "right": (0, rig.width - c)}
    return {f"{p}_{side}": keep[side] for p in prefixes for side in CAMERA_POSITIONS}


def rig_cameras(input_data: Mapping[str, tuple[int, Any]], kind: str,
                rig: CameraRig = DEFAULT_RIG) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The (left, front, right) ``(height, width, 4)`` uint8 BGRA images of the ``<kind>_<side>``
    cameras in a leaderboard ``input_data`` dict; KeyError / ValueError naming the sensor id."""
    images = []
    for side in CAMERA_POSITIONS:
        sensor_id = f"{kind}_{side}"
        try:
            image = np.asarray(input_data[sensor_id][1])
        except KeyError:
            raise KeyError(f"input_data lacks sensor {sensor_id!r}") from None
        if image.shape != (rig.height, rig.width, 4) or image.dtype != np.uint8:
            raise ValueError(f"{sensor_id}: expected a {rig.height}x{rig.width}x4 uint8 BGRA image, "
                             f"got {image.shape} {image.dtype}")
        images.append(image)
    return images[0], images[1], images[2]


def _crops(left: np.ndarray, front: np.ndarray, right: np.ndarray, strip_width: int) -> list[np.ndarray]:
    """The three views kept in the strip (left's right part, front, right's left part)."""
    if not (left.shape == front.shape == right.shape):
        raise ValueError(f"camera images differ in shape: {left.shape}, {front.shape}, {right.shape}")
    c = strip_crop(front.shape[1], strip_width)
    return [left[:, c:], front, right[:, : right.shape[1] - c]]


def rgb_strip(left: np.ndarray, front: np.ndarray, right: np.ndarray,
              strip_width: int = LETFUSER_STRIP_WIDTH) -> np.ndarray:
    """(H, 768, 3) RGB uint8 strip from (H, W, 4) BGRA camera data or (H, W, 3) RGB arrays."""
    arrs = [np.asarray(a) for a in (left, front, right)]
    for a in arrs:
        if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4):
            raise ValueError(f"rgb camera image must be (H, W, 4) BGRA or (H, W, 3) RGB uint8, got {a.dtype} {a.shape}")
    parts = [cv2.cvtColor(np.ascontiguousarray(a), cv2.COLOR_BGRA2RGB) if a.shape[2] == 4 else a
             for a in _crops(*arrs, strip_width)]
    return np.concatenate(parts, axis=1)


def _channel_strip(views: tuple[np.ndarray, ...], strip_width: int, decode: Any, dtype: type,
                   what: str) -> np.ndarray:
    """(H, strip_width) strip of one value per pixel: CARLA BGRA camera images go through
    ``decode``, (H, W) arrays of values are cast to ``dtype``; ``what`` names the kind in errors."""
    parts = []
    for a in _crops(*(np.asarray(v) for v in views), strip_width):
        if a.ndim == 3 and a.dtype == np.uint8 and a.shape[2] in (3, 4):
            parts.append(decode(a))
        elif a.ndim == 2:
            parts.append(a.astype(dtype, copy=False))
        else:
            raise ValueError(f"{what} image must be (H, W, 4) uint8 BGRA or (H, W) values, got {a.dtype} {a.shape}")
    return np.concatenate(parts, axis=1)


def depth_strip(left: np.ndarray, front: np.ndarray, right: np.ndarray,
                strip_width: int = LETFUSER_STRIP_WIDTH) -> np.ndarray:
    """(H, 768) float32 depth [m] from (H, W, 4) uint8 CARLA-encoded depth or (H, W) float metres."""
    return _channel_strip((left, front, right), strip_width, decode_depth, np.float32, "depth")


def semantic_strip(left: np.ndarray, front: np.ndarray, right: np.ndarray,
                   strip_width: int = LETFUSER_STRIP_WIDTH) -> np.ndarray:
    """(H, 768) uint8 tags from (H, W, 4) BGRA CARLA semantic images (tag in R) or (H, W) tags."""
    return _channel_strip((left, front, right), strip_width, decode_semantic, np.uint8, "semantic")


_BUILDERS = {"rgb": rgb_strip, "depth": depth_strip, "semantic": semantic_strip,
             "semantic_segmentation": semantic_strip}


def build_strip(kind: str, left: np.ndarray, front: np.ndarray, right: np.ndarray) -> np.ndarray:
    """Dispatch to :func:`rgb_strip`, :func:`depth_strip` or :func:`semantic_strip` by ``kind``."""
    if kind not in _BUILDERS:
        raise ValueError(f"unknown strip kind {kind!r}; use one of {sorted(_BUILDERS)}")
    return _BUILDERS[kind](left, front, right)


def strips_from_input_data(input_data: Mapping[str, tuple[int, Any]],
                           prefixes: Mapping[str, str] | None = None) -> dict[str, np.ndarray]:
    """Strips of every kind present in a leaderboard ``input_data`` dict.

    ``prefixes`` maps kind → id prefix (default rgb → 'rgb', depth → 'depth',
    semantic → 'semantics'); a kind is built when its three ``<prefix>_<side>`` ids are present.
    """
    prefixes = dict(prefixes or {"rgb": "rgb", "depth": "depth", "semantic": "semantics"})
    out = {}
    for kind, prefix in prefixes.items():
        ids = [f"{prefix}_{side}" for side, _ in LETFUSER_SIDES]
        if all(i in input_data for i in ids):
            out[kind] = build_strip(kind, *(input_data[i][1] for i in ids))
    return out
