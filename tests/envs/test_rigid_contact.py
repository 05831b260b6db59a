"""Rigid contact: a car driven into a solid object stands still against it (no push-and-bounce),
so that the leaderboard's AgentBlockedTest (180 s below 0.1 m/s) fires as in CARLA."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors.collision import CollisionClass, boxes_overlap
from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.actors.traffic import TrafficDensity
from letfuser_bench.envs.simulation import DT, Prop, World
from letfuser_bench.envs.world.geometry import box_corners_2d
from letfuser_bench.envs.world.routing import plan_route
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.routes import parse_route_file
from letfuser_bench.scoring.criteria import RouteMonitor
from letfuser_bench.scoring.rules import RULESETS
from letfuser_bench.scoring.statistics import Failure, InfractionType

NONE = TrafficDensity(0, 0, 0)
WALL_AHEAD = 20.0  #: distance from the ego's centre to the wall's centre [m]


def _world_with_wall(kind: str = "barrier", cls: CollisionClass = CollisionClass.LAYOUT):
    """Town05 without traffic, the ego at the start of short route 0 (473 m, straight for its
    first 30 m) and a 6 m wide, 1 m deep solid box across its lane ``WALL_AHEAD`` ahead."""
    w = World("town05", NONE, seed=0)
    defn = parse_route_file(ROUTES_DIR / "town05_short.xml")[0]
    route = plan_route(w.town, np.asarray(defn.keypoints))
    yaw = float(route.yaw[0])
    start = route.points[0]
    w.reset(EgoState(float(start[0]), float(start[1]), yaw, 0.0))
    fwd = np.array([math.cos(yaw), math.sin(yaw)])
    w.props.append(Prop(start + WALL_AHEAD * fwd, 1.0, 6.0, 2.0, yaw, cls, kind, int(Tag.WALL), (120, 120, 120)))
    return w, route, fwd


def _wall_gap(w: World) -> float:
    p = w.props[0]
    wall = box_corners_2d(p.center[None], np.array([p.length]), np.array([p.width]), np.array([p.yaw]))[0]
    front = 0.5 * w.ego_params.length
    return float((p.center - w.ego.state.position) @ w.ego.state.forward - 0.5 * p.length - front) \
        if not boxes_overlap(w.ego.corners()[None], wall[None])[0] else -1.0


def test_full_throttle_into_a_wall_stands_still_against_it_without_bouncing() -> None:
    w, _, fwd = _world_with_wall()
    start = w.ego.state.position.copy()
    first_hit, speeds, progress = None, [], []
    for k in range(int(10.0 / DT)):
        report = w.step(0.0, 1.0, 0.0)
        if report.collisions and first_hit is None:
            first_hit = k
            assert report.collisions[0].cls == CollisionClass.LAYOUT and report.collisions[0].other_kind == "barrier"
        if first_hit is not None:
            speeds.append(w.ego.state.speed)
            progress.append(float((w.ego.state.position - start) @ fwd))
    assert first_hit is not None and first_hit * DT < 6.0
    # every tick after the contact: no speed into the wall, the car stays where it touched it
    assert max(speeds) < 0.1
    assert max(speeds) == 0.0
    assert max(progress) - min(progress) < 0.01
    assert np.all(np.diff(progress) >= -1e-9)  # never pushed back out (no bounce loop)
    gap = _wall_gap(w)
    assert 0.0 <= gap < 0.01
    assert progress[0] == pytest.approx(WALL_AHEAD - 0.5 - 0.5 * w.ego_params.length, abs=0.01)


def test_a_car_scraping_a_rail_slides_along_it_and_can_steer_away() -> None:
    """A guard rail 10° across the ego's heading: the ego meets it, keeps the part of its motion
    along the rail (no speed into it, never overlapping it), and steering away frees it; only a
    car driven square into a wall stands still (the test above)."""
    w, _, fwd = _world_with_wall()
    yaw = w.ego.state.yaw
    right = np.array([-fwd[1], fwd[0]])  # CARLA's frame is left-handed (y to the south)
    rail_yaw = yaw - math.radians(10.0)  # from 3 m to the ego's right, converging with its path
    rail_fwd = np.array([math.cos(rail_yaw), math.sin(rail_yaw)])
    w.props[0] = Prop(w.ego.state.position + 5.0 * fwd + 3.0 * right + 20.0 * rail_fwd, 40.0, 0.3, 1.0, rail_yaw,
                      CollisionClass.LAYOUT, "guard_rail", int(Tag.GUARD_RAIL), (150, 150, 150))
    rail = box_corners_2d(w.props[0].center[None], np.array([40.0]), np.array([0.3]), np.array([rail_yaw]))[0]
    contact, along = None, []
    for k in range(int(9.0 / DT)):
        # 3 s of scraping, then half a second steering away (left)
        steer = -0.3 if contact is not None and 0 <= k - contact - int(3.0 / DT) < int(0.5 / DT) else 0.0
        report = w.step(steer, 0.6, 0.0)
        assert not boxes_overlap(w.ego.corners()[None], rail[None])[0]
        if report.collisions and contact is None:
            contact = k
        if contact is not None:
            along.append((float(w.ego.state.position @ rail_fwd), w.ego.state.speed))
    assert contact is not None
    scraping = along[: int(3.0 / DT)]
    assert scraping[-1][0] - scraping[0][0] > 3.0  # it slid several metres along the rail
    assert min(v for _, v in scraping[5:]) > 0.5  # never pinned at a standstill
    assert along[-1][1] > 2.0 and not w.ego_collisions()  # steered away, driving on


def test_released_and_braked_the_car_stays_put_against_the_wall() -> None:
    """Released and braked, the car stays put and reports no new contact."""
    w, _, _ = _world_with_wall()
    for _ in range(int(8.0 / DT)):
        w.step(0.0, 1.0, 0.0)
    assert w.ego.state.speed == 0.0
    before = w.ego.state.position.copy()
    reports = [w.step(0.0, 0.0, 1.0) for _ in range(20)]
    assert not any(r.collisions for r in reports)
    assert np.allclose(w.ego.state.position, before)


def test_a_parked_vehicle_is_rigid_too() -> None:
    w, _, _ = _world_with_wall(kind="van", cls=CollisionClass.VEHICLE)
    speeds = []
    hit = False
    for _ in range(int(12.0 / DT)):
        hit = hit or bool(w.step(0.0, 0.6, 0.0).collisions)
        if hit:
            speeds.append(w.ego.state.speed)
    assert hit and max(speeds) == 0.0


@pytest.mark.e2e
def test_agent_blocked_fires_180_s_after_pinning_against_the_wall() -> None:
    """The criterion input (the speed trace) stays below 0.1 m/s, so blocked fires after 180 s."""
    w, route, _ = _world_with_wall()
    mon = RouteMonitor(w, route, RULESETS["lb1"])
    assert mon.timeout_s > 200.0
    contact_t = None
    while not mon.done:
        report = w.step(0.0, 1.0, 0.0)
        if report.collisions and contact_t is None:
            contact_t = w.time
        mon.update(report.collisions, w.time)
        assert w.time < 200.0
    assert mon.failure == Failure.BLOCKED
    blocked = [e for e in mon.events if e.type == InfractionType.VEHICLE_BLOCKED]
    assert len(blocked) == 1
    assert contact_t is not None
    # the speed fell below 0.1 m/s at the contact tick; blocked fires 180 s later
    assert blocked[0].time_s - contact_t == pytest.approx(RULESETS["lb1"].blocked_time_s, abs=2 * DT)


def test_something_moving_into_a_standing_ego_pushes_it_out_without_overlap() -> None:
    w, _, fwd = _world_with_wall(kind="car", cls=CollisionClass.VEHICLE)
    prop = w.props[0]
    prop.center = w.ego.state.position + 5.0 * fwd
    prop.velocity, prop.moving = -1.0 * fwd, True  # 1 m/s straight at the ego's nose
    pushes = 0
    for _ in range(int(4.0 / DT)):
        before = w.ego.state.position.copy()
        if w.step(0.0, 0.0, 1.0).collisions:
            pushes += 1
            assert float((w.ego.state.position - before) @ fwd) < 0.0  # pushed backwards
        assert w.ego.state.speed == 0.0
        assert _wall_gap(w) >= 0.0  # never left inside the other body
    assert pushes > 0
