"""Background traffic: rule-following over 5 simulated minutes, determinism, input checks."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.actors.collision import CollisionClass, overlapping_pairs
from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.actors.pedestrians import PedState
from letfuser_bench.envs.actors.traffic import TrafficDensity
from letfuser_bench.envs.simulation import World
from letfuser_bench.envs.world.network import STOP
from letfuser_bench.envs.world.signals import LightState, WalkState
from letfuser_bench.envs.world.town import make_town


def _world(seed: int = 0, town: str = "town05", density: TrafficDensity | None = None) -> World:
    w = World(town, density, seed=seed)
    b = w.town.bounds
    # a parked ego in the middle of the grid, off the lanes
    w.reset(EgoState(0.5 * (b[0] + b[2]) + 40.0, 0.5 * (b[1] + b[3]) + 40.0, 0.0, 0.0))
    return w


def _five_minutes_drive() -> dict:
    """Run 1WN traffic in town05 for 5 simulated minutes, collecting rule checks."""
    w = _world(seed=7)
    town = w.town
    ped = w.traffic.pedestrians
    veh = w.traffic.vehicles
    lights = w.traffic.lights
    sw = town.sidewalks
    cw_junction = np.array([c.junction for c in sw.crosswalks])
    cw_signal = np.array([c.signalised for c in sw.crosswalks])
    stats = {"npc_pairs": 0, "ped_hits": 0, "walk_violations": 0, "road_violations": 0, "stuck": 0,
             "max_vehicles": 0, "ped_crossings": 0}
    stopped_for = {}
    for k in range(6000):
        w.step(0.0, 0.0, 1.0)
        fp = w.actor_footprints()
        pairs = overlapping_pairs(fp)
        if len(pairs):
            cls = fp.cls[pairs]
            stats["npc_pairs"] += int(np.sum((cls[:, 0] == CollisionClass.VEHICLE)
                                             & (cls[:, 1] == CollisionClass.VEHICLE)))
            stats["ped_hits"] += int(np.sum(cls[:, 0] != cls[:, 1]))
        idx = ped.active
        crossing = idx[ped.state[idx] == PedState.CROSS]
        stats["ped_crossings"] += crossing.size
        if crossing.size:
            cw = ped.cw[crossing]
            sig = cw_signal[cw]
            ws = lights.walk_state[cw_junction[cw]]
            stats["walk_violations"] += int(np.sum(sig & (ws == WalkState.DONT_WALK)))
        if k % 20 == 0:
            for i in idx[ped.state[idx] != PedState.CROSS]:
                lane, s, lat, dist = town.lanes.project(np.array([ped.x[i], ped.y[i]]))
                if lane >= 0 and dist < 0.5 * town.lanes.width[lane] - 0.2:
                    stats["road_violations"] += 1
        vidx = veh.active
        stats["max_vehicles"] = max(stats["max_vehicles"], vidx.size)
        for i in vidx:
            u = int(veh.uid[i])
            stopped_for[u] = stopped_for.get(u, 0) + 1 if veh.v[i] < 0.1 else 0
            if stopped_for[u] > 150 * 20:
                stats["stuck"] += 1
    stats["crossings"] = list(veh.line_crossings)
    stats["stop_lanes"] = {l for l in range(town.lanes.n) if veh.stop_kind[l] == STOP}
    return stats


_five_minutes_drive.background_for_fixture = "five_minutes"  # driven beside the tests (tests/envs/conftest.py)


@pytest.fixture(scope="module")
def five_minutes(background_drives) -> dict:
    """The rule checks of 5 simulated minutes of 1WN traffic in town05 (:func:`_five_minutes_drive`)."""
    return background_drives.result("five_minutes", _five_minutes_drive)


def test_no_npc_runs_a_red_light(five_minutes: dict) -> None:
    crossings = five_minutes["crossings"]
    assert len(crossings) > 100, "traffic should flow through junctions"
    assert not [c for c in crossings if c[3] == LightState.RED]


def test_npcs_stop_at_stop_signs(five_minutes: dict) -> None:
    at_signs = [c for c in five_minutes["crossings"] if c[2] in five_minutes["stop_lanes"]]
    assert at_signs
    assert all(c[4] for c in at_signs)


def test_no_npc_collisions(five_minutes: dict) -> None:
    assert five_minutes["max_vehicles"] >= 40
    assert five_minutes["npc_pairs"] == 0
    assert five_minutes["ped_hits"] == 0


def test_pedestrians_follow_their_phase_and_stay_off_roads(five_minutes: dict) -> None:
    assert five_minutes["ped_crossings"] > 0
    assert five_minutes["walk_violations"] == 0
    assert five_minutes["road_violations"] == 0


def test_no_gridlock(five_minutes: dict) -> None:
    assert five_minutes["stuck"] == 0


def _trajectory(seed: int, steps: int = 200) -> np.ndarray:
    w = _world(seed)
    out = []
    for _ in range(steps):
        w.step(0.0, 0.0, 1.0)
        v = w.traffic.vehicles
        idx = v.active
        out.append(np.concatenate([v.uid[idx], v.x[idx], v.y[idx],
                                   w.traffic.pedestrians.x[w.traffic.pedestrians.active]]))
    return np.concatenate(out)


def test_same_seed_same_trajectories_other_seed_differs() -> None:
    a = _trajectory(3)
    make_town("town01")  # another town built in between changes nothing
    _world(5, town="town01").step(0.0, 0.0, 1.0)
    b = _trajectory(3)
    c = _trajectory(4)
    assert np.array_equal(a, b)
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_density_is_held_near_the_ego() -> None:
    d = TrafficDensity(vehicles=20, cyclists=4, pedestrians=10, radius=120.0)
    w = _world(1, density=d)
    v = w.traffic.vehicles
    from letfuser_bench.envs.actors.kinds import Kind
    idx = v.active
    assert np.sum(v.kind[idx] != Kind.CYCLIST) == 20
    assert np.sum(v.kind[idx] == Kind.CYCLIST) == 4
    assert w.traffic.pedestrians.active.size == 10
    assert np.all(v.lat_bias[idx][v.kind[idx] == Kind.CYCLIST] > 0.5), "cyclists keep to the right edge"


def test_bad_inputs_get_clear_errors() -> None:
    with pytest.raises(ValueError, match="vehicles"):
        TrafficDensity(vehicles=-1)
    with pytest.raises(ValueError, match="radius"):
        TrafficDensity(radius=0.0)
    with pytest.raises(ValueError, match="unknown traffic density"):
        TrafficDensity.named("crowded")
    with pytest.raises(TypeError, match="seed"):
        World("town05", seed="7")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="seed"):
        World("town05", seed=-1)
    with pytest.raises(TypeError, match="density"):
        World("town05", density=40)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="valid towns"):
        World("springfield")
