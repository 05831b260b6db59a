"""Vehicle kinds: dimensions [m], colours and behaviour-parameter ranges.

Behaviour parameters are drawn per instance from these ranges (never by
mutating a class, as highway-env's ``IntersectionEnv`` does with
``IDMVehicle``), so towns and envs in one process never leak into each other.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

__all__ = ["Kind", "KindSpec", "KIND_SPECS", "VEHICLE_COLORS"]


class Kind(IntEnum):
    CAR = 0
    VAN = 1
    TRUCK = 2
    CYCLIST = 3


@dataclass(frozen=True)
class KindSpec:
    """Dimensions [m] and IDM/MOBIL parameter ranges (low, high)."""

    length: float
    width: float
    height: float
    speed_factor: tuple[float, float]  #: desired speed as a fraction of the limit [-]
    max_speed: float  #: [m/s]
    accel: tuple[float, float]  #: IDM maximum acceleration [m/s²]
    decel: tuple[float, float]  #: IDM comfortable deceleration [m/s²]
    headway: tuple[float, float]  #: IDM time headway [s]
    min_gap: float  #: IDM jam distance [m]
    politeness: float  #: MOBIL politeness [-]
    weight: float  #: spawn weight among motor vehicles [-]


KIND_SPECS: dict[Kind, KindSpec] = {
    Kind.CAR: KindSpec(4.6, 1.9, 1.5, (0.85, 1.05), 30.0, (1.6, 2.4), (2.5, 3.2), (1.1, 1.6), 2.0, 0.3, 0.75),
    Kind.VAN: KindSpec(5.4, 2.05, 2.2, (0.8, 1.0), 28.0, (1.2, 1.8), (2.2, 2.8), (1.3, 1.8), 2.5, 0.4, 0.17),
    Kind.TRUCK: KindSpec(7.2, 2.45, 3.4, (0.7, 0.9), 24.0, (0.7, 1.1), (1.8, 2.4), (1.6, 2.2), 3.0, 0.5, 0.08),
    Kind.CYCLIST: KindSpec(1.8, 0.7, 1.75, (1.0, 1.0), 6.5, (0.8, 1.2), (2.0, 2.5), (1.0, 1.4), 1.5, 0.0, 0.0),
}

VEHICLE_COLORS: tuple[tuple[int, int, int], ...] = (
    (200, 30, 30), (30, 60, 170), (230, 230, 230), (20, 20, 25), (150, 150, 160), (40, 120, 60),
    (220, 180, 40), (120, 70, 40), (90, 20, 90), (240, 120, 20), (80, 150, 200), (170, 170, 120),
)
