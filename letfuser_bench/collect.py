"""Record expert driving as a training set: ``python -m letfuser_bench.collect``.

    python -m letfuser_bench.collect --towns train --scenario 1WN,1WA --out data/ [--routes ...] [--workers N]

The privileged expert drives every route of the chosen route sets; every 10th
tick (2 Hz) the LeTFuser rig is rendered and saved in the TransFuser 2022
layout, one folder per route::

    <out>/<town>_<scenario>_route<id>[_s<seed>][_noise<percent>]/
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
(the expert's steering angle input, normalised), ``route_offset`` (signed
lateral distance of the ego from the route, right positive [m]). Lighting,
traffic density and seeds vary per route.

With ``--noise SHARE`` (e.g. 0.2) the executed steering is perturbed in short
seeded bursts covering about that share of the drive (:mod:`letfuser_bench.noise`);
the recorded ``steer``/``throttle``/``brake`` stay the expert's own, ``steer_noise``
is the offset applied at the frame (``steer_executed`` what the car got), and
``perturbed`` marks frames whose label horizon a burst overlaps (the loader skips
them; at 0.2 that is about 45 % of a noisy route's frames). Such routes go to folders
suffixed ``_noise<percent>``, and a non-zero ``--seed`` adds ``_s<seed>``, so
they sit beside the clean recordings.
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

__all__ = ["CollectJob", "collect_route", "lateral_offset", "main", "route_directions", "SAVE_EVERY"]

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
    noise: float = 0.0  #: share of ticks under a steering burst (0: clean expert)


LABEL_FRAMES = 3  #: saved frames of look-ahead in the waypoint labels


def _folder(job: CollectJob, town: str, route_id: str) -> Path:
    suffix = (f"_s{job.seed}" if job.seed else "") + (f"_noise{round(job.noise * 100)}" if job.noise else "")
    return Path(job.out) / f"{town}_{job.scenario}_route{route_id}{suffix}"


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
    from letfuser_bench.noise import NoiseSchedule
    from letfuser_bench.scoring.criteria import RouteMonitor
    from envs.simulation import DT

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
    noise = NoiseSchedule(job.noise, seed, int(monitor.timeout_s / DT) + 1, DT)
    route_xy = np.asarray(env.route.points)[:, :2]
    route_fwd = route_directions(route_xy)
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
            offset = lateral_offset(route_xy, route_fwd, s.position)
            records.append({
                "x": s.x, "y": s.y, "theta": s.yaw, "speed": s.speed, "target_speed": info["target_speed"],
                "x_command": tx, "y_command": ty, "command": cmd,
                "steer": control.steer, "throttle": control.throttle, "brake": control.brake,
                "junction": bool(info["junction"]), "vehicle_hazard": bool(info["vehicle_hazard"]),
                "light_hazard": bool(info["light_hazard"]), "walker_hazard": bool(info["walker_hazard"]),
                "stop_sign_hazard": bool(info["stop_sign_hazard"]), "light_state": state,
                "red_light": int(state in (LightState.RED, LightState.YELLOW) and to_line < 15.0),
                "angle": float(info["angle"]), "town": pr.town, "scenario": job.scenario,
                "route_offset": offset, "steer_noise": noise.offset(tick),
                "steer_executed": min(1.0, max(-1.0, control.steer + noise.offset(tick))),
                # the labels need ticks tick..tick+29; tick+30 is included too, conservatively
                "perturbed": noise.overlaps(tick, tick + LABEL_FRAMES * SAVE_EVERY),
            })
            frame += 1
        steer = min(1.0, max(-1.0, control.steer + noise.offset(tick)))
        env.step(np.array([steer, control.throttle, control.brake]))
        monitor.update(env.last_collisions, w.time)
        tick += 1
    _add_waypoints(records, LABEL_FRAMES)
    for k, rec in enumerate(records):
        (folder / "measurements" / f"{k:04d}.json").write_text(json.dumps(rec))
    status = "completed" if monitor.completed else str(monitor.failure.value if monitor.failure else "ended")
    (folder / "done").write_text(json.dumps({"frames": len(records), "status": status, "route": pr.id,
                                             "town": pr.town, "scenario": job.scenario, "seed": job.seed,
                                             "noise": job.noise,
                                             "perturbed_frames": sum(r["perturbed"] for r in records)}))
    return str(folder), len(records), status


def route_directions(points: np.ndarray) -> np.ndarray:
    """Unit forward vectors (N, 2) of a dense route's points (N, 2) [m]."""
    fwd = np.gradient(points, axis=0)
    return fwd / np.maximum(np.linalg.norm(fwd, axis=1, keepdims=True), 1e-9)


def lateral_offset(points: np.ndarray, forward: np.ndarray, position: np.ndarray) -> float:
    """Signed distance [m] of ``position`` from the nearest route point, across the route:
    positive to the right of the driving direction (CARLA frame: x east, y south)."""
    near = int(np.argmin(np.sum((points - position) ** 2, axis=1)))
    rel = position - points[near]
    return float(forward[near, 0] * rel[1] - forward[near, 1] * rel[0])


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


def _integer(flag: str, value: str) -> int:
    """``value`` as an int, or a ValueError that names ``flag``."""
    try:
        return int(value)
    except ValueError:
        raise ValueError(f"{flag} must be an integer, got {value!r}") from None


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
    ap.add_argument("--noise", default="0", help="share of the drive under seeded steering bursts, 0 <= x < 1 "
                    "(recovery data; e.g. 0.2); 0 = the clean expert")
    args = ap.parse_args(argv)
    try:
        scenarios = [s for s in args.scenario.split(",") if s]
        for s in scenarios:
            if s not in ("1WN", "1WA"):
                raise ValueError(f"--scenario: unknown scenario {s!r}; valid: 1WN, 1WA")
        workers, seed, max_routes = (_integer(flag, value) for flag, value in (
            ("--workers", args.workers), ("--seed", args.seed), ("--max-routes", args.max_routes)))
        if workers < 1 or seed < 0 or max_routes < 0:
            raise ValueError("--workers must be >= 1, --seed and --max-routes >= 0")
        try:
            noise = float(args.noise)
        except ValueError:
            noise = math.nan
        if not 0.0 <= noise < 1.0 or abs(noise * 100 - round(noise * 100)) > 1e-9:
            raise ValueError(f"--noise must be a share in [0, 1) in whole percent, e.g. 0.2; got {args.noise}")
        files = _route_files(args.towns, args.routes)
        jobs = []
        for f in files:
            n = len(parse_route_file(f))
            for scen in scenarios:
                for i in range(n if max_routes == 0 else min(n, max_routes)):
                    jobs.append(CollectJob(str(f), i, scen, args.out, seed, noise))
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
