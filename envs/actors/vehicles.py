"""NPC vehicles and cyclists as one struct-of-arrays fleet.

Each vehicle lives on a lane at arc length ``s`` [m] with a lateral offset
[m] (non-zero while it changes lane, and for cyclists who keep to the right
edge). One :meth:`VehicleFleet.step` advances every vehicle at once:

* leaders are found by sorting all vehicles (and the ego, and stopped
  obstacles) by (lane, s): the vehicle ahead in the same lane, else the first one
  on the next lane of the vehicle's route, so cost grows linearly with the
  number of vehicles;
* IDM gives the acceleration towards the leader, the stop line of a red or
  yellow light, a stop sign, a pedestrian on a crosswalk, and a junction whose
  conflicting connector lanes are occupied;
* MOBIL lane changes are evaluated for a few vehicles per tick (each vehicle
  about once a second); a vehicle that changes lane follows a smooth path from
  the old lane's centre to the new one's (:func:`lane_change_profile`, over
  :data:`LANE_CHANGE_DURATION` at the speed it starts with), heading along the
  path's tangent;
* vehicles pick a random successor lane when they enter a lane (routes through
  junctions), seeded from the world's generator.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.actors.collision import CollisionClass, Footprints
from letfuser_bench.envs.actors.kinds import KIND_SPECS, VEHICLE_COLORS, Kind
from letfuser_bench.envs.world.geometry import SHAPE_CYCLIST, SHAPE_FLAT_ONLY, SHAPE_VEHICLE, BoxSet
from letfuser_bench.envs.world.network import MERGE, SIGNAL, STOP, RoadGraph
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.signals import LightState, TrafficLights

PEDAL_CYCLE_LENGTH = 2.1  #: [m] a cyclist travels per crank turn (drawn pedalling, detailed look)

__all__ = ["VehicleFleet", "ObstacleEntry", "IDM_DELTA", "LANE_CHANGE_DURATION", "LANE_CHANGE_MAX_HEADING",
           "PULL_IN_MAX_HEADING", "lane_change_profile", "manoeuvre_length"]

IDM_DELTA = 4.0  #: IDM acceleration exponent [-]
MAX_BRAKE = 9.0  #: emergency deceleration limit of NPCs [m/s²]
YELLOW_DECEL = 3.5  #: a vehicle stops at yellow if it can with this deceleration [m/s²]
#: nominal duration of a lane change [s], at the speed it starts with: lane changes observed in
#: traffic take several seconds (Toledo & Zohar, "Modeling duration of lane changes", TRR 1999,
#: 2007, from NGSIM trajectories); 3 s is the brisk end, which keeps a change within the
#: free length of a town's street lane
LANE_CHANGE_DURATION = 3.0
#: steepest heading to the lane [rad] of a lane change's path: a slow vehicle's change gets
#: longer rather than steeper (a 3.5 m change then needs 37 m), so the yaw stays within a
#: few degrees of the lane at any speed, as in a change on a public road
LANE_CHANGE_MAX_HEADING = math.radians(10.0)
#: steepest heading [rad] when an offset set from outside relaxes to the lane's centre (a van
#: pulling off the kerb into its lane, 1WA S6): a low-speed manoeuvre, steered more sharply
PULL_IN_MAX_HEADING = math.radians(25.0)
#: a lane change is begun only if it is complete this far before its lane ends [m]
LANE_CHANGE_END_MARGIN = 5.0
#: the largest slope d/dτ of :func:`lane_change_profile`'s easing (at τ = ½) [-]
PROFILE_PEAK_SLOPE = 1.875
LOOKAHEAD = 60.0  #: distance inspected for stop lines and crosswalks [m]
CYCLIST_EDGE_GAP = 0.6  #: a cyclist's centre rides this far inside its lane's right edge [m]
SCRIPTED_ACCEL = 4.0  #: acceleration limit of a vehicle following a scripted speed (1WA actors) [m/s²]
#: arc length given to a free-pose vehicle that is off every lane: it sorts after the end of
#: its lane (lanes are shorter, keys are :data:`_KEY_SCALE` apart), where it leads no one [m]
OFF_LANES_S = 5.0e4
_KEY_SCALE = 1.0e5  #: lane id → sort-key offset (longer than any lane) [m]


def lane_change_profile(progress: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Quintic easing of a lateral manoeuvre: ``(e, de/dτ)`` at ``progress`` τ ∈ [0, 1] [-].

    ``e(τ) = 10τ³ − 15τ⁴ + 6τ⁵`` goes from 0 to 1 with zero slope and zero curvature at both
    ends (the minimum-jerk path), so the lateral offset ``lat0 · (1 − e)`` leaves the old lane
    and joins the new one tangentially; its slope peaks at :data:`PROFILE_PEAK_SLOPE` at τ = ½.
    """
    t = np.clip(np.asarray(progress, np.float64), 0.0, 1.0)
    t2 = t * t
    e = t2 * t * (10.0 + t * (-15.0 + 6.0 * t))
    de = 30.0 * t2 * (1.0 - t) ** 2
    return e, de


def manoeuvre_length(offset: np.ndarray, speed: np.ndarray, max_heading: float = LANE_CHANGE_MAX_HEADING) -> np.ndarray:
    """Path length [m] of a lateral manoeuvre over ``offset`` [m] begun at ``speed`` [m/s]:
    :data:`LANE_CHANGE_DURATION` of travel, and at least what keeps the path's heading to the
    lane within ``max_heading`` [rad]."""
    steep = PROFILE_PEAK_SLOPE * np.abs(np.asarray(offset, np.float64)) / math.tan(max_heading)
    return np.maximum(np.asarray(speed, np.float64) * LANE_CHANGE_DURATION, steep)


