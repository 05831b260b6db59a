"""``sensor.lidar.ray_cast`` from rendered depth (no ray tracer needed).

Eight 45° depth cameras around the lidar (yaw ``22.5° + k · 45°`` in the
sensor frame, a small overlap at the seams; a half-turn sweep starting at 0°
or 180° needs four) are rendered by the same rasteriser, only those the
tick's sweep crosses; each laser ray (elevation of its channel, azimuth of
its firing) looks up the planar depth ``d`` of the pixel it passes through in
the camera whose sector holds its azimuth, and the hit point is
``(d / x_ray) · ray`` with ``x_ray`` the ray's component along that camera's
axis. The lookup of all rays is one njit loop.

As CARLA's ``ARayCastSemanticLidar::SimulateLidar`` / ``ARayCastLidar``:

* each tick covers ``rotation_frequency · 360° / fps`` of azimuth (at most a
  full turn), continuing where the previous tick stopped (derived from the
  frame number: frame k starts at ``k · sector``); each channel fires
  ``RoundHalfFromZero(points_per_second / fps / channels)`` rays at azimuths
  ``start + i · sector / n`` (i = 0 .. n−1);
* channels are spaced evenly from ``upper_fov`` down to ``lower_fov``; points
  are written channel by channel, each in firing order;
* drop-off: a ray is dropped before it is cast with probability
  ``dropoff_general_rate``; a hit of intensity ``I ≤ dropoff_intensity_limit``
  is kept with probability ``α·I + β``, ``α = dropoff_zero_intensity /
  dropoff_intensity_limit``, ``β = 1 − dropoff_zero_intensity`` (CARLA's
  ``PostprocessDetection``); the draws come from
  :func:`letfuser_bench.envs.sensors.noise.tick_rng` (route seed, sensor id,
  frame), so a tick's cloud is reproducible bit for bit;
* output (N, 4) float32 [x, y, z, intensity] in the sensor frame (x forward,
  y right, z up, left-handed as CARLA), intensity
  ``exp(−atmosphere_attenuation_rate · distance)``; rays with no hit within
  ``range`` give no point.

Not modelled: ``noise_stddev`` (0 in CARLA's blueprint and on the leaderboard).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from letfuser_bench.envs.sensors.lighting import Lighting
from letfuser_bench.envs.sensors.noise import STREAM_LIDAR, tick_rng
from letfuser_bench.envs.sensors.renderer import FAR_PLANE, CameraRenderer, Pose, PreparedScene
from letfuser_bench.envs.sensors.specs import LidarSpec
from letfuser_bench.envs.sensors.transforms import rotation_matrix_rad, sensor_world_pose
from letfuser_bench.envs.world.geometry import BoxSet

__all__ = ["LidarRenderer", "ATMOSPHERE_ATTENUATION", "N_FACES", "face_of", "points_per_channel"]

ATMOSPHERE_ATTENUATION: float = 0.004
"""CARLA's default ``atmosphere_attenuation_rate`` [1/m] (also the leaderboard's)."""
N_FACES = 8
"""Depth cameras around the lidar (45° each): fewer pixels per degree of sweep than four 90° faces."""
SEAM_PX = 2.0
"""Overlap of neighbouring faces [px each side], so every ray's 2x2 neighbourhood lies inside its face."""
OVERSAMPLE = 1.5
"""Face pixels per ray spacing (the finer of the elevation and azimuth steps)."""
_SKY_DEPTH = 0.999 * FAR_PLANE
_FLOAT_EPS = float(np.finfo(np.float32).eps)  # CARLA's "active" test for drop-off rates


def points_per_channel(spec: LidarSpec, fps: float) -> int:
    """Rays per channel per tick: CARLA's ``RoundHalfFromZero(points_per_second · dt / channels)`` (≥ 1)."""
    x = spec.points_per_second / float(fps) / spec.channels
    return max(1, int(math.floor(x + 0.5)))


