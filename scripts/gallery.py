"""Gallery of the detailed camera look: the LeTFuser rig's three views, depth and semantics.

    python scripts/gallery.py                 # writes docs/gallery/*.png
    python scripts/gallery.py --out /tmp/g    # elsewhere

Drives the expert for a few seconds through town05 with 1WN traffic, then
renders the three cameras (left | front | right, 320×160, fov 60) at a
junction, on the highway (the fastest lane), among pedestrians, in rain
(HardRainNoon) and at sunset (ClearSunset); then drives the expert up the
steepest street of a hilly town (``--hill-town``, town06) and renders the
climb (``hill.png``). Each picture has three rows: rgb, depth (log scale,
near = bright) and CARLA's semantic palette. Deterministic for a seed.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from letfuser_bench.envs.sensors.kinematics import EgoKinematics  # noqa: E402
from letfuser_bench.envs.sensors.letfuser_rig import DEFAULT_RIG  # noqa: E402
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene  # noqa: E402
from letfuser_bench.envs.sensors.transforms import Mount  # noqa: E402
from letfuser_bench.envs.sensors.weather import UnknownWeatherError, check_weather_name, weather_lighting  # noqa: E402
from letfuser_bench.envs.world.semantics import colorize  # noqa: E402

MOUNTS = [Mount(DEFAULT_RIG.x, DEFAULT_RIG.y, DEFAULT_RIG.z, 0.0, 0.0, yaw) for _, yaw in DEFAULT_RIG.sides()]
WARMUP_TICKS = 60  #: expert ticks (3 s at 20 Hz) before the pictures: traffic in motion
JUNCTION = "J2_2"  #: the signalised junction the route crosses (the sensor benchmark's)
DEPTH_RANGE = (1.0, 150.0)  #: [m] near and far end of the depth picture's log scale
HILL_RUN_UP = 40.0  #: [m] the hill view's route starts this far below the steepest point of its street


def _steepest_climb(town) -> np.ndarray:
    """(2, 2) route keypoints [m] on the street lane (no junction) that climbs most steeply: from
    :data:`HILL_RUN_UP` metres below its steepest point to the lane's end."""
    lanes = town.lanes
    best = (-1.0, None)
    for k in range(len(lanes.length)):
        if lanes.junction[k] >= 0:
            continue
        p = lanes.polyline(k)
        d = np.diff(p, axis=0)
        grade = town.ground.grade_along(p[:-1], np.arctan2(d[:, 1], d[:, 0]))
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(d, axis=1))])
        ok = (s[:-1] > HILL_RUN_UP) & (s[-1] - s[:-1] > 20.0)  # room to run up to it and beyond
        if ok.any() and float(grade[ok].max()) > best[0]:
            i = int(np.flatnonzero(ok)[np.argmax(grade[ok])])
            start = int(np.searchsorted(s, s[i] - HILL_RUN_UP))
            best = (float(grade[i]), np.array([p[start], p[-1]]))
    return best[1]


def _drive_expert(env, ticks: int) -> None:
    from letfuser_bench.agents.expert import ExpertAgent

    agent = ExpertAgent("")
    agent.set_privileged(env.world, env.route)
    for _ in range(ticks):
        c = agent.run_step({}, env.world.time)
        env.step(np.array([c.steer, c.throttle, c.brake]))


def _sheet(out) -> np.ndarray:
    """(3·H, 3·W, 3) BGR picture: rgb, depth and semantics of the three cameras."""
    rgb = np.concatenate([out.bgra[k, :, :, :3] for k in range(3)], axis=1)
    d = np.concatenate(list(out.depth), axis=1)
    lo, hi = np.log(DEPTH_RANGE[0]), np.log(DEPTH_RANGE[1])
    g = (255 * (1.0 - np.clip((np.log(np.maximum(d, 1e-3)) - lo) / (hi - lo), 0, 1))).astype(np.uint8)
    depth = np.repeat(g[:, :, None], 3, axis=2)
    sem = colorize(np.concatenate(list(out.semantic), axis=1))[:, :, ::-1]
    return np.concatenate([rgb, depth, sem], axis=0)


