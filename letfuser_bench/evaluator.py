"""One route: environment + agent + criteria, tick by tick.

The harness drives the same :class:`letfuser_bench.envs.driving_env.DrivingEnv` that a
Gymnasium user drives, with the agent's sensor list. Faults inside the agent
are recorded as the leaderboard records them and never escape:

* constructor / ``setup`` / ``sensors()`` raise → ``Failed - Agent couldn't be set up`` (DS 0);
* invalid sensor list → ``Failed - Agent's sensors were invalid`` (the run stops: ``Rejected``);
* ``run_step`` raises, returns NaN or out-of-range controls, or takes longer than
  the agent timeout → ``Failed - Agent crashed`` with the reason in the record;
* the simulator itself fails → ``Failed - Simulation crashed`` (the run stops: ``Crashed``).
"""
from __future__ import annotations

import concurrent.futures
import sys
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from letfuser_bench.agent_loader import instantiate_agent
from letfuser_bench.agents.base import Location, RoadOption, Rotation, Transform, VehicleControl
from letfuser_bench.callbacks import ControlHook, DriveCallback, RouteEnd, RouteStart, Tick, VideoRecorder
from letfuser_bench.envs.driving_env import DrivingEnv, RouteSpec
from letfuser_bench.envs.sensors import gnss_from_location
from letfuser_bench.envs.sensors.weather import route_lighting
from letfuser_bench.routes import PlannedRoute
from letfuser_bench.scoring.criteria import RouteMonitor
from letfuser_bench.scoring.rules import RuleSet, get_ruleset
from letfuser_bench.scoring.statistics import Failure, build_route_record, route_status

__all__ = ["DriveCallback", "ControlHook", "RouteJob", "RouteOutcome", "run_route", "route_seed", "global_plans",
           "AGENT_TORCH_THREADS"]


@dataclass(frozen=True)
class RouteJob:
    """Everything needed to run one route (picklable, for worker processes).

    Attributes:
        index: record index in this run's results file (n × repetitions + repetition for the
            n-th route run).
        route: the planned route.
        agent_spec: canonical agent spec (resolved again in workers).
        agent_config: path handed to the agent's constructor.
        scenario: '1WN' or '1WA'.
        seed: run seed; repetition: repetition number.
        ruleset, sensor_track: rule-set and sensor-track names.
        agent_timeout: seconds one ``run_step`` may take [s].
        record_dir: folder for an MP4 of the composite view, or None.
        seed_index: the record index this route run has in a run of the whole route file
            (position × repetitions + repetition); it keys the route's seed, so that a
            ``--routes-subset`` run drives each route in the traffic of the full run.
            None: ``index`` (the whole file is run).
        reset_seed: the env's reset seed; None: :func:`route_seed` of (seed, seed_key, repetition).
            Data collection derives its own.
        density: background traffic preset ('none', 'light', 'normal', 'busy'); None: the env's default.
        lighting: None (the env's fixed lighting) or 'random' (drawn from the reset seed).
    """

    index: int
    route: PlannedRoute
    agent_spec: str
    agent_config: str
    scenario: str
    seed: int
    repetition: int
    ruleset: str = "lb1"
    sensor_track: str = "lb1"
    agent_timeout: float = 60.0
    record_dir: str | None = None
    seed_index: int | None = None
    reset_seed: int | None = None
    density: str | None = None
    lighting: str | None = None

    @property
    def seed_key(self) -> int:
        """The index that keys this route run's seed (``seed_index``, else ``index``)."""
        return self.index if self.seed_index is None else self.seed_index

    @property
    def env_seed(self) -> int:
        """The env's reset seed (``reset_seed``, else :func:`route_seed` of the run seed, ``seed_key``
        and the repetition)."""
        return route_seed(self.seed, self.seed_key, self.repetition) if self.reset_seed is None else self.reset_seed


@dataclass
class RouteOutcome:
    """The record of a route and what the run should do next."""

    record: dict[str, Any]
    sensors: list[dict[str, Any]] = field(default_factory=list)
    stop_run: bool = False  # invalid sensors or a simulator crash end the evaluation
    error: str = ""
    wall_time: float = 0.0
    sim_time: float = 0.0
    completed: bool = False  # the criteria saw the route completed


