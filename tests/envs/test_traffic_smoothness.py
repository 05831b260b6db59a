"""Background traffic moves like traffic: no actor jumps further in a tick than its speed
takes it, lane changes ease over along a smooth path with the heading on its tangent,
walkers speed up and slow down within their limits, and nothing appears or vanishes in
the cameras' view (1WN traffic around an ego driving a town05 route)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors import pedestrians as pedmod
from letfuser_bench.envs.actors import vehicles as vehmod
from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.actors.kinds import Kind
from letfuser_bench.envs.actors.traffic import CAMERA_VIEW_RANGE, PEDESTRIAN_RADIUS, CameraView, TrafficDensity
from letfuser_bench.envs.scenarios.counterfactual import RouteKinematicEgo
from letfuser_bench.envs.sensors.letfuser_rig import DEFAULT_RIG
from letfuser_bench.envs.sensors.renderer import CameraRenderer
from letfuser_bench.envs.simulation import DT, World
from letfuser_bench.envs.world.scenery import StaticObject
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.routes import parse_route_file, plan, resolve_route_file

#: a tick's displacement may exceed speed × DT by this factor: an offset point on a curve
#: (a cyclist at its lane's right edge in a left turn) or a lane-change path runs slightly
#: longer than the lane's centre line [-]
STEP_FACTOR = 1.2
STEP_SLACK = 0.02  #: [m] and by this much (rounding of the lane samples)
IN_VIEW_DISTANCE = 60.0  #: nothing appears or vanishes this near the ego inside a camera's field of view [m]
EGO_SPEED = 8.0  #: the scripted ego's speed along its route [m/s]


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + np.pi) % (2 * np.pi) - np.pi


def _in_camera_fov(points: np.ndarray, radius: np.ndarray, ego_xy: np.ndarray, ego_yaw: float) -> np.ndarray:
    """(N,) any part of the discs is within a LeTFuser camera's horizontal field of view
    (worked out here from the rig, apart from the traffic's own rule)."""
    rig = DEFAULT_RIG
    cam = ego_xy + rig.x * np.array([math.cos(ego_yaw), math.sin(ego_yaw)])
    rel = points - cam
    d = np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-9)
    spread = np.arcsin(np.clip(radius / d, 0.0, 1.0))
    bearing = np.arctan2(rel[:, 1], rel[:, 0]) - ego_yaw
    out = np.zeros(points.shape[0], bool)
    for _side, yaw in rig.sides():
        out |= np.abs(_wrap(bearing - math.radians(yaw))) <= math.radians(0.5 * rig.fov) + spread
    return out | (d <= radius)


def _actors(w: World) -> dict[str, tuple[np.ndarray, ...]]:
    """Per class: (uids, positions (N, 2), speeds, radii) of the actors alive now."""
    v, p = w.traffic.vehicles, w.traffic.pedestrians
    vi, pi = v.active, p.active
    return {
        "vehicle": (v.uid[vi].copy(), np.column_stack([v.x[vi], v.y[vi]]), v.v[vi].copy(),
                    0.5 * np.hypot(v.length[vi], v.width[vi])),
        "pedestrian": (p.uid[pi].copy(), np.column_stack([p.x[pi], p.y[pi]]), p.v[pi].copy(),
                       np.full(pi.size, PEDESTRIAN_RADIUS)),
    }


