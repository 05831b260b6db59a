"""The rgb camera's lens post-process: lens-circle vignetting and chromatic aberration.

The leaderboard-1.0 agent wrapper sets, on every rgb camera,
``lens_circle_multiplier`` 3.0, ``lens_circle_falloff`` 3.0,
``chromatic_aberration_intensity`` 0.5 and ``chromatic_aberration_offset`` 0
(:data:`letfuser_bench.sensor_limits.LEADERBOARD_1_0_SENSOR_OVERRIDES`;
leaderboard 1.0 allows rgb cameras only). Here the lens acts on
``sensor.camera.rgb`` images only: depth and semantic images are never
touched (their pixels are measurements, not light).

Chromatic aberration (exact). CARLA passes the two attributes to Unreal
Engine 4's post-process settings ``SceneFringeIntensity`` and
``ChromaticAberrationStartOffset``; UE4's tonemapper (``PostProcessTonemap``)
turns them into per-channel scales ``s_c = 0.01 · intensity · 0.007 · (λ_c −
λ_B) / (1 − offset)`` with the primaries' wavelengths λ_R = 611.3, λ_G =
549.1, λ_B = 464.3 nm, and samples channel c at the screen position ``p −
sign(p) · max(0, |p| − offset) · s_c`` (per axis, ``p`` in [−1, 1] from the
image centre), bilinearly with clamped edges; blue is not displaced. At 0.5
the red channel is sampled 0.51 % of the half-width nearer the centre at the
image border (0.8 px on a 320 px image), green 0.30 %.

Vignetting (a documented model). CARLA's lens-circle parameters feed its
``PhysicLensDistortion`` post-process material, a binary Unreal asset whose
graph is not published, and CARLA's documentation gives their ranges ([0, 10]
each, defaults multiplier 0 and falloff 5) but no formula. The model here keeps
their roles: a radial darkening that is off at multiplier 0 (CARLA's default
images are not vignetted), grows with the multiplier and is pushed towards the
corners by a larger falloff::

    gain(ρ) = 1 − min(1, (multiplier / 10) · ρ^falloff)

with ρ the distance of the pixel centre from the image centre divided by the
half-diagonal (ρ = 1 at the corners), so that at the top of CARLA's range
(multiplier 10) the corners go black. At the leaderboard's 3 / 3 a 2:1 image
keeps 70 % of its brightness in the corners, 78.5 % at the middle of the left
and right edges, 97 % at the middle of the top edge. The gain multiplies the
8-bit colour values (the rasteriser's output) after the chromatic aberration,
as the lens comes before the sensor's readout; the result is rounded to the
nearest integer.

Cost (``benchmarks/lidar_speed.py``): a per-camera table of gains and sample
positions is built once; each image is one njit pass.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = [
    "LensSettings",
    "LensEffect",
    "vignette_gain",
    "chromatic_scales",
    "LENS_CIRCLE_MULTIPLIER_MAX",
    "PRIMARY_WAVELENGTHS_NM",
]

LENS_CIRCLE_MULTIPLIER_MAX: float = 10.0
"""Top of CARLA's documented ``lens_circle_multiplier`` range: the multiplier at which the corners go black."""
PRIMARY_WAVELENGTHS_NM: tuple[float, float, float] = (611.3, 549.1, 464.3)
"""(R, G, B) primaries' wavelengths [nm] of UE4's colour-fringe model."""
FRINGE_SLOPE_PER_NM: float = 0.007
"""UE4's colour-fringe scale per nm of wavelength difference to blue."""
FRINGE_PERCENT: float = 0.01
"""UE4 reads ``SceneFringeIntensity`` in percent."""


@dataclass(frozen=True)
class LensSettings:
    """The rgb lens attributes (CARLA blueprint names and defaults)."""

    lens_circle_multiplier: float = 0.0
    lens_circle_falloff: float = 5.0
    chromatic_aberration_intensity: float = 0.0
    chromatic_aberration_offset: float = 0.0

    @property
    def vignetting(self) -> bool:
        """True when the lens circle darkens anything."""
        return self.lens_circle_multiplier > 0.0

    @property
    def aberration(self) -> bool:
        """True when a channel is displaced."""
        return self.chromatic_aberration_intensity > 0.0 and self.chromatic_aberration_offset < 1.0

    @property
    def active(self) -> bool:
        """True when the lens changes an image."""
        return self.vignetting or self.aberration


