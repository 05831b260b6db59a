"""``carla`` as far as a sensor-only leaderboard agent uses it (LeTFuser bench's shim).

Units and frames are CARLA's: metres, degrees, x forward / east, y right / south,
z up, yaw clockwise seen from above. Only what an agent builds or reads is here:
controls, geometry and the traffic-light states; there is no client, world or
actor (a SENSORS-track agent has no use for them).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum

from letfuser_bench.agents.base import VehicleControl as _BaseControl

__all__ = ["VehicleControl", "Vector3D", "Location", "Rotation", "Transform", "TrafficLightState"]


@dataclass
class VehicleControl(_BaseControl):
    """``carla.VehicleControl``: steer in [-1, 1], throttle and brake in [0, 1]; the gear fields
    are accepted and ignored (the car has an automatic gearbox)."""

    manual_gear_shift: bool = False
    gear: int = 0


class Vector3D:
    """``carla.Vector3D`` [m or m/s]: mutable, with the arithmetic CARLA defines."""

    __slots__ = ("x", "y", "z")

    def __init__(self, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> None:
        self.x, self.y, self.z = float(x), float(y), float(z)

    def __add__(self, other: Vector3D) -> Vector3D:
        return type(self)(self.x + other.x, self.y + other.y, self.z + other.z)

    def __sub__(self, other: Vector3D) -> Vector3D:
        return type(self)(self.x - other.x, self.y - other.y, self.z - other.z)

    def __mul__(self, k: float) -> Vector3D:
        return type(self)(self.x * k, self.y * k, self.z * k)

    __rmul__ = __mul__

    def __truediv__(self, k: float) -> Vector3D:
        return type(self)(self.x / k, self.y / k, self.z / k)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Vector3D) and (self.x, self.y, self.z) == (other.x, other.y, other.z)

    def __hash__(self) -> int:
        return hash((self.x, self.y, self.z))

    def __repr__(self) -> str:
        return f"{type(self).__name__}(x={self.x:.6f}, y={self.y:.6f}, z={self.z:.6f})"

    def length(self) -> float:
        """Euclidean norm."""
        return math.sqrt(self.x * self.x + self.y * self.y + self.z * self.z)

    def squared_length(self) -> float:
        """Squared Euclidean norm."""
        return self.x * self.x + self.y * self.y + self.z * self.z

    def distance(self, other: Vector3D) -> float:
        """Euclidean distance to ``other``."""
        return (self - other).length()

    def distance_2d(self, other: Vector3D) -> float:
        """Distance in the x-y plane."""
        return math.hypot(self.x - other.x, self.y - other.y)

    def dot(self, other: Vector3D) -> float:
        """Scalar product."""
        return self.x * other.x + self.y * other.y + self.z * other.z

    def cross(self, other: Vector3D) -> Vector3D:
        """Vector product."""
        return Vector3D(self.y * other.z - self.z * other.y, self.z * other.x - self.x * other.z,
                        self.x * other.y - self.y * other.x)

    def make_unit_vector(self) -> Vector3D:
        """This vector scaled to length 1 (the zero vector stays zero)."""
        n = self.length()
        return type(self)() if n == 0.0 else self / n


class Location(Vector3D):
    """``carla.Location``: a world position [m]."""

    __slots__ = ()


class Rotation:
    """``carla.Rotation`` [deg]; note CARLA's argument order (pitch, yaw, roll)."""

    __slots__ = ("pitch", "yaw", "roll")

    def __init__(self, pitch: float = 0.0, yaw: float = 0.0, roll: float = 0.0) -> None:
        self.pitch, self.yaw, self.roll = float(pitch), float(yaw), float(roll)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Rotation) and (self.pitch, self.yaw, self.roll) == (other.pitch, other.yaw, other.roll)

    def __hash__(self) -> int:
        return hash((self.pitch, self.yaw, self.roll))

    def __repr__(self) -> str:
        return f"Rotation(pitch={self.pitch:.6f}, yaw={self.yaw:.6f}, roll={self.roll:.6f})"

    def get_forward_vector(self) -> Vector3D:
        """Unit vector along the heading."""
        p, y = math.radians(self.pitch), math.radians(self.yaw)
        return Vector3D(math.cos(p) * math.cos(y), math.cos(p) * math.sin(y), math.sin(p))

    def get_right_vector(self) -> Vector3D:
        """Unit vector to the right of the heading (roll 0: in the x-y plane)."""
        p, y, r = (math.radians(a) for a in (self.pitch, self.yaw, self.roll))
        return Vector3D(-math.cos(y) * math.sin(p) * math.sin(r) - math.sin(y) * math.cos(r),
                        -math.sin(y) * math.sin(p) * math.sin(r) + math.cos(y) * math.cos(r),
                        math.cos(p) * math.sin(r))

    def get_up_vector(self) -> Vector3D:
        """Unit vector up from the heading."""
        return self.get_right_vector().cross(self.get_forward_vector())


class Transform:
    """``carla.Transform``: a location and a rotation."""

    __slots__ = ("location", "rotation")

    def __init__(self, location: Location | None = None, rotation: Rotation | None = None) -> None:
        self.location = Location() if location is None else location
        self.rotation = Rotation() if rotation is None else rotation

    def __repr__(self) -> str:
        return f"Transform({self.location!r}, {self.rotation!r})"

    def get_forward_vector(self) -> Vector3D:
        """Unit vector along the heading."""
        return self.rotation.get_forward_vector()

    def get_right_vector(self) -> Vector3D:
        """Unit vector to the right of the heading."""
        return self.rotation.get_right_vector()

    def get_up_vector(self) -> Vector3D:
        """Unit vector up from the heading."""
        return self.rotation.get_up_vector()

    def transform(self, point: Vector3D) -> Location:
        """``point`` given in this transform's frame, in the world frame [m]."""
        f, r, u = self.get_forward_vector(), self.get_right_vector(), self.get_up_vector()
        world = self.location + f * point.x + r * point.y + u * point.z
        return Location(world.x, world.y, world.z)


class TrafficLightState(IntEnum):
    """``carla.TrafficLightState``, with CARLA's values."""

    Red = 0
    Yellow = 1
    Green = 2
    Off = 3
    Unknown = 4
