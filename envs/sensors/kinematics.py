"""Ego state and the non-visual sensors: GNSS, IMU, speedometer (pure functions).

The readers are noise-free; :func:`add_gnss_noise` and :func:`add_imu_noise`
add CARLA's sensor noise (normal, plus bias) from a generator the caller keys
per tick (:mod:`letfuser_bench.envs.sensors.noise`).

Conventions (CARLA): world x east, y south, z up (left-handed); yaw [rad]
positive from +x towards +y (clockwise seen from above); vehicle frame x
forward, y right, z up.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.sensors.transforms import Mount, rotation_matrix_rad
from letfuser_bench.envs.world.terrain import GRAVITY

__all__ = [
    "EgoKinematics",
    "EARTH_RADIUS_M",
    "GRAVITY",
    "gnss_from_location",
    "location_from_gnss",
    "compass_from_yaw",
    "read_gnss",
    "read_imu",
    "read_speedometer",
    "add_gnss_noise",
    "add_imu_noise",
]

EARTH_RADIUS_M: float = 6378137.0
# GRAVITY (terrain's): CARLA's IMU adds it to the world-frame z acceleration (a car at rest reads az = +9.81)
TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class EgoKinematics:
    """The ego state sensors read.

    Attributes:
        x, y, z: vehicle origin in the world [m] (z at ground level, as CARLA's actor location).
        yaw: heading [rad], CARLA sign (from +x towards +y).
        speed: forward speed [m/s] (signed; negative when reversing).
        accel_long: acceleration along the vehicle x axis [m/s²].
        accel_lat: acceleration along the vehicle y axis (to the right) [m/s²];
            a car turning right at speed v, yaw rate r has accel_lat = v·r > 0.
        yaw_rate: d(yaw)/dt [rad/s]; positive turning right (clockwise from above).
        pitch, roll: attitude [rad], CARLA signs (nose up, right side down); 0 on flat towns.
        pitch_rate, roll_rate: d(pitch)/dt, d(roll)/dt [rad/s] (riding over a hill); 0 on flat towns.
    """

    x: float
    y: float
    z: float
    yaw: float
    speed: float = 0.0
    accel_long: float = 0.0
    accel_lat: float = 0.0
    yaw_rate: float = 0.0
    pitch: float = 0.0
    roll: float = 0.0
    pitch_rate: float = 0.0
    roll_rate: float = 0.0

    def rotation(self) -> np.ndarray:
        """(3, 3) world-from-vehicle rotation."""
        return rotation_matrix_rad(self.roll, self.pitch, self.yaw)

    def point_to_world(self, p_vehicle: np.ndarray) -> np.ndarray:
        """(3,) vehicle-frame point → world [m]."""
        return np.array([self.x, self.y, self.z]) + self.rotation() @ np.asarray(p_vehicle, np.float64)


def gnss_from_location(
    x: float, y: float, z: float, lat_ref: float = 0.0, lon_ref: float = 0.0, alt_ref: float = 0.0
) -> tuple[float, float, float]:
    """World location [m] → (lat, lon [deg], alt [m]) with CARLA's Mercator (``GeoLocation``)."""
    scale = math.cos(lat_ref * math.pi / 180.0)
    mx = scale * lon_ref * math.pi * EARTH_RADIUS_M / 180.0 + x
    my = scale * EARTH_RADIUS_M * math.log(math.tan((90.0 + lat_ref) * math.pi / 360.0)) - y
    lon = mx * 180.0 / (math.pi * EARTH_RADIUS_M * scale)
    lat = 360.0 * math.atan(math.exp(my / (EARTH_RADIUS_M * scale))) / math.pi - 90.0
    return lat, lon, alt_ref + z


def location_from_gnss(
    lat: float, lon: float, alt: float = 0.0, lat_ref: float = 0.0, lon_ref: float = 0.0, alt_ref: float = 0.0
) -> tuple[float, float, float]:
    """Inverse of :func:`gnss_from_location`: (lat, lon [deg], alt [m]) → world (x, y, z) [m].

    ``x = s·R·radians(lon − lon_ref)``, ``y = s·R·(ln tan((90 + lat_ref)·π/360) − ln tan((90 + lat)·π/360))``
    with ``s = cos(lat_ref)``; the reference's own term is exactly 0 at ``lat_ref = 0``.
    This is the one GNSS → world projection: agents that read the gnss sensor import it.
    """
    scale = math.cos(lat_ref * math.pi / 180.0)
    r = EARTH_RADIUS_M * scale
    y_ref = r * math.log(math.tan((90.0 + lat_ref) * math.pi / 360.0)) if lat_ref != 0.0 else 0.0
    x = math.radians(lon - lon_ref) * r
    y = y_ref - r * math.log(math.tan((90.0 + lat) * math.pi / 360.0))
    return x, y, alt - alt_ref


def compass_from_yaw(yaw: float) -> float:
    """CARLA compass [rad] in [0, 2π): 0 facing north (−y), π/2 facing east (+x), clockwise."""
    c = (yaw + 0.5 * math.pi) % TWO_PI
    return 0.0 if c >= TWO_PI else c


_ORIGIN_MOUNT = Mount()
"""A sensor at the vehicle origin, unrotated (the default mount)."""


def read_gnss(ego: EgoKinematics, mount: Mount = _ORIGIN_MOUNT, lat_ref: float = 0.0,
              lon_ref: float = 0.0) -> np.ndarray:
    """``sensor.other.gnss`` data: float64 [lat, lon, alt] of the mount point (noise-free)."""
    p = ego.point_to_world(mount.translation())
    return np.array(gnss_from_location(p[0], p[1], p[2], lat_ref, lon_ref), np.float64)


def read_imu(ego: EgoKinematics, mount: Mount = _ORIGIN_MOUNT) -> np.ndarray:
    """``sensor.other.imu`` data: float64 [ax, ay, az, gx, gy, gz, compass] (noise-free).

    As CARLA's ``InertialMeasurementUnit``: the accelerometer reads the mount
    point's acceleration plus +9.81 on world z, expressed in the sensor frame
    (x forward, y right, z up: a car at rest reads (0, 0, 9.81); braking gives
    ax < 0; turning right at speed gives ay > 0). The acceleration of the
    mount point adds the centripetal term −r²·(mx, my) of a yaw rate r at
    mount offset (mx, my); the angular-acceleration term is neglected. The
    gyroscope reads the body's angular velocity in the sensor frame, as
    Unreal's physics reports it (CARLA's ``GetPhysicsAngularVelocityInRadians``
    unrotated into the actor): on level ground (0, 0, yaw_rate) (turning right
    gives gz > 0); on a hill the world yaw rate about z, the pitch rate about
    the yawed right axis and the roll rate about the forward axis, with
    Unreal's rotator signs (a positive pitch is a rotation of −pitch about y,
    a positive roll of −roll about x), expressed in the pitched and rolled
    frame. On a slope gravity also shows in ax and ay (nose up at rest reads
    ax = +9.81·sin(pitch)). The compass is the heading of the sensor's
    forward axis, 0 = north (−y), clockwise.
    """
    r_wv = ego.rotation()
    r_vs = mount.rotation()
    w = ego.yaw_rate
    a_v = np.array([ego.accel_long - w * w * mount.x, ego.accel_lat - w * w * mount.y, 0.0])
    f_v = a_v + r_wv.T @ np.array([0.0, 0.0, GRAVITY])
    acc = r_vs.T @ f_v
    if ego.pitch == 0.0 and ego.roll == 0.0 and ego.pitch_rate == 0.0 and ego.roll_rate == 0.0:
        gyro = r_vs.T @ np.array([0.0, 0.0, w])
    else:
        cy, sy = math.cos(ego.yaw), math.sin(ego.yaw)
        omega = (np.array([0.0, 0.0, w]) - ego.pitch_rate * np.array([-sy, cy, 0.0])
                 - ego.roll_rate * r_wv[:, 0])
        gyro = r_vs.T @ (r_wv.T @ omega)
    fwd = r_wv @ r_vs[:, 0]
    compass = compass_from_yaw(math.atan2(fwd[1], fwd[0])) if abs(fwd[0]) + abs(fwd[1]) > 1e-12 else 0.0
    return np.array([acc[0], acc[1], acc[2], gyro[0], gyro[1], gyro[2], compass], np.float64)


def add_gnss_noise(gnss: np.ndarray, stddev: tuple[float, float, float], bias: tuple[float, float, float],
                   rng: np.random.Generator) -> np.ndarray:
    """CARLA's ``AGnssSensor`` noise: [lat, lon, alt] + bias + N(0, stddev) per component (a new array).

    Args:
        gnss: float64 [lat, lon [deg], alt [m]] from :func:`read_gnss`.
        stddev, bias: (lat [deg], lon [deg], alt [m]).
        rng: this tick's generator (:func:`letfuser_bench.envs.sensors.noise.tick_rng`); three draws.
    """
    return np.asarray(gnss, np.float64) + np.asarray(bias, np.float64) + rng.normal(0.0, stddev)


def add_imu_noise(imu: np.ndarray, accel_stddev: tuple[float, float, float],
                  gyro_stddev: tuple[float, float, float], gyro_bias: tuple[float, float, float],
                  rng: np.random.Generator) -> np.ndarray:
    """CARLA's ``AInertialMeasurementUnit`` noise on [ax, ay, az, gx, gy, gz, compass] (a new array).

    Accelerometer + N(0, accel_stddev) [m/s²]; gyroscope + gyro_bias +
    N(0, gyro_stddev) [rad/s]; the compass is noise-free, as in CARLA.
    ``rng`` gives six draws (accelerometer x, y, z, then gyroscope x, y, z).
    """
    out = np.array(imu, np.float64)
    out[0:3] += rng.normal(0.0, accel_stddev)
    out[3:6] += np.asarray(gyro_bias, np.float64) + rng.normal(0.0, gyro_stddev)
    return out


def read_speedometer(ego: EgoKinematics) -> dict[str, float]:
    """``sensor.speedometer`` data: {'speed': forward speed [m/s]}."""
    return {"speed": float(ego.speed)}
