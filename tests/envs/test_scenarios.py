"""1WA events: each fires on a short route that has it, its actor acts, and it is a real
conflict (a constant-speed ego collides) that braking avoids.

The ego is scripted (:class:`RouteKinematicEgo`, 4 m/s, the expert's cruise speed) from
3 m before the trigger, with no background traffic, so each drive lasts a few seconds.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors.collision import CollisionClass
from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.actors.kinds import KIND_SPECS, Kind
from letfuser_bench.envs.actors.traffic import TrafficDensity
from letfuser_bench.envs.actors.vehicles import OFF_LANES_S
from letfuser_bench.envs.scenarios import adversarial as adv
from letfuser_bench.envs.scenarios.adversarial import EVENT_HANDLERS, ScenarioRunner
from letfuser_bench.envs.scenarios.base import EVENT_TYPES, ScenarioEvent
from letfuser_bench.envs.scenarios.counterfactual import (
    BRAKE_DECEL,
    CONFLICT_HORIZON,
    RouteKinematicEgo,
    rollout,
    rollout_from_trigger,
    snapshot,
)
from letfuser_bench.envs.simulation import DT, World
from letfuser_bench.envs.world.signals import LightState
from letfuser_bench.envs.world.town import make_town
from letfuser_bench.routes import parse_route_file, plan, resolve_route_file

EGO_SPEED = 4.0  #: [m/s]
START_BEFORE = 3.0  #: the ego starts this far before the trigger [m]
HORIZON = CONFLICT_HORIZON  #: counterfactual horizon [s]
MAX_WAIT = 40.0  #: simulated seconds to wait for the activation [s]

#: event type → a short-set route that has it
ROUTE_OF = {"S2": "6", "S3": "2", "S4": "1", "S5": "3", "S6": "3", "S7": "2", "S8": "5", "S9": "9",
            "DoubleGreen": "7", "Jaywalker": "4"}


@pytest.fixture(scope="module")
def short_set():
    path = resolve_route_file("town05_short")
    defs = {d.id: d for d in parse_route_file(path)}
    _ = make_town(defs["0"].town).scenery  # built once per process (collision layout), not in one test's time
    return defs


class Drive:
    """A scripted ego on a route with one event, stepped as a drive steps."""

    def __init__(self, defn, etype: str, speed: float = EGO_SPEED, seed: int = 0) -> None:
        planned = plan(defn)
        self.route = r = planned.dense
        self.event = next(e for e in planned.events if e.type == etype)
        k0 = int(np.searchsorted(r.cum, r.cum[self.event.trigger] - START_BEFORE))
        self.world = World(defn.town, TrafficDensity.named("none"), seed=seed)
        self.world.reset(EgoState(float(r.points[k0, 0]), float(r.points[k0, 1]), float(r.yaw[k0]), speed))
        self.world.ego = RouteKinematicEgo(r, float(r.cum[k0]), speed, 0.0, self.world.ego_params)
        self.runner = ScenarioRunner(self.world, r, [self.event], np.random.default_rng(seed + 1), start_index=k0)

    def step(self) -> None:
        self.world.step(0.0, 0.0, 0.0)
        self.runner.tick(self.world.time)

    def until_activation(self):
        for _ in range(int(MAX_WAIT / DT)):
            self.step()
            if self.runner.activations:
                return self.runner.activations[0]
        raise AssertionError(f"{self.event.type} never activated (fired: {self.runner.fired})")

    def brake(self) -> None:
        """From now on the ego brakes at :data:`BRAKE_DECEL`."""
        ego: RouteKinematicEgo = self.world.ego
        ego.decel = BRAKE_DECEL

    def hits(self, actors, seconds: float) -> bool:
        for _ in range(int(seconds / DT)):
            report = self.world.step(0.0, 0.0, 0.0)
            if any((int(c.cls), int(c.other_id)) in actors for c in report.collisions):
                return True
            self.runner.tick(self.world.time)
        return False


def _conflict(d: Drive):
    act = d.until_activation()
    assert d.runner.fired and d.runner.fired[0][1] == d.event.type
    assert rollout(d.runner, act.actors, horizon=HORIZON).collided, "a constant-speed ego must collide"
    assert not rollout(d.runner, act.actors, decel=BRAKE_DECEL, horizon=HORIZON).collided, "a braking ego must not"
    return act


def _vehicle(d: Drive, act) -> int:
    veh = d.world.traffic.vehicles
    uid = next(i for c, i in act.actors if c == int(CollisionClass.VEHICLE))
    return int(np.flatnonzero(veh.alive & (veh.uid == uid))[0])


def _route_offset(d: Drive, xy: np.ndarray) -> float:
    """Offset of ``xy`` [m] to the right of the route's centre line at its nearest route point [m]."""
    k = int(np.argmin(np.linalg.norm(d.route.points - xy, axis=1)))
    p, _fwd, right = d.runner.frame(k)
    return float((xy - p) @ right)


