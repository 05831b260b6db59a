"""LeTFuser's sensor suite and the conversion of raw sensor data to model inputs.

The rig (three RGB and three depth cameras at (1.3, 0, 2.3) m, yaw −60° / 0° /
+60°, 320×160 px, 60° FOV, the 768-px left | front | right strip) and the
CARLA depth codec are shared types of the environment: their one home is
:mod:`letfuser_bench.envs.sensors.letfuser_rig` and
:mod:`letfuser_bench.envs.sensors.carla_format`. This module re-exports them and
reads the agent's ``input_data`` into strips with them.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from letfuser_bench.envs.sensors import letfuser_rig as _rig
from letfuser_bench.envs.sensors.carla_format import decode_depth, encode_depth
from letfuser_bench.envs.sensors.letfuser_rig import CAMERA_POSITIONS, DEFAULT_RIG, CameraRig, rig_cameras

__all__ = [
    "CAMERA_POSITIONS",
    "CameraRig",
    "DEFAULT_RIG",
    "letfuser_sensors",
    "rgb_strip",
    "depth_strip",
    "decode_depth",
    "encode_depth",
]


def letfuser_sensors(rig: CameraRig = DEFAULT_RIG) -> list[dict[str, Any]]:
    """The sensor list (leaderboard dicts): 3 RGB + 3 depth cameras, GNSS, IMU, speedometer.

    Camera ids are ``rgb_<pos>`` / ``depth_<pos>``; the others ``gps``, ``imu``,
    ``speed`` (:func:`letfuser_bench.envs.sensors.letfuser_rig.letfuser_sensor_dicts`).
    """
    return _rig.letfuser_sensor_dicts(rig)


def rgb_strip(input_data: dict[str, tuple[int, Any]], rig: CameraRig = DEFAULT_RIG) -> np.ndarray:
    """The ``(height, strip_width, 3)`` uint8 RGB strip from the three BGRA ``rgb_<pos>`` cameras."""
    return _rig.rgb_strip(*rig_cameras(input_data, "rgb", rig), strip_width=rig.strip_width)


def depth_strip(input_data: dict[str, tuple[int, Any]], rig: CameraRig = DEFAULT_RIG) -> np.ndarray:
    """The ``(height, strip_width)`` float32 depth strip [m] from the three ``depth_<pos>`` cameras."""
    return _rig.depth_strip(*rig_cameras(input_data, "depth", rig), strip_width=rig.strip_width)
