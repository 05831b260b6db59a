"""LeTFuser's sensor suite and the conversion of raw sensor data to model inputs.

Three RGB and three depth cameras at (1.3, 0, 2.3) m, yaw −60° / 0° / +60°,
320×160 px, 60° FOV; the 960-px strip left | front | right is centre-cropped to
768 px (the left camera keeps its right 224 px, the front all 320, the right
its left 224). Cameras deliver BGRA uint8; depth is CARLA's 24-bit planar
encoding ``d = 1000 · (R + 256 G + 65536 B) / (256³ − 1)`` [m].
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

CAMERA_POSITIONS = ("left", "front", "right")
"""Camera order in the strip."""


@dataclass(frozen=True)
class CameraRig:
    """Geometry of the three-camera rig [m, deg, px]."""

    x: float = 1.3
    y: float = 0.0
    z: float = 2.3
    yaw: float = 60.0
    width: int = 320
    height: int = 160
    fov: float = 60.0
    strip_width: int = 768

    @property
    def side_keep(self) -> int:
        """Columns kept from each side camera (224 for the default rig)."""
        return (self.strip_width - self.width) // 2

    def yaw_of(self, position: str) -> float:
        """Yaw of a camera [deg]: left −yaw, front 0, right +yaw."""
        return {"left": -self.yaw, "front": 0.0, "right": self.yaw}[position]


DEFAULT_RIG = CameraRig()


def letfuser_sensors(rig: CameraRig = DEFAULT_RIG) -> list[dict[str, Any]]:
    """The sensor list (leaderboard dicts): 3 RGB + 3 depth cameras, GNSS, IMU, speedometer.

    Camera ids are ``rgb_<pos>`` / ``depth_<pos>``; the others ``gps``, ``imu``, ``speed``.
    """
    sensors: list[dict[str, Any]] = []
    for kind in ("rgb", "depth"):
        for pos in CAMERA_POSITIONS:
            sensors.append({
                "type": f"sensor.camera.{kind}", "id": f"{kind}_{pos}",
                "x": rig.x, "y": rig.y, "z": rig.z, "roll": 0.0, "pitch": 0.0, "yaw": rig.yaw_of(pos),
                "width": rig.width, "height": rig.height, "fov": rig.fov,
            })
    for sensor_type, sensor_id in (("sensor.other.gnss", "gps"), ("sensor.other.imu", "imu"),
                                   ("sensor.speedometer", "speed")):
        sensors.append({"type": sensor_type, "id": sensor_id,
                        "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0})
    return sensors


def _crop(position: str, image: np.ndarray, rig: CameraRig) -> np.ndarray:
    keep = rig.side_keep
    if position == "left":
        return image[:, rig.width - keep:]
    if position == "right":
        return image[:, :keep]
    return image


def _camera(input_data: dict[str, tuple[int, Any]], sensor_id: str, rig: CameraRig) -> np.ndarray:
    try:
        image = np.asarray(input_data[sensor_id][1])
    except KeyError:
        raise KeyError(f"input_data lacks sensor {sensor_id!r}") from None
    if image.shape[:2] != (rig.height, rig.width) or image.ndim != 3 or image.shape[2] < 3:
        raise ValueError(f"{sensor_id}: expected a {rig.height}x{rig.width}x4 BGRA image, got {image.shape}")
    return image


def rgb_strip(input_data: dict[str, tuple[int, Any]], rig: CameraRig = DEFAULT_RIG) -> np.ndarray:
    """The ``(H, 768, 3)`` uint8 RGB strip from the three BGRA cameras."""
    out = np.empty((rig.height, rig.strip_width, 3), np.uint8)
    col = 0
    for pos in CAMERA_POSITIONS:
        crop = _crop(pos, _camera(input_data, f"rgb_{pos}", rig), rig)
        w = crop.shape[1]
        out[:, col:col + w] = crop[:, :, 2::-1]  # BGR(A) → RGB
        col += w
    return out


def decode_depth(bgra: np.ndarray) -> np.ndarray:
    """CARLA 24-bit planar depth (BGRA uint8) → metres, float32."""
    b = bgra[..., 0].astype(np.float32)
    g = bgra[..., 1].astype(np.float32)
    r = bgra[..., 2].astype(np.float32)
    return (r + g * 256.0 + b * 65536.0) * np.float32(1000.0 / (256.0**3 - 1.0))


def encode_depth(depth_m: np.ndarray) -> np.ndarray:
    """Inverse of :func:`decode_depth` (for tests and synthetic data): metres → BGRA uint8."""
    v = np.clip(np.rint(np.asarray(depth_m, np.float64) / 1000.0 * (256.0**3 - 1.0)), 0, 256**3 - 1).astype(np.int64)
    out = np.empty(v.shape + (4,), np.uint8)
    out[..., 2] = v & 255
    out[..., 1] = (v >> 8) & 255
    out[..., 0] = (v >> 16) & 255
    out[..., 3] = 255
    return out


def depth_strip(input_data: dict[str, tuple[int, Any]], rig: CameraRig = DEFAULT_RIG) -> np.ndarray:
    """The ``(H, 768)`` float32 depth strip [m] from the three depth cameras."""
    out = np.empty((rig.height, rig.strip_width), np.float32)
    col = 0
    for pos in CAMERA_POSITIONS:
        crop = _crop(pos, _camera(input_data, f"depth_{pos}", rig), rig)
        w = crop.shape[1]
        out[:, col:col + w] = decode_depth(crop)
        col += w
    return out