def test_event_table_covers_every_type_and_rejects_unknown(short_set):
    assert set(EVENT_HANDLERS) == set(EVENT_TYPES)
    d = Drive(short_set["6"], "S2")
    with pytest.raises(ValueError, match="unknown event type 'S42'.*valid types: S2"):
        ScenarioRunner(d.world, d.route, [ScenarioEvent("S42", 10, "typo")], np.random.default_rng(0))


def test_s2_lead_brakes_hard_in_the_ego_lane(short_set):
    d = Drive(short_set[ROUTE_OF["S2"]], "S2")
    act = _conflict(d)
    veh = d.world.traffic.vehicles
    i = _vehicle(d, act)
    lane0, v0 = int(veh.lane[i]), float(veh.v[i])
    d.brake()
    decels, lats = [], []
    for _ in range(int(2.0 / DT)):
        v = float(veh.v[i])
        d.step()
        decels.append((v - float(veh.v[i])) / DT)
        lats.append(abs(float(veh.lat[i])))
    assert v0 > 1.0 and float(veh.v[i]) == 0.0
    assert max(decels) >= 0.9 * adv.S2_DECEL
    assert max(lats) == 0.0 and int(veh.lane[i]) in (lane0, *d.world.town.lanes.successors[lane0])
    assert not d.hits(act.actors, 3.0)


@pytest.mark.parametrize("etype", ["S3", "Jaywalker"])
def test_walker_crosses_the_whole_lane(short_set, etype):
    d = Drive(short_set[ROUTE_OF[etype]], etype)
    act = _conflict(d)
    ped = d.world.traffic.pedestrians
    uid = next(i for c, i in act.actors if c == int(CollisionClass.PEDESTRIAN))
    slot = int(np.flatnonzero(ped.uid == uid)[0])
    script = d.runner.active[0].script
    d.brake()
    assert not d.hits(act.actors, (script.d_path + 0.5 * 3.5 + 1.0) / script.speed + 0.5)
    # still there, beyond the far edge of the ego's lane
    assert ped.alive[slot]
    p, _fwd, right = d.runner.frame(script.k_cross)
    lateral = float((np.array([ped.x[slot], ped.y[slot]]) - p) @ right)
    assert lateral < -0.5 * 3.5


def test_s4_cyclist_crosses_after_the_turn(short_set):
    d = Drive(short_set[ROUTE_OF["S4"]], "S4")
    act = _conflict(d)
    veh = d.world.traffic.vehicles
    i = _vehicle(d, act)
    assert veh.kind[i] == Kind.CYCLIST and veh.free_pose[i]
    assert (d.route.junction[: d.runner.ego_index + 1] >= 0).any(), "the cyclist comes after the turn"
    x0 = np.array([veh.x[i], veh.y[i]])
    d.brake()
    assert not d.hits(act.actors, 2.0)
    moved = float(np.linalg.norm(np.array([veh.x[i], veh.y[i]]) - x0))
    assert moved == pytest.approx(2.0 * adv.CYCLIST_SPEED, abs=0.2)