@njit(cache=True, inline="always")
def _edge_depth(depth, sem, s, j0, i0, fu, fv, width, height):
    """Depth at (i0 + fu, j0 + fv) where the 2x2 neighbourhood is not one plane (an edge, a crease, sky).

    The surface of the nearest pixel wins, and its plane is rebuilt from the
    samples carrying its semantic tag, on which 1/d is affine in the image:
    three of the four span it (a crease: ground meeting a wall, say); two in
    a row (or column) span it with the next row (column) beyond them, which
    matters at grazing angles, where a ground pixel spans metres. Failing
    that, the nearest pixel's depth.
    """
    jn = j0 + (1 if fv >= 0.5 else 0)
    iN = i0 + (1 if fu >= 0.5 else 0)
    dn = float(depth[s, jn, iN])
    if dn >= _SKY_DEPTH:
        return dn
    tn = sem[s, jn, iN]
    m00 = sem[s, j0, i0] == tn
    m01 = sem[s, j0, i0 + 1] == tn
    m10 = sem[s, j0 + 1, i0] == tn
    m11 = sem[s, j0 + 1, i0 + 1] == tn
    w00 = 1.0 / depth[s, j0, i0]
    w01 = 1.0 / depth[s, j0, i0 + 1]
    w10 = 1.0 / depth[s, j0 + 1, i0]
    w11 = 1.0 / depth[s, j0 + 1, i0 + 1]
    same = int(m00) + int(m01) + int(m10) + int(m11)
    w = -1.0
    if same == 3:
        if not m11:
            w = w00 + fu * (w01 - w00) + fv * (w10 - w00)
        elif not m00:
            w = w11 + (1.0 - fu) * (w10 - w11) + (1.0 - fv) * (w01 - w11)
        elif not m01:
            w = w00 + fv * (w10 - w00) + fu * (w11 - w10)
        else:
            w = w00 + fu * (w01 - w00) + fv * (w11 - w01)
    elif same == 2 and m00 == m01:  # a row of two: extend with the row beyond it
        jr = jn + (jn - (j0 + 1 - (jn - j0)))
        if 0 <= jr < height and sem[s, jr, i0] == tn and sem[s, jr, i0 + 1] == tn:
            a = (1.0 - fu) / depth[s, jn, i0] + fu / depth[s, jn, i0 + 1]
            b = (1.0 - fu) / depth[s, jr, i0] + fu / depth[s, jr, i0 + 1]
            w = a + ((j0 + fv) - jn) / (jr - jn) * (b - a)
    elif same == 2 and m00 == m10:  # a column of two: extend with the column beyond it
        ir = iN + (iN - (i0 + 1 - (iN - i0)))
        if 0 <= ir < width and sem[s, j0, ir] == tn and sem[s, j0 + 1, ir] == tn:
            a = (1.0 - fv) / depth[s, j0, iN] + fv / depth[s, j0 + 1, iN]
            b = (1.0 - fv) / depth[s, j0, ir] + fv / depth[s, j0 + 1, ir]
            w = a + ((i0 + fu) - iN) / (ir - iN) * (b - a)
    if not w > 0.0:
        return dn
    d = 1.0 / w
    return d if d < _SKY_DEPTH else dn


def face_of(az: np.ndarray) -> np.ndarray:
    """Index of the face whose 45° sector holds each azimuth [rad] (face k spans [k·45°, (k+1)·45°))."""
    return np.floor(np.mod(az, 2.0 * math.pi) / (2.0 * math.pi / N_FACES)).astype(np.int64) % N_FACES


@njit(cache=True)
def _cast(elev, az_cos, az_sin, face, face_cos, face_sin, depth, sem, slot, fx, fy, cx, cy, width, height, max_range,
          atten, use_general, ray_keep, use_intensity, u_int, limit, alpha, beta, out):
    """Trace every ray of the tick against the face depth maps; write kept points to ``out``; return their count."""
    n = 0
    for c in range(elev.size):
        se = math.sin(elev[c])
        ce = math.cos(elev[c])
        for p in range(az_cos.size):
            if use_general and not ray_keep[c, p]:
                continue
            dx = ce * az_cos[p]
            dy = ce * az_sin[p]
            dz = se
            k = face[p]
            cp = face_cos[k]
            sp = face_sin[k]
            xc = cp * dx + sp * dy
            yc = -sp * dx + cp * dy
            uf = cx + fx * yc / xc - 0.5
            vf = cy - fy * dz / xc - 0.5
            i0 = min(max(int(math.floor(uf)), 0), width - 2)
            j0 = min(max(int(math.floor(vf)), 0), height - 2)
            fu = min(max(uf - i0, 0.0), 1.0)
            fv = min(max(vf - j0, 0.0), 1.0)
            s = slot[k]
            d00 = float(depth[s, j0, i0])
            d01 = float(depth[s, j0, i0 + 1])
            d10 = float(depth[s, j0 + 1, i0])
            d11 = float(depth[s, j0 + 1, i0 + 1])
            dmax = max(max(d00, d01), max(d10, d11))
            w00 = 1.0 / d00
            w01 = 1.0 / d01
            w10 = 1.0 / d10
            w11 = 1.0 / d11
            wmax = max(max(w00, w01), max(w10, w11))
            if dmax < _SKY_DEPTH and abs(w00 + w11 - w01 - w10) <= 1e-4 * wmax:
                # inverse depth is affine in screen space on a plane: bilinear 1/d is exact there
                w = (1.0 - fv) * ((1.0 - fu) * w00 + fu * w01) + fv * ((1.0 - fu) * w10 + fu * w11)
                d = 1.0 / w
            else:
                d = _edge_depth(depth, sem, s, j0, i0, fu, fv, width, height)
            if d >= _SKY_DEPTH:
                continue
            t = d / xc
            if t > max_range:
                continue
            inten = math.exp(-atten * t)
            if use_intensity and inten <= limit and not u_int[c, p] < alpha * inten + beta:
                continue
            out[n, 0] = dx * t
            out[n, 1] = dy * t
            out[n, 2] = dz * t
            out[n, 3] = inten
            n += 1
    return n


