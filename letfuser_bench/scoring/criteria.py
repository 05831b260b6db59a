"""Infraction criteria, evaluated every tick on the privileged world state.

One :class:`RouteMonitor` per route run. Each tick it is given the world after
the step and the collisions the step produced; it records infraction events
(with leaderboard messages naming the other actor and the position), tracks
route completion, and says when a criterion ends the route (deviation,
blocked, timeout) or the route is completed. Thresholds come from the rule set.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.actors.collision import CollisionClass
from letfuser_bench.envs.simulation import Collision, World
from letfuser_bench.envs.world.network import SIGNAL, STOP
from letfuser_bench.envs.world.routing import DenseRoute
from letfuser_bench.envs.world.signals import LightState
from letfuser_bench.scoring.rules import LB1, RuleSet
from letfuser_bench.scoring.statistics import (
    ROUTE_TIMEOUT_MESSAGE,
    Failure,
    InfractionEvent,
    InfractionType,
    blocked_message,
    collision_message,
    outside_lanes_message,
    red_light_message,
    route_deviation_message,
    stop_sign_message,
)

__all__ = ["RouteMonitor", "StopLine"]


@dataclass(frozen=True)
class StopLine:
    """A stop line across one approach lane: endpoints [m], the lane, its junction and kind."""

    lane: int
    junction: int
    kind: str
    a: np.ndarray
    b: np.ndarray


def _stop_lines(world: World) -> list[StopLine]:
    L = world.town.lanes
    out = []
    for j in world.town.graph.junctions:
        if j.kind not in (SIGNAL, STOP):
            continue
        for arm in j.arms:
            for lane in arm.in_lanes:
                end = L.polyline(lane)[-1]
                h = L.heading(np.array([lane]), np.array([L.length[lane]]))[0]
                n = np.array([-math.sin(h), math.cos(h)]) * 0.5 * L.width[lane]
                out.append(StopLine(lane, j.id, j.kind, end - n, end + n))
    return out


def _segments_cross(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray) -> bool:
    def orient(a, b, c) -> float:
        return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    d1, d2 = orient(q0, q1, p0), orient(q0, q1, p1)
    d3, d4 = orient(p0, p1, q0), orient(p0, p1, q1)
    return (d1 * d2 < 0) and (d3 * d4 < 0)


def _xyz(p) -> tuple[float, float, float]:
    return (round(float(p[0]), 3), round(float(p[1]), 3), 0.0)


@dataclass
class _StopArea:
    line: StopLine
    inside: bool = False
    min_speed: float = math.inf


@dataclass
class RouteMonitor:
    """Watches one route.

    Args:
        world: the world being driven (privileged access).
        route: the dense route.
        ruleset: thresholds and factors.
    """

    world: World
    route: DenseRoute
    ruleset: RuleSet = LB1
    events: list[InfractionEvent] = field(default_factory=list)
    failure: Failure | None = None
    completed: bool = False
    index: int = 0  # next dense point not yet passed
    driven: float = 0.0  # distance driven [m]
    outside: float = 0.0  # of which outside route lanes [m]

    def __post_init__(self) -> None:
        self.timeout_s = float(self.ruleset.route_timeout_s(self.route.length))
        self._lines = _stop_lines(self.world)
        self._line_ends = np.array([0.5 * (l.a + l.b) for l in self._lines]) if self._lines else np.zeros((0, 2))
        self._stop_areas: dict[int, _StopArea] = {}
        self._last_rear = self.world.ego.rear_axle()
        self._last_pos = self.world.ego.state.position
        self._last_collision: tuple[int, int, float, np.ndarray] | None = None  # (cls, id, time, pos)
        self._recent_red: dict[int, float] = {}
        self._still_since: float | None = None
        self._far_progress = 0.0
        self._last_progress = 0.0
        self._was_in_junction = False
        self._junction_exit_time = -math.inf
        fwd = np.gradient(self.route.points, axis=0)
        self._fwd = fwd / np.maximum(np.linalg.norm(fwd, axis=1, keepdims=True), 1e-9)

    # ---------------------------------------------------------------- per tick
    @property
    def route_completion(self) -> float:
        """RC [0..100]: route length up to the last passed point over the total."""
        if self.completed:
            return 100.0
        if self.index == 0:
            return 0.0
        return float(100.0 * self.route.cum[self.index - 1] / max(self.route.length, 1e-9))

    @property
    def done(self) -> bool:
        return self.completed or self.failure is not None

    def update(self, collisions: list[Collision], time: float) -> None:
        """Check every criterion after one tick at simulated ``time`` [s]."""
        w = self.world
        ego = w.ego.state
        pos = ego.position
        step = float(np.linalg.norm(pos - self._last_pos))
        self.driven += step
        self._collisions(collisions, time)
        self._red_lights(time)
        self._stop_signs(ego.speed)
        self._outside_lanes(pos, ego.yaw, step, time)
        self._completion(pos)
        if not self.completed:
            self._deviation(pos)
            self._blocked(ego.speed, time, pos)
            if time >= self.timeout_s and self.failure is None:
                self.events.append(InfractionEvent(InfractionType.ROUTE_TIMEOUT, ROUTE_TIMEOUT_MESSAGE, time_s=time))
                self.failure = Failure.TIMED_OUT
        self._last_pos = pos
        self._last_rear = w.ego.rear_axle()

    def finish(self) -> list[InfractionEvent]:
        """Events of the route, with the outside-lanes share added at the end (if any)."""
        events = list(self.events)
        if self.outside > 0 and self.driven > 0:
            pct = min(100.0, 100.0 * self.outside / self.driven)
            events.append(InfractionEvent(InfractionType.OUTSIDE_ROUTE_LANES, outside_lanes_message(self.outside, pct),
                                          percentage=pct))
        return events

    # ---------------------------------------------------------------- criteria
    def _collisions(self, collisions: list[Collision], time: float) -> None:
        r = self.ruleset
        for c in collisions:
            p = np.array(c.position)
            last = self._last_collision
            if last is not None:
                same_actor = last[0] == c.cls and last[1] == c.other_id and time - last[2] < r.collision_dedup_time_s
                near = float(np.linalg.norm(p - last[3])) < r.collision_dedup_distance_m
                if same_actor or near:
                    continue
            self._last_collision = (int(c.cls), c.other_id, time, p)
            kind = {CollisionClass.PEDESTRIAN: InfractionType.COLLISION_PEDESTRIAN,
                    CollisionClass.VEHICLE: InfractionType.COLLISION_VEHICLE,
                    CollisionClass.LAYOUT: InfractionType.COLLISION_LAYOUT}[c.cls]
            prefix = {CollisionClass.PEDESTRIAN: "walker", CollisionClass.VEHICLE: "vehicle",
                      CollisionClass.LAYOUT: "static"}[c.cls]
            self.events.append(InfractionEvent(kind, collision_message(f"{prefix}.{c.other_kind}", c.other_id, _xyz(p)),
                                               time_s=time, location=_xyz(p)))

    def _red_lights(self, time: float) -> None:
        if not self._lines:
            return
        rear = self.world.ego.rear_axle()
        near = np.flatnonzero(np.linalg.norm(self._line_ends - rear, axis=1) < self.ruleset.red_light_distance_m)
        lights = self.world.traffic.lights
        for k in near:
            line = self._lines[k]
            if line.kind != SIGNAL:
                continue
            if not _segments_cross(self._last_rear, rear, line.a, line.b):
                continue
            # crossing in the driving direction only
            lane_dir = self.world.town.lanes.heading(np.array([line.lane]),
                                                     np.array([self.world.town.lanes.length[line.lane]]))[0]
            if float(np.dot(rear - self._last_rear, [math.cos(lane_dir), math.sin(lane_dir)])) <= 0:
                continue
            if lights.lane_state[line.lane] == LightState.RED:
                if time - self._recent_red.get(line.lane, -math.inf) < 5.0:
                    continue
                self._recent_red[line.lane] = time
                mid = 0.5 * (line.a + line.b)
                self.events.append(InfractionEvent(InfractionType.RED_LIGHT,
                                                   red_light_message(f"{line.junction}.{line.lane}", _xyz(mid)),
                                                   time_s=time, location=_xyz(mid)))

    def _stop_signs(self, speed: float) -> None:
        """Trigger area: the last 5 m of a stop-sign approach lane, full lane width."""
        w = self.world
        L = w.town.lanes
        pos = w.ego.state.position
        for k in np.flatnonzero(np.linalg.norm(self._line_ends - pos, axis=1) < 12.0):
            line = self._lines[k]
            if line.kind != STOP:
                continue
            area = self._stop_areas.setdefault(k, _StopArea(line))
            mid = 0.5 * (line.a + line.b)
            h = L.heading(np.array([line.lane]), np.array([L.length[line.lane]]))[0]
            fwd = np.array([math.cos(h), math.sin(h)])
            rel = pos - mid
            along, across = float(rel @ fwd), float(rel @ np.array([-fwd[1], fwd[0]]))
            heading = w.ego.state.forward
            aligned = float(heading @ fwd) > math.cos(math.radians(45.0))  # travelling along this approach
            inside = aligned and -5.0 <= along <= 0.5 and abs(across) <= 0.5 * L.width[line.lane]
            if inside:
                area.inside = True
                area.min_speed = min(area.min_speed, speed)
            elif area.inside:
                area.inside = False
                if along > 0.5 and area.min_speed >= self.ruleset.stop_speed_mps:
                    self.events.append(InfractionEvent(InfractionType.STOP_SIGN,
                                                       stop_sign_message(f"{line.junction}.{line.lane}", _xyz(mid)),
                                                       location=_xyz(mid)))
                area.min_speed = math.inf

    def _outside_lanes(self, pos: np.ndarray, yaw: float, step: float, time: float) -> None:
        L = self.world.town.lanes
        lane, s, lat, dist = L.project(pos)  # nearest lane by distance alone
        in_junction = (lane >= 0 and L.junction[lane] >= 0
                       and self.world.town.graph.junctions[L.junction[lane]].is_intersection)
        if in_junction:
            self._was_in_junction = True
            return
        if self._was_in_junction:
            self._was_in_junction = False
            self._junction_exit_time = time
        out = lane < 0 or dist > 0.5 * L.width[lane] + self.ruleset.outside_lane_margin_m
        if not out:
            h = L.heading(np.array([lane]), np.array([s]))[0]
            diff = abs(math.degrees((yaw - h + math.pi) % (2 * math.pi) - math.pi))
            limit = self.ruleset.wrong_way_heading_after_junction_deg if time - self._junction_exit_time < 2.0 \
                else self.ruleset.wrong_way_heading_deg
            out = diff > limit
        if out:
            self.outside += step

    def _completion(self, pos: np.ndarray) -> None:
        r = self.route
        n = len(r)
        window = self.ruleset.completion_window_points
        for i in range(self.index, min(self.index + window, n)):
            if float(np.dot(pos - r.points[i], self._fwd[i])) > 0:
                self.index = i + 1
        if self.route_completion > self.ruleset.completion_min_percentage and \
                float(np.linalg.norm(pos - r.points[-1])) < self.ruleset.completion_distance_m:
            self.completed = True

    def _deviation(self, pos: np.ndarray) -> None:
        r = self.route
        lo = max(self.index - 1, 0)
        hi = min(lo + self.ruleset.route_deviation_window_points, len(r))
        d = float(np.min(np.linalg.norm(r.points[lo:hi] - pos, axis=1)))
        if d >= self.ruleset.route_deviation_max_m:
            self._fail_deviation(pos)
            return
        progress = r.cum[max(self.index - 1, 0)]
        if d > self.ruleset.route_deviation_min_m:
            self._far_progress += max(progress - self._last_progress, 0.0)
            if self._far_progress > self.ruleset.route_deviation_max_fraction * r.length:
                self._fail_deviation(pos)
        self._last_progress = progress

    def _fail_deviation(self, pos: np.ndarray) -> None:
        if self.failure is None:
            self.events.append(InfractionEvent(InfractionType.ROUTE_DEVIATION, route_deviation_message(_xyz(pos)),
                                               location=_xyz(pos)))
            self.failure = Failure.DEVIATED

    def _blocked(self, speed: float, time: float, pos: np.ndarray) -> None:
        if speed < self.ruleset.blocked_speed_mps:
            if self._still_since is None:
                self._still_since = time
            elif time - self._still_since >= self.ruleset.blocked_time_s and self.failure is None:
                self.events.append(InfractionEvent(InfractionType.VEHICLE_BLOCKED, blocked_message(_xyz(pos)),
                                                   time_s=time, location=_xyz(pos)))
                self.failure = Failure.BLOCKED
        else:
            self._still_since = None
