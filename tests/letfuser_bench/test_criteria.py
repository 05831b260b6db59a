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


def test_repeat_hit_on_the_same_actor_counts_once() -> None:
    w, route, _ = _setup()
    mon = RouteMonitor(w, route)
    hit = Collision(CollisionClass.VEHICLE, 42, "car", (10.0, 0.0))
    mon.update([hit], 1.0)
    mon.update([Collision(CollisionClass.VEHICLE, 42, "car", (14.0, 0.0))], 3.0)  # same actor within 5 s
    mon.update([Collision(CollisionClass.VEHICLE, 43, "car", (10.5, 0.0))], 4.0)  # within 3 m of the last hit
    mon.update([Collision(CollisionClass.VEHICLE, 44, "car", (30.0, 0.0))], 10.0)
    veh = [e for e in mon.events if e.type == InfractionType.COLLISION_VEHICLE]
    assert len(veh) == 2
    assert "vehicle.car" in veh[0].message and "id=42" in veh[0].message and "x=10.0" in veh[0].message
    assert infraction_penalty(mon.finish()) == pytest.approx(0.36)
    mon.update([Collision(CollisionClass.PEDESTRIAN, 7, "pedestrian", (60.0, 0.0))], 20.0)
    assert infraction_penalty(mon.finish()) == pytest.approx(0.36 * 0.5)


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
