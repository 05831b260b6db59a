"""Infraction criteria on constructed world states (no traffic; the ego is placed by hand)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors.collision import CollisionClass
from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.actors.traffic import TrafficDensity
from letfuser_bench.envs.simulation import Collision, World
from letfuser_bench.envs.world.network import SIGNAL, STOP
from letfuser_bench.envs.world.routing import plan_route
from letfuser_bench.envs.world.signals import LightState
from letfuser_bench.scoring.criteria import RouteMonitor
from letfuser_bench.scoring.statistics import Failure, InfractionType, infraction_penalty

NONE = TrafficDensity(0, 0, 0)


def _street_lane(world: World, min_length: float = 90.0) -> int:
    L = world.town.lanes
    return next(i for i in range(L.n) if L.junction[i] < 0 and L.length[i] > min_length
                and world.town.graph.streets[L.street[i]].plan.kind == "arterial")


def _setup(length: float = 60.0):
    w = World("town05", NONE, seed=0)
    L = w.town.lanes
    lane = _street_lane(w)
    a = L.position(np.array([lane]), np.array([5.0]))[0]
    b = L.position(np.array([lane]), np.array([5.0 + length]))[0]
    route = plan_route(w.town, np.array([a, b]))
    w.reset(EgoState(float(a[0]), float(a[1]), float(route.yaw[0]), 0.0))
    return w, route, lane


def _place(w: World, xy, yaw: float, speed: float = 3.0) -> None:
    w.ego.state = EgoState(float(xy[0]), float(xy[1]), float(yaw), speed)


def _drive_along(w: World, mon: RouteMonitor, route, upto: float, lateral: float = 0.0, dt: float = 0.05,
                 speed: float = 4.0) -> float:
    """Move the ego along the route to fraction ``upto``; returns the time reached."""
    t = 0.0
    k_end = int(upto * (len(route) - 1))
    for k in range(0, k_end + 1):
        p = route.points[k]
        n = np.array([-math.sin(route.yaw[k]), math.cos(route.yaw[k])])
        _place(w, p + n * lateral + np.array([math.cos(route.yaw[k]), math.sin(route.yaw[k])]) * 0.3,
               route.yaw[k], speed)
        t += dt * 5
        mon.update([], t)
    return t


def test_route_completion_half_and_full() -> None:
    w, route, _ = _setup()
    mon = RouteMonitor(w, route)
    _drive_along(w, mon, route, 0.5)
    assert mon.route_completion == pytest.approx(50.0, abs=1.0)
    assert not mon.done
    _drive_along(w, mon, route, 1.0)
    assert mon.completed and mon.route_completion == 100.0


def _hit(w: World, mon: RouteMonitor, t: float, cls: CollisionClass, other: int, kind: str = "car") -> None:
    """One tick at time ``t`` [s] in which the ego (where it stands) touches actor ``other``."""
    p = w.ego.state.position
    mon.update([Collision(cls, other, kind, (float(p[0]), float(p[1])))], t)


def _at(w: World, route, d: float, speed: float = 3.0) -> None:
    """Put the ego on the route, ``d`` metres from its start."""
    k = int(round(d))
    _place(w, route.points[k], route.yaw[k], speed)


def test_collision_spot_is_forgotten_once_the_ego_is_5_m_away() -> None:
    """The issue's drive: a second vehicle hit 29.75 s later and 2.18 m from the first, after the
    ego had gone 12.4 m away, counts (CollisionTest forgets a spot beyond MAX_AREA_OF_COLLISION = 5 m)."""
    w, route, _ = _setup(80.0)
    mon = RouteMonitor(w, route)
    _at(w, route, 20.0)
    _hit(w, mon, 1.0, CollisionClass.VEHICLE, 42)
    first = w.ego.state.position
    t = 1.0
    for d in np.arange(21.0, 33.0, 0.5):  # away to 12.4 m (13 m along) and back to 2.18 m
        _at(w, route, d)
        t += 0.5
        mon.update([], t)
    k = np.flatnonzero(np.abs(route.cum - (route.cum[20] + 2.18)) < 0.6)[0]
    back = route.points[20] + (route.points[k] - route.points[20]) * 2.18 / max(route.cum[k] - route.cum[20], 1e-9)
    _place(w, back, route.yaw[k], 1.0)
    assert float(np.linalg.norm(back - first)) == pytest.approx(2.18, abs=0.01)
    _hit(w, mon, 1.0 + 29.75, CollisionClass.VEHICLE, 43)
    veh = [e for e in mon.events if e.type == InfractionType.COLLISION_VEHICLE]
    assert len(veh) == 2
    assert "vehicle.car" in veh[0].message and "id=42" in veh[0].message
    assert infraction_penalty(mon.finish()) == pytest.approx(0.6 ** 2)


def test_collision_near_a_remembered_spot_or_with_the_last_actor_is_dropped() -> None:
    """CollisionTest: within 3 m of a spot still remembered (ego never 5 m away) → dropped; 3.5 m away
    → counted; the last actor within 5 s → dropped anywhere; after 5 s → counted again."""
    w, route, _ = _setup(80.0)
    mon = RouteMonitor(w, route)
    _at(w, route, 10.0)
    _hit(w, mon, 1.0, CollisionClass.VEHICLE, 42)
    _at(w, route, 12.5)
    _hit(w, mon, 2.0, CollisionClass.VEHICLE, 43)  # 2.5 m from the spot: dropped
    _at(w, route, 13.5)
    _hit(w, mon, 3.0, CollisionClass.VEHICLE, 44)  # 3.5 m: counted, 44 is now the last actor
    _at(w, route, 30.0)
    mon.update([], 4.0)  # both spots forgotten
    _hit(w, mon, 5.0, CollisionClass.VEHICLE, 44)  # same actor 2 s later: dropped
    _at(w, route, 50.0)
    mon.update([], 8.5)  # 5.5 s after the last counted hit: 44 forgotten
    _hit(w, mon, 9.0, CollisionClass.VEHICLE, 44)
    ids = [e.message.split("id=")[1].split(" ")[0] for e in mon.events if e.type == InfractionType.COLLISION_VEHICLE]
    assert ids == ["42", "44", "44"]


def test_static_objects_are_deduplicated_by_spot_only() -> None:
    """CARLA's static objects share id 0, so CollisionTest never remembers them: the same pole hit
    again 4 m on within a second counts, 2 m on does not."""
    w, route, _ = _setup(80.0)
    mon = RouteMonitor(w, route)
    _at(w, route, 10.0)
    _hit(w, mon, 1.0, CollisionClass.LAYOUT, 7, "pole")
    _at(w, route, 12.0)
    _hit(w, mon, 1.2, CollisionClass.LAYOUT, 7, "pole")
    _at(w, route, 14.0)
    _hit(w, mon, 1.5, CollisionClass.LAYOUT, 7, "pole")
    layout = [e for e in mon.events if e.type == InfractionType.COLLISION_LAYOUT]
    assert len(layout) == 2 and "static.pole" in layout[0].message
    assert infraction_penalty(mon.finish()) == pytest.approx(0.65 ** 2)


def _off_side(w: World, lane: int) -> float:
    """+1 or -1: the side of ``lane`` with no parallel lane (towards the kerb)."""
    L = w.town.lanes
    return -1.0 if L.left[lane] < 0 and L.right[lane] >= 0 else 1.0


def test_outside_lanes_counts_route_progress_not_distance_driven() -> None:
    """The issue's short route 3: a car pressed against a lamp post beside the road goes back and
    forth for 148 m while making about 3 m of route progress: OutsideRouteLanesTest counts the 3 m
    (here 3 of the 110 m of progress, 2.7 %, IP 0.973), not the 148 m driven (57 % of the 260 m driven)."""
    w, route, lane = _setup(110.0)
    mon = RouteMonitor(w, route)
    t = 0.0
    for k in range(0, 101):
        _place(w, route.points[k], route.yaw[k])
        t += 0.25
        mon.update([], t)
    side = _off_side(w, lane)
    off = 0.5 * w.town.lanes.width[lane] + 1.3 + 1.0  # 1 m beyond lane_width/2 + ALLOWED_OUT_DISTANCE
    driven_outside = 0.0
    last = None
    for rep in range(58):  # to and fro along 3 m of the route
        for d in (np.linspace(100.0, 103.0, 13) if rep % 2 == 0 else np.linspace(103.0, 100.0, 13)):
            k = int(d)
            f = d - k
            p = route.points[k] * (1 - f) + route.points[min(k + 1, len(route) - 1)] * f
            yaw = route.yaw[k]
            q = p + side * off * np.array([-math.sin(yaw), math.cos(yaw)])
            if last is not None:
                driven_outside += float(np.linalg.norm(q - last))
            last = q
            _place(w, q, yaw, 0.5)
            t += 0.25
            mon.update([], t)
    for k in range(104, len(route)):
        _place(w, route.points[k], route.yaw[k])
        t += 0.25
        mon.update([], t)
    assert driven_outside > 148.0
    ev = [e for e in mon.finish() if e.type == InfractionType.OUTSIDE_ROUTE_LANES]
    assert len(ev) == 1
    assert mon.outside == pytest.approx(3.0, abs=1.01)
    assert mon.progress == pytest.approx(route.length, abs=1.5)
    assert ev[0].percentage == pytest.approx(100.0 * mon.outside / mon.progress)
    assert ev[0].percentage < 4.0
    assert "outside its route lanes for about" in ev[0].message and "% of the completed route" in ev[0].message


def _junction_route(w: World):
    """A route from a signalised approach lane straight through its junction and on."""
    L = w.town.lanes
    veh = w.traffic.vehicles
    sig_lane, conn = next((i, int(c)) for i in range(L.n) if veh.stop_kind[i] == SIGNAL and L.length[i] > 40
                          for c in L.successors[i] if L.movement[c] == "straight")
    out = L.successors[conn][0]
    a = L.position(np.array([sig_lane]), np.array([L.length[sig_lane] - 30.0]))[0]
    b = L.position(np.array([out]), np.array([min(30.0, L.length[out] - 1.0)]))[0]
    return plan_route(w.town, np.array([a, b])), sig_lane, conn, out


def test_off_every_lane_in_a_junction_counts_but_wrong_way_there_does_not() -> None:
    """OutsideRouteLanesTest in a junction: the wrong-lane test is skipped (is_junction), being off
    every driving lane is not (here junction interiors used to be exempt altogether)."""
    w = World("town05", NONE, seed=0)
    L = w.town.lanes
    route, _, _, _ = _junction_route(w)
    inside = np.flatnonzero(route.junction >= 0)
    assert inside.size > 5
    # 1) through the junction on the route but facing backwards: not counted
    mon = RouteMonitor(w, route)
    w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), 0.0))
    t = 0.0
    for k in range(len(route)):
        yaw = route.yaw[k] + (math.pi if route.junction[k] >= 0 else 0.0)
        _place(w, route.points[k], yaw)
        t += 0.25
        mon.update([], t)
    assert mon.outside == 0.0 and not [e for e in mon.finish() if e.type == InfractionType.OUTSIDE_ROUTE_LANES]
    # 2) through the junction, off every lane where the junction leaves room: that progress counts
    mon = RouteMonitor(w, route)
    w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), 0.0))
    t = 0.0
    off_ticks = 0
    for k in range(len(route)):
        fwd = np.array([math.cos(route.yaw[k]), math.sin(route.yaw[k])])
        p = route.points[k] + 0.3 * fwd  # just past point k, so this tick passes it
        if route.junction[k] >= 0:
            n = np.array([-fwd[1], fwd[0]])
            for q in (p + sgn * d * n for d in np.arange(3.0, 10.0, 0.25) for sgn in (1.0, -1.0)):
                lane, _, _, dist = L.project(q)
                if lane < 0 or dist > 0.5 * L.width[lane] + 1.3 + 0.2:
                    assert L.junction[L.project(p)[0]] >= 0
                    p = q
                    off_ticks += 1
                    break
        _place(w, p, route.yaw[k])
        t += 0.25
        mon.update([], t)
    assert off_ticks >= 5
    assert mon.outside == pytest.approx(off_ticks, abs=1.0)  # 1 m of route progress per tick
    ev = [e for e in mon.finish() if e.type == InfractionType.OUTSIDE_ROUTE_LANES]
    assert len(ev) == 1 and ev[0].percentage == pytest.approx(100.0 * mon.outside / mon.progress)


def test_wrong_way_after_a_junction_counts_from_120_deg() -> None:
    """Leaving a junction, the first lane is compared with the ego's heading: more than 120 deg off
    (MAX_ALLOWED_VEHICLE_ANGLE) is a wrong lane, 110 deg off is not."""
    for turn_deg, counted in ((130.0, True), (110.0, False)):
        w = World("town05", NONE, seed=0)
        route, _, _, out = _junction_route(w)
        w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), 0.0))
        mon = RouteMonitor(w, route)
        t = 0.0
        for k in range(len(route)):
            after = route.junction[k] < 0 and route.lanes[k] == out
            _place(w, route.points[k], route.yaw[k] + (math.radians(turn_deg) if after else 0.0))
            t += 0.25
            mon.update([], t)
        after_len = float(route.cum[-1] - route.cum[np.flatnonzero(route.lanes == out)[0]])
        if counted:
            assert mon.outside == pytest.approx(after_len, abs=2.0)
        else:
            assert mon.outside == 0.0


def test_driving_in_the_opposite_lane_is_a_wrong_lane() -> None:
    """Outside junctions a change to a lane whose direction differs by 150 deg or more
    (MAX_ALLOWED_WAYPOINT_ANGLE) flips the wrong-lane state: 30 m in the oncoming lane of a
    two-way street count, the way back clears it."""
    w, route, lane = _setup(100.0)
    L = w.town.lanes
    mon = RouteMonitor(w, route)
    def oncoming(q: np.ndarray, yaw: float) -> bool:
        other, s_other, _, dist = L.project(q)
        h = L.heading(np.array([other]), np.array([s_other]))[0]
        return other >= 0 and L.junction[other] < 0 and dist < 0.2 and math.cos(h - yaw) < -0.99

    n0 = np.array([-math.sin(route.yaw[40]), math.cos(route.yaw[40])])
    offset = next(sgn * m * L.width[lane] for m in (1, 2, 3) for sgn in (1.0, -1.0)
                  if oncoming(route.points[40] + sgn * m * L.width[lane] * n0, route.yaw[40]))
    t = 0.0
    for k in range(len(route)):
        p = route.points[k]
        if 40 <= k < 70:
            p = p + offset * np.array([-math.sin(route.yaw[k]), math.cos(route.yaw[k])])
            assert oncoming(p, route.yaw[k])
        _place(w, p, route.yaw[k])
        t += 0.25
        mon.update([], t)
    assert mon.outside == pytest.approx(30.0, abs=1.5)
    assert mon.progress == pytest.approx(route.length, abs=1.5)


def test_twenty_percent_outside_lanes_gives_0_8() -> None:
    w, route, lane = _setup(100.0)
    mon = RouteMonitor(w, route)
    # 80 % on the lane, then 20 % far outside (6 m to the side of a 3.5 m lane, but within 15 m)
    _drive_along(w, mon, route, 0.8)
    t = 100.0
    n_total = len(route) - 1
    for k in range(int(0.8 * n_total) + 1, n_total + 1):
        yaw = route.yaw[k]
        nrm = np.array([-math.sin(yaw), math.cos(yaw)])
        side = -1.0 if w.town.lanes.left[lane] < 0 and w.town.lanes.right[lane] >= 0 else 1.0
        _place(w, route.points[k] + nrm * side * 9.0, yaw)
        t += 0.25
        mon.update([], t)
    ev = [e for e in mon.finish() if e.type == InfractionType.OUTSIDE_ROUTE_LANES]
    assert len(ev) == 1
    assert ev[0].percentage == pytest.approx(20.0, abs=2.5)
    assert infraction_penalty(mon.finish()) == pytest.approx(0.8, abs=0.025)


def test_standing_still_180_s_ends_as_blocked() -> None:
    from letfuser_bench.envs.world.routing import random_route

    w = World("town05", NONE, seed=0)
    route = random_route(w.town, np.random.default_rng(0), 300.0, 400.0)
    w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), 0.0))
    mon = RouteMonitor(w, route)
    assert mon.timeout_s > 200
    _place(w, route.points[0], route.yaw[0], 0.0)
    t = 0.0
    while not mon.done and t < 170.0:
        t += 1.0
        mon.update([], t)
    assert not mon.done
    while not mon.done:
        t += 1.0
        mon.update([], t)
    assert mon.failure == Failure.BLOCKED and t == pytest.approx(181.0, abs=1.0)


def test_route_of_100_m_times_out_at_85_s() -> None:
    w, route, _ = _setup(100.0)
    mon = RouteMonitor(w, route)
    assert route.length == pytest.approx(100.0, abs=1.0)
    assert mon.timeout_s == int(0.8 * route.length + 5)
    _place(w, route.points[0], route.yaw[0], 0.5)  # moving slowly, never blocked
    t = 0.0
    while not mon.done:
        t += 0.5
        mon.update([], t)
    assert mon.failure == Failure.TIMED_OUT and t == pytest.approx(mon.timeout_s, abs=0.5)
    assert 84 <= mon.timeout_s <= 85


def test_turning_away_30_m_ends_as_deviation() -> None:
    w, route, _ = _setup()
    mon = RouteMonitor(w, route)
    t = _drive_along(w, mon, route, 0.3)
    k = mon.index
    yaw = route.yaw[k] + math.pi / 2
    base = route.points[k]
    for d in np.arange(1.0, 40.0, 1.0):
        _place(w, base + d * np.array([math.cos(yaw), math.sin(yaw)]), yaw)
        t += 0.25
        mon.update([], t)
        if mon.done:
            break
    assert mon.failure == Failure.DEVIATED
    dev = [e for e in mon.events if e.type == InfractionType.ROUTE_DEVIATION]
    assert dev and "deviated" in dev[0].message


def test_running_a_red_light_and_a_stop_sign() -> None:
    w = World("town05", NONE, seed=0)
    L = w.town.lanes
    lights = w.traffic.lights
    veh = w.traffic.vehicles
    sig_lane = next(i for i in range(L.n) if veh.stop_kind[i] == SIGNAL and L.length[i] > 40)
    conn = L.successors[sig_lane][0]
    a = L.position(np.array([sig_lane]), np.array([L.length[sig_lane] - 30.0]))[0]
    b = L.position(np.array([conn]), np.array([L.length[conn] * 0.8]))[0]
    route = plan_route(w.town, np.array([a, b]))
    w.reset(EgoState(float(a[0]), float(a[1]), float(route.yaw[0]), 0.0))
    mon = RouteMonitor(w, route)
    lights.lane_state[sig_lane] = LightState.RED
    t = 0.0
    for k in range(len(route)):
        _place(w, route.points[k], route.yaw[k], 4.0)
        lights.lane_state[sig_lane] = LightState.RED
        t += 0.25
        mon.update([], t)
    red = [e for e in mon.events if e.type == InfractionType.RED_LIGHT]
    assert len(red) == 1
    # a stop sign passed without stopping
    w2 = World("town05", NONE, seed=0)
    stop_lane = next(i for i in range(L.n) if w2.traffic.vehicles.stop_kind[i] == STOP and L.length[i] > 40)
    conn = L.successors[stop_lane][0]
    a = L.position(np.array([stop_lane]), np.array([L.length[stop_lane] - 30.0]))[0]
    b = L.position(np.array([conn]), np.array([L.length[conn] * 0.8]))[0]
    route = plan_route(w2.town, np.array([a, b]))
    w2.reset(EgoState(float(a[0]), float(a[1]), float(route.yaw[0]), 0.0))
    mon = RouteMonitor(w2, route)
    t = 0.0
    for k in range(len(route)):
        _place(w2, route.points[k], route.yaw[k], 3.0)
        t += 0.25
        mon.update([], t)
    assert [e.type for e in mon.events].count(InfractionType.STOP_SIGN) == 1
    assert infraction_penalty(mon.finish()) == pytest.approx(0.8)
    # stopping in the trigger area first is fine
    w3 = World("town05", NONE, seed=0)
    w3.reset(EgoState(float(a[0]), float(a[1]), float(route.yaw[0]), 0.0))
    mon = RouteMonitor(w3, route)
    t = 0.0
    stopped = False
    for k in range(len(route)):
        p = route.points[k]
        d_line = L.length[stop_lane] - route.s[k] if route.lanes[k] == stop_lane else -1.0
        speed = 0.0 if (0.5 < d_line < 3.0 and not stopped) else 3.0
        stopped |= speed == 0.0
        _place(w3, p, route.yaw[k], speed)
        t += 0.25
        mon.update([], t)
    assert stopped and not [e for e in mon.events if e.type == InfractionType.STOP_SIGN]


def _stop_route(w: World):
    L = w.town.lanes
    stop_lane = next(i for i in range(L.n) if w.traffic.vehicles.stop_kind[i] == STOP and L.length[i] > 60)
    conn = L.successors[stop_lane][0]
    a = L.position(np.array([stop_lane]), np.array([L.length[stop_lane] - 50.0]))[0]
    b = L.position(np.array([conn]), np.array([L.length[conn] * 0.8]))[0]
    return plan_route(w.town, np.array([a, b])), stop_lane


def _drive_with_a_stop_at(d_stop: float | None) -> list:
    """Drive a stop-sign approach at 3 m/s, standing still for one tick ``d_stop`` metres before
    the stop line (None: never); the stop-sign events."""
    w = World("town05", NONE, seed=0)
    L = w.town.lanes
    route, stop_lane = _stop_route(w)
    w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), 0.0))
    mon = RouteMonitor(w, route)
    t = 0.0
    stopped = False
    for k in range(len(route)):
        d_line = L.length[stop_lane] - route.s[k] if route.lanes[k] == stop_lane else -1.0
        speed = 0.0 if (d_stop is not None and not stopped and d_line <= d_stop) else 3.0
        stopped |= speed == 0.0
        _place(w, route.points[k], route.yaw[k], speed)
        t += 0.25
        mon.update([], t)
    assert d_stop is None or stopped
    return [e for e in mon.events if e.type == InfractionType.STOP_SIGN]


def test_stop_anywhere_the_sign_affects_the_ego_counts() -> None:
    """RunningStopTest: the stop may come anywhere while the sign affects the ego, i.e. while the ego
    or one of the 20 lane points 1 m apart ahead of it is in the sign's box (CARLA 0.9.10: a cube of
    0.9 × lane width ending at the line, 3.15 m on a 3.5 m lane): a stop 8 m before the line is a
    stop (it was an infraction when only the last 5 m counted), 22 m before too, 30 m before is not."""
    from letfuser_bench.scoring.rules import LB1

    assert (LB1.stop_proximity_m, LB1.stop_speed_mps, LB1.stop_waypoint_step_m) == (50.0, 0.1, 1.0)
    assert (LB1.stop_lookahead_points, LB1.stop_box_lane_width_fraction) == (20, 0.9)
    assert not _drive_with_a_stop_at(8.0)
    assert not _drive_with_a_stop_at(22.0)  # 20 m of look-ahead reach 2 m into the 3.15 m box
    assert len(_drive_with_a_stop_at(30.0)) == 1
    assert len(_drive_with_a_stop_at(None)) == 1


def test_red_light_counts_while_the_tail_is_over_the_line() -> None:
    """RunningRedLightTest tests the tail segment (0.8 × half length behind the centre to 1 m behind
    the rear) against the stop line (0.4 × lane width each side): a light turning red with the ego's
    centre 2.5 m past the line counts, once however long it stays so; red with the centre 5 m past
    the line (tail clear) does not."""
    for past, counted in ((2.5, 1), (5.0, 0)):
        w = World("town05", NONE, seed=0)
        L = w.town.lanes
        lights = w.traffic.lights
        route, sig_lane, conn, _ = _junction_route(w)
        w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), 0.0))
        mon = RouteMonitor(w, route)
        t = 0.0
        for d in np.arange(-30.0, past + 0.25, 0.25):  # over the line under green, to `past` m beyond it
            lane, s = (sig_lane, L.length[sig_lane] + d) if d <= 0 else (conn, d)
            p, yaw = L.position(np.array([lane]), np.array([s]))[0], L.heading(np.array([lane]), np.array([s]))[0]
            lights.lane_state[sig_lane] = LightState.GREEN
            _place(w, p, yaw, 4.0)
            t += 0.0625
            mon.update([], t)
        for _ in range(10):  # standing there, red
            lights.lane_state[sig_lane] = LightState.RED
            _place(w, p, yaw, 0.0)
            t += 0.125
            mon.update([], t)
        red = [e for e in mon.events if e.type == InfractionType.RED_LIGHT]
        assert len(red) == counted, past
