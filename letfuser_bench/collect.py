"""Record expert driving as a training set: ``python -m letfuser_bench.collect``.

    python -m letfuser_bench.collect --towns train --scenario 1WN,1WA --out data/ [--routes ...] [--workers N]

The privileged expert drives every route of the chosen route sets; every 10th
tick (2 Hz) the LeTFuser rig is rendered and saved in the TransFuser 2022
layout, one folder per route::

    <out>/<town>_<scenario>_route<id>/
        rgb/%04d.png          160×768 RGB strip (left | front | right)
        depth/%04d.png        160×768 depth strip, CARLA's 24-bit encoding in R, G, B
        semantics/%04d.png    160×768 CARLA tags (0..22)
        measurements/%04d.json
        done                  written last: the route is complete (a rerun skips it)

Measurement keys: ``x, y, theta`` (ego pose [m, m, rad], CARLA world frame),
``speed`` [m/s], ``target_speed`` [m/s], ``x_command, y_command`` (the next
global-plan point [m]), ``command`` (RoadOption value), ``waypoints`` (ego
positions of the next 3 saved frames in the current ego frame, x forward, y
right [m]), ``steer, throttle, brake``, ``junction``, ``vehicle_hazard``,
``light_hazard``, ``walker_hazard``, ``stop_sign_hazard``, ``light_state``
(of the light governing the ego's lane: 0 green, 1 yellow, 2 red, 3 none),
``red_light`` (1 when that light is red or yellow and within 15 m), ``angle``
(the expert's steering angle input, normalised). Lighting, traffic density
and seeds vary per route.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import numpy as np

__all__ = ["CollectJob", "collect_route", "main", "SAVE_EVERY"]

SAVE_EVERY = 10  #: ticks between saved frames (20 Hz → 2 Hz)
DENSITIES = ("light", "normal", "busy")


@dataclass(frozen=True)
class CollectJob:
    """One route to record."""

    route_file: str
    route_index: int
    scenario: str
    out: str
    seed: int


def _folder(job: CollectJob, town: str, route_id: str) -> Path:
    return Path(job.out) / f"{town}_{job.scenario}_route{route_id}"


def collect_route(job: CollectJob) -> tuple[str, int, str]:
    """Drive one route with the expert and save its frames. Returns (folder, frames, status)."""
    import cv2

    from agents.expert import ExpertAgent
    from envs.actors.traffic import TrafficDensity
    from envs.driving_env import DrivingEnv, RouteSpec
    from envs.sensors import encode_depth
    from envs.world.signals import LightState
    from letfuser_bench.evaluator import global_plans, route_seed
    from letfuser_bench.routes import parse_route_file, plan
    from letfuser_bench.scoring.criteria import RouteMonitor

    defs = parse_route_file(job.route_file)
    pr = plan(defs[job.route_index], job.route_file)
    folder = _folder(job, pr.town, pr.id)
    if (folder / "done").exists():
        return str(folder), len(list((folder / "measurements").glob("*.json"))), "skipped"
    seed = route_seed(job.seed, job.route_index, {"1WN": 0, "1WA": 1}[job.scenario])
    rng = np.random.default_rng(seed)
    density = TrafficDensity.named(DENSITIES[int(rng.integers(len(DENSITIES)))])
    env = DrivingEnv(town=pr.town, scenario=job.scenario, route=RouteSpec(pr.dense, list(pr.events), pr.id),
                     sensors=[{"type": "sensor.speedometer", "id": "speed"}], observation="sensors",
                     density=density, lighting="random")
    env.reset(seed=seed)
    agent = ExpertAgent("")
    gps, world_plan = global_plans(env.route)
    agent.set_global_plan(gps, world_plan)
    agent.set_privileged(env.world, env.route)
    monitor = RouteMonitor(env.world, env.route)
    for sub in ("rgb", "depth", "semantics", "measurements"):
        (folder / sub).mkdir(parents=True, exist_ok=True)
    from envs.world.routing import downsample_indices

    plan_pts = [(w.location.x, w.location.y, int(opt)) for w, opt in world_plan]
    plan_idx = downsample_indices(env.route)
    records: list[dict] = []
    frame = 0
    tick = 0
    w = env.world
    lights = w.traffic.lights
    L = w.town.lanes
    while not monitor.done:
        control = agent.run_step({}, w.time)
        if tick % SAVE_EVERY == 0:
            strips = env.render_rig()
            name = f"{frame:04d}.png"
            cv2.imwrite(str(folder / "rgb" / name), strips["rgb"][:, :, ::-1])
            cv2.imwrite(str(folder / "depth" / name), encode_depth(strips["depth"])[:, :, :3])
            cv2.imwrite(str(folder / "semantics" / name), strips["semantics"])
            s = w.ego.state
            tx, ty, cmd = _next_plan_point(plan_pts, plan_idx, agent._index, s.position)
            lane = w.ego_lane
            state = int(lights.lane_state[lane]) if lane >= 0 else int(LightState.OFF)
            to_line = float(L.length[lane] - w.ego_s) if lane >= 0 else math.inf
            info = agent.last_info
            records.append({
                "x": s.x, "y": s.y, "theta": s.yaw, "speed": s.speed, "target_speed": info["target_speed"],
                "x_command": tx, "y_command": ty, "command": cmd,
                "steer": control.steer, "throttle": control.throttle, "brake": control.brake,
                "junction": bool(info["junction"]), "vehicle_hazard": bool(info["vehicle_hazard"]),
                "light_hazard": bool(info["light_hazard"]), "walker_hazard": bool(info["walker_hazard"]),
                "stop_sign_hazard": bool(info["stop_sign_hazard"]), "light_state": state,
                "red_light": int(state in (LightState.RED, LightState.YELLOW) and to_line < 15.0),
                "angle": float(info["angle"]), "town": pr.town, "scenario": job.scenario,
            })
            frame += 1
        env.step(np.array([control.steer, control.throttle, control.brake]))
        monitor.update(env.last_collisions, w.time)
        tick += 1
    _add_waypoints(records)
    for k, rec in enumerate(records):
        (folder / "measurements" / f"{k:04d}.json").write_text(json.dumps(rec))
    status = "completed" if monitor.completed else str(monitor.failure.value if monitor.failure else "ended")
    (folder / "done").write_text(json.dumps({"frames": len(records), "status": status, "route": pr.id,
                                             "town": pr.town, "scenario": job.scenario}))
    return str(folder), len(records), status


def _next_plan_point(plan_pts: list[tuple[float, float, int]], plan_idx: list[int], ego_index: int,
                     pos: np.ndarray) -> tuple[float, float, int]:
    """The first global-plan point ahead of the ego (by route index) and more than 4 m away."""
    for (x, y, opt), k in zip(plan_pts, plan_idx):
        if k > ego_index and math.hypot(x - pos[0], y - pos[1]) > 4.0:
            return x, y, opt
    return plan_pts[-1]


def _add_waypoints(records: list[dict], n: int = 3) -> None:
    """Ego positions of the next ``n`` saved frames in each frame's ego frame (x forward, y right) [m]."""
    for k, rec in enumerate(records):
        c, s = math.cos(rec["theta"]), math.sin(rec["theta"])
        wps = []
        for j in range(1, n + 1):
            f = records[min(k + j, len(records) - 1)]
            dx, dy = f["x"] - rec["x"], f["y"] - rec["y"]
            wps.append([c * dx + s * dy, -s * dx + c * dy])
        rec["waypoints"] = wps


