"""Traffic-light controllers: phases, per-lane state, double green."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.world.network import SIGNAL
from letfuser_bench.envs.world.signals import LightState, SignalTiming, TrafficLights, WalkState
from letfuser_bench.envs.world.town import make_town


@pytest.fixture(scope="module")
def lights() -> TrafficLights:
    return TrafficLights(make_town("town05").graph, np.random.default_rng(3))


def _approach_states(lights: TrafficLights, j: int) -> list[int]:
    return [int(lights.lane_state[a[0]]) for a in lights.approaches_of(j)]


def test_one_approach_green_at_a_time_with_yellow_and_all_red(lights: TrafficLights) -> None:
    j = next(c.junction for c in lights.controllers if len(c.approaches) == 4)
    t = SignalTiming()
    seen = set()
    greens_per_approach = np.zeros(4)
    for k in range(int(lights.controllers[lights.controller_of[j]].cycle / 0.05) + 1):
        lights.update(k * 0.05)
        st = _approach_states(lights, j)
        assert sum(s in (LightState.GREEN, LightState.YELLOW) for s in st) <= 1
        if lights.walk_state[j] != WalkState.DONT_WALK:
            assert all(s == LightState.RED for s in st), "pedestrians walk only when all vehicles have red"
        seen.add(tuple(st))
        greens_per_approach += np.array(st) == LightState.GREEN
    assert all(g * 0.05 == pytest.approx(t.green, abs=0.1) for g in greens_per_approach)
    assert (LightState.RED,) * 4 in seen  # all-red clearance


def test_every_signal_lane_is_governed_and_others_are_off(lights: TrafficLights) -> None:
    g = lights.graph
    governed = set()
    for j in g.junctions:
        if j.kind == SIGNAL:
            for arm in j.arms:
                governed.update(arm.in_lanes)
    lights.update(12.3)
    for lane in range(g.lanes.n):
        state = lights.state_of_lane(lane)
        assert (state != LightState.OFF) == (lane in governed)


def test_double_green_gives_two_conflicting_approaches_green() -> None:
    town = make_town("town05")
    lights = TrafficLights(town.graph, np.random.default_rng(0))
    j = next(c.junction for c in lights.controllers if len(c.approaches) == 4)
    lights.double_green(j, 0, 1, start=5.0, duration=4.0)
    lights.update(6.0)
    st = _approach_states(lights, j)
    assert st[0] == LightState.GREEN and st[1] == LightState.GREEN
    lights.update(9.5)
    st = _approach_states(lights, j)
    assert sum(s == LightState.GREEN for s in st) <= 1
    with pytest.raises(ValueError):
        lights.double_green(j, 0, 0, 0.0, 1.0)


def test_offsets_are_seeded() -> None:
    g = make_town("town05").graph
    a = TrafficLights(g, np.random.default_rng(1))
    b = TrafficLights(g, np.random.default_rng(1))
    c = TrafficLights(g, np.random.default_rng(2))
    assert [x.offset for x in a.controllers] == [x.offset for x in b.controllers]
    assert [x.offset for x in a.controllers] != [x.offset for x in c.controllers]
