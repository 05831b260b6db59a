"""Infraction criteria, evaluated every tick on the privileged world state.

One :class:`RouteMonitor` per route run. Each tick it is given the world after
the step and the collisions the step produced; it records infraction events
(with leaderboard messages naming the other actor and the position), tracks
route completion, and says when a criterion ends the route (deviation,
blocked, timeout) or the route is completed. Thresholds come from the rule set.

Each criterion follows the class of scenario_runner's ``atomic_criteria.py``
(branch ``leaderboard-1.0``) that leaderboard 1.0 runs: ``CollisionTest``,
``RunningRedLightTest``, ``RunningStopTest``, ``OutsideRouteLanesTest``,
``InRouteTest``, ``RouteCompletionTest``, ``ActorSpeedAboveThresholdTest``.
Where the lane graph stands in for CARLA's map (a lane id for a road/lane id
pair, the stop line at a lane's end for a light's or sign's waypoints), the
method says so; ``docs/rules.md`` lists every rule and its departures.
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
    """A stop line across one approach lane at its end: the lane, its junction, the arm
    (approach) index in that junction, the kind (signal or stop), the lane's direction at the
    line (unit vector), the line's middle and the lane width [m]."""

    lane: int
    junction: int
    arm: int
    kind: str
    forward: np.ndarray
    mid: np.ndarray
    width: float

    def ends(self, half_width_fraction: float) -> tuple[np.ndarray, np.ndarray]:
        """The line's end points [m], ``half_width_fraction`` × lane width either side of the middle."""
        n = np.array([-self.forward[1], self.forward[0]]) * half_width_fraction * self.width
        return self.mid - n, self.mid + n


def _stop_lines(world: World) -> list[StopLine]:
    L = world.town.lanes
    out = []
    for j in world.town.graph.junctions:
        if j.kind not in (SIGNAL, STOP):
            continue
        for k, arm in enumerate(j.arms):
            for lane in arm.in_lanes:
                end = L.polyline(lane)[-1]
                h = L.heading(np.array([lane]), np.array([L.length[lane]]))[0]
                fwd = np.array([math.cos(h), math.sin(h)])
                out.append(StopLine(int(lane), j.id, k, j.kind, fwd, np.asarray(end, np.float64),
                                    float(L.width[lane])))
    return out