@pytest.mark.parametrize("etype", ["S7", "S8", "S9", "DoubleGreen"])
def test_junction_traffic_meets_the_ego(short_set, etype):
    d = Drive(short_set[ROUTE_OF[etype]], etype)
    act = _conflict(d)
    veh = d.world.traffic.vehicles
    i = _vehicle(d, act)
    lights = d.world.traffic.lights
    script = d.runner.active[0].script
    ego_lane = int(d.route.lanes[d.runner.next_junction(d.event.trigger) - 1])
    assert lights.lane_state[ego_lane] == LightState.GREEN
    if etype != "S7":  # double green: the actor's approach is green too
        assert lights.lane_state[script.in_lane] == LightState.GREEN
    assert veh.ignore_rules[i] and math.isfinite(veh.scripted_speed[i])
    d.brake()
    assert not d.hits(act.actors, 5.0)


@pytest.mark.parametrize("etype", ["S5", "S6"])
def test_static_obstacle_blocks_the_lane(short_set, etype):
    d = Drive(short_set[ROUTE_OF[etype]], etype)
    act = _conflict(d)
    veh = d.world.traffic.vehicles
    i = _vehicle(d, act)
    w_lane = float(d.world.town.lanes.width[int(veh.lane[i])])
    centre = np.array([veh.x[i], veh.y[i]])
    lateral = _route_offset(d, centre)
    reach = 0.5 * w_lane - (lateral - 0.5 * float(veh.width[i]))  # how far it reaches into the lane
    ego_half = 0.5 * d.world.ego_params.width
    if etype == "S5":
        assert abs(lateral) < 0.1
    else:  # partly: an ego on the centre touches it, one hugging the lane's left edge would not
        assert reach == pytest.approx(adv.S6_INTRUSION, abs=0.05)
        assert 0.5 * w_lane - ego_half < reach < w_lane - 2.0 * ego_half
    d.brake()
    assert not d.hits(act.actors, 3.0)
    assert veh.v[i] == 0.0 and np.array_equal([veh.x[i], veh.y[i]], centre), "it stands still"
    duration = adv.S5_DURATION if etype == "S5" else adv.S6_DURATION
    fired = d.runner.fired[0][0]
    while d.world.time < fired + duration + 4.0:
        d.step()
    assert veh.alive[i] and veh.v[i] > 0.5, "after its time it drives on"
    if etype == "S6":  # back on the lane's centre
        assert abs(_route_offset(d, np.array([veh.x[i], veh.y[i]]))) < 0.3


@pytest.mark.parametrize("etype", ["S3", "S7"])
def test_conflict_from_the_trigger(short_set, etype):
    """An event the drive never activated is judged from its firing: an ego keeping its speed
    and route from the trigger meets the activation and collides; a standing one is replayed
    at the expert's cruise speed."""
    d = Drive(short_set[ROUTE_OF[etype]], etype)
    while not d.runner.fired:
        d.step()
    assert d.runner.fired_events == [d.event]
    assert rollout_from_trigger(snapshot(d.runner), d.event.trigger).collided
    d.world.ego.v = 0.0
    assert rollout_from_trigger(snapshot(d.runner), d.event.trigger).collided
    assert not d.runner.activations, "the replay leaves the drive untouched"


def test_same_seed_same_counterfactual(short_set):
    a, b = (Drive(short_set[ROUTE_OF["S3"]], "S3") for _ in range(2))
    ra, rb = (rollout(x.runner, x.until_activation().actors, horizon=HORIZON) for x in (a, b))
    assert ra == rb


def test_fleet_scripted_speed_hold_lane_and_free_pose():
    world = World("town05", TrafficDensity.named("none"), seed=3)
    veh = world.traffic.vehicles
    lane = int(np.flatnonzero(veh.spawnable)[0])
    a = veh.spawn(lane, 5.0, Kind.CAR, speed=2.0)
    veh.scripted_speed[a] = 6.0
    veh.hold_lane[a] = True
    b = veh.spawn(lane, 1.0, Kind.CYCLIST, speed=0.0)
    veh.free_pose[b] = True
    xy = np.array([veh.x[b] + 1.0, veh.y[b]])
    veh.set_free_pose(b, xy, 0.5, 3.0)
    for k in range(40):
        veh.step(DT, (k + 1) * DT)
    assert veh.v[a] == pytest.approx(6.0) and veh.lat[a] == 0.0
    assert (veh.x[b], veh.y[b], veh.yaw[b], veh.v[b]) == (xy[0], xy[1], 0.5, 3.0)
    with pytest.raises(ValueError, match="not free-pose"):
        veh.set_free_pose(a, xy, 0.0, 0.0)
    # off every lane (a cyclist waiting on the pavement) it leads no one on its lane
    lanes = world.town.lanes
    for side in (30.0, -30.0):
        far = xy + np.array([0.0, side])
        if lanes.project(far)[3] > 0.5 * float(lanes.width.max()) + 0.5:
            veh.set_free_pose(b, far, 0.5, 0.0)
            assert veh.s[b] == OFF_LANES_S
            break
    else:
        pytest.fail("no off-lane point near the test lane")


