"""DAgger frames: the network (mixed with the expert) drives a route; every saved frame it reaches is
labelled with what the expert does from there.

One route of one round is a :class:`DaggerJob`; :func:`drive_route` drives it through THE drive
loop (:func:`letfuser_bench.evaluator.run_route`) with the network as the agent, an
:class:`~letfuser_bench.training.mixing.ExpertMixer` as hook and a :class:`DaggerRecorder`.
Every :data:`~letfuser_bench.training.collection.SAVE_EVERY` th tick (2 Hz, as ``collect``) the
recorder writes one frame in the TransFuser 2022 layout of ``collect``, so that the trainer loads
it unchanged. Since the loader takes a frame's waypoint labels from the ego positions of the
next three frames of its folder, each frame is a folder of its own::

    <frames>/<town>_<scenario>_route<id>_d<round>_<route set>_t<tick>/
        rgb/0000.png, depth/0000.png, semantics/0000.png   the frame the network reached
        measurements/0000.json     its measurements, with the expert's controls and decision at that
                                   state (steer, throttle, brake, hazards, target speed), ``waypoints``
                                   the expert's, and the DAgger keys below
        measurements/0001..0003.json   the expert's continuation 0.5, 1.0, 1.5 s on (measurements only)
        done                       ``status`` "completed": the continuation ran its 1.5 s horizon

The continuation is exact: a :func:`~letfuser_bench.training.state_copy.fork` of (env, expert) at
that tick driven by the expert (:func:`~letfuser_bench.training.state_copy.continue_expert`). A
frame whose continuation ends before the horizon (the copy completes or leaves the route, or runs
out of time) gets no folder, as ``collect``'s last frames of a route train on nothing.

DAgger keys of ``0000.json``: ``driver`` ("network" or "expert": whose control the car got at this
tick), ``beta`` (the round's β), ``round``, ``tick``, ``network_waypoints`` (the network's own
prediction at this frame in the code frame, x right, y = −forward [m]; null for an agent that
exposes none), ``steer_executed``, ``throttle_executed``, ``brake_executed`` (what the car got).

A route's frames are complete when ``<drives>/<key>.json`` holds its summary (written last); a
killed route is driven again, writing the same frames (determinism: same seed, same bits).
"""
from __future__ import annotations

import json
import os
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from letfuser_bench.callbacks import RouteEnd, RouteStart, Tick
from letfuser_bench.training.collection import (
    DENSITIES,
    LABEL_FRAMES,
    SAVE_EVERY,
    SCENARIO_STREAM,
    CollectJob,
    FrameRecorder,
    _add_waypoints,
)
from letfuser_bench.training.mixing import ExpertMixer, SegmentSchedule
from letfuser_bench.training.noise import SteeringNoise

__all__ = ["DaggerJob", "DaggerRecorder", "drive_route", "dagger_seed", "DAGGER_SEED_TAG", "frame_folder_name",
           "HORIZON_TICKS"]

DAGGER_SEED_TAG = 0xDA66E4
"""First entropy word of every DAgger drive's seed: its seeds are a stream of their own, apart from
the evaluation's and ``collect``'s (``SeedSequence([seed, index, repetition])``)."""
HORIZON_TICKS = LABEL_FRAMES * SAVE_EVERY
"""The label horizon [ticks]: the expert's continuation runs to the third saved frame on (1.5 s)."""


def dagger_seed(seed: int, round_number: int, route_index: int, scenario: str) -> int:
    """The env reset seed of one DAgger drive (run seed, round, route position, scenario)."""
    return int(np.random.SeedSequence([DAGGER_SEED_TAG, int(seed), int(round_number), int(route_index),
                                       SCENARIO_STREAM[scenario]]).generate_state(1)[0])


@dataclass(frozen=True)
class DaggerJob:
    """One route of one DAgger round.

    Attributes:
        route_file: route file path; route_index: position of the route in it.
        scenario: '1WN' or '1WA'.
        round_number: the round (from 1).
        beta: share of :data:`~letfuser_bench.training.mixing.SEGMENT_TICKS` segments the expert drives.
        seed: the run seed (with the round, route and scenario it makes :func:`dagger_seed`).
        split: the route file's split ('train' or 'val', :mod:`letfuser_bench.training.split`).
        frames: folder of the frame folders; drives: folder of the per-route summaries.
        agent_spec, agent_config: the driving agent (``letfuser`` and the round's network config).
    """

    route_file: str
    route_index: int
    scenario: str
    round_number: int
    beta: float
    seed: int
    split: str
    frames: str
    drives: str
    agent_spec: str = "letfuser"
    agent_config: str = ""

    @property
    def key(self) -> str:
        """The route run's name: route set, position, scenario."""
        return f"{Path(self.route_file).stem}_{self.route_index}_{self.scenario}"

    @property
    def reset_seed(self) -> int:
        return dagger_seed(self.seed, self.round_number, self.route_index, self.scenario)


