"""``sensor.lidar.ray_cast`` from rendered depth (no ray tracer needed).

Four 90° depth cameras around the lidar (yaw 0, 90, 180, 270 in the sensor
frame) are rendered by the same rasteriser; each laser ray (elevation of its
channel, azimuth of its firing) looks up the planar depth ``d`` of the pixel
it passes through in the camera covering its azimuth, and the hit point is
``(d / x_ray) · ray`` with ``x_ray`` the ray's component along that camera's
axis.

Like CARLA 0.9.10: each tick covers ``360° · rotation_frequency / fps`` of
azimuth (at most a full turn), continuing where the previous tick stopped
(derived from the frame number: frame k starts at ``k · sector``);
``points_per_second / fps`` points per tick spread over the channels;
channels spaced evenly from ``upper_fov`` down to ``lower_fov``; output
(N, 4) float32 [x, y, z, intensity] in the sensor frame (x forward, y right,
z up, left-handed as CARLA), intensity ``exp(−0.004 · distance)``; rays with
no hit within ``range`` give no point. Not modelled: CARLA's random point
drop-off (``dropoff_*`` attributes) and noise.
"""
from __future__ import annotations

import math

import numpy as np

from letfuser_bench.envs.sensors.lighting import Lighting
from letfuser_bench.envs.sensors.renderer import CameraRenderer, Pose, PreparedScene
from letfuser_bench.envs.sensors.specs import LidarSpec
from letfuser_bench.envs.sensors.transforms import rotation_matrix_rad, sensor_world_pose
from letfuser_bench.envs.world.geometry import BoxSet

__all__ = ["LidarRenderer", "ATMOSPHERE_ATTENUATION"]

ATMOSPHERE_ATTENUATION: float = 0.004  # CARLA default atmosphere_attenuation_rate [1/m]


class LidarRenderer:
    """Simulates one lidar spec over a prepared scene.

    Args:
        scene: the static world.
        spec: the lidar spec (channels, range, rates, fov).
        fps: simulation rate [Hz] (20 on the leaderboard).
        max_width: cap on the per-face camera width [px] (cost control).
    """

    def __init__(self, scene: PreparedScene, spec: LidarSpec, fps: float = 20.0, max_width: int = 1024) -> None:
        self.spec = spec
        self.fps = float(fps)
        self.sector_deg = min(360.0, 360.0 * spec.rotation_frequency / self.fps)
        self.points_per_channel = max(1, int(spec.points_per_second / self.fps / spec.channels))
        el_step = (spec.upper_fov - spec.lower_fov) / max(1, spec.channels - 1)
        az_step = self.sector_deg / self.points_per_channel
        target = max(0.05, min(el_step if spec.channels > 1 else az_step, az_step) / 1.5)  # deg per pixel
        width = int(min(max_width, max(64, math.ceil(114.59 / target))))
        e_max = math.radians(max(abs(spec.upper_fov), abs(spec.lower_fov), 1.0))
        f = width / 2.0
        half_h = f * math.tan(e_max) / math.cos(math.pi / 4) + 2.0
        height = int(min(4096, 2 * math.ceil(half_h)))
        self.camera = CameraRenderer(scene, width, height, 90.0, view_range=max(spec.range, 1.0) + 10.0)
        self.elevations = np.radians(np.linspace(spec.upper_fov, spec.lower_fov, spec.channels))

    def _ray_angles(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        start = (frame * self.sector_deg) % 360.0 if self.sector_deg < 360.0 else 0.0
        az = np.radians(start + (np.arange(self.points_per_channel) + 0.5) * self.sector_deg / self.points_per_channel)
        el = np.repeat(self.elevations, az.size)
        return el, np.tile(az, self.elevations.size)

    def read(self, ego: Pose, boxes: BoxSet | None, frame: int, lighting: Lighting | None = None) -> np.ndarray:
        """(N, 4) float32 [x, y, z, intensity] point cloud for this tick."""
        el, az = self._ray_angles(frame)
        ce = np.cos(el)
        dirs = np.stack([ce * np.cos(az), ce * np.sin(az), np.sin(el)], axis=1)  # sensor frame
        cam_idx = np.round(np.mod(az, 2 * math.pi) / (math.pi / 2)).astype(np.int64) % 4
        used = np.unique(cam_idx)
        pitch = float(getattr(ego, "pitch", 0.0))
        roll = float(getattr(ego, "roll", 0.0))
        pos, r_ws = sensor_world_pose(ego.x, ego.y, ego.z, ego.yaw, self.spec.mount, pitch, roll)
        rots = np.array([r_ws @ rotation_matrix_rad(0.0, 0.0, k * math.pi / 2) for k in used])
        out = self.camera.render(np.repeat(pos[None], used.size, 0), rots, boxes, lighting)
        slot = np.full(4, -1, np.int64)
        slot[used] = np.arange(used.size)
        psi = cam_idx * (math.pi / 2)
        cp, sp = np.cos(psi), np.sin(psi)
        x_c = cp * dirs[:, 0] + sp * dirs[:, 1]
        y_c = -sp * dirs[:, 0] + cp * dirs[:, 1]
        z_c = dirs[:, 2]
        cam = self.camera
        # continuous pixel coordinates relative to pixel centres, and the 2x2 neighbourhood
        uf = cam.cx + cam.fx * y_c / x_c - 0.5
        vf = cam.cy - cam.fy * z_c / x_c - 0.5
        i0 = np.clip(np.floor(uf), 0, cam.width - 2).astype(np.int64)
        j0 = np.clip(np.floor(vf), 0, cam.height - 2).astype(np.int64)
        fu = np.clip(uf - i0, 0.0, 1.0)
        fv = np.clip(vf - j0, 0.0, 1.0)
        k = slot[cam_idx]
        d00 = out.depth[k, j0, i0].astype(np.float64)
        d01 = out.depth[k, j0, i0 + 1].astype(np.float64)
        d10 = out.depth[k, j0 + 1, i0].astype(np.float64)
        d11 = out.depth[k, j0 + 1, i0 + 1].astype(np.float64)
        # inverse depth is affine in screen space on a plane, so bilinear 1/d is exact there;
        # where the 2x2 neighbourhood is not affine (a depth edge, sky) take the nearest pixel
        w00, w01, w10, w11 = 1.0 / d00, 1.0 / d01, 1.0 / d10, 1.0 / d11
        w = (1 - fv) * ((1 - fu) * w00 + fu * w01) + fv * ((1 - fu) * w10 + fu * w11)
        wmax = np.maximum(np.maximum(w00, w01), np.maximum(w10, w11))
        near_u = np.where(fu < 0.5, 0, 1)
        near_v = np.where(fv < 0.5, 0, 1)
        d_near = np.choose(near_v * 2 + near_u, [d00, d01, d10, d11])
        dmax = np.maximum(np.maximum(d00, d01), np.maximum(d10, d11))
        smooth = (dmax < 999.0) & (np.abs(w00 + w11 - w01 - w10) <= 1e-4 * wmax)
        d = np.where(smooth, 1.0 / w, d_near)
        t = d / x_c
        keep = (d < 999.0) & (t <= self.spec.range)
        pts = dirs[keep] * t[keep, None]
        inten = np.exp(-ATMOSPHERE_ATTENUATION * t[keep])
        return np.column_stack([pts, inten]).astype(np.float32)