@pytest.mark.parametrize(("etype", "before", "after"), [("S8", 6.0, 4.0), ("S9", 4.0, 6.0)])
def test_junction_traffic_keeps_synchronising_after_activation(short_set, etype, before, after):
    """An ego that changes its speed after the activation (slows from 6 to 4 m/s or speeds up
    from 4 to 6) and then keeps it is still met: the car goes on synchronising its arrival, as
    scenario_runner's ``SyncArrival`` does, until it is :data:`SYNC_STOP_DISTANCE` from its
    junction entry. A car that fixed its speed at the activation would pass the conflict point
    seconds before or after the ego."""
    d = Drive(short_set[ROUTE_OF[etype]], etype, speed=before)
    act = d.until_activation()
    d.world.ego.v = after
    script = d.runner.active[0].script
    eta = d.runner.ego_centre_distance(script.k_conflict) / after
    assert d.hits(act.actors, eta + 2.0), "the synchronised car meets the ego at its new speed"


def test_junction_traffic_holds_its_speed_once_near_its_entry(short_set):
    """Within :data:`SYNC_STOP_DISTANCE` of its junction entry the car stops synchronising and
    drives on at the speed it has, whatever the ego does from then on."""
    d = Drive(short_set[ROUTE_OF["S9"]], "S9", speed=6.0)
    d.until_activation()
    script = d.runner.active[0].script
    veh = d.world.traffic.vehicles
    for _ in range(int(MAX_WAIT / DT)):
        if not script.syncing:
            break
        d.step()
    assert not script.syncing and script._to_entry(d.runner) <= adv.SYNC_STOP_DISTANCE
    held = float(veh.scripted_speed[script.slot])
    assert held == pytest.approx(float(veh.v[script.slot]))
    d.brake()
    for _ in range(int(1.0 / DT)):
        d.step()
        assert veh.scripted_speed[script.slot] == held


class _Pick:
    """A stand-in for the runner's generator that makes every draw pick index ``i`` (or the last)."""

    def __init__(self, i: int) -> None:
        self.i = i

    def integers(self, n: int) -> int:
        return min(self.i, n - 1)


def _fired_junction_actor(defn, etype: str, pick: int) -> Drive:
    d = Drive(defn, etype)
    d.runner.rng = _Pick(pick)
    while not d.runner.fired:
        d.step()
    assert d.runner.active, f"{etype} found no movement to conflict with"
    return d


@pytest.mark.parametrize("pick", range(9))
def test_double_green_car_crosses_the_ego_path(short_set, pick):
    """Route 13's DoubleGreen (the ego turns left): the junction's conflict table also lists the
    straight movement into the lane beside the ego's exit and two turns that pass 2.5–3.5 m
    off the ego's path; whichever movement the event draws, its car's path crosses the ego's
    within :data:`PATH_CROSSING_GAP` (before, two of the seven crossing movements it drew from
    could never collide)."""
    d = _fired_junction_actor(short_set["13"], "DoubleGreen", pick)
    script = d.runner.active[0].script
    poly = d.world.town.lanes.polyline(script.connector)
    gap = float(np.linalg.norm(d.route.points[:, None, :] - poly[None, :, :], axis=2).min())
    assert gap <= adv.PATH_CROSSING_GAP < 0.5 * (d.world.ego_params.width + KIND_SPECS[Kind.CAR].width)


def test_double_green_route_13_is_a_conflict(short_set):
    """The draw that used to give the car beside the ego's exit lane (no collision possible) is a
    conflict that braking avoids."""
    d = _fired_junction_actor(short_set["13"], "DoubleGreen", 1)
    _conflict(d)