def frame_folder_name(job: DaggerJob, town: str, route_id: str, tick: int) -> str:
    """``<town>_<scenario>_route<id>_d<round>_<route set>_t<tick>`` (the town first, as ``collect``'s)."""
    return f"{town}_{job.scenario}_route{route_id}_d{job.round_number}_{Path(job.route_file).stem}_t{tick:05d}"


def _code_frame_waypoints(records: list[dict[str, Any]]) -> np.ndarray:
    """The waypoint labels the loader derives from a frame folder's records: the positions of records
    1..3 in record 0's code frame (x right, y = −forward) [m], (3, 2)."""
    from letfuser_bench.training.dataset import to_code_frame

    m = records[0]
    return np.array([to_code_frame(r["x"] - m["x"], r["y"] - m["y"], m["theta"]) for r in records[1:]])


class DaggerRecorder(FrameRecorder):
    """Writes every saved frame of a mixed drive as a labelled frame folder (module docstring).

    Args:
        job: the DAgger job; town, route_id: the route's town and id.
        mixer: the drive's expert mixer (with ``fork_every`` = :data:`SAVE_EVERY`).
    """

    def __init__(self, job: DaggerJob, town: str, route_id: str, mixer: ExpertMixer) -> None:
        collect_job = CollectJob(job.route_file, job.route_index, job.scenario, job.frames, job.seed, 0.0, job.split)
        super().__init__(Path(job.frames), collect_job, town, route_id, SteeringNoise(0.0, job.reset_seed))
        self.dagger = job
        self.mixer = mixer
        self.frames = 0  #: frame folders written
        self.unlabelled = 0  #: saved ticks whose continuation ended before the horizon
        self.network_frames = 0  #: frames at which the network's control was applied
        self.label_seconds: list[float] = []  #: wall time of each continuation [s]
        self.record_seconds: list[float] = []  #: wall time of each frame's images and files [s]
        self.label_errors: list[float] = []  #: mean distance network prediction ↔ label [m] per frame
        self.fork_mismatches = 0  #: continuations whose first control differs from the drive's (never, if exact)

    def on_route_start(self, start: RouteStart) -> None:
        self._read_route(start)
        self.noise.on_route_start(start)
        Path(self.dagger.frames).mkdir(parents=True, exist_ok=True)

    def on_control(self, tick: Tick) -> None:
        if tick.index % SAVE_EVERY:
            return
        from letfuser_bench.training.state_copy import continue_expert

        m = self.mixer
        expert_tick = Tick(tick.index, tick.env, m.expert, m.expert_control, tick.executed)
        first = self._measurement(expert_tick)
        env_copy, expert_copy = m.take_fork()
        t0 = time.perf_counter()
        cont = continue_expert(env_copy, expert_copy, HORIZON_TICKS, SAVE_EVERY,
                               lambda j, e, x, c: self._measurement(Tick(tick.index + j, e, x, c, c)))
        self.label_seconds.append(time.perf_counter() - t0)
        if (cont.first_control.steer, cont.first_control.throttle, cont.first_control.brake) != (
                m.expert_control.steer, m.expert_control.throttle, m.expert_control.brake):
            self.fork_mismatches += 1
        if not cont.complete:
            self.unlabelled += 1
            return
        t1 = time.perf_counter()
        records = [first] + cont.records
        _add_waypoints(records, LABEL_FRAMES)
        prediction = _network_waypoints(tick.agent)
        first.update({
            "driver": "expert" if m.expert_drives else "network", "beta": self.dagger.beta,
            "round": self.dagger.round_number, "tick": tick.index,
            "network_waypoints": None if prediction is None else prediction.tolist(),
            "throttle_executed": tick.executed.throttle, "brake_executed": tick.executed.brake})
        if prediction is not None:
            self.label_errors.append(float(np.linalg.norm(prediction - _code_frame_waypoints(records), axis=1).mean()))
        self.network_frames += not m.expert_drives
        self._write_frame(tick, records)
        self.record_seconds.append(time.perf_counter() - t1)

    def _write_frame(self, tick: Tick, records: list[dict[str, Any]]) -> None:
        """The frame folder, written beside its final name and renamed (a reader sees all or nothing)."""
        name = frame_folder_name(self.dagger, self.town, self.route_id, tick.index)
        root = Path(self.dagger.frames)
        tmp = root / f".{name}.tmp"
        if tmp.exists():
            shutil.rmtree(tmp)
        self.folder = tmp
        for sub in ("rgb", "depth", "semantics", "measurements"):
            (tmp / sub).mkdir(parents=True)
        self._save_images(tick, 0)
        for k, rec in enumerate(records):
            (tmp / "measurements" / f"{k:04d}.json").write_text(json.dumps(rec))
        (tmp / "done").write_text(json.dumps({
            "frames": len(records), "status": "completed", "route": self.route_id, "town": self.town,
            "scenario": self.dagger.scenario, "seed": self.dagger.seed, "noise": 0.0, "perturbed_frames": 0,
            "split": self.dagger.split, "route_set": Path(self.dagger.route_file).name,
            "dagger": {"round": self.dagger.round_number, "tick": tick.index, "driver": records[0]["driver"],
                       "beta": self.dagger.beta, "reset_seed": self.dagger.reset_seed}}))
        final = root / name
        if final.exists():
            shutil.rmtree(final)
        os.replace(tmp, final)
        self.frames += 1

    def on_route_end(self, end: RouteEnd) -> None:
        """The drive's status (the route summary is :func:`drive_route`'s)."""
        if self._start is None:
            self.status = "not started" if end.record is None else str(end.record["status"])
            return
        self.status = str(end.record["status"]) if end.record is not None else "harness fault"


