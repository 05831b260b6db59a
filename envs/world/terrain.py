"""Ground height of a town: gentle hills as smooth bumps over the flat plane.

The lanes, sidewalks and scenery are laid out in the horizontal plane; a town's
:class:`Ground` says how high the ground stands at each point. The scenery
drapes the road, markings, sidewalks and terrain over it and stands buildings,
trees and poles on it (:mod:`~letfuser_bench.envs.world.scenery`); the world
stands actors on it (:meth:`Ground.place`); the ego reads its height, pitch,
roll and the grade's pull (:mod:`~letfuser_bench.envs.actors.ego`). Each
:class:`Hill` is a raised-cosine bump: height ``h`` at its centre, falling
smoothly to 0 at ``radius``; bumps add up. A hill's steepest grade is
``π·|h| / (2·radius)``, which :data:`MAX_GRADE` bounds.

Frame: x east, y south, z up [m], as everywhere in the world.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from letfuser_bench.envs.world.geometry import BoxSet
from letfuser_bench.envs.world.semantics import Tag

__all__ = ["Hill", "Ground", "MAX_GRADE", "GRAVITY", "TILTED_TAGS"]

MAX_GRADE = 0.08
"""Steepest grade a hill may have [-] (8 %: a steep urban street; CARLA's towns stay below it)."""
GRAVITY: float = 9.81
"""Standard gravity [m/s²], CARLA's value (its IMU adds it to the world z acceleration)."""
TILTED_TAGS: tuple[int, ...] = (int(Tag.VEHICLE),)
"""Tags of the boxes :meth:`Ground.place` pitches and rolls with the slope (cars, trucks,
bicycles); pedestrians stand upright."""


@dataclass(frozen=True)
class Hill:
    """A smooth bump of the ground.

    Attributes:
        center: (x, y) [m]; radius: where the bump has fallen to 0 [m];
        height: at the centre [m] (negative: a hollow).
    """

    center: tuple[float, float]
    radius: float
    height: float

    @property
    def max_grade(self) -> float:
        """Steepest slope of the bump [-] (half-way out)."""
        return math.pi * abs(self.height) / (2.0 * self.radius)


class Ground:
    """The ground height field of a town (flat where it has no hills).

    Args:
        hills: the bumps; each must be gentler than :data:`MAX_GRADE`.

    Raises:
        ValueError: a hill with a non-positive radius or steeper than MAX_GRADE.
    """

    def __init__(self, hills: tuple[Hill, ...] = ()) -> None:
        for h in hills:
            if h.radius <= 0.0:
                raise ValueError(f"hill at {h.center}: radius {h.radius} m must be positive")
            if h.max_grade > MAX_GRADE:
                raise ValueError(f"hill at {h.center}: grade {h.max_grade:.3f} exceeds {MAX_GRADE}; "
                                 f"widen it to at least {math.pi * abs(h.height) / (2 * MAX_GRADE):.0f} m")
        self.hills = tuple(hills)
        self._c = np.array([h.center for h in hills], np.float64).reshape(-1, 2)
        self._r = np.array([h.radius for h in hills], np.float64)
        self._h = np.array([h.height for h in hills], np.float64)
        self._kappa = np.abs(self._h) * math.pi ** 2 / (2.0 * self._r ** 2)  # curvature bound of each bump [1/m]

    @property
    def flat(self) -> bool:
        """Whether the ground is the plane z = 0 everywhere."""
        return not self.hills

    def _bumps(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        xy = np.asarray(xy, np.float64)
        rel = xy[..., None, :] - self._c  # (..., H, 2)
        d = np.linalg.norm(rel, axis=-1)
        inside = d < self._r
        return rel, d, inside

    def height(self, xy: np.ndarray) -> np.ndarray:
        """Ground height z (...) [m] at points (..., 2) [m]."""
        xy = np.asarray(xy, np.float64)
        if self.flat:
            return np.zeros(xy.shape[:-1])
        _, d, inside = self._bumps(xy)
        z = np.where(inside, 0.5 * self._h * (1.0 + np.cos(np.pi * np.minimum(d / self._r, 1.0))), 0.0)
        return z.sum(-1)

    def gradient(self, xy: np.ndarray) -> np.ndarray:
        """(dz/dx, dz/dy) (..., 2) [-] at points (..., 2) [m]."""
        xy = np.asarray(xy, np.float64)
        if self.flat:
            return np.zeros(xy.shape)
        rel, d, inside = self._bumps(xy)
        # dz/dd of one bump, times the unit vector away from its centre
        dz_dd = np.where(inside, -0.5 * self._h * np.pi / self._r * np.sin(np.pi * np.minimum(d / self._r, 1.0)), 0.0)
        unit = rel / np.maximum(d, 1e-12)[..., None]
        return (dz_dd[..., None] * unit).sum(-2)

    def grade_along(self, xy: np.ndarray, heading: np.ndarray) -> np.ndarray:
        """Slope (...) [-] along ``heading`` [rad] at ``xy`` (..., 2) [m]: positive uphill."""
        g = self.gradient(xy)
        heading = np.asarray(heading, np.float64)
        return g[..., 0] * np.cos(heading) + g[..., 1] * np.sin(heading)

    @property
    def max_curvature(self) -> float:
        """An upper bound of the ground's curvature |d²z/ds²| in any direction [1/m] (see
        :meth:`curvature_bound`)."""
        if self.flat:
            return 0.0
        return float(np.sum(self._kappa))

    def curvature_bound(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """(N,) upper bound of the curvature [1/m] over each xy box [lo, hi] (N, 2) [m]; 0 where no
        hill reaches into the box (the plane there).

        One bump's second derivative along any line is at most ``|h|·π² / (2·r²)`` (radially at
        the centre and the rim; across, ``(dz/dd)/d`` is no larger); the bumps a box reaches add up.
        """
        lo = np.asarray(lo, np.float64).reshape(-1, 2)
        hi = np.asarray(hi, np.float64).reshape(-1, 2)
        if self.flat:
            return np.zeros(lo.shape[0])
        near = np.clip(self._c[None], lo[:, None], hi[:, None])  # (N, H, 2) box point closest to each centre
        reach = np.linalg.norm(near - self._c[None], axis=-1) < self._r[None]
        return (reach * self._kappa[None]).sum(axis=1)

    def attitude(self, xy: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(pitch, roll) (...) [rad] of a body resting on the ground at ``xy`` (..., 2) [m] heading ``yaw`` [rad].

        CARLA signs: pitch positive nose up (uphill ahead), roll positive right side down. The
        body's forward and right axes lie in the tangent plane: ``tan(pitch) = g_f`` and
        ``tan(roll) = −g_r / sqrt(1 + g_f²)``, with ``g_f``, ``g_r`` the slopes along the
        heading and to its right (the right of heading (cos, sin) is (−sin, cos): y points south).
        """
        g = self.gradient(xy)
        yaw = np.asarray(yaw, np.float64)
        c, s = np.cos(yaw), np.sin(yaw)
        g_f = g[..., 0] * c + g[..., 1] * s
        g_r = -g[..., 0] * s + g[..., 1] * c
        return np.arctan(g_f), np.arctan(-g_r / np.sqrt(1.0 + g_f * g_f))

    def place(self, boxes: BoxSet, tilt_tags: tuple[int, ...] = TILTED_TAGS) -> BoxSet:
        """``boxes`` standing on the ground: each ``z0`` raised by the ground height under its
        centre, and the boxes tagged ``tilt_tags`` pitched and rolled with the slope there
        (the rest, e.g. pedestrians, stay upright). A flat ground returns ``boxes`` itself."""
        if self.flat or len(boxes) == 0:
            return boxes
        c = np.asarray(boxes.center, np.float64).reshape(-1, 2)
        tilt = np.isin(np.asarray(boxes.semantic), np.asarray(tilt_tags, np.uint8))
        pitch, roll = self.attitude(c, boxes.yaw)
        return replace(boxes, z0=np.asarray(boxes.z0, np.float64) + self.height(c),
                       pitch=np.where(tilt, boxes.pitch + pitch, boxes.pitch),
                       roll=np.where(tilt, boxes.roll + roll, boxes.roll))
