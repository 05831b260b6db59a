"""1WA: scripted adversarial events placed on the route, each a real conflict.

An event *fires* when the ego reaches its trigger point on the route (it places its
actors), and *activates* when its actor starts the hazardous action (the lead brakes,
the walker steps out, the red-light runner commits). The activation is timed from the
ego's own speed so that, at that instant:

* an ego that keeps its speed and follows its route collides with the event's actor
  within a few seconds (the actor is synchronised with the ego's arrival, as
  scenario_runner's ``SyncArrival`` and ``InTimeToArrivalToLocation`` conditions do);
* an ego that brakes at once (8 m/s² or less) or yields does not: the actor starts its
  action early enough (S2: a time gap of :data:`S2_BRAKE_HEADWAY`; crossers: their time
  to reach the ego's path less :data:`SYNC_LAG`, 1 to 2.4 s; junction actors:
  :data:`JUNCTION_COMMIT_ETA`) for the expert's speed's stopping distance (1 m at 4 m/s).

What each event does (leaderboard-1.0 scenario numbers; scenario_runner branch
``leaderboard-1.0``):

1. **S2** (FollowLeadingVehicle): a car appears :data:`S2_DISTANCE` ahead in the ego's
   lane, cruises slower than the ego and holds its lane; when the time gap to the ego
   falls to :data:`S2_BRAKE_HEADWAY` it brakes hard (:data:`S2_DECEL`) to a stop, stays
   stopped in the lane for :data:`S2_HOLD`, then drives on.
2. **S3** (DynamicObjectCrossing): a van parked at the kerb hides a walker who steps out
   when the ego's time of arrival matches his, crosses the whole road to the far kerb and
   is removed only once out of the ego's view. **Jaywalker**: the same without the van.
3. **S4** (VehicleTurningRoute): a cyclist (a fleet cyclist in free pose: bike and rider)
   crosses the ego's exit road after the turn, timed likewise.
4. **S5** / **S6**: a broken-down van stands in the lane; a van stands half on the kerb,
   :data:`S6_INTRUSION` into the lane (an ego on the lane's centre hits it), for
   :data:`S6_DURATION`, then pulls into the lane and drives on.
5. **S7** (OppositeVehicleRunningRedLight): a car on a crossing approach ignores its red
   light and is timed to reach the crossing point of the two paths with the ego; the ego's
   approach is held green.
6. **S8** / **S9** (SignalizedJunctionLeftTurn / RightTurn) and **DoubleGreen**: the
   ego's approach and a conflicting one get green together; a car on the conflicting one
   (oncoming straight for S8, crossing from the left into the ego's exit for S9) is timed
   to meet the ego on the junction.

Junction cars (S7, S8, S9, DoubleGreen) synchronise their arrival with the ego's every tick,
as ``SyncArrival`` does, until :data:`SYNC_STOP_DISTANCE` from their junction entry, then
hold their speed; they take only movements whose path really meets the ego's
(:data:`PATH_CROSSING_GAP`).

Every activation is recorded in :attr:`ScenarioRunner.activations` with the ego's state
and the keys of the event's actors, so that the constant-speed counterfactual can be
replayed from it (:mod:`letfuser_bench.envs.scenarios.counterfactual`).
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.actors.collision import CollisionClass
from letfuser_bench.envs.actors.kinds import Kind
from letfuser_bench.envs.actors.pedestrians import PedState
from letfuser_bench.envs.scenarios.base import EVENT_TYPES, TRIGGER_DISTANCE, ScenarioEvent
from letfuser_bench.envs.simulation import DT, PROP_ID_BASE, Prop, World
from letfuser_bench.envs.world.network import SIGNAL
from letfuser_bench.envs.world.routing import DenseRoute
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.town import Town

__all__ = ["ScenarioRunner", "Activation", "random_events", "JUNCTION_EVENTS", "MID_BLOCK_EVENTS", "EVENT_HANDLERS",
           "S2_DISTANCE", "S2_BRAKE_HEADWAY", "S2_DECEL", "S2_HOLD", "WALKER_SPEED", "JAYWALKER_SPEED",
           "CYCLIST_SPEED", "SYNC_MIN_SPEED", "JUNCTION_COMMIT_ETA", "SYNC_STOP_DISTANCE",
           "PATH_CROSSING_GAP"]

JUNCTION_EVENTS = ("S4", "S7", "S8", "S9", "DoubleGreen")
MID_BLOCK_EVENTS = ("S2", "S3", "S5", "S6", "Jaywalker")

# ---- timing shared by the events
SYNC_MIN_SPEED = 1.0  #: the ego must move at least this fast for an actor to time itself on it [m/s]
SYNC_LAG = 0.3  #: a crosser reaches the ego's path this long after the ego's front would reach it [s]
GIVE_UP = 180.0  #: an actor that never activated is dropped this long after its firing (blocked time) [s]
OUT_OF_VIEW_BEHIND = 3.0  #: a retired actor is this far behind the ego's centre [m] ...
OUT_OF_VIEW_DISTANCE = 40.0  #: ... or this far from it [m]

# ---- S2: leading vehicle brakes (scenario_runner FollowLeadingVehicle: the lead starts 25 m ahead,
# brakes with brake 1.0, i.e. the car's full braking)
S2_DISTANCE = 25.0  #: lead's spawn distance ahead of the trigger [m]
S2_SPEED_RATIO = 0.6  #: lead cruises at this fraction of the ego's speed, so the ego closes in [-]
S2_MIN_SPEED = 2.0  #: and at least this fast [m/s]
S2_BRAKE_HEADWAY = 2.0  #: the lead brakes when the bumper gap is this many seconds of the ego's speed [s]
S2_DECEL = 8.0  #: the lead's hard braking [m/s²]
S2_HOLD = 8.0  #: it stands still in the lane this long [s]

# ---- S3 / Jaywalker / S4: crossers
S3_DISTANCE = 22.0  #: occluder van and walker ahead of the trigger [m]
WALKER_SPEED = 2.5  #: S3's walker (scenario_runner DynamicObjectCrossing: 2.5 m/s) [m/s]
JAYWALKER_DISTANCE = 28.0  #: [m]
JAYWALKER_SPEED = 1.6  #: [m/s]
S4_AFTER_EXIT = 12.0  #: the cyclist crosses this far after the junction exit [m]
S4_START_OFFSET = 2.0  #: it waits this far beyond the right road edge [m]
CYCLIST_SPEED = 3.0  #: [m/s]
KERB_MARGIN = 1.0  #: a crosser walks on this far past the far road edge, then stands [m]
CROSSER_LINGER = 30.0  #: it is removed at the latest this long after crossing [s]

# ---- S5 / S6: static obstacles
S5_DISTANCE = 35.0  #: [m]
S5_DURATION = 25.0  #: the broken-down van stands this long [s]
S6_DISTANCE = 30.0  #: [m]
#: how far the S6 van reaches into the lane from its right edge [m]: more than half the lane less
#: half the ego (0.7 m in a 3.5 m lane for the 2.1 m wide ego), so an ego on the lane centre hits
#: it, and little enough that a car hugging the left edge could squeeze by within the lane
S6_INTRUSION = 1.1
S6_DURATION = 20.0  #: the van stands this long, then pulls into the lane and drives on [s]
STATIC_ACTIVATION_ETA = 3.0  #: a static obstacle "activates" when the ego is this many seconds away [s]

# ---- S7 / S8 / S9 / DoubleGreen: junction actors
JUNCTION_SPAWN_ETA = 8.0  #: the actor is placed when the ego is this many seconds from the conflict point [s]
JUNCTION_COMMIT_ETA = 5.0  #: it activates (the event is live) at this ego time of arrival [s]
#: it keeps synchronising its arrival with the ego's (scenario_runner ``SyncArrival``, every tick)
#: until its front is this close to its junction entry, then drives on at the speed it has
#: (scenario_runner leaderboard-1.0: S9 ``SignalizedJunctionRightTurn`` ends ``SyncArrival`` with
#: ``InTriggerDistanceToLocation(other, get_crossing_point(other), 5)``, S7
#: ``OppositeVehicleRunningRedLight`` with ``InTriggerDistanceToNextIntersection(other, 5)``) [m]
SYNC_STOP_DISTANCE = 5.0
JUNCTION_MIN_SPEED = 3.0  #: speed range of a synchronised junction actor [m/s]
JUNCTION_MAX_SPEED = 14.0  #: [m/s]
S7_SPEED = 8.0  #: the red-light runner's preferred speed [m/s]
TURN_TRAFFIC_SPEED = 6.9  #: S8/S9 traffic (scenario_runner SignalizedJunction*Turn: 25 km/h) [m/s]
JUNCTION_GREEN = 30.0  #: how long the scripted green (or double green) lasts from the firing [s]
#: a movement of the junction is the actor's only if its centre line comes this close to the ego's
#: route [m]: about half the ego's 2.1 m width, so the actor's centre passes over the ego's body.
#: The junction's conflict table (built for yielding, with a lane-wide margin) also lists movements
#: into the lane beside the ego's exit (3.5 m away on town05) and turns that pass it 2.5 m off,
#: which no timing makes a collision.
PATH_CROSSING_GAP = 1.0
JUNCTION_RELEASE = 12.0  #: the actor becomes ordinary traffic this far past the conflict point [m]
JUNCTION_TIMEOUT = 60.0  #: a committed junction actor is released at the latest this long after giving up time [s]

#: actor key as collisions report it: (collision class, uid or PROP_ID_BASE + prop index)
ActorKey = tuple[int, int]


@dataclass(frozen=True)
class Activation:
    """The moment an event's actor started its hazardous action.

    Attributes:
        time: simulated time [s].
        type: event type; name: its label in the route file; trigger: dense route index.
        ego_index: dense route index nearest the ego then; ego_speed: its speed [m/s].
        actors: keys (collision class, id) of the event's actors, as collisions report them.
    """

    time: float
    type: str
    name: str
    trigger: int
    ego_index: int
    ego_speed: float
    actors: frozenset[ActorKey]


class _Script:
    """An event's running behaviour: ``run`` returns False once it is over."""

    activated = False

    def run(self, runner: ScenarioRunner, time: float) -> bool:  # pragma: no cover - interface
        raise NotImplementedError

    def keys(self, runner: ScenarioRunner) -> frozenset[ActorKey]:  # pragma: no cover - interface
        raise NotImplementedError


