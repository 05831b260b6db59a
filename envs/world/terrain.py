"""Ground height of a town: gentle hills as smooth bumps over the flat plane.

The lanes, sidewalks and scenery are laid out in the horizontal plane; a town's
:class:`Ground` says how high the ground stands at each point, so that the
renderer (road and scenery vertices) and the ego (pitch and the grade's pull)
can read it. Each :class:`Hill` is a raised-cosine bump: height ``h`` at its
centre, falling smoothly to 0 at ``radius``; bumps add up. A hill's steepest
grade is ``π·|h| / (2·radius)``, which :data:`MAX_GRADE` bounds.

Frame: x east, y south, z up [m], as everywhere in the world.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Hill", "Ground", "MAX_GRADE"]

MAX_GRADE = 0.08
"""Steepest grade a hill may have [-] (8 %: a steep urban street; CARLA's towns stay below it)."""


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