AGENT_TORCH_THREADS = 1
"""torch intra-op threads every route run starts with, whatever ``--workers`` and the machine's
cores. A CPU kernel's float sums depend on how it splits them over threads: the shipped network's
waypoints differ by about 2e-6 m between 1 and 2 threads, enough for a route to end otherwise
(route 1 of town05 short: completed with 2 workers, timed out with 1 worker and its 2 threads,
before the pin). The parallelism of an evaluation comes from ``--workers``; an agent may still
set its own count in ``setup`` (LeTFuser: ``"num_threads"``), which then holds in every run."""


def _pin_torch_threads() -> int | None:
    """Set :data:`AGENT_TORCH_THREADS` if torch is loaded (an agent's module imported it);
    returns the count it replaced (None: torch not loaded)."""
    torch = sys.modules.get("torch")
    if torch is None:
        return None
    before = torch.get_num_threads()
    torch.set_num_threads(AGENT_TORCH_THREADS)
    return before


def route_seed(seed: int, index: int, repetition: int) -> int:
    """Seed of one route run, derived from the run seed, the route index and the repetition."""
    return int(np.random.SeedSequence([int(seed), int(index), int(repetition)]).generate_state(1)[0])


def global_plans(route) -> tuple[list[tuple[dict[str, float], RoadOption]], list[tuple[Transform, RoadOption]]]:
    """The route downsampled to about one point per 50 m, as GPS and world entries."""
    from letfuser_bench.envs.world.routing import downsample_indices

    gps, world = [], []
    for k in downsample_indices(route):
        x, y = float(route.points[k, 0]), float(route.points[k, 1])
        opt = RoadOption(int(route.options[k]))
        lat, lon, alt = gnss_from_location(x, y, 0.0)
        gps.append(({"lat": lat, "lon": lon, "z": alt}, opt))
        world.append((Transform(Location(x, y, 0.0), Rotation(0.0, float(np.degrees(route.yaw[k])), 0.0)), opt))
    return gps, world


def _record(job: RouteJob, rules: RuleSet, status: str, rc: float, events, length: float, game: float,
            system: float) -> dict[str, Any]:
    return build_route_record(index=job.index, route_id=job.route.id, status=status, route_completion=rc,
                              events=events, route_length_m=length, duration_game_s=game,
                              duration_system_s=system, ruleset=rules, lane_length_m=job.route.dense.length)


def run_route(job: RouteJob, agent_cls: type, progress: Callable[[float], None] | None = None,
              callbacks: Sequence[DriveCallback] = (), hooks: Sequence[ControlHook] = ()) -> RouteOutcome:
    """Run one route with a fresh agent; never raises for agent faults. The agent runs with
    :data:`AGENT_TORCH_THREADS`; the caller's torch thread count is restored afterwards.

    ``callbacks`` watch the drive (:mod:`letfuser_bench.callbacks`; with ``job.record_dir`` a
    :class:`~letfuser_bench.callbacks.VideoRecorder` is added last); ``hooks`` turn the agent's
    control into the executed one, in their order."""
    watchers = list(callbacks) + ([VideoRecorder(job.record_dir)] if job.record_dir is not None else [])
    before = _pin_torch_threads()
    outcome: RouteOutcome | None = None
    try:
        outcome = _run_route(job, agent_cls, progress, watchers, tuple(hooks))
        return outcome
    finally:
        if before is not None:
            sys.modules["torch"].set_num_threads(before)
        end = RouteEnd(job, outcome.record if outcome is not None else None,
                       outcome.completed if outcome is not None else False)
        for cb in watchers:
            cb.on_route_end(end)


def _execute(hooks: tuple[ControlHook, ...], tick: int, control: VehicleControl) -> VehicleControl:
    """``control`` after every hook, in order (the same object without hooks)."""
    for hook in hooks:
        control = hook.executed(tick, control)
    return control