@dataclass
class ObstacleEntry:
    """Something NPCs must not drive into, placed on a lane: the ego, a parked or
    scripted obstacle, a jaywalking pedestrian.

    Attributes:
        lane, s: lane id and arc length of its centre [m].
        half_length: half its extent along the lane [m].
        speed: its speed along the lane [m/s].
    """

    lane: int
    s: float
    half_length: float
    speed: float


class VehicleFleet:
    """All NPC vehicles and cyclists of one world.

    Args:
        graph: the town's roads.
        lights: the town's traffic lights.
        rng: the world's generator (all random choices come from it).
        capacity: maximum number of vehicles alive at once.
    """

    def __init__(self, graph: RoadGraph, lights: TrafficLights, rng: np.random.Generator, capacity: int = 512) -> None:
        self.graph = graph
        self.lanes = graph.lanes
        self.lights = lights
        self.rng = rng
        self.capacity = capacity
        n = capacity
        self.alive = np.zeros(n, bool)
        self.uid = np.zeros(n, np.int64)  # unique per spawned actor
        self.kind = np.zeros(n, np.int8)
        self.lane = np.zeros(n, np.int64)
        self.s = np.zeros(n)
        # transient lateral offset [m] (a lane change, or an offset set from outside, relaxing to 0):
        # lat = lc_lat0 · (1 − e(lc_done / lc_length)) along lane_change_profile's easing
        self.lat = np.zeros(n)
        self.lc_lat0 = np.zeros(n)  # offset where the manoeuvre began [m]
        self.lc_length = np.zeros(n)  # path length of the manoeuvre [m]; 0: none in progress
        self.lc_done = np.zeros(n)  # distance travelled since it began [m]
        self.lat_slope = np.zeros(n)  # d lat / d s of the path now [-]
        self._lat_set = np.zeros(n)  # lat as the fleet last wrote it (any other value was set from outside)
        self.lat_bias = np.zeros(n)  # permanent offset (cyclists) [m]
        self.v = np.zeros(n)
        self.a = np.zeros(n)
        self.next_lane = np.zeros(n, np.int64)
        self.next_lane2 = np.zeros(n, np.int64)
        self.prev_lane = np.full(n, -1, np.int64)  # lane left by the last lane change (ghost)
        self.length = np.zeros(n)
        self.width = np.zeros(n)
        self.height = np.zeros(n)
        self.v0_factor = np.ones(n)
        self.v_max = np.ones(n)
        self.a_max = np.ones(n)
        self.b_comf = np.ones(n)
        self.headway = np.ones(n)
        self.min_gap = np.ones(n)
        self.politeness = np.zeros(n)
        self.color = np.zeros((n, 3), np.uint8)
        self.stopped_at_sign = np.zeros(n, bool)  # came to a stop at the current stop line
        self.stop_time = np.full(n, np.inf)  # when it stopped there [s]
        self.released = np.zeros(n, bool)  # may enter the stop-sign junction
        self.x = np.zeros(n)
        self.y = np.zeros(n)
        self.yaw = np.zeros(n)
        # scripted behaviour (1WA): rules ignored, forced braking, frozen in place, fixed paths
        self.ignore_rules = np.zeros(n, bool)
        self.forced_decel = np.zeros(n)  # [m/s²] applied while time < forced_until
        self.forced_until = np.full(n, -np.inf)
        self.frozen_until = np.full(n, -np.inf)  # stands still (hazard lights) until [s]
        self.paths: dict[int, list[int]] = {}  # slot → lanes to take next, in order
        # scripted actors (1WA): a speed to hold (NaN: off; it caps IDM, or replaces it for a
        # vehicle that ignores rules), no lane changes, or a pose set from outside every tick
        # (a cyclist crossing the road off the lanes)
        self.scripted_speed = np.full(n, np.nan)  # [m/s]
        self.hold_lane = np.zeros(n, bool)
        self.free_pose = np.zeros(n, bool)
        self.frame = 0
        self.time = 0.0
        self._next_uid = 1
        #: every stop line crossed: (time [s], uid, lane, light state then, had stopped at a stop sign)
        self.line_crossings: list[tuple[float, int, int, int, bool]] = []
        self._build_static_tables()

    # ------------------------------------------------------------------ tables
    def _build_static_tables(self) -> None:
        L = self.lanes
        g = self.graph
        n = L.n
        # connectors that leave the same lane overlap near their start: map vehicles there
        # onto the predecessor lane so followers see them
        self.pred_single = np.full(n, -1, np.int64)
        self.start_overlap = np.zeros(n)
        self.end_overlap = np.zeros(n)
        for lane in range(n):
            if L.junction[lane] < 0:
                continue
            preds = L.predecessors[lane]
            if len(preds) == 1:
                self.pred_single[lane] = preds[0]
            sibs = [c for c in L.successors[preds[0]] if c != lane] if preds else []
            self.start_overlap[lane] = _overlap_length(L.polyline(lane), [L.polyline(c) for c in sibs], 2.2)
            succ = L.successors[lane]
            if succ:
                merging = [c for c in L.predecessors[succ[0]] if c != lane]
                self.end_overlap[lane] = _overlap_length(L.polyline(lane)[::-1],
                                                         [L.polyline(c)[::-1] for c in merging], 2.2)
        self.is_connector = L.junction >= 0
        # lanes whose heading turns anywhere along them (an offset line there is not parallel)
        turn = np.abs(np.diff(np.unwrap(L.heading_samples)))
        last = L.offset + L.count - 1
        same_lane = np.ones(turn.size, bool)
        same_lane[last[:-1]] = False  # the step from one lane's last sample to the next lane's first
        self.curved = np.zeros(n, bool)
        np.logical_or.at(self.curved, L.lane_of_sample[:-1][same_lane & (turn > 1e-6)], True)
        self.stop_junction = g.stop_line_junction
        kinds = np.array([j.kind for j in g.junctions] + ["none"])
        self.stop_kind = kinds[self.stop_junction]  # 'signal' / 'stop' / 'none'
        self.turn_connector = np.array([m in ("left", "right") for m in L.movement])
        # conflicting connector pairs for the junction-occupancy rule
        pa, pb = [], []
        for j in g.junctions:
            for c, others in j.conflicts.items():
                for o in others:
                    pa.append(c)
                    pb.append(o)
        self.conflict_a = np.array(pa, np.int64)
        self.conflict_b = np.array(pb, np.int64)
        # merge yield: ramp lanes ending at a MERGE node yield to the conflicting connector
        self.yield_lane = np.zeros(n, bool)
        for j in g.junctions:
            if j.kind != MERGE:
                continue
            for arm in j.arms:
                if g.streets[g.street_index[arm.street]].plan.kind == "ramp":
                    for lane in arm.in_lanes:
                        self.yield_lane[lane] = True
        self.spawnable = np.array([L.junction[i] < 0 and L.length[i] > 25.0 for i in range(n)])
        self.cyclable = np.array([
            L.junction[i] < 0 and L.length[i] > 25.0 and g.streets[L.street[i]].plan.kind in ("minor", "arterial")
            and L.right[i] < 0 for i in range(n)
        ])
        self.crosswalk_lanes: dict[int, list[tuple[int, float, float, float]]] = {}

    # ------------------------------------------------------------------ spawning
    def spawn(self, lane: int, s: float, kind: Kind, speed: float | None = None) -> int:
        """Add a vehicle on ``lane`` at arc length ``s`` [m]; returns its slot index."""
        free = np.flatnonzero(~self.alive)
        if free.size == 0:
            raise RuntimeError("vehicle capacity exhausted")
        i = int(free[0])
        spec = KIND_SPECS[Kind(kind)]
        r = self.rng
        self.alive[i] = True
        self.uid[i] = self._next_uid
        self._next_uid += 1
        self.kind[i] = int(kind)
        self.lane[i] = lane
        self.s[i] = s
        self.lat[i] = 0.0
        self.lc_lat0[i] = self.lc_length[i] = self.lc_done[i] = self.lat_slope[i] = self._lat_set[i] = 0.0
        self.lat_bias[i] = self.lane_offset(kind, lane)
        self.length[i], self.width[i], self.height[i] = spec.length, spec.width, spec.height
        self.v0_factor[i] = r.uniform(*spec.speed_factor)
        self.v_max[i] = spec.max_speed if kind != Kind.CYCLIST else r.uniform(4.0, spec.max_speed)
        self.a_max[i] = r.uniform(*spec.accel)
        self.b_comf[i] = r.uniform(*spec.decel)
        self.headway[i] = r.uniform(*spec.headway)
        self.min_gap[i] = spec.min_gap
        self.politeness[i] = spec.politeness
        if kind == Kind.CYCLIST:
            self.color[i] = VEHICLE_COLORS[int(r.integers(len(VEHICLE_COLORS)))]
        else:
            self.color[i] = VEHICLE_COLORS[int(r.integers(len(VEHICLE_COLORS)))]
        self.next_lane[i] = self._pick_successor(lane)
        self.next_lane2[i] = self._pick_successor(self.next_lane[i])
        self.prev_lane[i] = -1
        self.stopped_at_sign[i] = False
        self.released[i] = False
        self.stop_time[i] = np.inf
        self.v[i] = self.desired_speed(i) if speed is None else speed
        self.a[i] = 0.0
        self.ignore_rules[i] = False
        self.forced_decel[i] = 0.0
        self.forced_until[i] = -np.inf
        self.frozen_until[i] = -np.inf
        self.scripted_speed[i] = np.nan
        self.hold_lane[i] = False
        self.free_pose[i] = False
        self.paths.pop(i, None)
        self._update_pose(np.array([i]))
        return i

    def lane_offset(self, kind: Kind | int, lane: int) -> float:
        """Where a vehicle of ``kind`` keeps on ``lane`` [m right of its centre]: cyclists ride
        :data:`CYCLIST_EDGE_GAP` inside the right edge, motor vehicles on the centre."""
        return float(0.5 * self.lanes.width[lane] - CYCLIST_EDGE_GAP) if kind == Kind.CYCLIST else 0.0

    def set_path(self, slot: int, lanes: list[int]) -> None:
        """Make vehicle ``slot`` take ``lanes`` (successors of its current lane, in order) next."""
        lanes = [int(x) for x in lanes]
        self.paths[slot] = lanes[2:]
        self.next_lane[slot] = lanes[0] if lanes else self._pick_successor(int(self.lane[slot]))
        self.next_lane2[slot] = lanes[1] if len(lanes) > 1 else self._pick_successor(int(self.next_lane[slot]))

    def set_free_pose(self, slot: int, xy: np.ndarray, yaw: float, speed: float) -> None:
        """Place free-pose vehicle ``slot`` at ``xy`` [m] heading ``yaw`` [rad] moving at ``speed`` [m/s].

        While it is on a lane (within half the lane's width plus 0.5 m of its centre) its lane
        and arc length are that lane's, so NPCs on it see it as a leader; off the lanes it
        keeps its lane and gets the arc length :data:`OFF_LANES_S`, where it leads no one."""
        if not self.free_pose[slot]:
            raise ValueError(f"vehicle slot {slot} is not free-pose: set free_pose[{slot}] first")
        lane, s, _lat, dist = self.lanes.project(np.asarray(xy, np.float64))
        if lane >= 0 and dist < 0.5 * float(self.lanes.width[lane]) + 0.5:
            self.lane[slot] = lane
            self.s[slot] = min(max(float(s), 0.0), float(self.lanes.length[lane]))
        else:
            self.s[slot] = OFF_LANES_S
        self.x[slot], self.y[slot] = float(xy[0]), float(xy[1])
        self.yaw[slot] = yaw
        self.v[slot] = speed

    def retire(self, idx: np.ndarray) -> None:
        """Remove vehicles (slot indices)."""
        self.alive[np.asarray(idx, np.int64)] = False

    def desired_speed(self, i: int) -> float:
        return float(min(self.v_max[i], self.v0_factor[i] * self.lanes.speed_limit[self.lane[i]]))

    def _pick_successor(self, lane: int) -> int:
        succ = self.lanes.successors[lane]
        if not succ:
            return -1
        if len(succ) == 1:
            return succ[0]
        return succ[int(self.rng.integers(len(succ)))]

    # ------------------------------------------------------------------ queries
    @property
    def active(self) -> np.ndarray:
        """Slot indices of the vehicles alive, in slot order."""
        return np.flatnonzero(self.alive)

    def footprints(self) -> Footprints:
        """Collision footprints of all alive vehicles (class VEHICLE, ids = uids)."""
        idx = self.active
        return Footprints(np.column_stack([self.x[idx], self.y[idx]]), self.length[idx], self.width[idx],
                          self.yaw[idx], np.full(idx.size, CollisionClass.VEHICLE, np.int8), self.uid[idx].copy())

    def boxes(self) -> BoxSet:
        """Render boxes of all alive vehicles: body + cabin for motor vehicles, bike + rider for cyclists."""
        idx = self.active
        if idx.size == 0:
            return BoxSet.empty()
        c = np.column_stack([self.x[idx], self.y[idx]])
        yaw = self.yaw[idx]
        L, W, H = self.length[idx], self.width[idx], self.height[idx]
        cyc = self.kind[idx] == Kind.CYCLIST
        body_h = np.where(cyc, 1.0, H * 0.55)
        sem = np.full(idx.size, Tag.VEHICLE, np.uint8)
        # appearance (detailed look): the body box is the actor's envelope, drawn shaped; the cabin is flat-only
        shape = np.where(cyc, SHAPE_CYCLIST, SHAPE_VEHICLE).astype(np.uint8)
        pedal = np.where(cyc, (self.time * self.v[idx] / PEDAL_CYCLE_LENGTH) * 2 * np.pi, 0.0)
        body = BoxSet(c, np.zeros(idx.size), L, np.where(cyc, 0.25, W), body_h, yaw, sem, self.color[idx],
                      shape=shape, variant=self.uid[idx].astype(np.uint32), phase=pedal,
                      full_height=np.where(cyc, 1.75, H))
        fwd = np.stack([np.cos(yaw), np.sin(yaw)], 1)
        cab_shift = np.where(cyc, -0.15, -0.08 * L)
        cab_color = np.where(cyc[:, None], np.array([[60, 60, 200]], np.uint8),
                             (self.color[idx] * 0.6).astype(np.uint8))
        cabin = BoxSet(c + fwd * cab_shift[:, None], body_h, np.where(cyc, 0.45, 0.55 * L),
                       np.where(cyc, 0.5, 0.92 * W), np.where(cyc, 0.75, H - body_h), yaw, sem, cab_color,
                       shape=np.full(idx.size, SHAPE_FLAT_ONLY, np.uint8))
        return BoxSet.concat([body, cabin])

    # ------------------------------------------------------------------ stepping
    def step(
        self,
        dt: float,
        time: float,
        obstacles: list[ObstacleEntry] | None = None,
        crosswalk_blocked: np.ndarray | None = None,
        crosswalk_people: list[np.ndarray] | None = None,
        occupied_extra: np.ndarray | None = None,
    ) -> None:
        """Advance every vehicle by ``dt`` [s].

        Args:
            time: simulated time at the end of the step [s].
            obstacles: the ego and other things on lanes that NPCs must not hit.
            crosswalk_blocked: (n_crosswalks,) bool, someone on or stepping onto it.
            crosswalk_people: per crosswalk, positions along it [m] of the people on it.
            occupied_extra: connector lane ids occupied by non-NPC vehicles (the ego).
        """
        self.frame += 1
        self.time = time
        idx = self.active
        if idx.size == 0:
            return
        L = self.lanes
        obstacles = obstacles or []
        moved = self.lat[idx] != self._lat_set[idx]
        if moved.any():  # an offset set from outside (a scripted actor) relaxes to the lane's centre
            self._begin_manoeuvre(idx[moved], self.lat[idx[moved]], PULL_IN_MAX_HEADING)
        lane = self.lane[idx]
        s = self.s[idx]
        v = self.v[idx]
        half = 0.5 * self.length[idx]

        # ---- sort keys (lane, s), with overlap regions mapped to the shared lane
        key_lane, key_s = self._key_positions(lane, s)
        ent_lane = [key_lane]
        ent_s = [key_s]
        ent_half = [half]
        ent_v = [v]
        ent_owner = [np.arange(idx.size)]
        ghost = self.prev_lane[idx] >= 0
        if ghost.any():
            gl = self.prev_lane[idx][ghost]
            ent_lane.append(gl)
            ent_s.append(np.clip(s[ghost] * L.length[gl] / np.maximum(L.length[lane[ghost]], 1e-6), 0, L.length[gl]))
            ent_half.append(half[ghost])
            ent_v.append(v[ghost])
            ent_owner.append(np.flatnonzero(ghost))
        for ob in obstacles:
            kl, ks = self._key_positions(np.array([ob.lane]), np.array([ob.s]))
            ent_lane.append(kl)
            ent_s.append(ks)
            ent_half.append(np.array([ob.half_length]))
            ent_v.append(np.array([ob.speed]))
            ent_owner.append(np.array([-1]))
        e_lane = np.concatenate(ent_lane)
        e_s = np.concatenate(ent_s)
        e_half = np.concatenate(ent_half)
        e_v = np.concatenate(ent_v)
        e_owner = np.concatenate(ent_owner)
        key = e_lane * _KEY_SCALE + e_s
        order = np.argsort(key, kind="stable")
        skey = key[order]
        s_lane = e_lane[order]

        # own entry position in sorted order: real vehicles are the first idx.size entries
        own_pos = np.empty(idx.size, np.int64)
        own_pos[order[order < idx.size]] = np.flatnonzero(order < idx.size)
        gap = np.full(idx.size, np.inf)
        v_lead = np.zeros(idx.size)
        nxt = own_pos + 1
        # skip entries that are this vehicle's own ghost
        ok = nxt < order.size
        for _ in range(2):
            same = ok & (s_lane[np.minimum(nxt, order.size - 1)] == key_lane)
            own_ghost = same & (e_owner[order[np.minimum(nxt, order.size - 1)]] == np.arange(idx.size))
            nxt = np.where(own_ghost, nxt + 1, nxt)
            ok = nxt < order.size
        same = ok & (s_lane[np.minimum(nxt, order.size - 1)] == key_lane)
        j = order[np.minimum(nxt, order.size - 1)]
        g_same = e_s[j] - key_s - e_half[j] - half
        gap = np.where(same, g_same, gap)
        v_lead = np.where(same, e_v[j], v_lead)
        # no leader on the key lane: first entry on the route's next lane
        path_next = np.where(key_lane != lane, lane, self.next_lane[idx])
        path_next2 = np.where(key_lane != lane, self.next_lane[idx], self.next_lane2[idx])
        remain = L.length[key_lane] - key_s
        for nl, extra in ((path_next, np.zeros(idx.size)), (path_next2, None)):
            need = ~same & (nl >= 0)
            if extra is None:
                extra = L.length[np.maximum(path_next, 0)]
            if not need.any():
                break
            first = np.searchsorted(skey, np.maximum(nl, 0) * _KEY_SCALE - 0.5 * _KEY_SCALE)
            firstc = np.minimum(first, order.size - 1)
            hit = need & (first < order.size) & (s_lane[firstc] == nl)
            j = order[firstc]
            g_next = remain + extra + e_s[j] - e_half[j] - half
            gap = np.where(hit, np.minimum(gap, g_next), gap)
            v_lead = np.where(hit & (g_next <= gap + 1e-9), e_v[j], v_lead)
            same = same | hit

        # ---- static constraints: distance to a point where the vehicle must stop
        stop_dist = self._stop_constraints(idx, lane, s, v, half, crosswalk_blocked, crosswalk_people, occupied_extra)
        stop_dist = np.where(self.ignore_rules[idx], np.inf, stop_dist)

        # ---- IDM
        v0 = np.minimum(self.v_max[idx], self.v0_factor[idx] * L.speed_limit[lane])
        # anticipate slower lanes ahead (turn connectors) within braking distance
        nl = self.next_lane[idx]
        has_nl = nl >= 0
        lim_next = np.where(has_nl, self.v0_factor[idx] * L.speed_limit[np.maximum(nl, 0)], v0)
        d_end = np.maximum(L.length[lane] - s, 0.0)
        v0 = np.minimum(v0, np.sqrt(lim_next**2 + 2.0 * self.b_comf[idx] * 0.6 * d_end))
        a_free = self.a_max[idx] * (1.0 - (v / np.maximum(v0, 0.1)) ** IDM_DELTA)
        a_lead = self._idm_interaction(idx, v, v_lead, gap)
        a_stop = self._idm_interaction(idx, v, np.zeros(idx.size), stop_dist)
        acc = np.minimum(a_free + 0.0, np.minimum(a_free + a_lead, a_free + a_stop))
        acc = np.clip(acc, -MAX_BRAKE, self.a_max[idx])
        target = self.scripted_speed[idx]
        scripted = np.isfinite(target)
        if scripted.any():
            # a scripted speed caps IDM; one that also ignores rules ignores its leaders too
            acc_s = np.clip((np.nan_to_num(target) - v) / dt, -MAX_BRAKE, SCRIPTED_ACCEL)
            acc = np.where(scripted, np.where(self.ignore_rules[idx], acc_s, np.minimum(acc_s, acc)), acc)
        forced = time < self.forced_until[idx]
        acc = np.where(forced, np.minimum(acc, -self.forced_decel[idx]), acc)
        frozen = time < self.frozen_until[idx]
        acc = np.where(frozen, -MAX_BRAKE, acc)
        free = self.free_pose[idx]
        acc = np.where(free, 0.0, acc)
        self.a[idx] = acc

        # ---- integrate
        v_new = np.maximum(v + acc * dt, 0.0)
        ds = np.where(free, 0.0, np.maximum(0.5 * (v + v_new) * dt, 0.0))
        ds = self._ground_step(idx, ds, free)
        self.v[idx] = v_new
        self.s[idx] = s + ds
        self._advance_manoeuvres(idx, ds)
        done_change = (np.abs(self.lat[idx]) < 0.8) & (self.prev_lane[idx] >= 0)
        self.prev_lane[idx[done_change]] = -1
        self._advance_lanes(idx[~free])
        if self.frame % 2 == 0:
            self._lane_changes(idx, order, skey, s_lane, e_s, e_half, e_v)
        self._update_pose(idx[~free])

    def _ground_step(self, idx: np.ndarray, ds: np.ndarray, free: np.ndarray) -> np.ndarray:
        """Arc lengths [m] to advance vehicles ``idx`` along their lanes so that none covers more
        ground than ``ds`` [m], its speed's distance: a vehicle off its lane's centre (changing
        lane, a cyclist at the right edge) runs on a longer line on the outside of a curve; one
        secant step of the pose rule. (Across a straight lane a lane change's path is at most
        1/cos(LANE_CHANGE_MAX_HEADING) − 1 = 1.5 % longer than the lane: left as it is.)"""
        man = self.lc_length[idx] > 0.0
        off = ~free & (ds > 0.0) & self.curved[self.lane[idx]] & (man | (self.lat_bias[idx] != 0.0))
        if not off.any():
            return ds
        j = idx[off]
        step = ds[off]
        lat = self.lat[j]
        man = man[off]
        if man.any():
            e, _ = lane_change_profile((self.lc_done[j] + step) / np.where(man, self.lc_length[j], 1.0))
            lat = np.where(man, self.lc_lat0[j] * (1.0 - e), lat)
        ahead = self.lanes.position(self.lane[j], self.s[j] + step, lat + self.lat_bias[j])
        ground = np.hypot(ahead[:, 0] - self.x[j], ahead[:, 1] - self.y[j])
        out = ds.copy()
        out[off] = np.where(ground > step, step * step / np.maximum(ground, 1e-12), step)
        return out

    def _begin_manoeuvre(self, slots: np.ndarray, lat0: np.ndarray, max_heading: float) -> None:
        """Start relaxing vehicles ``slots`` from lateral offset ``lat0`` [m] to the lane's centre
        along :func:`lane_change_profile` over :func:`manoeuvre_length` at their speed now."""
        lat0 = np.asarray(lat0, np.float64)
        self.lat[slots] = lat0
        self._lat_set[slots] = lat0
        self.lc_lat0[slots] = lat0
        self.lc_done[slots] = 0.0
        self.lc_length[slots] = np.where(lat0 != 0.0, manoeuvre_length(lat0, self.v[slots], max_heading), 0.0)
        self.lat_slope[slots] = 0.0

    def _advance_manoeuvres(self, idx: np.ndarray, ds: np.ndarray) -> None:
        """Move the lateral offsets of vehicles ``idx`` that travelled ``ds`` [m] along their
        manoeuvre's path: progress is distance, so a vehicle that stops stands still (it never
        slides sideways) and keeps the path's heading."""
        on = self.lc_length[idx] > 0.0
        if not on.any():
            return
        j = idx[on]
        self.lc_done[j] += ds[on]
        progress = self.lc_done[j] / self.lc_length[j]
        e, de = lane_change_profile(progress)
        lat0 = self.lc_lat0[j]
        done = progress >= 1.0
        self.lat[j] = np.where(done, 0.0, lat0 * (1.0 - e))
        self.lat_slope[j] = np.where(done, 0.0, -lat0 * de / self.lc_length[j])
        self.lc_length[j[done]] = 0.0
        self._lat_set[j] = self.lat[j]

    def _key_positions(self, lane: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        L = self.lanes
        key_lane = lane.copy()
        key_s = s.copy()
        conn = self.is_connector[lane]
        start = conn & (s < self.start_overlap[lane]) & (self.pred_single[lane] >= 0)
        p = self.pred_single[lane]
        key_lane = np.where(start, p, key_lane)
        key_s = np.where(start, L.length[np.maximum(p, 0)] + s, key_s)
        end = conn & ~start & (s > L.length[lane] - self.end_overlap[lane])
        if end.any():
            succ = L.succ_table[lane, 0]
            key_lane = np.where(end, succ, key_lane)
            key_s = np.where(end, s - L.length[lane], key_s)
        return key_lane, key_s

    def _idm_interaction(self, idx: np.ndarray, v: np.ndarray, v_lead: np.ndarray, gap: np.ndarray) -> np.ndarray:
        """The IDM interaction term −a·(s*/gap)² [m/s²] (0 for no leader)."""
        a, b = self.a_max[idx], self.b_comf[idx]
        s_star = self.min_gap[idx] + np.maximum(0.0, v * self.headway[idx] + v * (v - v_lead) / (2.0 * np.sqrt(a * b)))
        finite = np.isfinite(gap)
        g = np.maximum(gap, 0.1)
        term = -a * (s_star / g) ** 2
        return np.where(finite, term, 0.0)

    def _stop_constraints(
        self,
        idx: np.ndarray,
        lane: np.ndarray,
        s: np.ndarray,
        v: np.ndarray,
        half: np.ndarray,
        crosswalk_blocked: np.ndarray | None,
        crosswalk_people: list[np.ndarray] | None,
        occupied_extra: np.ndarray | None,
    ) -> np.ndarray:
        """Gap [m] from each vehicle's front to the nearest place it must stop at (inf if none)."""
        L = self.lanes
        stop = np.full(idx.size, np.inf)
        front = s + half
        d_end = L.length[lane] - front  # front to the lane end (stop line for approach lanes)
        kind = self.stop_kind[lane]
        near = d_end < LOOKAHEAD
        # --- occupancy of junction connectors (NPCs on connectors, committed ones, the ego)
        occ = np.zeros(L.n)
        on_conn = self.is_connector[lane]
        np.add.at(occ, lane[on_conn], 1.0)
        committed = self.released[idx] & ~on_conn & (self.next_lane[idx] >= 0)
        np.add.at(occ, self.next_lane[idx][committed], 1.0)
        if occupied_extra is not None and len(occupied_extra):
            np.add.at(occ, np.asarray(occupied_extra, np.int64), 1.0)
        blocked = np.bincount(self.conflict_a, weights=occ[self.conflict_b], minlength=L.n) > 0 \
            if self.conflict_a.size else np.zeros(L.n, bool)
        nl = self.next_lane[idx]
        nl_blocked = np.where(nl >= 0, blocked[np.maximum(nl, 0)], False)

        # --- traffic lights
        sig = near & (kind == SIGNAL)
        if sig.any():
            st = self.lights.lane_state[lane]
            red = sig & (st == LightState.RED)
            yellow = sig & (st == LightState.YELLOW)
            can_stop = v**2 <= 2.0 * YELLOW_DECEL * np.maximum(d_end, 0.01)
            must = red | (yellow & can_stop) | (sig & (st == LightState.GREEN) & nl_blocked & (d_end > 0.5))
            # a vehicle already over the line keeps going
            must &= d_end > -0.5
            stop = np.where(must, np.maximum(d_end - 0.3, 0.0), stop)
        # --- stop signs: stop, then go when released (first come, junction clear)
        sg = near & (kind == STOP)
        if sg.any():
            vi = idx[sg]
            at_line = (d_end[sg] < 4.0) & (v[sg] < 0.1)
            newly = at_line & ~self.stopped_at_sign[vi]
            self.stopped_at_sign[vi[newly]] = True
            self.stop_time[vi[newly]] = self.time
            waiting = self.stopped_at_sign[idx] & ~self.released[idx] & sg
            if waiting.any():
                self._release_stop_queue(idx, lane, waiting, blocked)
            hold = sg & ~self.released[idx]
            stop = np.where(hold, np.maximum(d_end - 0.3, 0.0), stop)
        # --- merge yield at on-ramps
        yl = near & self.yield_lane[lane] & (d_end < 30.0)
        if yl.any():
            hold = yl & nl_blocked
            stop = np.where(hold, np.maximum(d_end - 0.3, 0.0), stop)
        # --- pedestrians on crosswalks across this lane or the next one
        if crosswalk_blocked is not None and crosswalk_blocked.any():
            for k in np.flatnonzero(near | self.is_connector[lane]):
                g = self._crosswalk_gap(lane[k], s[k], half[k], self.next_lane[idx[k]], crosswalk_blocked,
                                        crosswalk_people)
                if g < stop[k]:
                    stop[k] = g
        return stop

    def _crosswalk_gap(self, lane: int, s: float, half: float, next_lane: int, blocked: np.ndarray,
                       people: list[np.ndarray] | None) -> float:
        L = self.lanes
        best = np.inf
        for ln, base in ((lane, 0.0), (next_lane, L.length[lane] - s)):
            if ln < 0:
                continue
            for cw, s_in, _s_out, q in self.crosswalk_lanes.get(int(ln), ()):
                if not blocked[cw]:
                    continue
                if people is not None and len(people[cw]):
                    if np.min(np.abs(people[cw] - q)) > 0.5 * L.width[ln] + 2.5:
                        continue
                if ln == lane:
                    if s + half > s_in + 0.5:  # already on it: clear it
                        continue
                    d = s_in - (s + half) - 1.0
                else:
                    d = base + s_in - half - 1.0
                best = min(best, max(d, 0.0))
        return best

    def _release_stop_queue(self, idx: np.ndarray, lane: np.ndarray, waiting: np.ndarray, blocked: np.ndarray) -> None:
        junction = self.stop_junction[lane]
        for jn in np.unique(junction[waiting]):
            cand = np.flatnonzero(waiting & (junction == jn))
            # a junction that has a released vehicle still before its line takes no one else
            committed = self.released[idx] & (self.stop_junction[lane] == jn) & ~self.is_connector[lane]
            if committed.any():
                continue
            first = cand[np.argmin(self.stop_time[idx[cand]])]
            nl = self.next_lane[idx[first]]
            if nl >= 0 and not blocked[nl] and self.time - self.stop_time[idx[first]] >= 1.0:
                self.released[idx[first]] = True

    def _advance_lanes(self, idx: np.ndarray) -> None:
        L = self.lanes
        for _ in range(3):
            over = self.s[idx] > L.length[self.lane[idx]]
            if not over.any():
                return
            vi = idx[over]
            for i in vi:
                nl = self.next_lane[i]
                if nl < 0:
                    self.s[i] = L.length[self.lane[i]]
                    self.v[i] = 0.0
                    continue
                self.s[i] -= L.length[self.lane[i]]
                if self.stop_kind[self.lane[i]] in (SIGNAL, STOP):
                    self.line_crossings.append((self.time, int(self.uid[i]), int(self.lane[i]),
                                                int(self.lights.lane_state[self.lane[i]]),
                                                bool(self.stopped_at_sign[i])))
                self.lane[i] = nl
                self.next_lane[i] = self.next_lane2[i]
                path = self.paths.get(int(i))
                if path:
                    self.next_lane2[i] = path.pop(0)
                else:
                    self.paths.pop(int(i), None)
                    self.next_lane2[i] = self._pick_successor(self.next_lane[i]) if self.next_lane[i] >= 0 else -1
                self.prev_lane[i] = -1
                self.stopped_at_sign[i] = False
                self.released[i] = False
                self.stop_time[i] = np.inf
                if self.kind[i] == Kind.CYCLIST:
                    bias = self.lane_offset(Kind.CYCLIST, nl)
                    if bias != self.lat_bias[i]:  # a lane of another width: ease over to the new edge
                        slot = np.array([i])
                        self._begin_manoeuvre(slot, self.lat[slot] + self.lat_bias[i] - bias, PULL_IN_MAX_HEADING)
                        self.lat_bias[i] = bias

    def _lane_changes(self, idx, order, skey, s_lane, e_s, e_half, e_v) -> None:
        L = self.lanes
        sel = ((self.uid[idx] + self.frame // 2) % 10 == 0) & ~self.ignore_rules[idx]
        sel &= ~self.hold_lane[idx] & ~self.free_pose[idx]
        sel &= np.array([int(i) not in self.paths for i in idx], bool) if self.paths else True
        sel &= (self.kind[idx] != Kind.CYCLIST) & (self.prev_lane[idx] < 0) & ~self.is_connector[self.lane[idx]]
        sel &= (self.lc_length[idx] == 0.0) & (self.lat[idx] == 0.0)
        sel &= (L.length[self.lane[idx]] - self.s[idx] > 35.0) & (self.s[idx] > 8.0)
        for k in np.flatnonzero(sel):
            i = idx[k]
            lane = self.lane[i]
            best, best_gain = -1, 0.2
            a_old = self.a[i]
            for target, bias in ((L.left[lane], 0.0), (L.right[lane], 0.05)):
                if target < 0:
                    continue
                s_t = self.s[i] * L.length[target] / L.length[lane]
                pos = int(np.searchsorted(skey, target * _KEY_SCALE + s_t))
                lead = fol = None
                if pos < skey.size and s_lane[pos] == target:
                    lead = order[pos]
                if pos - 1 >= 0 and s_lane[pos - 1] == target:
                    fol = order[pos - 1]
                h = 0.5 * self.length[i]
                v = self.v[i]
                gap_lead = (e_s[lead] - s_t - e_half[lead] - h) if lead is not None else np.inf
                gap_fol = (s_t - e_s[fol] - e_half[fol] - h) if fol is not None else np.inf
                if gap_lead < 3.0 or gap_fol < 3.0:
                    continue
                ii = np.array([i])
                v0 = min(self.v_max[i], self.v0_factor[i] * L.speed_limit[target])
                a_free = self.a_max[i] * (1 - (v / max(v0, 0.1)) ** IDM_DELTA)
                a_new = a_free + float(self._idm_interaction(ii, np.array([v]),
                                                             np.array([e_v[lead] if lead is not None else v]),
                                                             np.array([gap_lead]))[0])
                if fol is not None:
                    vf = e_v[fol]
                    # the follower as if it were this vehicle (parameters unknown for the ego): a_max 2, b 3
                    s_star = 2.0 + max(0.0, vf * 1.5 + vf * (vf - v) / (2 * math.sqrt(6.0)))
                    a_fol = -2.0 * (s_star / max(gap_fol, 0.1)) ** 2
                    if a_fol < -3.0:
                        continue
                else:
                    a_fol = 0.0
                gain = a_new - a_old + self.politeness[i] * min(a_fol, 0.0) + bias
                if gain > best_gain:
                    best, best_gain = target, gain
            if best >= 0:
                # the target lane's coordinates of where the vehicle is: it starts from there
                # (no jump where the lanes are not equally long, on a curve)
                here = L.position(np.array([lane]), np.array([self.s[i]]), self.lat[i] + self.lat_bias[i])[0]
                t_lane, s_new, lat0, _dist = L.project(here, lanes=np.array([best]))
                if t_lane != best:
                    side = -1.0 if best == L.left[lane] else 1.0
                    s_new = self.s[i] * L.length[best] / L.length[lane]
                    lat0 = -side * 0.5 * (L.width[lane] + L.width[best])
                length = float(manoeuvre_length(np.array([lat0]), np.array([self.v[i]]))[0])
                if L.length[best] - s_new < length + LANE_CHANGE_END_MARGIN:
                    continue  # it would not be complete before the lane ends
                self.prev_lane[i] = lane
                self.lane[i] = best
                self.s[i] = s_new
                self._begin_manoeuvre(np.array([i]), np.array([lat0]), LANE_CHANGE_MAX_HEADING)
                self.next_lane[i] = self._pick_successor(best)
                self.next_lane2[i] = self._pick_successor(self.next_lane[i]) if self.next_lane[i] >= 0 else -1

    def _update_pose(self, idx: np.ndarray) -> None:
        pos, h = self.lanes.pose(self.lane[idx], self.s[idx], self.lat[idx] + self.lat_bias[idx])
        self.x[idx] = pos[:, 0]
        self.y[idx] = pos[:, 1]
        # the path's tangent: lateral offsets grow to the right, as headings do (x east, y south)
        self.yaw[idx] = h + np.arctan(self.lat_slope[idx])


def _overlap_length(poly: np.ndarray, others: list[np.ndarray], tol: float) -> float:
    """Arc length from the start of ``poly`` over which it stays within ``tol`` [m] of another polyline."""
    if not others:
        return 0.0
    pts = poly[::2]
    d = np.full(len(pts), np.inf)
    for o in others:
        dd = np.linalg.norm(pts[:, None, :] - o[None, ::2, :], axis=2).min(axis=1)
        d = np.minimum(d, dd)
    far = np.flatnonzero(d > tol)
    k = far[0] if far.size else len(pts)
    return float(k * 2 * 0.5 + 1.0)