def _network_waypoints(agent: Any) -> np.ndarray | None:
    """The LeTFuser agent's predicted waypoints of its last step (3, 2) [m], code frame; None otherwise."""
    out = getattr(agent, "last_outputs", None)
    if not out or "waypoints" not in out:
        return None
    return np.asarray(out["waypoints"][0], np.float64)


def drive_route(job: DaggerJob, schedule: Callable[[int], bool] | None = None) -> dict[str, Any]:
    """Drive one DAgger route and write its frames; returns the route summary (also written to
    ``<drives>/<key>.json``, last). A route whose summary exists is not driven again.

    ``schedule`` (tick → the expert's control is applied) replaces the job's seeded β draws
    (:class:`~letfuser_bench.training.mixing.SegmentSchedule`), e.g. to hand the car to the expert
    from one tick on (:func:`~letfuser_bench.training.mixing.from_tick`)."""
    from letfuser_bench.agent_loader import resolve_agent
    from letfuser_bench.evaluator import RouteJob, run_route
    from letfuser_bench.routes import parse_route_file, plan

    summary_path = Path(job.drives) / f"{job.key}.json"
    if summary_path.exists():
        return json.loads(summary_path.read_text()) | {"skipped": True}
    defs = parse_route_file(job.route_file)
    pr = plan(defs[job.route_index], job.route_file)
    prefix = f"{pr.town}_{job.scenario}_route{pr.id}_d{job.round_number}_{Path(job.route_file).stem}_t"
    root = Path(job.frames)
    if root.is_dir():  # a killed drive's frames: driven again, identically
        for old in root.glob(prefix + "*"):
            shutil.rmtree(old)
    seed = job.reset_seed
    density = DENSITIES[int(np.random.default_rng(seed).integers(len(DENSITIES)))]
    resolved = resolve_agent(job.agent_spec)
    from letfuser_bench.run import _sensor_track  # the evaluation's track: letfuser for the LeTFuser agent

    route_job = RouteJob(index=job.route_index, route=pr, agent_spec=resolved.spec, agent_config=job.agent_config,
                         scenario=job.scenario, seed=job.seed, repetition=0, reset_seed=seed, density=density,
                         lighting="random", sensor_track=_sensor_track(None, job.agent_spec, resolved.spec))
    if schedule is None:
        schedule = SegmentSchedule(job.beta, int(np.random.SeedSequence([seed, 1]).generate_state(1)[0]))
    mixer = ExpertMixer(schedule, fork_every=SAVE_EVERY)
    recorder = DaggerRecorder(job, pr.town, pr.id, mixer)
    t0 = time.perf_counter()
    outcome = run_route(route_job, resolved.cls, callbacks=[mixer, recorder], hooks=[mixer])
    wall = time.perf_counter() - t0
    error = outcome.record["meta"].get("agent_error") or outcome.record["meta"].get("error")
    summary = {
        "key": job.key, "route_file": Path(job.route_file).name, "route_index": job.route_index,
        "route_id": pr.id, "scenario": job.scenario, "split": job.split, "round": job.round_number,
        "beta": job.beta, "reset_seed": seed, "density": density, "status": outcome.record["status"],
        "route_completion": float(outcome.record["scores"]["score_route"]),
        "driving_score": float(outcome.record["scores"]["score_composed"]),
        "frames": recorder.frames, "network_frames": recorder.network_frames, "unlabelled": recorder.unlabelled,
        "fork_mismatches": recorder.fork_mismatches, "wall_s": wall, "sim_s": outcome.sim_time,
        "fork_s": float(sum(mixer.fork_seconds)), "label_s": float(sum(recorder.label_seconds)),
        "record_s": float(sum(recorder.record_seconds)),
        "label_error_sum_m": float(sum(recorder.label_errors)), "label_error_frames": len(recorder.label_errors),
    }
    if error:  # no summary: a rerun drives the route again
        summary["error"] = str(error)
        return summary
    summary_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = summary_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(summary, indent=1))
    os.replace(tmp, summary_path)
    return summary


def mean_or_none(total: float, n: int) -> float | None:
    """``total / n``, or None for n = 0 (strict JSON has no NaN)."""
    return total / n if n else None



