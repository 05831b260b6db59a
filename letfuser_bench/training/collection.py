"""Expert data collection: a recorder callback of THE drive loop (:func:`letfuser_bench.evaluator.run_route`).

The privileged expert drives a route through ``run_route``, exactly as an evaluated agent
would; :class:`FrameRecorder` watches each tick and, every :data:`SAVE_EVERY` th tick (2 Hz),
renders the LeTFuser rig and keeps the frame's measurements; at the route's end it writes the
TransFuser 2022 layout described in :mod:`letfuser_bench.collect`. With a noise share,
:class:`~letfuser_bench.training.noise.SteeringNoise` perturbs the executed steering as a control
hook of the loop; the recorded ``steer``/``throttle``/``brake`` stay the expert's own.

The recorder reads the expert only through its public properties
(:attr:`~letfuser_bench.agents.expert.ExpertAgent.decision`,
:attr:`~letfuser_bench.agents.expert.ExpertAgent.route_index`).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from letfuser_bench.callbacks import DriveCallback, RouteEnd, RouteStart, Tick
from letfuser_bench.training.noise import SteeringNoise

__all__ = ["CollectJob", "FrameRecorder", "LABEL_FRAMES", "SAVE_EVERY", "DENSITIES", "collect_route",
           "lateral_offset", "route_directions", "route_folder", "split_marker", "SCENARIO_STREAM"]

SAVE_EVERY = 10  #: ticks between saved frames (20 Hz → 2 Hz)
LABEL_FRAMES = 3  #: saved frames of look-ahead in the waypoint labels
DENSITIES = ("light", "normal", "busy")  #: background-traffic presets, one drawn per route from its seed
SCENARIO_STREAM = {"1WN": 0, "1WA": 1}  #: the scenario's term in the route seed
_SCENARIO_STREAM = SCENARIO_STREAM


@dataclass(frozen=True)
class CollectJob:
    """One route to record.

    Attributes:
        route_file: route file path; route_index: position of the route in it.
        scenario: '1WN' or '1WA'.
        out: dataset folder.
        seed: run seed (0: the clean recordings; another value records other traffic).
        noise: share of ticks under a steering burst, 0 ≤ noise < 1 (0: the clean expert).
        split: 'train', 'val' or 'eval' (:mod:`letfuser_bench.training.split`), written with the route
            set's name into the ``done`` file; '' writes neither (the trainer then goes by the town).
    """

    route_file: str
    route_index: int
    scenario: str
    out: str
    seed: int
    noise: float = 0.0
    split: str = ""


def split_marker(job: CollectJob) -> dict[str, str]:
    """The ``done`` file's ``split`` and ``route_set`` (the route file's name) of a job with a split; {} without."""
    return {"split": job.split, "route_set": Path(job.route_file).name} if job.split else {}


def route_folder(job: CollectJob, town: str, route_id: str) -> Path:
    """``<out>/<town>_<scenario>_route<id>[_s<seed>][_noise<percent>]``."""
    suffix = (f"_s{job.seed}" if job.seed else "") + (f"_noise{round(job.noise * 100)}" if job.noise else "")
    return Path(job.out) / f"{town}_{job.scenario}_route{route_id}{suffix}"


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


def _add_waypoints(records: list[dict], n: int = LABEL_FRAMES) -> None:
    """Ego positions of the next ``n`` saved frames in each frame's ego frame (x forward, y right) [m]."""
    for k, rec in enumerate(records):
        c, s = math.cos(rec["theta"]), math.sin(rec["theta"])
        wps = []
        for j in range(1, n + 1):
            f = records[min(k + j, len(records) - 1)]
            dx, dy = f["x"] - rec["x"], f["y"] - rec["y"]
            wps.append([c * dx + s * dy, -s * dx + c * dy])
        rec["waypoints"] = wps


