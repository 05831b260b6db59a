"""1WA: scripted adversarial events placed on the route.

Every event is built from the route geometry at its trigger and the seeded
generator of the route, so it is reproducible, and is placed so that a
driver at the expert's speed (4 m/s) who pays attention can stop in time:
hazards appear at least 12 m ahead, moving ones at walking or cycling speed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.actors.collision import CollisionClass
from letfuser_bench.envs.actors.kinds import Kind
from letfuser_bench.envs.actors.pedestrians import PedState
from letfuser_bench.envs.scenarios.base import EVENT_TYPES, TRIGGER_DISTANCE, ScenarioEvent
from letfuser_bench.envs.simulation import Prop, World
from letfuser_bench.envs.world.network import SIGNAL
from letfuser_bench.envs.world.routing import DenseRoute
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.town import Town

__all__ = ["ScenarioRunner", "random_events", "JUNCTION_EVENTS"]

JUNCTION_EVENTS = ("S4", "S7", "S8", "S9", "DoubleGreen")
MID_BLOCK_EVENTS = ("S2", "S3", "S5", "S6", "Jaywalker")


@dataclass
class _Active:
    event: ScenarioEvent
    fired_at: float
    state: dict


class ScenarioRunner:
    """Fires a route's events as the ego reaches their triggers and runs their scripts.

    Args:
        world: the world (props, traffic, lights are modified).
        route: the dense route.
        events: events on it (empty for 1WN).
        rng: the route's generator for event details.
    """

    def __init__(self, world: World, route: DenseRoute, events: list[ScenarioEvent], rng: np.random.Generator) -> None:
        self.world = world
        self.route = route
        self.pending = sorted(events, key=lambda e: e.trigger)
        self.active: list[_Active] = []
        self.fired: list[tuple[float, str]] = []  # (time, type) for logs and tests
        self.rng = rng
        self._index = 0

    def tick(self, time: float) -> None:
        """Advance: fire events whose trigger the ego reached, then step running scripts."""
        w, r = self.world, self.route
        pos = w.ego.state.position
        hi = min(len(r), self._index + 20)
        self._index += int(np.argmin(np.linalg.norm(r.points[self._index:hi] - pos, axis=1)))
        while self.pending and self._index >= self.pending[0].trigger - int(TRIGGER_DISTANCE):
            ev = self.pending.pop(0)
            state = self._fire(ev, time)
            self.fired.append((time, ev.type))
            if state is not None:
                self.active.append(_Active(ev, time, state))
        for a in list(self.active):
            if not self._run(a, time):
                self.active.remove(a)

    # ------------------------------------------------------------------ geometry helpers
    def _ahead(self, k: int, metres: float) -> int:
        r = self.route
        target = r.cum[min(k, len(r) - 1)] + metres
        return int(min(np.searchsorted(r.cum, target), len(r) - 1))

    def _frame(self, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        r = self.route
        p = r.points[k]
        h = r.yaw[k]
        fwd = np.array([math.cos(h), math.sin(h)])
        right = np.array([-math.sin(h), math.cos(h)])
        return p, fwd, right

    def _next_junction(self, k: int) -> int | None:
        r = self.route
        ahead = np.flatnonzero(r.junction[k:] >= 0)
        return int(k + ahead[0]) if ahead.size else None

    def _road_half_width(self, k: int) -> float:
        """Distance from the route point to the right road edge [m]."""
        L = self.world.town.lanes
        lane = int(self.route.lanes[k])
        right = L.right[lane]
        extra = 0.0
        while right >= 0:
            extra += L.width[right]
            right = L.right[right]
        return 0.5 * L.width[lane] + extra

    # ------------------------------------------------------------------ events
    def _fire(self, ev: ScenarioEvent, time: float) -> dict | None:
        handler = getattr(self, "_fire_" + ev.type.lower(), None)
        if handler is None:
            return None
        return handler(ev, time)

    def _run(self, a: _Active, time: float) -> bool:
        handler = getattr(self, "_run_" + a.event.type.lower(), None)
        return bool(handler(a, time)) if handler is not None else False

    def _spawn_on_route(self, k: int, kind: Kind, speed: float) -> int | None:
        """An NPC on the route's lane at route index k, following the route's lanes."""
        r = self.route
        veh = self.world.traffic.vehicles
        lane, s = int(r.lanes[k]), float(r.s[k])
        slot = veh.spawn(lane, s, kind, speed=speed)
        later = [int(x) for x in r.lanes[k:]]
        path = []
        for x in later:
            if x != lane and (not path or path[-1] != x):
                path.append(x)
        # only a successor chain (lane changes in the route are skipped by the NPC)
        chain, cur = [], lane
        for x in path:
            if x in self.world.town.lanes.successors[cur]:
                chain.append(x)
                cur = x
        if chain:
            veh.set_path(slot, chain)
        return slot

    # S2: a leading vehicle brakes hard
    def _fire_s2(self, ev: ScenarioEvent, time: float) -> dict | None:
        k = self._ahead(ev.trigger, float(ev.params.get("distance", 25.0)))
        slot = self._spawn_on_route(k, Kind.CAR, 5.0)
        return {"slot": slot, "uid": int(self.world.traffic.vehicles.uid[slot]), "phase": 0}

    def _run_s2(self, a: _Active, time: float) -> bool:
        veh = self.world.traffic.vehicles
        slot, st = a.state["slot"], a.state
        if not veh.alive[slot] or veh.uid[slot] != st["uid"]:
            return False
        if st["phase"] == 0 and time - a.fired_at > 3.0:
            veh.forced_decel[slot] = 7.0
            veh.forced_until[slot] = time + 4.0
            st["phase"] = 1
        return time - a.fired_at < 20.0

    # S3: a pedestrian dashes out from behind a parked van
    def _fire_s3(self, ev: ScenarioEvent, time: float) -> dict | None:
        k = self._ahead(ev.trigger, 22.0)
        p, fwd, right = self._frame(k)
        edge = self._road_half_width(k)
        van_c = p + right * (edge + 0.9) - fwd * 2.0
        self.world.props.append(Prop(van_c, 5.2, 2.0, 2.3, math.atan2(fwd[1], fwd[0]), CollisionClass.VEHICLE,
                                     "van", Tag.VEHICLE, (200, 200, 205)))
        start = p + right * (edge + 1.4) + fwd * 1.5
        ped = self.world.traffic.pedestrians
        slot = ped.spawn(0, 0.0)
        ped.state[slot] = PedState.FREE
        ped.x[slot], ped.y[slot] = start
        ped.yaw[slot] = math.atan2(-right[1], -right[0])
        ped.vx[slot] = ped.vy[slot] = 0.0
        return {"slot": slot, "uid": int(ped.uid[slot]), "dir": -right, "go": False, "end": p - right * (edge + 1.5),
                "point": p}

    def _run_s3(self, a: _Active, time: float) -> bool:
        return self._run_walker(a, time, speed=2.5, start_distance=12.0)

    def _run_walker(self, a: _Active, time: float, speed: float, start_distance: float) -> bool:
        ped = self.world.traffic.pedestrians
        st = a.state
        slot = st["slot"]
        if not ped.alive[slot] or ped.uid[slot] != st["uid"]:
            return False
        if not st["go"]:
            if np.linalg.norm(self.world.ego.state.position - st["point"]) < start_distance or time - a.fired_at > 20.0:
                st["go"] = True
            return True
        d = st["dir"] * speed
        ped.vx[slot], ped.vy[slot] = d
        ped.x[slot] += d[0] * 0.05
        ped.y[slot] += d[1] * 0.05
        if float(np.dot(np.array([ped.x[slot], ped.y[slot]]) - st["end"], st["dir"])) > 0:
            ped.retire(np.array([slot]))
            return False
        return time - a.fired_at < 60.0

    # Jaywalker: crosses mid-block, away from crosswalks
    def _fire_jaywalker(self, ev: ScenarioEvent, time: float) -> dict | None:
        k = self._ahead(ev.trigger, 28.0)
        p, fwd, right = self._frame(k)
        edge = self._road_half_width(k)
        ped = self.world.traffic.pedestrians
        slot = ped.spawn(0, 0.0)
        ped.state[slot] = PedState.FREE
        start = p + right * (edge + 1.5)
        ped.x[slot], ped.y[slot] = start
        ped.yaw[slot] = math.atan2(-right[1], -right[0])
        far = self._road_half_width(k) + 2 * 3.5 + 1.5
        return {"slot": slot, "uid": int(ped.uid[slot]), "dir": -right, "go": False, "end": p - right * far, "point": p}

    def _run_jaywalker(self, a: _Active, time: float) -> bool:
        return self._run_walker(a, time, speed=1.3, start_distance=24.0)

    # S5: a broken-down vehicle stands in the lane, then drives off
    def _fire_s5(self, ev: ScenarioEvent, time: float) -> dict | None:
        k = self._ahead(ev.trigger, 35.0)
        slot = self._spawn_on_route(k, Kind.VAN, 0.0)
        veh = self.world.traffic.vehicles
        veh.frozen_until[slot] = time + float(ev.params.get("duration", 25.0))
        return None

    # S6: a barrier intrudes into the lane from the right edge
    def _fire_s6(self, ev: ScenarioEvent, time: float) -> dict | None:
        k = self._ahead(ev.trigger, 30.0)
        p, fwd, right = self._frame(k)
        lane = int(self.route.lanes[k])
        w_lane = self.world.town.lanes.width[lane]
        intrusion = 0.25
        width = 1.0
        c = p + right * (0.5 * w_lane - intrusion + 0.5 * width)
        self.world.props.append(Prop(c, 3.0, width, 1.0, math.atan2(fwd[1], fwd[0]), CollisionClass.LAYOUT,
                                     "barrier", Tag.STATIC, (230, 120, 20)))
        return None

    # S4: a cyclist crosses after the ego's turn
    def _fire_s4(self, ev: ScenarioEvent, time: float) -> dict | None:
        j = self._next_junction(ev.trigger)
        if j is None:
            return None
        exit_k = j
        while exit_k < len(self.route) - 1 and self.route.junction[exit_k] >= 0:
            exit_k += 1
        k = self._ahead(exit_k, 14.0)
        p, fwd, right = self._frame(k)
        edge = self._road_half_width(k)
        start = p + right * (edge + 1.0)
        prop = Prop(start, 1.8, 0.7, 1.75, math.atan2(-right[1], -right[0]), CollisionClass.VEHICLE, "cyclist",
                    Tag.VEHICLE, (30, 150, 230))
        self.world.props.append(prop)
        return {"prop": prop, "dir": -right, "point": p, "go": False, "end": p - right * (edge + 8.0)}

    def _run_s4(self, a: _Active, time: float) -> bool:
        st = a.state
        prop: Prop = st["prop"]
        if not st["go"]:
            if np.linalg.norm(self.world.ego.state.position - st["point"]) < 16.0 or time - a.fired_at > 40.0:
                st["go"] = True
                prop.velocity = st["dir"] * 3.5
                prop.moving = True
            return True
        if float(np.dot(prop.center - st["end"], st["dir"])) > 0:
            prop.moving = False
            if prop in self.world.props:
                self.world.props.remove(prop)
            return False
        return True

    # junction helpers for S7, S8, S9 and DoubleGreen
    def _junction_context(self, trigger: int) -> tuple[int, int, int] | None:
        """(junction id, ego approach index, route index of the connector) of the next signalised junction."""
        j_k = self._next_junction(trigger)
        if j_k is None or j_k == 0:
            return None
        w = self.world
        jid = int(self.route.junction[j_k])
        junction = w.town.graph.junctions[jid]
        if junction.kind != SIGNAL:
            return None
        in_lane = int(self.route.lanes[j_k - 1])
        approaches = w.traffic.lights.approaches_of(jid)
        ego_app = next((a for a, lanes in enumerate(approaches) if in_lane in lanes), None)
        if ego_app is None:
            return None
        return jid, ego_app, j_k

    def _conflicting(self, jid: int, ego_connector: int, approach_filter) -> tuple[int, int, int] | None:
        """(approach index, in-lane, connector) of a movement that crosses the ego's connector."""
        w = self.world
        junction = w.town.graph.junctions[jid]
        approaches = w.traffic.lights.approaches_of(jid)
        options = []
        for c in sorted(junction.conflicts.get(ego_connector, ())):
            in_lane = w.town.lanes.predecessors[c][0]
            app = next((a for a, lanes in enumerate(approaches) if in_lane in lanes), None)
            if app is not None and approach_filter(c, app):
                options.append((app, in_lane, c))
        if not options:
            return None
        return options[int(self.rng.integers(len(options)))]

    def _spawn_before_line(self, in_lane: int, connector: int, distance: float, speed: float) -> int:
        veh = self.world.traffic.vehicles
        L = self.world.town.lanes
        s = max(L.length[in_lane] - distance, 1.0)
        slot = veh.spawn(in_lane, s, Kind.CAR, speed=speed)
        nxt = L.successors[connector]
        veh.set_path(slot, [connector] + ([nxt[0]] if nxt else []))
        return slot

    def _fire_s7(self, ev: ScenarioEvent, time: float) -> dict | None:
        ctx = self._junction_context(ev.trigger)
        if ctx is None:
            return None
        jid, ego_app, j_k = ctx
        conn = int(self.route.lanes[j_k])
        pick = self._conflicting(jid, conn,
                                 lambda c, app: app != ego_app and self.world.town.lanes.movement[c] == "straight")
        if pick is None:
            return None
        _, in_lane, c = pick
        slot = self._spawn_before_line(in_lane, c, 45.0, 8.0)
        veh = self.world.traffic.vehicles
        veh.ignore_rules[slot] = True
        return None

    def _fire_s8(self, ev: ScenarioEvent, time: float) -> dict | None:
        return self._oncoming(ev, time, want="left")

    def _fire_s9(self, ev: ScenarioEvent, time: float) -> dict | None:
        return self._oncoming(ev, time, want="right")

    def _oncoming(self, ev: ScenarioEvent, time: float, want: str) -> dict | None:
        ctx = self._junction_context(ev.trigger)
        if ctx is None:
            return None
        jid, ego_app, j_k = ctx
        conn = int(self.route.lanes[j_k])
        pick = self._conflicting(jid, conn, lambda c, app: app != ego_app)
        if pick is None:
            return None
        app, in_lane, c = pick
        self.world.traffic.lights.double_green(jid, ego_app, app, time, 14.0)
        self._spawn_before_line(in_lane, c, 40.0, 7.0)
        return None

    def _fire_doublegreen(self, ev: ScenarioEvent, time: float) -> dict | None:
        ctx = self._junction_context(ev.trigger)
        if ctx is None:
            return None
        jid, ego_app, j_k = ctx
        n = len(self.world.traffic.lights.approaches_of(jid))
        others = [a for a in range(n) if a != ego_app]
        other = others[int(self.rng.integers(len(others)))]
        self.world.traffic.lights.double_green(jid, ego_app, other, time, 12.0)
        return None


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
    for e in events:
        assert e.type in EVENT_TYPES
    return sorted(events, key=lambda e: e.trigger)