def _segments_intersect(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray) -> bool:
    """Whether segments p0-p1 and q0-q1 share a point, touching included (as shapely's
    ``intersection`` is non-empty for touching lines)."""
    def orient(a, b, c) -> float:
        return float((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    def on_segment(a, b, c) -> bool:  # c collinear with a-b: within its bounding box?
        return (min(a[0], b[0]) - 1e-12 <= c[0] <= max(a[0], b[0]) + 1e-12
                and min(a[1], b[1]) - 1e-12 <= c[1] <= max(a[1], b[1]) + 1e-12)

    d1, d2 = orient(q0, q1, p0), orient(q0, q1, p1)
    d3, d4 = orient(p0, p1, q0), orient(p0, p1, q1)
    if ((d1 > 0 and d2 < 0) or (d1 < 0 and d2 > 0)) and ((d3 > 0 and d4 < 0) or (d3 < 0 and d4 > 0)):
        return True
    return ((d1 == 0 and on_segment(q0, q1, p0)) or (d2 == 0 and on_segment(q0, q1, p1))
            or (d3 == 0 and on_segment(p0, p1, q0)) or (d4 == 0 and on_segment(p0, p1, q1)))


def _angle_deg(a: float, b: float) -> float:
    """Absolute difference of two headings [rad] in degrees, 0..180."""
    return abs(math.degrees((a - b + math.pi) % (2 * math.pi) - math.pi))


def _xyz(p) -> tuple[float, float, float]:
    return (round(float(p[0]), 3), round(float(p[1]), 3), 0.0)


@dataclass
class _StopTarget:
    """The stop sign ``RunningStopTest`` is dealing with: has the ego stopped, has it been in the box."""

    line: StopLine
    stopped: bool = False
    entered: bool = False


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
    progress: float = 0.0  # route progress counted by the outside-lanes test [m]
    outside: float = 0.0  # of which made outside the route lanes [m]

    def __post_init__(self) -> None:
        self.timeout_s = float(self.ruleset.route_timeout_s(self.route.length))
        self._lines = _stop_lines(self.world)
        self._line_mids = np.array([line.mid for line in self._lines]) if self._lines else np.zeros((0, 2))
        # traffic lights: one per signalised approach (junction, arm), centred on its stop lines
        self._lights: dict[tuple[int, int], tuple[np.ndarray, list[StopLine]]] = {}
        for line in self._lines:
            if line.kind == SIGNAL:
                self._lights.setdefault((line.junction, line.arm), (np.zeros(2), []))[1].append(line)
        for key, (_, lines) in list(self._lights.items()):
            self._lights[key] = (np.mean([line.mid for line in lines], axis=0), lines)
        self._last_red_light: tuple[int, int] | None = None
        self._stop_target: _StopTarget | None = None
        self._last_pos = self.world.ego.state.position
        # CollisionTest: registered spots (ego positions at counted hits), last other actor and when
        self._collision_spots: list[np.ndarray] = []
        self._last_collision_id: tuple[int, int] | None = None
        self._last_collision_time = -math.inf
        self._still_since: float | None = None
        self._far_progress = 0.0
        self._last_progress = 0.0
        # OutsideRouteLanesTest: its own index of passed route points, and the wrong-lane state
        self._lanes_index = 0
        self._outside_active = False
        self._wrong_lane_active = False
        self._last_lane: int | None = None
        start_lane, start_s, _, _ = self.world.town.lanes.project(self._last_pos)
        self._pre_lane, self._pre_s = start_lane, start_s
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
        self._collisions(collisions, time, pos)
        self._red_lights(time)
        self._stop_signs(ego.speed, time)
        self._outside_lanes(pos, ego.yaw)
        self._completion(pos)
        if not self.completed:
            self._deviation(pos)
            self._blocked(ego.speed, time, pos)
            if time >= self.timeout_s and self.failure is None:
                self.events.append(InfractionEvent(InfractionType.ROUTE_TIMEOUT, ROUTE_TIMEOUT_MESSAGE, time_s=time))
                self.failure = Failure.TIMED_OUT
        self._last_pos = pos

    def finish(self) -> list[InfractionEvent]:
        """Events of the route, with the outside-lanes share added at the end (if any): the route
        progress made outside [m] and its share [%] of the route progress made, as
        ``OutsideRouteLanesTest.terminate`` reports them."""
        events = list(self.events)
        if self.outside > 0 and self.progress > 0:
            pct = min(100.0, 100.0 * self.outside / self.progress)
            events.append(InfractionEvent(InfractionType.OUTSIDE_ROUTE_LANES, outside_lanes_message(self.outside, pct),
                                          percentage=pct))
        return events

    # ---------------------------------------------------------------- criteria
    def _collisions(self, collisions: list[Collision], time: float, pos: np.ndarray) -> None:
        """``CollisionTest``: the tick's hits (its sensor callbacks), then its ``update``.

        A hit is dropped when its other actor is the last one counted (remembered for
        ``collision_dedup_time_s`` after the last counted hit; static objects are never
        remembered) or when the ego stands within ``collision_dedup_distance_m`` of a registered
        spot. A counted hit registers the ego's position; a spot is forgotten once the ego is
        more than ``collision_forget_distance_m`` from it. Distances are in the ground plane [m].
        """
        r = self.ruleset
        for c in collisions:
            p = np.array(c.position, np.float64)  # the ego's position at the hit
            key = (int(c.cls), int(c.other_id))
            if self._last_collision_id == key:
                continue
            if any(float(np.linalg.norm(p - spot)) <= r.collision_dedup_distance_m for spot in self._collision_spots):
                continue
            kind = {CollisionClass.PEDESTRIAN: InfractionType.COLLISION_PEDESTRIAN,
                    CollisionClass.VEHICLE: InfractionType.COLLISION_VEHICLE,
                    CollisionClass.LAYOUT: InfractionType.COLLISION_LAYOUT}[c.cls]
            prefix = {CollisionClass.PEDESTRIAN: "walker", CollisionClass.VEHICLE: "vehicle",
                      CollisionClass.LAYOUT: "static"}[c.cls]
            self.events.append(InfractionEvent(kind, collision_message(f"{prefix}.{c.other_kind}", c.other_id, _xyz(p)),
                                               time_s=time, location=_xyz(p)))
            self._last_collision_time = time
            self._collision_spots.append(p)
            if c.cls != CollisionClass.LAYOUT:  # CARLA's static objects share id 0: never remembered
                self._last_collision_id = key
        self._collision_spots = [spot for spot in self._collision_spots
                                 if float(np.linalg.norm(pos - spot)) <= r.collision_forget_distance_m]
        if self._last_collision_id is not None and time - self._last_collision_time > r.collision_dedup_time_s:
            self._last_collision_id = None

    def _red_lights(self, time: float) -> None:
        """``RunningRedLightTest``: a red light within ``red_light_distance_m`` of the ego, and the
        ego's tail segment (from ``red_light_tail_near_fraction`` of its half length behind its
        centre to ``red_light_tail_far_extra_m`` behind its rear) over the stop line of a lane of
        that light, with the tail's far end on that lane and the ego heading along it. The light
        just counted is not counted again until another light is."""
        if not self._lights:
            return
        r = self.ruleset
        ego = self.world.ego
        pos, fwd = ego.state.position, ego.state.forward
        half = 0.5 * float(ego.params.length)
        tail_near = pos - r.red_light_tail_near_fraction * half * fwd
        tail_far = pos - (half + r.red_light_tail_far_extra_m) * fwd
        state = self.world.traffic.lights.lane_state
        tail_lane: int | None = None
        for key, (centre, lines) in self._lights.items():
            if key == self._last_red_light or float(np.linalg.norm(centre - pos)) > r.red_light_distance_m:
                continue
            for line in lines:
                if state[line.lane] != LightState.RED:
                    continue
                if tail_lane is None:
                    tail_lane = self.world.town.lanes.project(tail_far)[0]
                if tail_lane != line.lane or float(fwd @ line.forward) <= 0:
                    continue
                a, b = line.ends(r.red_light_line_half_width_fraction)
                if _segments_intersect(tail_near, tail_far, a, b):
                    self.events.append(InfractionEvent(InfractionType.RED_LIGHT,
                                                       red_light_message(f"{line.junction}.{line.lane}",
                                                                         _xyz(line.mid)),
                                                       time_s=time, location=_xyz(line.mid)))
                    self._last_red_light = key
                    break

    def _in_stop_box(self, line: StopLine, lane: int, s: float, lateral: float) -> bool:
        """Whether lane point (lane, s [m], distance ``lateral`` [m] from the centre line) lies in
        the stop's trigger box: the last ``stop_box_lane_width_fraction`` × width metres of the
        approach lane, as wide."""
        side = self.ruleset.stop_box_lane_width_fraction * line.width
        L = self.world.town.lanes
        return lane == line.lane and L.length[lane] - side <= s <= L.length[lane] and abs(lateral) <= 0.5 * side

    def _affected_by_stop(self, line: StopLine, lane: int, s: float, lateral: float) -> bool:
        """``RunningStopTest.is_actor_affected_by_stop``: the ego's position, or one of the
        ``stop_lookahead_points`` lane points ahead of it (``stop_waypoint_step_m`` apart, following
        each lane's first successor), lies in the stop's box; never beyond ``stop_proximity_m``."""
        r = self.ruleset
        if float(np.linalg.norm(line.mid - self.world.ego.state.position)) > r.stop_proximity_m:
            return False
        L = self.world.town.lanes
        if lane < 0:
            return False
        if self._in_stop_box(line, lane, s, lateral):
            return True
        for _ in range(r.stop_lookahead_points):
            s += r.stop_waypoint_step_m
            while s > L.length[lane]:
                if not L.successors[lane]:
                    return False
                s -= L.length[lane]
                lane = int(L.successors[lane][0])
            if self._in_stop_box(line, lane, s, 0.0):
                return True
        return False

    def _stop_signs(self, speed: float, time: float) -> None:
        """``RunningStopTest``: a stop sign affecting the ego becomes its target (only looked for
        while the ego heads along its nearest lane); a speed below ``stop_speed_mps`` while the
        target holds counts as the stop; when the sign no longer affects the ego, having been in
        its box without that stop is an infraction."""
        w = self.world
        pos = w.ego.state.position
        L = w.town.lanes
        lane, s, _, off = L.project(pos)  # off: distance from the lane's centre line [m]
        target = self._stop_target
        if target is None:
            if lane < 0 or not len(self._lines):
                return
            h = L.heading(np.array([lane]), np.array([s]))[0]
            if float(w.ego.state.forward @ np.array([math.cos(h), math.sin(h)])) <= 0:
                return  # ignored while going against the lane
            near = np.flatnonzero(np.linalg.norm(self._line_mids - pos, axis=1) <= self.ruleset.stop_proximity_m)
            for k in near:
                line = self._lines[int(k)]
                if line.kind != STOP:
                    continue
                if self._affected_by_stop(line, *self._on_lane(line, lane, s, off)):
                    self._stop_target = _StopTarget(line)
                    break
            return
        line = target.line
        if not target.stopped and speed < self.ruleset.stop_speed_mps:
            target.stopped = True
        on = self._on_lane(line, lane, s, off)
        if not target.entered and self._in_stop_box(line, *on):
            target.entered = True
        if not self._affected_by_stop(line, *on):
            if not target.stopped and target.entered:
                self.events.append(InfractionEvent(InfractionType.STOP_SIGN,
                                                   stop_sign_message(f"{line.junction}.{line.lane}", _xyz(line.mid)),
                                                   time_s=time, location=_xyz(line.mid)))
            self._stop_target = None

    def _on_lane(self, line: StopLine, lane: int, s: float, off: float) -> tuple[int, float, float]:
        """The ego's (lane, s [m], distance from the lane's centre line [m]): on the stop's approach
        lane when it lies within half the box's side of that lane (the box test is geometric in
        CARLA), else on its nearest lane. The distance covers a point past the lane's end too."""
        L = self.world.town.lanes
        if lane == line.lane:
            return lane, s, off
        a_lane, a_s, _, a_off = L.project(self.world.ego.state.position, lanes=np.array([line.lane]))
        if a_lane == line.lane and a_off <= 0.5 * self.ruleset.stop_box_lane_width_fraction * line.width:
            return a_lane, a_s, a_off
        return lane, s, off

    def _outside_lanes(self, pos: np.ndarray, yaw: float) -> None:
        """``OutsideRouteLanesTest``: out of lane when farther than half the lane width plus
        ``outside_lane_margin_m`` from the nearest lane's centre (junction lanes included), or in a
        wrong lane; the route progress (length between the route points passed, window of
        ``outside_lanes_window_points``) made while so is what counts."""
        L = self.world.town.lanes
        lane, s, _, dist = L.project(pos)  # nearest lane by distance alone, as CARLA's get_waypoint
        self._outside_active = lane < 0 or dist > 0.5 * L.width[lane] + self.ruleset.outside_lane_margin_m
        if lane >= 0:
            self._wrong_lane(lane, s, yaw)
        out = self._outside_active or self._wrong_lane_active
        r = self.route
        n = len(r)
        stop = min(self._lanes_index + self.ruleset.outside_lanes_window_points + 1, n)
        for i in range(self._lanes_index + 1, stop):
            if float(np.dot(pos - r.points[i], self._fwd[i])) > 0:
                gained = float(np.linalg.norm(r.points[i] - r.points[self._lanes_index]))
                self._lanes_index = i
                self.progress += gained
                if out:
                    self.outside += gained

    def _wrong_lane(self, lane: int, s: float, yaw: float) -> None:
        """``OutsideRouteLanesTest._is_at_wrong_lane`` on the lane graph (a lane id stands for
        CARLA's road and lane ids): skipped in a junction; on a change of nearest lane, right after
        a junction the ego's heading is compared with the new lane's
        (``wrong_way_heading_after_junction_deg``), elsewhere a change of lane direction of at least
        ``wrong_way_heading_deg`` flips the state and a smaller one clears it."""
        L = self.world.town.lanes
        r = self.ruleset
        in_junction = bool(L.junction[lane] >= 0)
        if in_junction:
            self._wrong_lane_active = False
        elif lane != self._last_lane:
            h = float(L.heading(np.array([lane]), np.array([s]))[0])
            pre = self._pre_lane
            if pre >= 0 and L.junction[pre] >= 0:
                self._wrong_lane_active = _angle_deg(yaw, h) > r.wrong_way_heading_after_junction_deg
            else:
                h_pre = float(L.heading(np.array([pre]), np.array([self._pre_s]))[0]) if pre >= 0 else h
                if _angle_deg(h_pre, h) >= r.wrong_way_heading_deg:
                    self._wrong_lane_active = not self._wrong_lane_active
                else:
                    self._wrong_lane_active = False
        self._last_lane = lane
        self._pre_lane, self._pre_s = lane, s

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