class LidarRenderer:
    """Simulates one lidar spec over a prepared scene.

    Args:
        scene: the static world.
        spec: the lidar spec (channels, range, rates, fov, attenuation, drop-off).
        fps: simulation rate [Hz] (20 on the leaderboard).
        max_width: cap on the per-face camera width [px] (cost control).
    """

    def __init__(self, scene: PreparedScene, spec: LidarSpec, fps: float = 20.0, max_width: int = 1024) -> None:
        self.spec = spec
        self.fps = float(fps)
        self.sector_deg = min(360.0, 360.0 * spec.rotation_frequency / self.fps)
        self.points_per_channel = points_per_channel(spec, self.fps)
        el_step = (spec.upper_fov - spec.lower_fov) / max(1, spec.channels - 1)
        az_step = self.sector_deg / self.points_per_channel
        target = max(0.05, min(el_step if spec.channels > 1 else az_step, az_step) / OVERSAMPLE)  # deg per px
        f = math.degrees(1.0) / target  # px per rad at the face centre
        half = math.radians(180.0 / N_FACES + SEAM_PX * target)
        width = int(min(max_width, max(32, math.ceil(2.0 * f * math.tan(half)))))
        fx = width / (2.0 * math.tan(half))
        e_max = math.radians(max(abs(spec.upper_fov), abs(spec.lower_fov), 1.0))
        half_h = fx * math.tan(e_max) / math.cos(half) + SEAM_PX
        height = int(min(4096, 2 * math.ceil(half_h)))
        self.camera = CameraRenderer(scene, width, height, math.degrees(2.0 * half),
                                     view_range=max(spec.range, 1.0) + 10.0)
        self.elevations = np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))
        self._general = spec.dropoff_general_rate > _FLOAT_EPS
        self._intensity = spec.dropoff_zero_intensity > 0.0 and spec.dropoff_intensity_limit > 0.0
        self._alpha = spec.dropoff_zero_intensity / spec.dropoff_intensity_limit if self._intensity else 0.0
        self._beta = 1.0 - spec.dropoff_zero_intensity
        self._face_yaw = (np.arange(N_FACES) + 0.5) * (2.0 * math.pi / N_FACES)
        self._face_cos, self._face_sin = np.cos(self._face_yaw), np.sin(self._face_yaw)
        self._out = np.empty((spec.channels * self.points_per_channel, 4), np.float32)

    @property
    def rays_per_tick(self) -> int:
        """Rays fired per tick before the general drop-off (channels × points per channel)."""
        return self.spec.channels * self.points_per_channel

    def _azimuths(self, frame: int) -> np.ndarray:
        """(P,) firing azimuths of one channel this tick [rad]."""
        start = (frame * self.sector_deg) % 360.0 if self.sector_deg < 360.0 else 0.0
        return np.radians(start + np.arange(self.points_per_channel) * (self.sector_deg / self.points_per_channel))

    def read(self, ego: Pose, boxes: BoxSet | None, frame: int, lighting: Lighting | None = None,
             seed: int = 0) -> np.ndarray:
        """(N, 4) float32 [x, y, z, intensity] point cloud for this tick.

        Args:
            ego: the vehicle pose.
            boxes: this frame's dynamic boxes.
            frame: the simulation frame (sweep position and drop-off draws).
            lighting: passed to the renderer (depth does not depend on it).
            seed: the route's seed (drop-off draws; unused without drop-off).
        """
        spec = self.spec
        az = self._azimuths(frame)
        face = face_of(az)
        faces = np.unique(face)
        pitch = float(getattr(ego, "pitch", 0.0))
        roll = float(getattr(ego, "roll", 0.0))
        pos, r_ws = sensor_world_pose(ego.x, ego.y, ego.z, ego.yaw, spec.mount, pitch, roll)
        rots = np.array([r_ws @ rotation_matrix_rad(0.0, 0.0, self._face_yaw[k]) for k in faces])
        out = self.camera.render(np.repeat(pos[None], faces.size, 0), rots, boxes, lighting)
        slot = np.full(N_FACES, -1, np.int64)
        slot[faces] = np.arange(faces.size)
        shape = (spec.channels, self.points_per_channel)
        ray_keep = np.ones((1, 1), np.bool_)  # placeholders when a drop-off stage is off
        u_int = np.ones((1, 1))
        if self._general or self._intensity:
            rng = tick_rng(seed, spec.id, frame, STREAM_LIDAR)
            if self._general:
                ray_keep = rng.random(shape) >= spec.dropoff_general_rate
            if self._intensity:
                u_int = rng.random(shape)
        cam = self.camera
        n = _cast(self.elevations, np.cos(az), np.sin(az), face, self._face_cos, self._face_sin, out.depth,
                  out.semantic, slot,
                  cam.fx, cam.fy, cam.cx, cam.cy, cam.width, cam.height, float(spec.range),
                  float(spec.atmosphere_attenuation_rate),
                  self._general, ray_keep, self._intensity, u_int, float(spec.dropoff_intensity_limit),
                  self._alpha, self._beta, self._out)
        return self._out[:n].copy()
