"""Towns: layout requirements, connectivity, determinism, static geometry."""
from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from letfuser_bench.envs.world.network import DIVERGE, MERGE, SIGNAL, STOP, build_road_graph
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.sidewalks import build_sidewalks
from letfuser_bench.envs.world.town import EVAL_TOWN, TOWN_NAMES, TRAIN_TOWNS, make_town
from letfuser_bench.envs.world.town_specs import TOWN_SPECS, town_plan


def test_unknown_town_lists_valid_names() -> None:
    with pytest.raises(ValueError) as e:
        make_town("town99")
    for name in TOWN_NAMES:
        assert name in str(e.value)
    with pytest.raises(ValueError):
        make_town(5)  # type: ignore[arg-type]


def test_town05_layout_meets_the_spec() -> None:
    town = make_town("town05")
    spec = town.spec
    assert spec.n_cols - 1 >= 3 and spec.n_rows - 1 >= 3
    assert 80 <= spec.block_x <= 150 and 80 <= spec.block_y <= 150
    g = town.graph
    kinds = Counter(j.kind for j in g.junctions)
    four_way_signals = [j for j in g.junctions if j.kind == SIGNAL and len(j.arms) == 4]
    t_junctions = [j for j in g.junctions if j.is_intersection and len(j.arms) == 3]
    assert len([j for j in g.junctions if j.is_intersection]) >= 9
    assert len(four_way_signals) >= 6
    assert t_junctions
    assert kinds[STOP] >= 2
    assert kinds[MERGE] >= 1 and kinds[DIVERGE] >= 1  # on/off ramps
    lanes_per_dir = Counter((s.plan.kind, s.plan.lanes_ab) for s in g.streets)
    assert lanes_per_dir[("arterial", 2)] > 0 and lanes_per_dir[("minor", 1)] > 0
    assert lanes_per_dir[("highway", 2)] > 0
    # turn lanes through every 4-way junction, as lanes vehicles drive
    for j in four_way_signals:
        moves = Counter(m for _, _, m in j.movement_of.values())
        assert moves["left"] >= 4 and moves["right"] >= 4 and moves["straight"] >= 4, j.name
    # the ring highway has curved sections
    L = town.lanes
    highway_lanes = [i for i in range(L.n) if L.street[i] >= 0 and g.streets[L.street[i]].plan.kind == "highway"]
    turning = 0
    for i in highway_lanes:
        h = np.unwrap(L.heading_samples[L.offset[i]: L.offset[i] + L.count[i]])
        turning += abs(h[-1] - h[0]) > np.pi / 4
    assert turning >= 8


def test_training_towns_differ_from_town05() -> None:
    assert len(TRAIN_TOWNS) >= 4 and EVAL_TOWN not in TRAIN_TOWNS
    ref = TOWN_SPECS[EVAL_TOWN]
    for name in TRAIN_TOWNS:
        s = TOWN_SPECS[name]
        layout = (s.n_cols, s.n_rows, s.block_x, s.block_y, s.arterial_lanes, s.arterial_cols, s.arterial_rows)
        assert layout != (ref.n_cols, ref.n_rows, ref.block_x, ref.block_y, ref.arterial_lanes, ref.arterial_cols,
                          ref.arterial_rows)
        assert s.look != ref.look


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_every_lane_is_reachable_and_connected(name: str) -> None:
    L = make_town(name).lanes
    edges: list[set[int]] = [set(L.successors[i]) for i in range(L.n)]
    for i in range(L.n):
        for j in (L.left[i], L.right[i]):
            if j >= 0:
                edges[i].add(int(j))
    for i in range(L.n):
        assert edges[i], f"lane {i} of {name} is a dead end"

    def reach(adj: list[set[int]]) -> set[int]:
        seen, todo = {0}, [0]
        while todo:
            for j in adj[todo.pop()]:
                if j not in seen:
                    seen.add(j)
                    todo.append(j)
        return seen

    back: list[set[int]] = [set() for _ in range(L.n)]
    for i, e in enumerate(edges):
        for j in e:
            back[j].add(i)
    assert len(reach(edges)) == L.n, "some lanes cannot be reached"
    assert len(reach(back)) == L.n, "some lanes cannot reach the rest"
    # consecutive lanes join without gaps
    for i in range(L.n):
        for j in L.successors[i]:
            assert np.linalg.norm(L.polyline(i)[-1] - L.polyline(j)[0]) < 0.05


@pytest.mark.parametrize("name", TOWN_NAMES)
def test_no_lane_overlaps_a_building(name: str) -> None:
    town = make_town(name)
    L = town.lanes
    buildings = [o for o in town.scenery.objects if o.kind == "building"]
    assert buildings
    pts = L.points
    for b in buildings:
        c, s = np.cos(b.yaw), np.sin(b.yaw)
        rel = pts - np.array(b.center)
        along = np.abs(rel @ np.array([c, s]))
        across = np.abs(rel @ np.array([-s, c]))
        inside = (along < 0.5 * b.length + 1.75) & (across < 0.5 * b.width + 1.75)
        assert not inside.any(), f"a lane of {name} runs through a building at {b.center}"


def test_building_is_deterministic_and_isolated() -> None:
    spec = TOWN_SPECS["town05"]
    g1 = build_road_graph(*town_plan(spec))
    make_town("town02")  # building another town must not change this one
    g2 = build_road_graph(*town_plan(spec))
    assert np.array_equal(g1.lanes.points, g2.lanes.points)
    assert [j.conflicts for j in g1.junctions] == [j.conflicts for j in g2.junctions]
    s1, s2 = build_sidewalks(spec, g1), build_sidewalks(spec, g2)
    assert [c.ends.tolist() for c in s1.crosswalks] == [c.ends.tolist() for c in s2.crosswalks]


def test_static_geometry_has_every_object_class() -> None:
    town = make_town("town05")
    kinds = Counter(o.kind for o in town.scenery.objects)
    for k in ("building", "tree", "lamp", "light_pole", "stop_sign", "guard_rail", "fence", "parked_car"):
        assert kinds[k] > 0, k
    tags = set(np.unique(town.mesh.semantic).tolist())
    for t in (Tag.ROAD, Tag.ROADLINE, Tag.SIDEWALK, Tag.BUILDING, Tag.VEGETATION, Tag.TERRAIN, Tag.POLE,
              Tag.TRAFFIC_LIGHT, Tag.TRAFFIC_SIGN, Tag.GUARD_RAIL, Tag.FENCE, Tag.VEHICLE):
        assert int(t) in tags, t.name
    # decals (markings) lie on the road plane, flagged by layer
    decal = town.mesh.layer > 0
    assert decal.any()
    assert np.allclose(town.mesh.vertices[town.mesh.faces[decal]][..., 2], 0.0)
    # crosswalks and stop lines exist at signalised junctions
    assert len(town.sidewalks.crosswalks) >= 20
    # collision footprints come from the same objects
    assert len(town.scenery.collision.fp) == sum(o.collidable for o in town.scenery.objects)


def test_lane_table_pose_and_projection_round_trip() -> None:
    L = make_town("town05").lanes
    rng = np.random.default_rng(0)
    lanes = rng.integers(0, L.n, 50)
    s = rng.uniform(0, 1, 50) * L.length[lanes]
    pos, h = L.pose(lanes, s, 0.3)
    for k in range(50):
        lane, ss, lat, dist = L.project(pos[k], h[k])
        p2 = L.position(np.array([lane]), np.array([ss]), lat)[0]
        assert np.linalg.norm(p2 - pos[k]) < 0.05
        assert abs(dist - 0.3) < 0.05 or lane != lanes[k]
