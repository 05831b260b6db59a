"""The highway-env network is the source of the lane geometry, and the LaneTable agrees with it."""
from __future__ import annotations

import numpy as np
import pytest
from highway_env.road.road import RoadNetwork

from letfuser_bench.envs.world.lanes import LaneInfo, LaneTable, SampledLane, resample_polyline
from letfuser_bench.envs.world.network import TownRoadNetwork
from letfuser_bench.envs.world.town import TOWN_NAMES, make_town


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_table_is_compiled_from_the_network_lanes(name: str) -> None:
    """Positions, headings, widths and lengths at sampled s along every lane agree exactly."""
    town = make_town(name)
    net, table = town.graph.network, town.lanes
    assert isinstance(net, TownRoadNetwork) and net.table is table
    assert len(net.lanes_list()) == table.n == len(net.lane_indices)
    rng = np.random.default_rng(0)
    for lane_id, index in enumerate(net.lane_indices):
        lane = net.get_lane(index)
        assert isinstance(lane, SampledLane)
        assert table.hl_lanes[lane_id] is lane
        assert table.infos[lane_id].index == index
        assert lane.length == table.length[lane_id]
        assert lane.width_at(0.0) == table.width[lane_id] == table.infos[lane_id].width
        assert lane.speed_limit == table.speed_limit[lane_id]
        s = np.concatenate([[0.0, lane.length], rng.uniform(0.0, lane.length, 6), [-1.0, lane.length + 1.0]])
        lat = rng.uniform(-2.0, 2.0, s.size)
        ids = np.full(s.size, lane_id)
        pos_t, head_t = table.pose(ids, s, lat)
        for k in range(s.size):
            assert np.array_equal(lane.position(s[k], lat[k]), pos_t[k])
            assert lane.heading_at(s[k]) == head_t[k]
        np.testing.assert_array_equal(lane.position(s, lat), table.position(ids, s, lat))


def test_local_coordinates_invert_position() -> None:
    town = make_town("town05")
    rng = np.random.default_rng(1)
    lanes = town.graph.network.lanes_by_id()
    for lane_id in rng.choice(len(lanes), 40, replace=False):
        lane = lanes[lane_id]
        for s in rng.uniform(0.5, lane.length - 0.5, 3):
            lat = float(rng.uniform(-1.0, 1.0))
            s_back, lat_back = lane.local_coordinates(lane.position(s, lat))
            assert s_back == pytest.approx(s, abs=0.05) and lat_back == pytest.approx(lat, abs=0.05)
        # off the ends, the end segments extend (as highway-env's straight lanes do)
        before = lane.position(0.0, 0.0) - 3.0 * np.array([np.cos(lane.heading_at(0.0)), np.sin(lane.heading_at(0.0))])
        assert lane.local_coordinates(before)[0] == pytest.approx(-3.0, abs=1e-9)
        h = lane.heading_at(lane.length)
        after = lane.position(lane.length, 0.0) + 2.0 * np.array([np.cos(h), np.sin(h)])
        assert lane.local_coordinates(after)[0] == pytest.approx(lane.length + 2.0, abs=1e-9)


def test_highway_env_topology() -> None:
    """Carriageway lanes are parallel lanes of one road, numbered from the left; connectors
    lead from a carriageway's end node to the next one's start node."""
    town = make_town("town05")
    net, table = town.graph.network, town.lanes
    for street in town.graph.streets:
        for lanes in (street.lanes_ab, street.lanes_ba):
            if not lanes:
                continue
            roads = {table.infos[k].index[:2] for k in lanes}
            assert len(roads) == 1
            assert [table.infos[k].index[2] for k in lanes] == list(range(len(lanes)))
            assert net.all_side_lanes(table.infos[lanes[0]].index) == [table.infos[k].index for k in lanes]
    for lane_id in range(table.n):
        for nxt in table.successors[lane_id]:
            a, b = table.infos[lane_id].index, table.infos[nxt].index
            assert RoadNetwork.is_leading_to_road(a, b)


def test_closest_lane_index_uses_the_table() -> None:
    town = make_town("town05")
    net, table = town.graph.network, town.lanes
    rng = np.random.default_rng(2)
    for lane_id in rng.choice(table.n, 30, replace=False):
        p = table.position(np.array([lane_id]), np.array([0.5 * table.length[lane_id]]))[0]
        h = float(table.heading(np.array([lane_id]), np.array([0.5 * table.length[lane_id]]))[0])
        found = net.get_closest_lane_index(p, h)
        assert net.get_lane(found).distance(p) < 1e-6


def test_constructor_and_from_lanes_agree() -> None:
    """The polyline constructor (kept for direct users) is the same compile path."""
    polys = [np.column_stack([np.linspace(0, 30, 7), np.zeros(7)]),
             np.column_stack([30 + 10 * np.sin(np.linspace(0, 1.5, 20)), 10 - 10 * np.cos(np.linspace(0, 1.5, 20))])]
    infos = [LaneInfo(("a", "b", 0), 0, -1, "follow", 3.5, 10.0, 0, 1),
             LaneInfo(("b", "c", 0), 1, -1, "follow", 3.0, 8.0, 0, 1)]
    t1 = LaneTable(polys, infos, [[1], []], [-1, -1], [-1, -1], ds=0.5)
    lanes = [SampledLane(resample_polyline(p, 0.5), 0.5, width=i.width) for p, i in zip(polys, infos)]
    t2 = LaneTable.from_lanes(lanes, infos, [[1], []], [-1, -1], [-1, -1])
    for attr in ("points", "heading_samples", "length", "offset", "count", "s_of_sample", "width"):
        np.testing.assert_array_equal(getattr(t1, attr), getattr(t2, attr))
    with pytest.raises(ValueError, match="sample spacing"):
        LaneTable.from_lanes([SampledLane(resample_polyline(polys[0], 0.5), 0.5),
                              SampledLane(resample_polyline(polys[1], 1.0), 1.0)], infos, [[1], []], [-1, -1], [-1, -1])
    with pytest.raises(ValueError, match="samples"):
        SampledLane(np.zeros((1, 2)), 0.5)
