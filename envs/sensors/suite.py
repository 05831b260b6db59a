"""The agent's sensor list, read every tick into the leaderboard ``input_data`` format.

::

    suite = SensorSuite(agent.sensors(), scene)           # validates; SensorSpecError if bad
    input_data = suite.read(ego, boxes, frame, lighting)   # {id: (frame, data)}

Cameras with the same mount, resolution and fov share one render pass (an
rgb + depth + semantic triple at one mount is rendered once), and all passes
of one resolution and fov are rendered in a single njit call.

Per sensor, the modelled CARLA attributes of its spec apply: the rgb lens
(:mod:`letfuser_bench.envs.sensors.lens`, rgb data only; the raw frames and
depth / semantic data are untouched), the lidar's drop-off, and GNSS / IMU
noise. Random draws are keyed by ``(noise_seed, sensor id, frame)``
(:mod:`letfuser_bench.envs.sensors.noise`): the caller passes the route's seed
and a tick reads the same whenever and wherever it is read.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from letfuser_bench.envs.sensors.carla_format import encode_depth, encode_semantic
from letfuser_bench.envs.sensors.kinematics import (
    EgoKinematics,
    add_gnss_noise,
    add_imu_noise,
    read_gnss,
    read_imu,
    read_speedometer,
)
from letfuser_bench.envs.sensors.lens import LensEffect, LensSettings
from letfuser_bench.envs.sensors.lidar import LidarRenderer
from letfuser_bench.envs.sensors.lighting import Lighting
from letfuser_bench.envs.sensors.noise import STREAM_GNSS, STREAM_IMU, tick_rng
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene
from letfuser_bench.envs.sensors.specs import (
    CameraSpec,
    GnssSpec,
    ImuSpec,
    LidarSpec,
    SensorSpec,
    SpeedometerSpec,
    parse_sensor_specs,
)
from letfuser_bench.envs.sensors.transforms import Mount
from letfuser_bench.envs.world.geometry import BoxSet

__all__ = ["SensorSuite", "CameraFrame", "lens_settings"]


@dataclass(frozen=True)
class CameraFrame:
    """Raw images of one camera mount from its render pass (shared by co-located cameras).

    Attributes:
        bgra: (H, W, 4) uint8 colour, BGRA.
        depth: (H, W) float32 planar depth [m] (1000 for sky).
        semantic: (H, W) uint8 CARLA tags.
    """

    bgra: np.ndarray
    depth: np.ndarray
    semantic: np.ndarray


class SensorSuite:
    """Validated sensors of one agent, rendered over one town.

    Args:
        specs: leaderboard-style sensor dicts or parsed specs.
        scene: the town's prepared static mesh.
        view_range: camera culling radius [m].
        near: camera near plane [m].
        gnss_reference: (lat_ref, lon_ref) [deg] of the town's Mercator origin.
        fps: simulation rate [Hz] (lidar sweep per tick).
        occlusion_culling: renderer option (images identical either way).

    Raises:
        SensorSpecError: if the list is invalid.
    """

    def __init__(
        self,
        specs: Iterable[Mapping[str, Any] | SensorSpec],
        scene: PreparedScene,
        view_range: float = 150.0,
        near: float = 0.1,
        gnss_reference: tuple[float, float] = (0.0, 0.0),
        fps: float = 20.0,
        occlusion_culling: bool = True,
    ) -> None:
        self.specs: tuple[SensorSpec, ...] = parse_sensor_specs(specs)
        self.scene = scene
        self.gnss_reference = (float(gnss_reference[0]), float(gnss_reference[1]))
        # render passes: one per distinct (mount, width, height, fov); grouped by (width, height, fov)
        self._pass_of: dict[str, tuple[tuple[int, int, float], int]] = {}
        groups: dict[tuple[int, int, float], list[Mount]] = {}
        keys: dict[tuple, tuple[tuple[int, int, float], int]] = {}
        for s in self.specs:
            if isinstance(s, CameraSpec):
                if s.render_key not in keys:
                    g = (s.width, s.height, s.fov)
                    groups.setdefault(g, []).append(s.mount)
                    keys[s.render_key] = (g, len(groups[g]) - 1)
                self._pass_of[s.id] = keys[s.render_key]
        self._groups = {
            g: (CameraRenderer(scene, g[0], g[1], g[2], view_range=view_range, near=near,
                               occlusion_culling=occlusion_culling), mounts)
            for g, mounts in groups.items()
        }
        self._lidars = {s.id: LidarRenderer(scene, s, fps=fps) for s in self.specs if isinstance(s, LidarSpec)}
        self._lenses: dict[str, LensEffect] = {}
        shared: dict[tuple[int, int, LensSettings], LensEffect] = {}
        for s in self.specs:
            if isinstance(s, CameraSpec) and s.kind == "rgb":
                settings = lens_settings(s)
                if settings.active:
                    key = (s.width, s.height, settings)
                    self._lenses[s.id] = shared.setdefault(key, LensEffect(s.width, s.height, settings))

    @property
    def n_render_passes(self) -> int:
        """Distinct camera mounts/intrinsics rendered per tick."""
        return sum(len(m) for _, m in self._groups.values())

    @property
    def camera_ids(self) -> list[str]:
        return [s.id for s in self.specs if isinstance(s, CameraSpec)]

    def render_cameras(self, ego: EgoKinematics, boxes: BoxSet | None = None,
                       lighting: Lighting | None = None,
                       columns: Mapping[str, tuple[int, int]] | None = None) -> dict[str, CameraFrame]:
        """Raw images of every camera id (co-located cameras share the same arrays).

        ``columns`` maps camera ids to the pixel columns ``(lo, hi)`` their caller needs (see
        :meth:`CameraRenderer.render`; a pass shared by several ids draws the union of theirs,
        and all columns as soon as one of them is not listed); the other columns read as sky.
        """
        windows = self._windows(columns) if columns else {}
        outputs = {g: r.render_mounts(ego, mounts, boxes, lighting, windows.get(g))
                   for g, (r, mounts) in self._groups.items()}
        frames: dict[str, CameraFrame] = {}
        cache: dict[tuple, CameraFrame] = {}
        for cid, (g, k) in self._pass_of.items():
            if (g, k) not in cache:
                o = outputs[g]
                cache[(g, k)] = CameraFrame(o.bgra[k], o.depth[k], o.semantic[k])
            frames[cid] = cache[(g, k)]
        return frames

    def _windows(self, columns: Mapping[str, tuple[int, int]]) -> dict[tuple[int, int, float], list]:
        """Per render group, the column window of each of its passes (None: all columns)."""
        spans: dict[tuple[tuple[int, int, float], int], tuple[int, int] | None] = {}
        for cid, key in self._pass_of.items():
            c = columns.get(cid)
            if c is None:
                spans[key] = None
            elif key not in spans:
                spans[key] = (int(c[0]), int(c[1]))
            elif spans[key] is not None:
                lo, hi = spans[key]
                spans[key] = (min(lo, int(c[0])), max(hi, int(c[1])))
        return {g: [spans[(g, k)] for k in range(len(mounts))] for g, (_, mounts) in self._groups.items()}

    def read_with_frames(
        self, ego: EgoKinematics, boxes: BoxSet | None, frame: int, lighting: Lighting | None = None,
        noise_seed: int = 0,
    ) -> tuple[dict[str, tuple[int, Any]], dict[str, CameraFrame]]:
        """:meth:`read` plus the raw camera frames (float depth, tags, lens-free colour) it was built from."""
        frames = self.render_cameras(ego, boxes, lighting) if self._groups else {}
        data: dict[str, tuple[int, Any]] = {}
        rgb_given: set[int] = set()
        for s in self.specs:
            if isinstance(s, CameraSpec):
                f = frames[s.id]
                if s.kind == "rgb":
                    lens = self._lenses.get(s.id)
                    if lens is not None:
                        img = lens.apply(f.bgra)
                    else:
                        img = f.bgra if id(f.bgra) not in rgb_given else f.bgra.copy()
                        rgb_given.add(id(f.bgra))
                elif s.kind == "depth":
                    img = encode_depth(f.depth)
                else:
                    img = encode_semantic(f.semantic)
                data[s.id] = (frame, img)
            elif isinstance(s, LidarSpec):
                data[s.id] = (frame, self._lidars[s.id].read(ego, boxes, frame, lighting, seed=noise_seed))
            elif isinstance(s, GnssSpec):
                value = read_gnss(ego, s.mount, *self.gnss_reference)
                if any(s.noise_stddev) or any(s.noise_bias):
                    value = add_gnss_noise(value, s.noise_stddev, s.noise_bias,
                                           tick_rng(noise_seed, s.id, frame, STREAM_GNSS))
                data[s.id] = (frame, value)
            elif isinstance(s, ImuSpec):
                value = read_imu(ego, s.mount)
                if any(s.accel_stddev) or any(s.gyro_stddev) or any(s.gyro_bias):
                    value = add_imu_noise(value, s.accel_stddev, s.gyro_stddev, s.gyro_bias,
                                          tick_rng(noise_seed, s.id, frame, STREAM_IMU))
                data[s.id] = (frame, value)
            elif isinstance(s, SpeedometerSpec):
                data[s.id] = (frame, read_speedometer(ego))
        return data, frames

    def read(
        self, ego: EgoKinematics, boxes: BoxSet | None, frame: int, lighting: Lighting | None = None,
        noise_seed: int = 0,
    ) -> dict[str, tuple[int, Any]]:
        """One tick of sensor data, ``{sensor id: (frame, data)}`` as the leaderboard hands to ``run_step``.

        Cameras give (H, W, 4) uint8 BGRA (rgb; depth encoded; tag in red),
        lidar (N, 4) float32, gnss float64 [lat, lon, alt], imu float64
        [ax, ay, az, gx, gy, gz, compass], speedometer {'speed': m/s}.

        Args:
            ego: the ego state (pose for cameras, kinematics for imu/speed).
            boxes: this frame's dynamic boxes (leave the ego out unless its
                body should be visible).
            frame: the simulation frame number carried in each tuple.
            lighting: per-route lighting (default lighting if None).
            noise_seed: the route's seed, keying the lidar drop-off and the
                GNSS / IMU noise draws (no effect on noise-free sensors).
        """
        return self.read_with_frames(ego, boxes, frame, lighting, noise_seed)[0]


def lens_settings(spec: CameraSpec) -> LensSettings:
    """The lens attributes of a camera spec."""
    return LensSettings(spec.lens_circle_multiplier, spec.lens_circle_falloff,
                        spec.chromatic_aberration_intensity, spec.chromatic_aberration_offset)