def _drive(minutes: float, seed: int = 0) -> dict:
    """1WN traffic in town05 around an ego driving long route 0 at :data:`EGO_SPEED`; every
    tick compared with the one before."""
    defn = {d.id: d for d in parse_route_file(resolve_route_file("town05_long"))}["0"]
    route = plan(defn).dense
    w = World(defn.town, TrafficDensity.named("normal"), seed=seed)
    w.reset(EgoState(float(route.points[0, 0]), float(route.points[0, 1]), float(route.yaw[0]), EGO_SPEED))
    w.ego = RouteKinematicEgo(route, 0.0, EGO_SPEED, 0.0, w.ego_params)
    veh, ped = w.traffic.vehicles, w.traffic.pedestrians
    lanes = w.town.lanes
    out = {"jumps": [], "yaw_excess": 0.0, "lane_changes": 0, "popped": [], "seen_spawns": [],
           "ped_dv": 0.0, "ped_waits": 0, "vehicles": [], "ticks": 0}
    before = _actors(w)
    ego_before = (w.ego.state.position.copy(), w.ego.state.yaw)
    for _ in range(int(minutes * 60.0 / DT)):
        ped_v = ped.v.copy()
        ped_alive, ped_uid = ped.alive.copy(), ped.uid.copy()
        was_changing = veh.lc_length > 0
        w.step(0.0, 0.0, 0.0)
        out["ticks"] += 1
        now = _actors(w)
        ego_xy, ego_yaw = w.ego.state.position.copy(), w.ego.state.yaw
        for cls in ("vehicle", "pedestrian"):
            u0, x0, v0, r0 = before[cls]
            u1, x1, v1, r1 = now[cls]
            _, i0, i1 = np.intersect1d(u0, u1, assume_unique=True, return_indices=True)
            step = np.hypot(*(x1[i1] - x0[i0]).T)
            allowed = np.maximum(v0[i0], v1[i1]) * DT * STEP_FACTOR + STEP_SLACK
            for k in np.flatnonzero(step > allowed):
                out["jumps"].append((cls, int(u1[i1[k]]), float(step[k]), float(allowed[k])))
            new = np.ones(u1.size, bool)
            new[i1] = False
            gone = np.ones(u0.size, bool)
            gone[i0] = False
            for label, mask, xy, rad, (exy, eyaw) in (("appeared", new, x1, r1, (ego_xy, ego_yaw)),
                                                     ("vanished", gone, x0, r0, ego_before)):
                if not mask.any():
                    continue
                near = np.hypot(*(xy[mask] - exy).T) <= IN_VIEW_DISTANCE
                seen = near & _in_camera_fov(xy[mask], rad[mask], exy, eyaw)
                out["popped"] += [(label, cls, xy[mask][k].tolist()) for k in np.flatnonzero(seen)]
            if new.any():  # the traffic's own rule: out of every camera's view, however far
                vis = w.traffic.visible(x1[new], r1[new])
                out["seen_spawns"] += [(cls, xy.tolist()) for xy in x1[new][vis]]
        # headings: the lane's, turned by the lane-change path's slope, within the bound
        vi = veh.active
        motor = vi[(veh.kind[vi] != Kind.CYCLIST) & ~veh.free_pose[vi]]
        h = lanes.heading(veh.lane[motor], veh.s[motor])
        out["yaw_excess"] = max(out["yaw_excess"], float(np.max(
            np.abs(_wrap(veh.yaw[motor] - h)), initial=0.0)) - vehmod.LANE_CHANGE_MAX_HEADING)
        out["lane_changes"] += int(np.sum((veh.lc_length[vi] > 0) & ~was_changing[vi]))
        # walkers: speed changes within the limits
        pi = ped.active
        kept = pi[ped_alive[pi] & (ped_uid[pi] == ped.uid[pi]) & (ped.state[pi] != pedmod.PedState.FREE)]
        dv = (ped.v[kept] - ped_v[kept]) / DT
        out["ped_dv"] = max(out["ped_dv"], float(np.max(dv - pedmod.WALK_ACCEL, initial=-1.0)),
                            float(np.max(-dv - pedmod.WALK_DECEL, initial=-1.0)))
        out["ped_waits"] += int(np.sum(ped.state[pi] == pedmod.PedState.WAIT))
        out["vehicles"].append(vi.size)
        before, ego_before = now, (ego_xy, ego_yaw)
    out["travelled"] = float(w.ego.d)
    return out


def _short_drive() -> dict:
    return _drive(1.5)


_short_drive.background_for_fixture = "short_drive"  # driven beside the tests (tests/envs/conftest.py)


@pytest.fixture(scope="module")
def short_drive(background_drives) -> dict:
    """1.5 simulated minutes of :func:`_drive`."""
    return background_drives.result("short_drive", _short_drive)


def test_no_actor_jumps(short_drive: dict) -> None:
    assert short_drive["travelled"] > 0.9 * EGO_SPEED * 90.0, "the ego drives through the town"
    assert short_drive["jumps"] == []


def test_lane_changes_keep_the_heading_near_the_lane(short_drive: dict) -> None:
    assert short_drive["lane_changes"] >= 3, "lane changes happen"
    assert short_drive["yaw_excess"] <= 1e-6


def test_walkers_speed_up_and_slow_down_within_limits(short_drive: dict) -> None:
    assert short_drive["ped_waits"] > 0, "walkers stop at crosswalks"
    assert short_drive["ped_dv"] <= 1e-9