class FrameRecorder(DriveCallback):
    """Saves the expert's drive of one route in the TransFuser 2022 layout.

    Args:
        folder: the route's folder (:func:`route_folder`).
        job: the collection job (written into the measurements and the ``done`` file).
        town, route_id: the route's town and id.
        noise: the loop's steering-noise hook (its schedule flags the perturbed frames).
    """

    def __init__(self, folder: Path, job: CollectJob, town: str, route_id: str, noise: SteeringNoise) -> None:
        self.folder = folder
        self.job = job
        self.town = town
        self.route_id = route_id
        self.noise = noise
        self.records: list[dict[str, Any]] = []
        self.status = "not started"
        self._start: RouteStart | None = None

    def on_route_start(self, start: RouteStart) -> None:
        self._read_route(start)
        for sub in ("rgb", "depth", "semantics", "measurements"):
            (self.folder / sub).mkdir(parents=True, exist_ok=True)

    def _read_route(self, start: RouteStart) -> None:
        """Keep the route's points, directions and global plan (what the measurements refer to)."""
        from letfuser_bench.envs.world.routing import downsample_indices

        self._start = start
        self._route_xy = np.asarray(start.env.route.points)[:, :2]
        self._route_fwd = route_directions(self._route_xy)
        self._plan_pts = [(w.location.x, w.location.y, int(opt)) for w, opt in start.world_plan]
        self._plan_idx = downsample_indices(start.env.route)

    def on_control(self, tick: Tick) -> None:
        if tick.index % SAVE_EVERY == 0:
            self._save_images(tick, len(self.records))
            self.records.append(self._measurement(tick))

    def _save_images(self, tick: Tick, frame: int) -> None:
        import cv2

        from letfuser_bench.envs.sensors import encode_depth

        strips = tick.env.render_rig()
        name = f"{frame:04d}.png"
        cv2.imwrite(str(self.folder / "rgb" / name), strips["rgb"][:, :, ::-1])
        cv2.imwrite(str(self.folder / "depth" / name), encode_depth(strips["depth"])[:, :, :3])
        cv2.imwrite(str(self.folder / "semantics" / name), strips["semantics"])

    def _measurement(self, tick: Tick) -> dict[str, Any]:
        """The frame's measurement record (keys in :mod:`letfuser_bench.collect`), but ``waypoints``."""
        from letfuser_bench.envs.world.signals import LightState

        w, expert, control = tick.env.world, tick.agent, tick.control
        s = w.ego.state
        tx, ty, cmd = _next_plan_point(self._plan_pts, self._plan_idx, expert.route_index, s.position)
        lane = w.ego_lane
        state = int(w.traffic.lights.lane_state[lane]) if lane >= 0 else int(LightState.OFF)
        to_line = float(w.town.lanes.length[lane] - w.ego_s) if lane >= 0 else math.inf
        d = expert.decision
        schedule = self.noise.schedule
        return {
            "x": s.x, "y": s.y, "theta": s.yaw, "speed": s.speed, "target_speed": d.target_speed,
            "x_command": tx, "y_command": ty, "command": cmd,
            "steer": control.steer, "throttle": control.throttle, "brake": control.brake,
            "junction": d.junction, "vehicle_hazard": d.vehicle_hazard,
            "light_hazard": d.light_hazard, "walker_hazard": d.walker_hazard,
            "stop_sign_hazard": d.stop_sign_hazard, "light_state": state,
            "red_light": int(state in (LightState.RED, LightState.YELLOW) and to_line < 15.0),
            "angle": d.angle, "town": self.town, "scenario": self.job.scenario,
            "route_offset": lateral_offset(self._route_xy, self._route_fwd, s.position),
            "steer_noise": schedule.offset(tick.index), "steer_executed": tick.executed.steer,
            # the labels need ticks tick..tick+29; tick+30 is included too, conservatively
            "perturbed": schedule.overlaps(tick.index, tick.index + LABEL_FRAMES * SAVE_EVERY),
        }

    def on_route_end(self, end: RouteEnd) -> None:
        """Write the measurements and, when the drive ran to its end without a fault, ``done``."""
        if self._start is None:
            self.status = "not started" if end.record is None else str(end.record["status"])
            return
        meta = end.record["meta"] if end.record is not None else {"error": "harness fault"}
        _add_waypoints(self.records, LABEL_FRAMES)
        for k, rec in enumerate(self.records):
            (self.folder / "measurements" / f"{k:04d}.json").write_text(json.dumps(rec))
        monitor = self._start.monitor
        if "agent_error" in meta or "error" in meta:  # no done: a rerun records the route again
            self.status = f"failed ({meta.get('agent_error') or meta.get('error')})"
            return
        self.status = "completed" if monitor.completed else str(monitor.failure.value if monitor.failure else "ended")
        (self.folder / "done").write_text(json.dumps({
            "frames": len(self.records), "status": self.status, "route": self.route_id, "town": self.town,
            "scenario": self.job.scenario, "seed": self.job.seed, "noise": self.job.noise,
            "perturbed_frames": sum(r["perturbed"] for r in self.records),
            **split_marker(self.job)}))


def collect_route(job: CollectJob) -> tuple[str, int, str]:
    """Drive one route with the expert through the drive loop and save its frames.
    Returns (folder, frames, status); a route whose folder holds ``done`` is skipped."""
    from letfuser_bench.agents.expert import ExpertAgent
    from letfuser_bench.evaluator import RouteJob, route_seed, run_route
    from letfuser_bench.routes import parse_route_file, plan

    defs = parse_route_file(job.route_file)
    pr = plan(defs[job.route_index], job.route_file)
    folder = route_folder(job, pr.town, pr.id)
    if (folder / "done").exists():
        return str(folder), len(list((folder / "measurements").glob("*.json"))), "skipped"
    seed = route_seed(job.seed, job.route_index, _SCENARIO_STREAM[job.scenario])
    density = DENSITIES[int(np.random.default_rng(seed).integers(len(DENSITIES)))]
    route_job = RouteJob(index=job.route_index, route=pr, agent_spec="expert", agent_config="",
                         scenario=job.scenario, seed=job.seed, repetition=0, reset_seed=seed,
                         density=density, lighting="random")
    noise = SteeringNoise(job.noise, seed)
    recorder = FrameRecorder(folder, job, pr.town, pr.id, noise)
    run_route(route_job, ExpertAgent, callbacks=[noise, recorder], hooks=[noise])
    return str(folder), len(recorder.records), recorder.status