def _lane_pose(points: np.ndarray, k: int, back: float = 0.0) -> EgoKinematics:
    """Ego on a lane polyline at point k, moved ``back`` metres against the lane direction."""
    k = int(np.clip(k, 1, len(points) - 1))
    heading = math.atan2(points[k, 1] - points[k - 1, 1], points[k, 0] - points[k - 1, 0])
    x = points[k, 0] - back * math.cos(heading)
    y = points[k, 1] - back * math.sin(heading)
    return EgoKinematics(float(x), float(y), 0.0, heading, speed=0.0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(Path(__file__).resolve().parents[1] / "docs" / "gallery"))
    ap.add_argument("--town", default="town05")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--weather", default="ClearNoon", help="preset of the junction, highway and pedestrian views")
    ap.add_argument("--hill-town", default="town06", help="town of the hill view (one with hills)")
    args = ap.parse_args(argv)
    try:
        check_weather_name(args.weather)
    except UnknownWeatherError as e:
        print(f"gallery: --weather: {e}", file=sys.stderr)
        return 2

    from letfuser_bench.envs.driving_env import DrivingEnv
    from letfuser_bench.envs.world.routing import plan_route
    from letfuser_bench.envs.world.town import TOWN_NAMES, make_town

    if args.hill_town not in TOWN_NAMES or make_town(args.hill_town).ground.flat:
        hilly = ", ".join(n for n in TOWN_NAMES if not make_town(n).ground.flat)
        print(f"gallery: --hill-town {args.hill_town!r} has no hills; use one of {hilly}", file=sys.stderr)
        return 2
    town = make_town(args.town)
    j = next((j for j in town.graph.junctions if j.name == JUNCTION), town.graph.junctions[0])
    route = plan_route(town, np.array([j.pos + [-1.75, 60.0], j.pos + [-1.75, -60.0]]))
    env = DrivingEnv(town=args.town, scenario="1WN", sensors=[{"type": "sensor.speedometer", "id": "speed"}],
                     observation="sensors", route=route)
    env.reset(seed=args.seed)
    _drive_expert(env, WARMUP_TICKS)
    boxes = env.world.boxes()
    lanes = env.town.lanes
    fastest = int(np.argmax(lanes.speed_limit))
    highway = lanes.polyline(fastest)
    peds = env.world.traffic.pedestrians
    idx = peds.active
    pxy = np.column_stack([peds.x[idx], peds.y[idx]])
    crowd = pxy[int(np.argmax((np.linalg.norm(pxy[:, None] - pxy[None], axis=2) < 20.0).sum(axis=1)))]
    best = min((float(np.min(np.linalg.norm(lanes.polyline(k) - crowd, axis=1))), k)
                for k in range(len(lanes.speed_limit)))[1]
    pl = lanes.polyline(best)
    near = int(np.argmin(np.linalg.norm(pl - crowd, axis=1)))
    views = {
        "junction": (env.kinematics(), args.weather),
        "highway": (_lane_pose(highway, len(highway) // 2), args.weather),
        "pedestrians": (_lane_pose(pl, near, back=12.0), args.weather),
        "rain": (env.kinematics(), "HardRainNoon"),
        "sunset": (env.kinematics(), "ClearSunset"),
    }
    renderer = CameraRenderer(PreparedScene(env.town.mesh, texture_seed=args.seed), DEFAULT_RIG.width,
                              DEFAULT_RIG.height, DEFAULT_RIG.fov, antialias=True)
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, (ego, weather) in views.items():
        out = renderer.render_mounts(ego, MOUNTS, boxes, weather_lighting(weather))
        path = out_dir / f"{name}.png"
        cv2.imwrite(str(path), _sheet(out))
        print(f"{path}: {name}, {weather}")
    # the climb: the expert drives up the steepest street of the hilly town
    hill = make_town(args.hill_town)
    hill_env = DrivingEnv(town=args.hill_town, scenario="1WN", sensors=[{"type": "sensor.speedometer", "id": "speed"}],
                          observation="sensors", route=plan_route(hill, _steepest_climb(hill)))
    hill_env.reset(seed=args.seed)
    _drive_expert(hill_env, WARMUP_TICKS)
    ego = hill_env.kinematics()
    hill_renderer = CameraRenderer(PreparedScene(hill.mesh, texture_seed=args.seed), DEFAULT_RIG.width,
                                   DEFAULT_RIG.height, DEFAULT_RIG.fov, antialias=True)
    out = hill_renderer.render_mounts(ego, MOUNTS, hill_env.world.boxes(), weather_lighting(args.weather))
    path = out_dir / "hill.png"
    cv2.imwrite(str(path), _sheet(out))
    print(f"{path}: hill, {args.weather}, {args.hill_town} at z {ego.z:.1f} m, pitch {math.degrees(ego.pitch):.1f} deg")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