@dataclass
class _Active:
    event: ScenarioEvent
    fired_at: float
    script: _Script


class ScenarioRunner:
    """Fires a route's events as the ego reaches their triggers and runs their scripts.

    Args:
        world: the world (props, traffic, lights are modified).
        route: the dense route.
        events: events on it (empty for 1WN).
        rng: the route's generator for event details.
        start_index: dense route index the ego starts at (0: the route's start).

    Raises:
        ValueError: an event's type has no handler (the message lists the valid types).
    """

    def __init__(self, world: World, route: DenseRoute, events: list[ScenarioEvent], rng: np.random.Generator,
                 start_index: int = 0) -> None:
        for ev in events:
            if ev.type not in EVENT_HANDLERS:
                raise ValueError(f"scenario event {ev.name or ev.type!r}: unknown event type {ev.type!r}; "
                                 f"valid types: {', '.join(EVENT_HANDLERS)}")
        self.world = world
        self.route = route
        self.pending = sorted(events, key=lambda e: e.trigger)
        self.active: list[_Active] = []
        self.fired: list[tuple[float, str]] = []  # (time, type) for logs and tests
        self.fired_events: list[ScenarioEvent] = []  # the same events, in firing order
        self.activations: list[Activation] = []
        self.rng = rng
        self._index = int(start_index)

    # ------------------------------------------------------------------ stepping
    def tick(self, time: float) -> None:
        """Advance: fire events whose trigger the ego reached, then step running scripts."""
        w, r = self.world, self.route
        pos = w.ego.state.position
        hi = min(len(r), self._index + 20)
        self._index += int(np.argmin(np.linalg.norm(r.points[self._index:hi] - pos, axis=1)))
        while self.pending and self._index >= self.pending[0].trigger - int(TRIGGER_DISTANCE):
            ev = self.pending.pop(0)
            script = EVENT_HANDLERS[ev.type](self, ev, time)
            self.fired.append((time, ev.type))
            self.fired_events.append(ev)
            if script is not None:
                self.active.append(_Active(ev, time, script))
        for a in list(self.active):
            was = a.script.activated
            alive = a.script.run(self, time)
            if a.script.activated and not was:
                self.activations.append(Activation(time, a.event.type, a.event.name, a.event.trigger, self._index,
                                                   float(w.ego.state.speed), a.script.keys(self)))
            if not alive:
                self.active.remove(a)

    # ------------------------------------------------------------------ ego timing
    @property
    def ego_index(self) -> int:
        """Dense route index nearest the ego (updated by :meth:`tick`)."""
        return self._index

    def ego_front_distance(self, k: int) -> float:
        """Route distance from the ego's front bumper to route point ``k`` [m] (negative once past)."""
        r = self.route
        return float(r.cum[k] - r.cum[self._index]) - 0.5 * self.world.ego_params.length

    def ego_centre_distance(self, k: int) -> float:
        """Route distance from the ego's centre to route point ``k`` [m]."""
        r = self.route
        return float(r.cum[k] - r.cum[self._index])

    def ego_speed(self) -> float:
        """[m/s]"""
        return float(self.world.ego.state.speed)

    def ego_moving(self) -> bool:
        """The ego is fast enough for actors to time themselves on it."""
        return self.ego_speed() >= SYNC_MIN_SPEED

    # ------------------------------------------------------------------ geometry helpers
    def ahead(self, k: int, metres: float) -> int:
        """Route index ``metres`` further along the route than ``k``."""
        r = self.route
        target = r.cum[min(k, len(r) - 1)] + metres
        return int(min(np.searchsorted(r.cum, target), len(r) - 1))

    def frame(self, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(route point, forward unit vector, right unit vector) at route index ``k`` (world frame, y south)."""
        r = self.route
        p = r.points[k]
        h = r.yaw[k]
        return p, np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])

    def next_junction(self, k: int) -> int | None:
        """Route index of the first junction point at or after ``k`` (None: no junction ahead)."""
        ahead = np.flatnonzero(self.route.junction[k:] >= 0)
        return int(k + ahead[0]) if ahead.size else None

    def right_edge(self, k: int) -> float:
        """Distance from the route point to the right road edge [m]."""
        L = self.world.town.lanes
        lane = int(self.route.lanes[k])
        right = L.right[lane]
        extra = 0.0
        while right >= 0:
            extra += L.width[right]
            right = L.right[right]
        return 0.5 * L.width[lane] + extra

    def left_edge(self, k: int) -> float:
        """Distance from the route point to the left road edge [m], over every lane to the left
        (same-direction and oncoming), found by probing for lane centres."""
        L = self.world.town.lanes
        p, _, right = self.frame(k)
        lane = int(self.route.lanes[k])
        x = 0.5 * float(L.width[lane])
        for _ in range(8):
            probe = p - right * (x + 0.5 * float(L.width[lane]))
            near = self.world.town.lanes.project_per_lane(probe, 0.8)
            if not near:
                break
            x += float(L.width[near[0][0]])
        return x

    def spawn_on_route(self, k: int, kind: Kind, speed: float) -> int:
        """An NPC on the route's lane at route index ``k``, following the route's lanes."""
        r = self.route
        veh = self.world.traffic.vehicles
        lane, s = int(r.lanes[k]), float(r.s[k])
        self._clear_lane(lane, s - 8.0, s + 8.0)
        slot = veh.spawn(lane, s, kind, speed=speed)
        path, cur = [], lane
        for x in (int(v) for v in r.lanes[k:]):
            if x != cur and x in self.world.town.lanes.successors[cur]:
                path.append(x)
                cur = x
        if path:
            veh.set_path(slot, path)
        return slot

    def _clear_lane(self, lane: int, s0: float, s1: float) -> None:
        """Remove NPCs on ``lane`` between arc lengths ``s0`` and ``s1`` [m] (room for a scripted actor)."""
        veh = self.world.traffic.vehicles
        idx = veh.active
        gone = idx[(veh.lane[idx] == lane) & (veh.s[idx] > s0) & (veh.s[idx] < s1)]
        if gone.size:
            veh.retire(gone)

    def out_of_view(self, xy: np.ndarray) -> bool:
        """``xy`` [m] is behind the ego or far from it."""
        ego = self.world.ego.state
        rel = np.asarray(xy) - ego.position
        return bool(rel @ ego.forward < -OUT_OF_VIEW_BEHIND or np.hypot(*rel) > OUT_OF_VIEW_DISTANCE)


# ====================================================================== S2
@dataclass
class _LeadBrakes(_Script):
    slot: int
    uid: int
    fired_at: float
    braked_at: float = math.inf

    def keys(self, runner: ScenarioRunner) -> frozenset[ActorKey]:
        return frozenset({(int(CollisionClass.VEHICLE), self.uid)})

    def run(self, runner: ScenarioRunner, time: float) -> bool:
        veh = runner.world.traffic.vehicles
        i = self.slot
        if not veh.alive[i] or veh.uid[i] != self.uid:
            return False
        if not self.activated:
            ego_v = runner.ego_speed()
            veh.scripted_speed[i] = max(S2_MIN_SPEED, S2_SPEED_RATIO * ego_v)
            gap = _bumper_gap(runner, i)
            if runner.ego_moving() and gap <= S2_BRAKE_HEADWAY * ego_v:
                self.activated = True
                self.braked_at = time
                veh.scripted_speed[i] = np.nan  # IDM again, under the forced braking
                veh.forced_decel[i] = S2_DECEL
                veh.forced_until[i] = time + S2_HOLD
            elif time - self.fired_at > GIVE_UP:
                veh.scripted_speed[i] = np.nan
                return False
            return True
        return time < self.braked_at + S2_HOLD  # then drives on as ordinary traffic, holding its lane


def _bumper_gap(runner: ScenarioRunner, slot: int) -> float:
    """Distance between the ego's front and vehicle ``slot``'s rear, along the ego's heading [m]."""
    veh = runner.world.traffic.vehicles
    ego = runner.world.ego.state
    rel = np.array([veh.x[slot], veh.y[slot]]) - ego.position
    return float(rel @ ego.forward) - 0.5 * runner.world.ego_params.length - 0.5 * float(veh.length[slot])


def _fire_s2(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    k = runner.ahead(ev.trigger, float(ev.params.get("distance", S2_DISTANCE)))
    speed = max(S2_MIN_SPEED, S2_SPEED_RATIO * runner.ego_speed())
    slot = runner.spawn_on_route(k, Kind.CAR, speed)
    veh = runner.world.traffic.vehicles
    veh.hold_lane[slot] = True
    veh.scripted_speed[slot] = speed
    return _LeadBrakes(slot, int(veh.uid[slot]), time)


# ====================================================================== S3, Jaywalker, S4
@dataclass
class _Crosser(_Script):
    """A walker (pedestrian slot) or a cyclist (free-pose vehicle slot) crossing the road.

    It waits at ``start`` until the ego's arrival at the crossing point ``k_cross`` leaves it
    just the time to reach the ego's path, then moves along ``direction`` at ``speed`` over
    ``d_path`` (to the ego's path) plus ``d_far`` (to the far kerb), stands, and is removed
    once out of the ego's view.
    """

    cyclist: bool
    slot: int
    uid: int
    start: np.ndarray
    direction: np.ndarray
    speed: float
    k_cross: int
    d_path: float
    d_far: float
    fired_at: float
    walked: float = 0.0
    crossed_at: float = math.inf
    prop: int = -1  # occluder prop index (S3), part of the event's actors

    def keys(self, runner: ScenarioRunner) -> frozenset[ActorKey]:
        cls = CollisionClass.VEHICLE if self.cyclist else CollisionClass.PEDESTRIAN
        out = {(int(cls), self.uid)}
        if self.prop >= 0:
            out.add((int(runner.world.props[self.prop].cls), PROP_ID_BASE + self.prop))
        return frozenset(out)

    def _alive(self, runner: ScenarioRunner) -> bool:
        pool = runner.world.traffic.vehicles if self.cyclist else runner.world.traffic.pedestrians
        return bool(pool.alive[self.slot] and pool.uid[self.slot] == self.uid)

    def _place(self, runner: ScenarioRunner, xy: np.ndarray, v: float) -> None:
        yaw = math.atan2(self.direction[1], self.direction[0])
        if self.cyclist:
            runner.world.traffic.vehicles.set_free_pose(self.slot, xy, yaw, v)
        else:
            ped = runner.world.traffic.pedestrians
            ped.x[self.slot], ped.y[self.slot] = float(xy[0]), float(xy[1])
            ped.yaw[self.slot] = yaw
            ped.vx[self.slot], ped.vy[self.slot] = self.direction * v

    def _retire(self, runner: ScenarioRunner) -> None:
        pool = runner.world.traffic.vehicles if self.cyclist else runner.world.traffic.pedestrians
        pool.retire(np.array([self.slot]))

    def run(self, runner: ScenarioRunner, time: float) -> bool:
        if not self._alive(runner):
            return False
        if not self.activated:
            t_to_path = self.d_path / self.speed
            eta = runner.ego_front_distance(self.k_cross) / max(runner.ego_speed(), 1e-6)
            if runner.ego_moving() and 0.0 < eta <= t_to_path - SYNC_LAG:
                self.activated = True
            else:
                if time - self.fired_at > GIVE_UP or (runner.ego_front_distance(self.k_cross) < 0.0
                                                      and runner.out_of_view(self.start)):
                    self._retire(runner)  # it never started (the ego passed too slowly) and is out of view
                    return False
                self._place(runner, self.start, 0.0)
                return True
        total = self.d_path + self.d_far + KERB_MARGIN
        if self.walked < total:
            self.walked = min(total, self.walked + self.speed * DT)
            self._place(runner, self.start + self.direction * self.walked, self.speed)
            if self.walked >= total:
                self.crossed_at = time
            return True
        here = self.start + self.direction * self.walked
        self._place(runner, here, 0.0)
        if runner.out_of_view(here) or time - self.crossed_at > CROSSER_LINGER:
            self._retire(runner)
            return False
        return True


def _walker(runner: ScenarioRunner, start: np.ndarray, direction: np.ndarray) -> tuple[int, int]:
    ped = runner.world.traffic.pedestrians
    slot = ped.spawn(0, 0.0)
    ped.state[slot] = PedState.FREE
    ped.x[slot], ped.y[slot] = float(start[0]), float(start[1])
    ped.yaw[slot] = math.atan2(direction[1], direction[0])
    ped.vx[slot] = ped.vy[slot] = 0.0
    return slot, int(ped.uid[slot])


def _crossing(runner: ScenarioRunner, k: int, start_offset: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """(start, direction, distance to the ego's path, distance from it to the far road edge) of a
    crossing from the right kerb at route index ``k`` [m]."""
    p, _fwd, right = runner.frame(k)
    d_path = runner.right_edge(k) + start_offset
    return p + right * d_path, -right, d_path, runner.left_edge(k)


def _fire_s3(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    k = runner.ahead(ev.trigger, S3_DISTANCE)
    p, fwd, right = runner.frame(k)
    edge = runner.right_edge(k)
    van_c = p + right * (edge + 0.9) - fwd * 2.0
    runner.world.props.append(Prop(van_c, 5.2, 2.0, 2.3, math.atan2(fwd[1], fwd[0]), CollisionClass.VEHICLE,
                                   "van", Tag.VEHICLE, (200, 200, 205)))
    k_cross = runner.ahead(k, 1.5)
    start, direction, d_path, d_far = _crossing(runner, k_cross, 1.4)
    slot, uid = _walker(runner, start, direction)
    return _Crosser(False, slot, uid, start, direction, WALKER_SPEED, k_cross, d_path, d_far, time,
                    prop=len(runner.world.props) - 1)


def _fire_jaywalker(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    k = runner.ahead(ev.trigger, JAYWALKER_DISTANCE)
    start, direction, d_path, d_far = _crossing(runner, k, 1.5)
    slot, uid = _walker(runner, start, direction)
    return _Crosser(False, slot, uid, start, direction, JAYWALKER_SPEED, k, d_path, d_far, time)


def _fire_s4(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    j = runner.next_junction(ev.trigger)
    if j is None:
        return None
    r = runner.route
    exit_k = j
    while exit_k < len(r) - 1 and r.junction[exit_k] >= 0:
        exit_k += 1
    k = runner.ahead(exit_k, S4_AFTER_EXIT)
    start, direction, d_path, d_far = _crossing(runner, k, S4_START_OFFSET)
    veh = runner.world.traffic.vehicles
    slot = veh.spawn(int(r.lanes[k]), float(r.s[k]), Kind.CYCLIST, speed=0.0)
    veh.free_pose[slot] = True
    veh.hold_lane[slot] = True
    veh.ignore_rules[slot] = True
    veh.set_free_pose(slot, start, math.atan2(direction[1], direction[0]), 0.0)
    return _Crosser(True, slot, int(veh.uid[slot]), start, direction, CYCLIST_SPEED, k, d_path, d_far, time)


# ====================================================================== S5, S6
@dataclass
class _Static(_Script):
    """A standing obstacle: activates when the ego is :data:`STATIC_ACTIVATION_ETA` away."""

    k: int
    key: ActorKey
    fired_at: float
    until: float

    def keys(self, runner: ScenarioRunner) -> frozenset[ActorKey]:
        return frozenset({self.key})

    def run(self, runner: ScenarioRunner, time: float) -> bool:
        if not self.activated:
            d = runner.ego_front_distance(self.k)
            if runner.ego_moving() and d <= STATIC_ACTIVATION_ETA * runner.ego_speed():
                self.activated = True
        return time < self.until and not (self.activated and runner.ego_front_distance(self.k) < -10.0)


def _fire_s5(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    k = runner.ahead(ev.trigger, S5_DISTANCE)
    slot = runner.spawn_on_route(k, Kind.VAN, 0.0)
    veh = runner.world.traffic.vehicles
    duration = float(ev.params.get("duration", S5_DURATION))
    veh.frozen_until[slot] = time + duration
    veh.hold_lane[slot] = True
    k_rear = max(k - int(round(0.5 * float(veh.length[slot]))), 0)
    return _Static(k_rear, (int(CollisionClass.VEHICLE), int(veh.uid[slot])), time, time + duration)


@dataclass
class _PartlyParked(_Static):
    """S6's van: stands with its left side :data:`S6_INTRUSION` into the lane until ``until``,
    then steers back onto the lane's centre (at the fleet's lane-change rate) and drives on."""

    slot: int = -1
    uid: int = -1

    def run(self, runner: ScenarioRunner, time: float) -> bool:
        veh = runner.world.traffic.vehicles
        if not (veh.alive[self.slot] and veh.uid[self.slot] == self.uid):
            return False
        super().run(runner, time)
        if time < self.until:
            return True
        veh.lat[self.slot] += veh.lat_bias[self.slot]  # the offset now relaxes to the centre as a lane change does
        veh.lat_bias[self.slot] = 0.0
        return False


def _fire_s6(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    k = runner.ahead(ev.trigger, S6_DISTANCE)
    slot = runner.spawn_on_route(k, Kind.VAN, 0.0)
    veh = runner.world.traffic.vehicles
    lane = int(runner.route.lanes[k])
    # its centre this far right of the lane's centre (positive lateral offset: to the right)
    veh.lat_bias[slot] = 0.5 * float(runner.world.town.lanes.width[lane]) - S6_INTRUSION + 0.5 * float(veh.width[slot])
    veh.lat[slot] = 0.0
    duration = float(ev.params.get("duration", S6_DURATION))
    veh.frozen_until[slot] = time + duration
    veh.hold_lane[slot] = True
    k_rear = max(k - int(round(0.5 * float(veh.length[slot]))), 0)
    uid = int(veh.uid[slot])
    return _PartlyParked(k_rear, (int(CollisionClass.VEHICLE), uid), time, time + duration, slot, uid)


# ====================================================================== S7, S8, S9, DoubleGreen
@dataclass
class _JunctionActor(_Script):
    """A car on a conflicting approach, synchronised to meet the ego at the paths' crossing.

    Placed when the ego is :data:`JUNCTION_SPAWN_ETA` from the conflict point (route index
    ``k_conflict``), it sets its speed every tick so its centre reaches the conflict point (arc
    ``d_conflict`` along in-lane + connector) when the ego's centre does, at the ego's speed
    then (an ego that slows, stops or speeds up is followed, as ``SyncArrival`` follows it); it
    activates at :data:`JUNCTION_COMMIT_ETA` and synchronises on until its front is
    :data:`SYNC_STOP_DISTANCE` from its junction entry (or the ego has passed the conflict
    point), then holds the speed it has through the junction.
    """

    in_lane: int
    connector: int
    d_conflict: float  # from the in-lane's start to the conflict point along its path [m]
    k_conflict: int
    preferred: float
    fired_at: float
    slot: int = -1
    uid: int = -1
    syncing: bool = True  # still synchronising its arrival on the ego's (SyncArrival running)

    def keys(self, runner: ScenarioRunner) -> frozenset[ActorKey]:
        return frozenset({(int(CollisionClass.VEHICLE), self.uid)})

    def _eta(self, runner: ScenarioRunner) -> float:
        if not runner.ego_moving():
            return math.inf
        d = runner.ego_centre_distance(self.k_conflict)
        return d / runner.ego_speed() if d > 0 else -1.0

    def _remaining(self, runner: ScenarioRunner) -> float:
        """The actor's path distance to the conflict point [m]."""
        veh = runner.world.traffic.vehicles
        L = runner.world.town.lanes
        lane, s = int(veh.lane[self.slot]), float(veh.s[self.slot])
        if lane == self.in_lane:
            return self.d_conflict - s
        if lane == self.connector:
            return self.d_conflict - float(L.length[self.in_lane]) - s
        return -math.inf  # beyond the connector

    def _to_entry(self, runner: ScenarioRunner) -> float:
        """The distance from the actor's front bumper to its junction entry (the end of its
        in-lane) [m]; 0 once it is on its connector or beyond."""
        veh = runner.world.traffic.vehicles
        if int(veh.lane[self.slot]) != self.in_lane:
            return 0.0
        L = runner.world.town.lanes
        return max(float(L.length[self.in_lane]) - float(veh.s[self.slot]) - 0.5 * float(veh.length[self.slot]), 0.0)

    def run(self, runner: ScenarioRunner, time: float) -> bool:
        veh = runner.world.traffic.vehicles
        L = runner.world.town.lanes
        if self.slot < 0:
            eta = self._eta(runner)
            if eta < 0 or time - self.fired_at > GIVE_UP:
                return False
            if eta > JUNCTION_SPAWN_ETA:
                return True
            d = float(np.clip(self.preferred * eta, 0.0, self.d_conflict - 1.0))
            s = self.d_conflict - d
            speed = float(np.clip(d / eta, JUNCTION_MIN_SPEED, JUNCTION_MAX_SPEED))
            runner._clear_lane(self.in_lane, s - 8.0, float(L.length[self.in_lane]) + 1.0)
            self.slot = veh.spawn(self.in_lane, s, Kind.CAR, speed=speed)
            self.uid = int(veh.uid[self.slot])
            nxt = L.successors[self.connector]
            veh.set_path(self.slot, [self.connector] + ([nxt[0]] if nxt else []))
            veh.ignore_rules[self.slot] = True  # it neither yields nor stops for its light
            veh.hold_lane[self.slot] = True
            veh.scripted_speed[self.slot] = speed
            return True
        if not veh.alive[self.slot] or veh.uid[self.slot] != self.uid:
            return False
        rem = self._remaining(runner)
        eta = self._eta(runner)
        if not self.activated:
            if 0.0 < eta <= JUNCTION_COMMIT_ETA and rem > 0:
                self.activated = True
            elif time - self.fired_at > GIVE_UP:
                veh.scripted_speed[self.slot] = np.nan
                veh.ignore_rules[self.slot] = False
                return False
        if self.syncing and (eta < 0.0 or self._to_entry(runner) <= SYNC_STOP_DISTANCE):
            self.syncing = False  # from here it drives on at the speed it has
            veh.scripted_speed[self.slot] = float(veh.v[self.slot])
        if self.syncing and rem > 0:
            # an ego standing still (eta inf) gets the slowest approach, as SyncArrival brakes for it
            veh.scripted_speed[self.slot] = float(np.clip(rem / eta, JUNCTION_MIN_SPEED, JUNCTION_MAX_SPEED))
        if rem < -JUNCTION_RELEASE or time - self.fired_at > GIVE_UP + JUNCTION_TIMEOUT:
            veh.scripted_speed[self.slot] = np.nan  # ordinary traffic from here on
            veh.ignore_rules[self.slot] = False
            veh.hold_lane[self.slot] = False
            return False
        return True


def _junction_context(runner: ScenarioRunner, trigger: int) -> tuple[int, int, int] | None:
    """(junction id, ego approach index, route index of the connector's first point) of the next
    signalised junction."""
    j_k = runner.next_junction(trigger)
    if j_k is None or j_k == 0:
        return None
    w = runner.world
    jid = int(runner.route.junction[j_k])
    if w.town.graph.junctions[jid].kind != SIGNAL:
        return None
    in_lane = int(runner.route.lanes[j_k - 1])
    ego_app = next((a for a, lanes in enumerate(w.traffic.lights.approaches_of(jid)) if in_lane in lanes), None)
    if ego_app is None:
        return None
    return jid, ego_app, j_k


def _lane_heading(runner: ScenarioRunner, lane: int) -> np.ndarray:
    poly = runner.world.town.lanes.polyline(lane)
    d = poly[-1] - poly[max(len(poly) - 3, 0)]
    return d / max(float(np.linalg.norm(d)), 1e-9)


def _movements(runner: ScenarioRunner, jid: int, ego_app: int, ego_connector: int) -> list[tuple[int, int, int, str]]:
    """(approach, in-lane, connector, relation) of the connectors crossing or merging with the ego's;
    relation is 'oncoming', 'crossing' (perpendicular approach) or 'same'."""
    w = runner.world
    L = w.town.lanes
    approaches = w.traffic.lights.approaches_of(jid)
    ego_in = L.predecessors[ego_connector][0]
    h_ego = _lane_heading(runner, ego_in)
    out = []
    for c in sorted(w.town.graph.junctions[jid].conflicts.get(ego_connector, ())):
        in_lane = L.predecessors[c][0]
        app = next((a for a, lanes in enumerate(approaches) if in_lane in lanes), None)
        if app is None or app == ego_app:
            continue
        dot = float(h_ego @ _lane_heading(runner, in_lane))
        out.append((app, in_lane, c, "oncoming" if dot < -0.7 else "crossing" if abs(dot) < 0.5 else "same"))
    return out


def _conflict_point(runner: ScenarioRunner, j_k: int, in_lane: int, connector: int) -> tuple[int, float, float]:
    """(ego route index, actor path distance from its in-lane's start [m], the paths' distance
    there [m]) where the two paths come closest."""
    r = runner.route
    L = runner.world.town.lanes
    end = j_k
    while end < len(r) - 1 and r.junction[end] >= 0:
        end += 1
    ks = np.arange(max(j_k - 2, 0), min(end + 4, len(r)))
    poly = L.polyline(connector)
    d = np.linalg.norm(r.points[ks][:, None, :] - poly[None, :, :], axis=2)
    a, b = np.unravel_index(int(np.argmin(d)), d.shape)
    arc = float(np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(poly, axis=0), axis=1))])[b])
    return int(ks[a]), float(L.length[in_lane]) + arc, float(d[a, b])


def _fire_junction(runner: ScenarioRunner, ev: ScenarioEvent, time: float, prefer: tuple[str, ...],
                   turn_filter: Callable[[int], bool], speed: float, red_runner: bool) -> _Script | None:
    ctx = _junction_context(runner, ev.trigger)
    if ctx is None:
        return None
    jid, ego_app, j_k = ctx
    w = runner.world
    conn = int(runner.route.lanes[j_k])
    listed = _movements(runner, jid, ego_app, conn)
    points = {m[2]: _conflict_point(runner, j_k, m[1], m[2]) for m in listed}
    moves = [m for m in listed if points[m[2]][2] <= PATH_CROSSING_GAP]  # paths that really meet the ego's
    if not moves:
        return None
    for rel in prefer:  # the most fitting movement available, else any conflicting one
        fit = [m for m in moves if m[3] == rel and turn_filter(m[2])]
        if fit:
            moves = fit
            break
    app, in_lane, c, _rel = moves[int(runner.rng.integers(len(moves)))]
    lights = w.traffic.lights
    if red_runner:  # the ego's approach green, the runner's left to its own phase
        n = len(lights.approaches_of(jid))
        others = [a for a in range(n) if a not in (ego_app, app)]
        if others:
            lights.double_green(jid, ego_app, others[int(runner.rng.integers(len(others)))], time, JUNCTION_GREEN)
    else:
        lights.double_green(jid, ego_app, app, time, JUNCTION_GREEN)
    k_conflict, d_conflict, _gap = points[c]
    return _JunctionActor(in_lane, c, d_conflict, k_conflict, speed, time)


def _fire_s7(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    L = runner.world.town.lanes
    return _fire_junction(runner, ev, time, ("crossing",), lambda c: L.movement[c] == "straight", S7_SPEED, True)


def _fire_s8(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    L = runner.world.town.lanes
    return _fire_junction(runner, ev, time, ("oncoming", "crossing"), lambda c: L.movement[c] == "straight",
                          TURN_TRAFFIC_SPEED, False)


def _fire_s9(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    L = runner.world.town.lanes
    return _fire_junction(runner, ev, time, ("crossing", "oncoming"), lambda c: L.movement[c] == "straight",
                          TURN_TRAFFIC_SPEED, False)


def _fire_doublegreen(runner: ScenarioRunner, ev: ScenarioEvent, time: float) -> _Script | None:
    return _fire_junction(runner, ev, time, ("crossing", "oncoming"), lambda c: True, TURN_TRAFFIC_SPEED, False)


#: event type → the function that fires it (places its actors; returns its running script or None)
EVENT_HANDLERS: dict[str, Callable[[ScenarioRunner, ScenarioEvent, float], _Script | None]] = {
    "S2": _fire_s2,
    "S3": _fire_s3,
    "S4": _fire_s4,
    "S5": _fire_s5,
    "S6": _fire_s6,
    "S7": _fire_s7,
    "S8": _fire_s8,
    "S9": _fire_s9,
    "DoubleGreen": _fire_doublegreen,
    "Jaywalker": _fire_jaywalker,
}
if set(EVENT_HANDLERS) != set(EVENT_TYPES):  # checked at import: a type without a handler fails loudly
    raise ImportError(f"1WA event handlers {sorted(EVENT_HANDLERS)} do not match the event types "
                      f"{sorted(EVENT_TYPES)} of letfuser_bench.envs.scenarios.base")


def random_events(town: Town, route: DenseRoute, rng: np.random.Generator,
                  per_100m: float = 0.6) -> list[ScenarioEvent]:
    """A seeded mix of 1WA events along a route (for routes without scenario triggers)."""
    events: list[ScenarioEvent] = []
    n = max(1, int(route.length / 100.0 * per_100m))
    junction_starts = [k for k in range(1, len(route)) if route.junction[k] >= 0 > route.junction[k - 1]]
    for _ in range(n):
        if junction_starts and rng.random() < 0.5:
            k = junction_starts[int(rng.integers(len(junction_starts)))]
            events.append(ScenarioEvent(str(rng.choice(JUNCTION_EVENTS)), max(k - 25, 0)))
        else:
            k = int(rng.integers(10, max(len(route) - 60, 11)))
            events.append(ScenarioEvent(str(rng.choice(MID_BLOCK_EVENTS)), k))
    return sorted(events, key=lambda e: e.trigger)
