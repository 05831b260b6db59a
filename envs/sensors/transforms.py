"""Frames, rotations and the pinhole model, in CARLA / Unreal conventions.

* World: x east, y south, z up [m] (left-handed). Yaw positive from +x towards
  +y (clockwise seen from above), pitch positive nose up, roll positive right
  side down: exactly CARLA's ``carla.Rotation``.
* Vehicle frame: x forward, y right, z up. Sensor mounts (x, y, z [m], roll,
  pitch, yaw [deg]) are given in it.
* Camera frame (UE): x forward = the depth axis, y right, z up. Image axes:
  u to the right, v down; ``u = cx + fx * y / x``, ``v = cy - fy * z / x``.

Rotation matrices here map a frame's axes into its parent: the columns of
``R`` are the frame's forward, right and up unit vectors expressed in the
parent frame, so ``p_parent = R @ p_local + t``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Mount",
    "rotation_matrix",
    "rotation_matrix_rad",
    "pinhole_intrinsics",
    "sensor_world_pose",
]


@dataclass(frozen=True)
class Mount:
    """A sensor's pose in the vehicle frame: x, y, z [m]; roll, pitch, yaw [deg]."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0

    def rotation(self) -> np.ndarray:
        """(3, 3) vehicle-from-sensor rotation."""
        return rotation_matrix(self.roll, self.pitch, self.yaw)

    def translation(self) -> np.ndarray:
        """(3,) sensor origin in the vehicle frame [m]."""
        return np.array([self.x, self.y, self.z], np.float64)


def rotation_matrix_rad(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """(3, 3) rotation for CARLA angles in radians (``carla.Transform`` matrix).

    Column 0 is the rotated forward (x) axis, column 1 the right (y) axis,
    column 2 the up (z) axis, all in the parent frame.
    """
    cy, sy = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    return np.array(
        [
            [cp * cy, cy * sp * sr - sy * cr, -(cy * sp * cr + sy * sr)],
            [cp * sy, sy * sp * sr + cy * cr, cy * sr - sy * sp * cr],
            [sp, -cp * sr, cp * cr],
        ],
        np.float64,
    )


def rotation_matrix(roll_deg: float, pitch_deg: float, yaw_deg: float) -> np.ndarray:
    """(3, 3) rotation for CARLA angles in degrees; see :func:`rotation_matrix_rad`."""
    return rotation_matrix_rad(math.radians(roll_deg), math.radians(pitch_deg), math.radians(yaw_deg))


def pinhole_intrinsics(width: int, height: int, fov_deg: float) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) [px] of CARLA's pinhole: fx = fy = W / (2 tan(fov/2)), cx = W/2, cy = H/2.

    ``fov_deg`` is the horizontal field of view [deg].
    """
    f = width / (2.0 * math.tan(math.radians(fov_deg) / 2.0))
    return f, f, width / 2.0, height / 2.0


def sensor_world_pose(
    ego_x: float,
    ego_y: float,
    ego_z: float,
    ego_yaw: float,
    mount: Mount,
    ego_pitch: float = 0.0,
    ego_roll: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """World position (3,) [m] and world-from-sensor rotation (3, 3) of a mounted sensor.

    Args:
        ego_x, ego_y, ego_z: vehicle origin in the world [m].
        ego_yaw, ego_pitch, ego_roll: vehicle attitude [rad], CARLA signs.
        mount: the sensor pose in the vehicle frame.
    """
    r_wv = rotation_matrix_rad(ego_roll, ego_pitch, ego_yaw)
    pos = np.array([ego_x, ego_y, ego_z], np.float64) + r_wv @ mount.translation()
    return pos, r_wv @ mount.rotation()
