"""Lidar and lens speed on one core: the leaderboard's settings beside the former ones.

    python benchmarks/lidar_speed.py                 # busy synthetic town
    python benchmarks/lidar_speed.py --town town05   # a real town with 1WN traffic

Prints, for an ego driving 0.5 m per frame with moving traffic:

* lidar rows — rays cast per tick (before the general drop-off), points
  returned per tick (mean), farthest point [m], ms of CPU per tick and rays
  cast per CPU second, for

  - ``declared``: a lidar given by type and pose only (CARLA's blueprint
    defaults: 32 channels, 10 m, 56,000 points/s), as every track but lb1 reads it;
  - ``lb1``: the same lidar after the leaderboard-1.0 overrides (64 channels,
    85 m, 600,000 points/s, drop-off 0.45 / 0.8 / 0.4);
  - ``…, no drop-off`` / ``…, former method``: the same rays (no drop-off)
    traced now and the way this module did before (four 90° depth faces,
    numpy lookups), for the before / after comparison; the share of rays
    whose hit agrees within 1 cm between the two is printed;

* lens rows — ms per rgb image of the lb1 lens (vignetting + chromatic
  aberration) at 320×160 and 960×480.

Runs on one core (numba threads 1, process pinned; ``--no-pin`` to skip);
the first call (compilation) is excluded; CPU figures keep each frame's
fastest of ``--repeat`` passes.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402
from sensor_speed import _best_rate, load_town_scene, synthetic_scene  # noqa: E402

from letfuser_bench.envs.sensors.lens import LensEffect  # noqa: E402
from letfuser_bench.envs.sensors.lidar import LidarRenderer  # noqa: E402
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene  # noqa: E402
from letfuser_bench.envs.sensors.specs import LidarSpec, parse_sensor_spec  # noqa: E402
from letfuser_bench.envs.sensors.suite import lens_settings  # noqa: E402
from letfuser_bench.envs.sensors.transforms import rotation_matrix_rad, sensor_world_pose  # noqa: E402
from letfuser_bench.sensor_limits import apply_sensor_overrides  # noqa: E402

DECLARED_LIDAR = {"type": "sensor.lidar.ray_cast", "id": "lidar", "x": 1.3, "y": 0.0, "z": 2.5,
                  "roll": 0.0, "pitch": 0.0, "yaw": -90.0}
"""A lidar as agents declare it (TransFuser-style mount), no attributes."""
RGB = {"type": "sensor.camera.rgb", "id": "rgb", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0,
       "yaw": 0.0, "fov": 60}


class FormerLidar:
    """The earlier tracing method, kept for the speed comparison: four 90° faces, numpy lookups, no drop-off."""

    def __init__(self, scene: PreparedScene, spec: LidarSpec, rays: LidarRenderer) -> None:
        self.spec, self.rays = spec, rays
        el_step = (spec.upper_fov - spec.lower_fov) / max(1, spec.channels - 1)
        az_step = rays.sector_deg / rays.points_per_channel
        target = max(0.05, min(el_step, az_step) / 1.5)
        width = int(min(1024, max(64, math.ceil(114.59 / target))))
        half_h = (width / 2.0) * math.tan(math.radians(max(abs(spec.upper_fov), abs(spec.lower_fov)))) \
            / math.cos(math.pi / 4) + 2.0
        self.camera = CameraRenderer(scene, width, int(min(4096, 2 * math.ceil(half_h))), 90.0,
                                     view_range=spec.range + 10.0)

    def read(self, ego, boxes, frame: int) -> np.ndarray:
        """(N, 4) float32 points, one row per hit ray (channel-major firing order)."""
        az = self.rays._azimuths(frame)
        el = np.repeat(self.rays.elevations, az.size)
        az = np.tile(az, self.rays.elevations.size)
        ce = np.cos(el)
        dirs = np.stack([ce * np.cos(az), ce * np.sin(az), np.sin(el)], axis=1)
        idx = np.round(np.mod(az, 2 * math.pi) / (math.pi / 2)).astype(np.int64) % 4
        used = np.unique(idx)
        pos, r_ws = sensor_world_pose(ego.x, ego.y, ego.z, ego.yaw, self.spec.mount)
        rots = np.array([r_ws @ rotation_matrix_rad(0.0, 0.0, k * math.pi / 2) for k in used])
        depth = self.camera.render(np.repeat(pos[None], used.size, 0), rots, boxes).depth
        slot = np.full(4, -1, np.int64)
        slot[used] = np.arange(used.size)
        psi = idx * (math.pi / 2)
        x_c = np.cos(psi) * dirs[:, 0] + np.sin(psi) * dirs[:, 1]
        y_c = -np.sin(psi) * dirs[:, 0] + np.cos(psi) * dirs[:, 1]
        c = self.camera
        uf = c.cx + c.fx * y_c / x_c - 0.5
        vf = c.cy - c.fy * dirs[:, 2] / x_c - 0.5
        i0 = np.clip(np.floor(uf), 0, c.width - 2).astype(np.int64)
        j0 = np.clip(np.floor(vf), 0, c.height - 2).astype(np.int64)
        fu, fv = np.clip(uf - i0, 0, 1), np.clip(vf - j0, 0, 1)
        k = slot[idx]
        d = [depth[k, j0 + a, i0 + b].astype(np.float64) for a in (0, 1) for b in (0, 1)]
        w = [1.0 / x for x in d]
        wi = (1 - fv) * ((1 - fu) * w[0] + fu * w[1]) + fv * ((1 - fu) * w[2] + fu * w[3])
        smooth = (np.maximum.reduce(d) < 999.0) & (np.abs(w[0] + w[3] - w[1] - w[2]) <= 1e-4 * np.maximum.reduce(w))
        near = np.choose(np.where(fv < 0.5, 0, 2) + np.where(fu < 0.5, 0, 1), d)
        dd = np.where(smooth, 1.0 / wi, near)
        t = dd / x_c
        keep = (dd < 999.0) & (t <= self.spec.range)
        pts = dirs[keep] * t[keep, None]
        return np.column_stack([pts, np.exp(-self.spec.atmosphere_attenuation_rate * t[keep])]).astype(np.float32)


def _by_ray(pts: np.ndarray, lidar: LidarRenderer, frame: int) -> np.ndarray:
    """(channels, points per channel) range of each ray's hit [m] (inf: no point), from the point directions."""
    spec = lidar.spec
    out = np.full((spec.channels, lidar.points_per_channel), np.inf)
    r = np.linalg.norm(pts[:, :3].astype(np.float64), axis=1)
    el = np.degrees(np.arcsin(np.clip(pts[:, 2] / np.maximum(r, 1e-9), -1.0, 1.0)))
    c = np.rint((spec.upper_fov - el) / ((spec.upper_fov - spec.lower_fov) / (spec.channels - 1))).astype(int)
    start = np.degrees(lidar._azimuths(frame)[0])
    az = (np.degrees(np.arctan2(pts[:, 1], pts[:, 0])) - start) % 360.0
    p = np.rint(az / (lidar.sector_deg / lidar.points_per_channel)).astype(int) % lidar.points_per_channel
    out[np.clip(c, 0, spec.channels - 1), p] = r
    return out


