"""LeTFuser's sensor rig and its 160×768 left | front | right strip.

The rig (``x13_agent.sensors()`` in ``pagand/e2etransfuser``): rgb and depth
cameras at (1.3, 0, 2.3) m, yaw −60 / 0 / +60 deg, 320×160 px, fov 60, plus
imu, gnss and speedometer. The 960-px strip of the three cameras is
centre-cropped to 768 px: the left camera keeps its right 224 columns, the
front all 320, the right camera its left 224.
"""
from __future__ import annotations

from typing import Any, Mapping

import cv2
import numpy as np

from envs.sensors.carla_format import decode_depth
from envs.sensors.specs import SensorSpec, parse_sensor_specs

__all__ = [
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
    "strip_crop",
    "rgb_strip",
    "depth_strip",
    "semantic_strip",
    "build_strip",
    "strips_from_input_data",
]

LETFUSER_CAMERA_WIDTH = 320
LETFUSER_CAMERA_HEIGHT = 160
LETFUSER_FOV = 60.0
LETFUSER_STRIP_WIDTH = 768
#: (side name, yaw [deg]) in strip order
LETFUSER_SIDES: tuple[tuple[str, float], ...] = (("left", -60.0), ("front", 0.0), ("right", 60.0))
_MOUNT = {"x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0}


def letfuser_camera_dicts(kind: str, prefix: str | None = None) -> list[dict[str, Any]]:
    """The three cameras of one kind ('rgb', 'depth', 'semantic_segmentation'), ids ``<prefix>_<side>``."""
    prefix = prefix or {"rgb": "rgb", "depth": "depth", "semantic_segmentation": "semantics"}[kind]
    return [
        {"type": f"sensor.camera.{kind}", **_MOUNT, "yaw": yaw,
         "width": LETFUSER_CAMERA_WIDTH, "height": LETFUSER_CAMERA_HEIGHT, "fov": LETFUSER_FOV,
         "id": f"{prefix}_{side}"}
        for side, yaw in LETFUSER_SIDES
    ]


_OTHERS: list[dict[str, Any]] = [
    {"type": "sensor.other.imu", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
     "sensor_tick": 0.05, "id": "imu"},
    {"type": "sensor.other.gnss", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0,
     "sensor_tick": 0.01, "id": "gps"},
    {"type": "sensor.speedometer", "reading_frequency": 20, "id": "speed"},
]

#: What the LeTFuser agent's ``sensors()`` returns: 3 rgb + 3 depth cameras, imu, gps, speed.
LETFUSER_RIG_DICTS: tuple[dict[str, Any], ...] = tuple(
    letfuser_camera_dicts("rgb") + letfuser_camera_dicts("depth") + _OTHERS
)
LETFUSER_RIG: tuple[SensorSpec, ...] = parse_sensor_specs(LETFUSER_RIG_DICTS)
#: Data-collection variant: adds 3 semantic cameras ``semantics_<side>`` (same render passes).
LETFUSER_RIG_WITH_SEMANTICS_DICTS: tuple[dict[str, Any], ...] = tuple(
    letfuser_camera_dicts("rgb") + letfuser_camera_dicts("depth")
    + letfuser_camera_dicts("semantic_segmentation") + _OTHERS
)
LETFUSER_RIG_WITH_SEMANTICS: tuple[SensorSpec, ...] = parse_sensor_specs(LETFUSER_RIG_WITH_SEMANTICS_DICTS)


def strip_crop(width: int = LETFUSER_CAMERA_WIDTH, strip_width: int = LETFUSER_STRIP_WIDTH) -> int:
    """Columns dropped from the outer side of each side camera (96 for 3×320 → 768)."""
    excess = 3 * width - strip_width
    if excess < 0 or excess % 2 or excess // 2 > width:
        raise ValueError(f"cannot centre-crop 3 x {width} px to {strip_width}")
    return excess // 2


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


def depth_strip(left: np.ndarray, front: np.ndarray, right: np.ndarray,
                strip_width: int = LETFUSER_STRIP_WIDTH) -> np.ndarray:
    """(H, 768) float32 depth [m] from (H, W, 4) uint8 CARLA-encoded depth or (H, W) float metres."""
    parts = []
    for a in _crops(*(np.asarray(a) for a in (left, front, right)), strip_width):
        if a.ndim == 3 and a.dtype == np.uint8 and a.shape[2] in (3, 4):
            parts.append(decode_depth(a))
        elif a.ndim == 2:
            parts.append(a.astype(np.float32, copy=False))
        else:
            raise ValueError(f"depth image must be (H, W, 4) uint8 BGRA or (H, W) metres, got {a.dtype} {a.shape}")
    return np.concatenate(parts, axis=1)


def semantic_strip(left: np.ndarray, front: np.ndarray, right: np.ndarray,
                   strip_width: int = LETFUSER_STRIP_WIDTH) -> np.ndarray:
    """(H, 768) uint8 tags from (H, W, 4) BGRA CARLA semantic images (tag in R) or (H, W) tags."""
    parts = []
    for a in _crops(*(np.asarray(a) for a in (left, front, right)), strip_width):
        if a.ndim == 3 and a.dtype == np.uint8 and a.shape[2] in (3, 4):
            parts.append(a[:, :, 2])
        elif a.ndim == 2:
            parts.append(a.astype(np.uint8, copy=False))
        else:
            raise ValueError(f"semantic image must be (H, W, 4) uint8 BGRA or (H, W) tags, got {a.dtype} {a.shape}")
    return np.concatenate(parts, axis=1)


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
