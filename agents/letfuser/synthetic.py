"""Synthetic sensor data for the LeTFuser agent (tests and benchmarks): a flat
ground plane under a sky, seen by the six cameras, plus GNSS/IMU/speedometer
readings for a given pose, in the leaderboard's ``input_data`` format.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from letfuser_bench.envs.sensors.carla_format import DEPTH_FAR_M
from letfuser_bench.envs.sensors.kinematics import GRAVITY, gnss_from_location

from .sensors import CAMERA_POSITIONS, DEFAULT_RIG, CameraRig, encode_depth


def world_to_gnss(x: float, y: float, lat_ref: float = 0.0, lon_ref: float = 0.0) -> tuple[float, float]:
    """CARLA world position [m] (x east, y south) → (lat, lon) [deg], CARLA's Mercator
    (:func:`letfuser_bench.envs.sensors.kinematics.gnss_from_location`, the one home of the projection)."""
    lat, lon, _ = gnss_from_location(x, y, 0.0, lat_ref, lon_ref)
    return lat, lon


def ground_plane_depth(rig: CameraRig = DEFAULT_RIG, far: float = DEPTH_FAR_M) -> np.ndarray:
    """Planar depth [m] of a flat ground seen by a level camera at height ``rig.z``; sky = ``far``."""
    f = rig.focal_length
    v = np.arange(rig.height, dtype=np.float64) + 0.5 - rig.height / 2.0  # rows below the horizon > 0
    with np.errstate(divide="ignore"):
        d = np.where(v > 0, rig.z * f / np.maximum(v, 1e-9), far)
    return np.repeat(np.minimum(d, far)[:, None], rig.width, axis=1)


def synthetic_input_data(
    x: float = 0.0,
    y: float = 0.0,
    compass: float = 0.0,
    speed: float = 0.0,
    frame: int = 0,
    seed: int = 0,
    rig: CameraRig = DEFAULT_RIG,
) -> dict[str, tuple[int, Any]]:
    """``input_data`` for the agent at world pose ``(x, y)`` [m], heading ``compass`` [rad], ``speed`` [m/s].

    Cameras show grey ground with noise under a blue sky (BGRA), depth cameras
    the ground plane (CARLA encoding).
    """
    rng = np.random.default_rng(seed)
    depth_bgra = encode_depth(ground_plane_depth(rig))
    sky = np.arange(rig.height) < rig.height // 2
    data: dict[str, tuple[int, Any]] = {}
    for pos in CAMERA_POSITIONS:
        img = np.empty((rig.height, rig.width, 4), np.uint8)
        img[..., :3] = rng.integers(90, 140, size=(rig.height, rig.width, 3), dtype=np.uint8)
        img[sky, :, :3] = (180, 130, 70)  # BGR of the sky
        img[..., 3] = 255
        data[f"rgb_{pos}"] = (frame, img)
        data[f"depth_{pos}"] = (frame, depth_bgra.copy())
    lat, lon = world_to_gnss(x, y)
    data["gps"] = (frame, np.array([lat, lon, 0.0]))
    data["imu"] = (frame, np.array([0.0, 0.0, GRAVITY, 0.0, 0.0, 0.0, compass]))
    data["speed"] = (frame, {"speed": float(speed)})
    return data