def _route_files(towns: str, routes: str | None) -> list[Path]:
    from envs.world.town import TRAIN_TOWNS, TOWN_NAMES
    from letfuser_bench.routes import resolve_route_file

    if routes:
        return [resolve_route_file(r) for r in routes.split(",") if r]
    names = TRAIN_TOWNS if towns == "train" else tuple(t for t in towns.split(",") if t)
    files = []
    for t in names:
        if t not in TOWN_NAMES:
            raise ValueError(f"--towns: unknown town {t!r}; valid: train or a comma list of {', '.join(TOWN_NAMES)}")
        files.append(resolve_route_file("short" if t == "town05" else f"train_{t}"))
    return files


def main(argv: list[str] | None = None) -> int:
    from tqdm import tqdm

    from letfuser_bench.routes import RouteFileError, parse_route_file

    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.collect", description=__doc__.splitlines()[0])
    ap.add_argument("--towns", default="train", help="'train' (all training towns) or a comma list, e.g. town05")
    ap.add_argument("--scenario", default="1WN,1WA", help="comma list of 1WN, 1WA")
    ap.add_argument("--out", required=True, help="dataset folder")
    ap.add_argument("--routes", default=None, help="comma list of route sets or files (overrides --towns)")
    ap.add_argument("--workers", default="1")
    ap.add_argument("--seed", default="0")
    ap.add_argument("--max-routes", default="0", help="at most this many routes per set and scenario (0 = all)")
    args = ap.parse_args(argv)
    try:
        scenarios = [s for s in args.scenario.split(",") if s]
        for s in scenarios:
            if s not in ("1WN", "1WA"):
                raise ValueError(f"--scenario: unknown scenario {s!r}; valid: 1WN, 1WA")
        workers, seed, max_routes = int(args.workers), int(args.seed), int(args.max_routes)
        if workers < 1 or seed < 0 or max_routes < 0:
            raise ValueError("--workers must be >= 1, --seed and --max-routes >= 0")
        files = _route_files(args.towns, args.routes)
        jobs = []
        for f in files:
            n = len(parse_route_file(f))
            for scen in scenarios:
                for i in range(n if max_routes == 0 else min(n, max_routes)):
                    jobs.append(CollectJob(str(f), i, scen, args.out, seed))
    except (ValueError, RouteFileError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    Path(args.out).mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    frames = 0
    statuses: dict[str, int] = {}
    bar = tqdm(total=len(jobs), unit="route", file=sys.stderr, dynamic_ncols=True)
    if workers == 1:
        results = map(collect_route, jobs)
    else:
        import multiprocessing as mp

        pool = mp.get_context("fork").Pool(workers, maxtasksperchild=4)
        results = pool.imap_unordered(collect_route, jobs)
    for folder, n, status in results:
        frames += n
        statuses[status] = statuses.get(status, 0) + 1
        bar.set_postfix_str(f"{Path(folder).name}: {n} frames, {status}")
        bar.update(1)
    bar.close()
    size = sum(p.stat().st_size for p in Path(args.out).rglob("*") if p.is_file())
    print(f"{len(jobs)} routes ({', '.join(f'{v} {k}' for k, v in sorted(statuses.items()))}), {frames} frames, "
          f"{size / 1e6:.1f} MB in {args.out}, {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
