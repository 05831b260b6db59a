"""Per-route lighting for the rasteriser: sun, ambient, tint, sky and fog."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Lighting", "DEFAULT_LIGHTING", "random_lighting"]


@dataclass(frozen=True)
class Lighting:
    """How a frame is lit.

    Attributes:
        sun_azimuth: direction the sunlight comes from, world yaw [deg]
            (0 = from the east, +90 = from the south, CARLA signs).
        sun_elevation: sun height above the horizon [deg], (0, 90].
        ambient: light reaching every face, in albedo units [0..1].
        diffuse: strength of the Lambert sun term [0..1].
        tint: (3,) RGB multipliers applied to every lit surface.
        sky_zenith: RGB of the sky straight up, 0..255.
        sky_horizon: RGB of the sky at (and below) the horizon, 0..255.
        fog_distance: distance [m] at which fog reaches half of ``fog_max``;
            0 disables fog.
        fog_max: largest fraction of the fog colour (the horizon colour) mixed in [0..1].
        wetness: how wet the ground looks [0..1] (darker asphalt and pavement).
        puddles: share of the road under standing water [0..1] (puddles mirror the sky).
        rain: falling rain [0..1] (streaks over the image).
        shadow: fraction of the direct sunlight a shadow removes on the ground [0..1]
            (0: no shadows; cast by buildings, trees and actors in the detailed look).
    """

    sun_azimuth: float = 135.0
    sun_elevation: float = 50.0
    ambient: float = 0.45
    diffuse: float = 0.6
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)
    sky_zenith: tuple[int, int, int] = (70, 130, 200)
    sky_horizon: tuple[int, int, int] = (190, 210, 230)
    fog_distance: float = 0.0
    fog_max: float = 0.0
    wetness: float = 0.0
    puddles: float = 0.0
    rain: float = 0.0
    shadow: float = 0.6

    def sun_direction(self) -> np.ndarray:
        """(3,) unit world vector pointing from the ground towards the sun."""
        az, el = math.radians(self.sun_azimuth), math.radians(self.sun_elevation)
        return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])

    def shadow_factor(self) -> float:
        """Brightness of shadowed level ground relative to sunlit level ground (1 = no shadow)."""
        sz = max(0.0, float(self.sun_direction()[2]))
        lit = self.ambient + self.diffuse * sz
        return (self.ambient + self.diffuse * sz * (1.0 - self.shadow)) / lit if lit > 0 else 1.0

    def packed(self) -> np.ndarray:
        """(24,) float64 array the njit kernel reads (layout private to the renderer)."""
        s = self.sun_direction()
        return np.array(
            [
                s[0], s[1], s[2], self.ambient, self.diffuse,
                *self.tint, *self.sky_zenith, *self.sky_horizon,
                self.fog_distance, self.fog_max, 0.0, 0.0,
                self.wetness, self.puddles, self.rain, self.shadow_factor(), 0.0, 0.0,
            ],
            np.float64,
        )


DEFAULT_LIGHTING = Lighting()


def random_lighting(rng: np.random.Generator, fog: bool = True) -> Lighting:
    """A plausible daytime lighting drawn from ``rng`` (seeded, reproducible).

    Sun anywhere in azimuth, 15–75° high; ambient 0.3–0.55; a mild warm/cool
    tint; sky colours from hazy to deep blue; with ``fog``, a 30 % chance of
    mild fog (half strength at 150–400 m, at most 40 %).
    """
    warm = rng.uniform(-0.08, 0.08)
    tint = (1.0 + warm, 1.0 + rng.uniform(-0.03, 0.03), 1.0 - warm)
    haze = rng.uniform(0.0, 1.0)
    zenith = np.array([70, 130, 200]) * (1 - haze) + np.array([150, 170, 195]) * haze
    horizon = np.array([190, 210, 230]) * (1 - haze) + np.array([205, 205, 205]) * haze
    zenith = np.clip(zenith * rng.uniform(0.85, 1.1), 0, 255)
    horizon = np.clip(horizon * rng.uniform(0.9, 1.08), 0, 255)
    foggy = fog and rng.uniform() < 0.3
    return Lighting(
        sun_azimuth=float(rng.uniform(-180.0, 180.0)),
        sun_elevation=float(rng.uniform(15.0, 75.0)),
        ambient=float(rng.uniform(0.3, 0.55)),
        diffuse=float(rng.uniform(0.45, 0.7)),
        tint=tuple(float(t) for t in tint),
        sky_zenith=tuple(int(c) for c in zenith),
        sky_horizon=tuple(int(c) for c in horizon),
        fog_distance=float(rng.uniform(150.0, 400.0)) if foggy else 0.0,
        fog_max=float(rng.uniform(0.15, 0.4)) if foggy else 0.0,
    )