def _run_route(job: RouteJob, agent_cls: type, progress: Callable[[float], None] | None,
               callbacks: list[DriveCallback], hooks: tuple[ControlHook, ...]) -> RouteOutcome:
    rules = get_ruleset(job.ruleset)
    t_start = time.perf_counter()
    length = job.route.dense.keypoint_length  # the leaderboard's route_length (keypoint lines)
    setup = instantiate_agent(agent_cls, job.agent_config, sensor_track=job.sensor_track)
    if not setup.ok:
        rec = _record(job, rules, setup.status, 0.0, [], length, 0.0, time.perf_counter() - t_start)
        rec["meta"]["agent_error"] = setup.error
        return RouteOutcome(rec, stop_run=setup.status == Failure.SENSORS_INVALID.status, error=setup.error)
    agent = setup.agent
    env = None
    monitor = None
    failure: Failure | None = None
    error = ""
    executor = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="agent")
    try:
        try:
            env = DrivingEnv(town=job.route.town, scenario=job.scenario,
                             route=RouteSpec(job.route.dense, list(job.route.events), job.route.id),
                             sensors=setup.sensors, observation="sensors", density=job.density,
                             lighting=route_lighting(job.route.definition.weather, job.lighting),
                             episode=rules.episode_thresholds())
            obs, info = env.reset(seed=job.env_seed)
        except Exception as exc:  # noqa: BLE001 - the simulator failed
            rec = _record(job, rules, Failure.SIMULATION_CRASHED.status, 0.0, [], length, 0.0,
                          time.perf_counter() - t_start)
            rec["meta"]["error"] = f"{type(exc).__name__}: {exc}"
            return RouteOutcome(rec, stop_run=True, error=traceback.format_exc())
        gps, world_plan = global_plans(env.route)
        try:
            agent.set_global_plan(gps, world_plan)
            if hasattr(agent, "set_privileged"):
                agent.set_privileged(env.world, env.route)
        except Exception as exc:  # noqa: BLE001 - agent code
            failure, error = Failure.AGENT_CRASHED, f"{type(exc).__name__}: {exc}"
        monitor = RouteMonitor(env.world, env.route, rules)
        start = RouteStart(job, env, agent, monitor, tuple(world_plan))
        for cb in callbacks:
            cb.on_route_start(start)
        k = 0
        game_time = sys.modules.get("srunner.scenariomanager.timer")  # a leaderboard agent's clock
        while failure is None and not monitor.done:
            input_data = info["input_data"]
            if game_time is not None and hasattr(game_time, "GameTime"):
                game_time.GameTime.on_carla_tick(float(env.world.time), int(env.world.frame))
            future = executor.submit(agent.run_step, input_data, float(env.world.time))
            try:
                control = future.result(timeout=job.agent_timeout)
            except concurrent.futures.TimeoutError:
                failure = Failure.AGENT_CRASHED
                error = f"run_step took longer than the agent timeout ({job.agent_timeout:g} s)"
                break
            except Exception as exc:  # noqa: BLE001 - agent code
                failure = Failure.AGENT_CRASHED
                error = traceback.format_exception_only(type(exc), exc)[-1].strip()
                break
            problem = _control_problem(control)
            if problem:
                failure, error = Failure.AGENT_CRASHED, problem
                break
            tick = Tick(k, env, agent, control, _execute(hooks, k, control))
            for cb in callbacks:
                cb.on_control(tick)
            executed = tick.executed
            try:
                obs, _, _, _, info = env.step(np.array([executed.steer, executed.throttle, executed.brake], np.float64))
            except Exception as exc:  # noqa: BLE001 - the simulator failed
                rec = _record(job, rules, Failure.SIMULATION_CRASHED.status, monitor.route_completion, monitor.finish(),
                              length, env.world.time, time.perf_counter() - t_start)
                rec["meta"]["error"] = f"{type(exc).__name__}: {exc}"
                return RouteOutcome(rec, stop_run=True, error=traceback.format_exc())
            monitor.update(env.last_collisions, env.world.time)
            for cb in callbacks:
                cb.on_tick(tick)
            if progress is not None and env.world.frame % 20 == 0:
                progress(monitor.route_completion)
            k += 1
    finally:
        executor.shutdown(wait=False, cancel_futures=True)
        try:
            agent.destroy()
        except Exception:  # noqa: BLE001 - agent code; the record is what matters
            pass
    events = monitor.finish() if monitor is not None else []
    status = route_status(monitor.completed if monitor else False, events,
                          failure or (monitor.failure if monitor else None), rules)
    sim_time = env.world.time if env is not None else 0.0
    rec = _record(job, rules, status, monitor.route_completion if monitor else 0.0, events, length, sim_time,
                  time.perf_counter() - t_start)
    if error:
        rec["meta"]["agent_error"] = error
    return RouteOutcome(rec, setup.sensors, error=error, wall_time=time.perf_counter() - t_start, sim_time=sim_time,
                        completed=bool(monitor.completed) if monitor is not None else False)


def _control_problem(control: Any) -> str:
    """A message naming what is wrong with a control, or '' if it is valid."""
    if not isinstance(control, VehicleControl):
        if all(hasattr(control, k) for k in ("steer", "throttle", "brake")):
            control = VehicleControl(control.steer, control.throttle, control.brake)
        else:
            return f"run_step returned {type(control).__name__}, not a VehicleControl"
    msg = control.validation_error()
    return f"invalid control: {msg}" if msg else ""