def _time(fn, n: int, repeat: int) -> float:
    """ms of CPU per call (each call's fastest repeat)."""
    return 1e3 / _best_rate(fn, n, repeat)[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--town", default="synthetic", help="'synthetic' (default) or a town name, e.g. town05")
    ap.add_argument("--frames", type=int, default=40, help="route length in frames (0.5 m apart)")
    ap.add_argument("--repeat", type=int, default=3, help="passes over the route")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-pin", action="store_true", help="do not pin the process to one CPU")
    args = ap.parse_args(argv)
    import numba

    numba.set_num_threads(1)
    if not args.no_pin and hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[-1]})
    bench = synthetic_scene(args.frames, args.seed) if args.town == "synthetic" \
        else load_town_scene(args.town, args.frames, args.seed)
    scene = PreparedScene(bench.mesh)
    egos = bench.egos
    boxes = [bench.boxes(k) for k in range(len(egos))]
    n = len(egos)
    print(f"scene: {bench.name}: {bench.mesh.n_faces} faces, {len(boxes[0])} boxes; {n} frames, one core")

    declared = parse_sensor_spec(DECLARED_LIDAR)
    lb1 = parse_sensor_spec(apply_sensor_overrides(DECLARED_LIDAR, "lb1"))
    print(f"{'lidar':<22}{'rays/tick':>10}{'points/tick':>13}{'max range m':>13}{'ms/tick':>10}{'Mrays/s':>10}")
    rows = [("declared (not lb1)", declared), ("lb1", lb1)]
    for label, spec in rows:
        lidar = LidarRenderer(scene, spec)
        counts, reach = [], 0.0
        for k in range(n):
            pts = lidar.read(egos[k], boxes[k], k, seed=args.seed)
            counts.append(len(pts))
            reach = max(reach, float(np.linalg.norm(pts[:, :3], axis=1).max(initial=0.0)))
        ms = _time(lambda k, lidar=lidar: lidar.read(egos[k], boxes[k], k, seed=args.seed), n, args.repeat)
        print(f"{label:<22}{lidar.rays_per_tick:>10}{np.mean(counts):>13.0f}{reach:>13.1f}{ms:>10.2f}"
              f"{lidar.rays_per_tick / ms / 1e3:>10.2f}")
    no_drop = LidarSpec(lb1.id, lb1.mount, lb1.channels, lb1.range, lb1.points_per_second, lb1.rotation_frequency,
                        lb1.upper_fov, lb1.lower_fov)
    for name, spec in (("declared", declared), ("lb1", no_drop)):
        current = LidarRenderer(scene, spec)
        former = FormerLidar(scene, spec, current)
        agree, both = [], []
        for k in range(0, n, max(1, n // 8)):
            ra = _by_ray(current.read(egos[k], boxes[k], k), current, k)
            rb = _by_ray(former.read(egos[k], boxes[k], k), current, k)
            hit = np.isfinite(ra) & np.isfinite(rb)
            both.append(float(hit.sum() / max(1, (np.isfinite(ra) | np.isfinite(rb)).sum())))
            agree.append(float(np.mean(np.abs(ra[hit] - rb[hit]) < 0.01)))
        for label, lid in ((f"{name}, no drop-off", current), (f"{name}, former method", former)):
            pts = np.mean([len(lid.read(egos[k], boxes[k], k)) for k in range(n)])
            ms = _time(lambda k, lid=lid: lid.read(egos[k], boxes[k], k), n, args.repeat)
            print(f"{label:<22}{current.rays_per_tick:>10}{pts:>13.0f}{'':>13}{ms:>10.2f}"
                  f"{current.rays_per_tick / ms / 1e3:>10.2f}")
        print(f"  {name}: current vs former method: {100 * np.mean(both):.2f} % of the rays hit in both, "
              f"{100 * np.mean(agree):.2f} % of those within 1 cm")

    rgb = apply_sensor_overrides(RGB, "lb1")
    rng = np.random.default_rng(args.seed)
    for w, h in ((320, 160), (960, 480)):
        lens = LensEffect(w, h, lens_settings(parse_sensor_spec({**rgb, "width": w, "height": h})))
        img = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
        lens.apply(img)
        t = time.process_time()
        reps = 200 if w < 500 else 40
        for _ in range(reps):
            lens.apply(img)
        print(f"lens (lb1: circle 3/3, aberration 0.5) {w}x{h}: {(time.process_time() - t) / reps * 1e3:.3f} "
              f"ms/image")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