def vignette_gain(width: int, height: int, multiplier: float, falloff: float) -> np.ndarray:
    """(H, W) float32 brightness gain of the lens circle (see the module docstring)."""
    x = (np.arange(width) + 0.5) - width / 2.0
    y = (np.arange(height) + 0.5) - height / 2.0
    rho = np.sqrt(x[None, :] ** 2 + y[:, None] ** 2) / math.hypot(width / 2.0, height / 2.0)
    return (1.0 - np.minimum(1.0, (multiplier / LENS_CIRCLE_MULTIPLIER_MAX) * rho ** falloff)).astype(np.float32)


def chromatic_scales(intensity: float, offset: float) -> tuple[float, float]:
    """(red, green) screen-position scales of UE4's colour fringe (blue: 0)."""
    if offset >= 1.0:
        return 0.0, 0.0
    lr, lg, lb = PRIMARY_WAVELENGTHS_NM
    k = FRINGE_PERCENT * intensity / (1.0 - offset)
    return k * FRINGE_SLOPE_PER_NM * (lr - lb), k * FRINGE_SLOPE_PER_NM * (lg - lb)


def _axis_samples(n: int, scale: float, offset: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bilinear taps (i0, i1, weight of i1) along one axis of ``n`` px for a fringe ``scale``."""
    p = ((np.arange(n) + 0.5) / n) * 2.0 - 1.0
    q = p - np.sign(p) * np.maximum(0.0, np.abs(p) - offset) * scale
    src = (q + 1.0) * 0.5 * n - 0.5  # continuous pixel index (centres at integers)
    src = np.clip(src, 0.0, n - 1.0)  # clamped sampler
    i0 = np.minimum(np.floor(src).astype(np.int64), max(n - 2, 0))
    w = src - i0
    i1 = np.minimum(i0 + 1, n - 1)
    return i0, i1, w.astype(np.float32)


@njit(cache=True)
def _apply(src, out, gain, use_gain, rx0, rx1, rwx, ry0, ry1, rwy, gx0, gx1, gwx, gy0, gy1, gwy):
    """BGRA ``src`` → ``out``: red and green resampled, all colours times ``gain``, alpha copied."""
    h, w = src.shape[0], src.shape[1]
    for j in range(h):
        for i in range(w):
            a = rwx[i]
            b = rwy[j]
            r = ((1.0 - b) * ((1.0 - a) * src[ry0[j], rx0[i], 2] + a * src[ry0[j], rx1[i], 2])
                 + b * ((1.0 - a) * src[ry1[j], rx0[i], 2] + a * src[ry1[j], rx1[i], 2]))
            a = gwx[i]
            b = gwy[j]
            g = ((1.0 - b) * ((1.0 - a) * src[gy0[j], gx0[i], 1] + a * src[gy0[j], gx1[i], 1])
                 + b * ((1.0 - a) * src[gy1[j], gx0[i], 1] + a * src[gy1[j], gx1[i], 1]))
            bl = float(src[j, i, 0])
            if use_gain:
                k = gain[j, i]
                r *= k
                g *= k
                bl *= k
            out[j, i, 0] = min(255, int(bl + 0.5))
            out[j, i, 1] = min(255, int(g + 0.5))
            out[j, i, 2] = min(255, int(r + 0.5))
            out[j, i, 3] = src[j, i, 3]


class LensEffect:
    """The lens of one rgb camera: tables built once per resolution, applied per image.

    Args:
        width, height: image size [px].
        settings: the camera's lens attributes.
    """

    def __init__(self, width: int, height: int, settings: LensSettings) -> None:
        self.width, self.height, self.settings = int(width), int(height), settings
        s = settings
        self.gain = vignette_gain(self.width, self.height, s.lens_circle_multiplier, s.lens_circle_falloff) \
            if s.vignetting else np.ones((1, 1), np.float32)
        sr, sg = chromatic_scales(s.chromatic_aberration_intensity, s.chromatic_aberration_offset) \
            if s.aberration else (0.0, 0.0)
        off = s.chromatic_aberration_offset
        self._taps = (*_axis_samples(self.width, sr, off), *_axis_samples(self.height, sr, off),
                      *_axis_samples(self.width, sg, off), *_axis_samples(self.height, sg, off))

    def apply(self, bgra: np.ndarray) -> np.ndarray:
        """A new (H, W, 4) uint8 BGRA image: ``bgra`` seen through the lens (the input is not modified)."""
        if bgra.shape != (self.height, self.width, 4) or bgra.dtype != np.uint8:
            raise ValueError(f"expected a ({self.height}, {self.width}, 4) uint8 BGRA image, got "
                             f"{bgra.shape} {bgra.dtype}")
        if not self.settings.active:
            return bgra.copy()
        out = np.empty_like(bgra)
        _apply(np.ascontiguousarray(bgra), out, self.gain, self.settings.vignetting, *self._taps)
        return out