def test_nothing_appears_or_vanishes_in_view(short_drive: dict) -> None:
    assert short_drive["popped"] == []
    assert short_drive["seen_spawns"] == []


def test_density_is_kept(short_drive: dict) -> None:
    target = TrafficDensity.named("normal")
    later = np.array(short_drive["vehicles"][len(short_drive["vehicles"]) // 4:])
    assert later.mean() >= 0.9 * (target.vehicles + target.cyclists)


@pytest.mark.e2e
def test_five_minutes_of_traffic_move_smoothly() -> None:
    out = _drive(5.0, seed=3)
    assert out["jumps"] == [] and out["popped"] == [] and out["seen_spawns"] == []
    assert out["yaw_excess"] <= 1e-6 and out["ped_dv"] <= 1e-9


# ---------------------------------------------------------------- the lane-change path
def test_lane_change_profile() -> None:
    t = np.linspace(0.0, 1.0, 2001)
    e, de = vehmod.lane_change_profile(t)
    assert e[0] == 0.0 and e[-1] == 1.0 and np.all(np.diff(e) > 0.0)
    assert de[0] == 0.0 and de[-1] == 0.0
    assert np.max(de) == pytest.approx(vehmod.PROFILE_PEAK_SLOPE) and t[np.argmax(de)] == pytest.approx(0.5)
    np.testing.assert_allclose(np.gradient(e, t), de, atol=1e-5)
    h = 1e-6  # the path's curvature (d²e/dτ²) is zero at both ends: it joins both lanes without a kink
    ends = vehmod.lane_change_profile(np.array([0.0, h, 1.0 - h, 1.0]))[1]
    assert abs(ends[1] - ends[0]) / h < 1e-4 and abs(ends[3] - ends[2]) / h < 1e-4
    # out of range clips
    assert vehmod.lane_change_profile(np.array([-0.5, 1.5]))[0].tolist() == [0.0, 1.0]


def test_manoeuvre_length_keeps_duration_and_heading() -> None:
    fast = vehmod.manoeuvre_length(np.array([3.5]), np.array([25.0]))[0]
    assert fast == pytest.approx(25.0 * vehmod.LANE_CHANGE_DURATION)
    for speed in (0.0, 3.0, 8.0, 14.0, 30.0):
        length = vehmod.manoeuvre_length(np.array([-3.5]), np.array([speed]))[0]
        assert length >= speed * vehmod.LANE_CHANGE_DURATION - 1e-9
        assert math.atan(vehmod.PROFILE_PEAK_SLOPE * 3.5 / length) <= vehmod.LANE_CHANGE_MAX_HEADING + 1e-12


def _lane_with_left_neighbour(w: World) -> int:
    L = w.town.lanes
    veh = w.traffic.vehicles
    for lane in range(L.n):
        left = int(L.left[lane])
        if left >= 0 and veh.spawnable[lane] and L.length[lane] > 180.0 and L.speed_limit[lane] >= 10.0:
            return lane
    raise AssertionError("town05 has a long street with two lanes one way")


def test_a_car_braking_mid_lane_change_does_not_slide_sideways() -> None:
    w = World("town05", TrafficDensity.named("none"), seed=2)
    veh = w.traffic.vehicles
    L = w.town.lanes
    lane = _lane_with_left_neighbour(w)
    blocker = veh.spawn(lane, 90.0, Kind.VAN, speed=0.0)
    veh.frozen_until[blocker] = np.inf
    car = veh.spawn(lane, 10.0, Kind.CAR, speed=12.0)
    t = 0.0
    for _ in range(int(8.0 / DT)):  # it changes to the free lane to pass the standing van
        t += DT
        veh.step(DT, t)
        if veh.lc_length[car] > 0 and veh.lc_done[car] > 0.3 * veh.lc_length[car]:
            break
    assert veh.lc_length[car] > 0 and veh.lane[car] == L.left[lane], "it is changing lane"
    veh.forced_decel[car] = 8.0
    veh.forced_until[car] = np.inf
    prev = np.array([veh.x[car], veh.y[car]])
    still = 0
    for _ in range(int(4.0 / DT)):
        v0 = float(veh.v[car])
        t += DT
        veh.step(DT, t)
        here = np.array([veh.x[car], veh.y[car]])
        step = float(np.hypot(*(here - prev)))
        assert step <= 0.5 * (v0 + float(veh.v[car])) * DT * 1.02 + 1e-9, "moves along its path only"
        h = float(L.heading(np.array([veh.lane[car]]), np.array([veh.s[car]]))[0])
        assert abs(_wrap(np.array(veh.yaw[car] - h))) <= vehmod.LANE_CHANGE_MAX_HEADING + 1e-9
        still += veh.v[car] == 0.0
        prev = here
    assert still > 20 and 0.0 < abs(float(veh.lat[car])) < 3.0, "stopped part-way across, and stays there"


def test_an_offset_set_from_outside_relaxes_smoothly() -> None:
    """A scripted offset (S6's van pulling off the kerb) eases back to the lane's centre."""
    w = World("town05", TrafficDensity.named("none"), seed=2)
    veh = w.traffic.vehicles
    lane = _lane_with_left_neighbour(w)
    van = veh.spawn(lane, 20.0, Kind.VAN, speed=0.0)
    veh.lat[van] = 1.6
    t, prev = 0.0, None
    for _ in range(int(5.0 / DT)):
        t += DT
        veh.step(DT, t)
        here = np.array([veh.x[van], veh.y[van]])
        if prev is not None:
            # along a path at most PULL_IN_MAX_HEADING off the lane
            assert np.hypot(*(here - prev)) <= float(veh.v[van]) * DT / math.cos(vehmod.PULL_IN_MAX_HEADING) + 1e-9
        prev = here
    assert veh.lat[van] == 0.0 and veh.lc_length[van] == 0.0 and veh.v[van] > 1.0


# ---------------------------------------------------------------- walkers
def test_walkers_stop_on_the_spot_within_the_deceleration_limit() -> None:
    """The speed profile a walker follows towards a kerb (as ``Pedestrians._walk`` does)."""
    for v0, d in ((1.6, 4.0), (1.0, 3.0), (1.4, 0.9), (1.2, 0.5)):
        v, left = v0, d
        for _ in range(400):
            v_new = min(max(min(v0, float(pedmod.stop_speed(np.array(v), np.array(left), DT))),
                            v - pedmod.WALK_DECEL * DT), v + pedmod.WALK_ACCEL * DT)
            assert (v - v_new) / DT <= pedmod.WALK_DECEL + 1e-9
            step = 0.5 * (v + v_new) * DT
            if step >= left - 1e-9:  # it stops at the kerb within this tick, braking within the limit
                assert v * v / (2.0 * left) <= pedmod.WALK_DECEL + 1e-6
                break
            v, left = v_new, left - step
        else:
            raise AssertionError("never arrived")


# ---------------------------------------------------------------- the cameras' view
def test_camera_view() -> None:
    assert CAMERA_VIEW_RANGE == 150.0
    import inspect

    assert CAMERA_VIEW_RANGE == inspect.signature(CameraRenderer).parameters["view_range"].default
    wall = StaticObject("building", Tag.BUILDING, (40.0, 0.0), 10.0, 30.0, 0.0, 0.15, 12.0, (100, 100, 100))
    low = StaticObject("building", Tag.BUILDING, (40.0, 40.0), 10.0, 30.0, 0.0, 0.15, 3.0, (100, 100, 100))
    view = CameraView([wall, low])
    ego = np.array([0.0, 0.0])
    pts = np.array([[100.0, 0.0], [100.0, 50.0], [-100.0, 0.0], [0.0, 100.0], [0.0, -100.0], [200.0, 0.0],
                    [80.0, 80.0]])
    r = np.full(len(pts), 2.5)
    fov = view.in_fov(pts, r, ego, 0.0)
    # ahead, ahead-right: seen; behind: not; right and left abeam: at the side cameras' edges (±90°)
    assert fov.tolist() == [True, True, False, True, True, False, True]
    assert view.hidden(view.origin(ego, 0.0), pts[:1], r[:1]).tolist() == [True], "behind the building"
    assert view.visible(pts, r, ego, 0.0).tolist() == [False, True, False, True, True, False, True], \
        "a low building hides nothing"
    # turned round, the ego sees what was behind it
    assert view.visible(pts[2:3], r[2:3], ego, math.pi).tolist() == [True]
    # a heading unknown: every direction counts as in view
    assert view.visible(pts[2:3], r[2:3], ego, None).tolist() == [True]
