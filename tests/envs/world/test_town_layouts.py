"""Layouts beyond the grid: roundabouts, curved and diagonal streets, blocks found from the road
surface; the evaluation town's geometry stays as it is."""
from __future__ import annotations

import dataclasses
import hashlib
import math

import numpy as np
import pytest

from letfuser_bench.envs.world.network import MERGE, TURN_LATERAL_ACCEL, build_road_graph
from letfuser_bench.envs.world.scenery import _inside_polygon, triangulate_polygon
from letfuser_bench.envs.world.sidewalks import build_sidewalks
from letfuser_bench.envs.world.town import EVAL_TOWN, TRAIN_TOWNS, make_town
from letfuser_bench.envs.world.town_specs import (
    RING_KIND,
    ROUNDABOUT,
    TOWN_SPECS,
    curve_min_radius,
    roundabout_centre,
    town_plan,
)

#: SHA-256 of town05's lanes, junction topology, sidewalks and static objects (see _geometry_digest);
#: the evaluation town must not change: a new value here means every town05 result is void
TOWN05_GEOMETRY_SHA256 = "55b8fc23a0ccbfba3b9d93b1d0a16c3b4e56cd800ab342d7810d6e2772310233"


def _geometry_digest(name: str) -> str:
    town = make_town(name)
    h = hashlib.sha256()
    L = town.lanes
    for a in (L.points, L.length, L.width, L.speed_limit, L.junction, L.street, L.succ_table, L.left, L.right):
        h.update(np.ascontiguousarray(a).tobytes())
    for j in town.graph.junctions:
        h.update(repr((j.name, j.kind, sorted((c, sorted(o)) for c, o in j.conflicts.items()))).encode())
    for b in town.sidewalks.blocks:
        h.update(np.ascontiguousarray(b.outline).tobytes())
        h.update(np.ascontiguousarray(b.walk_loop).tobytes())
        h.update(np.ascontiguousarray(b.inner).tobytes())
    for c in town.sidewalks.crosswalks:
        h.update(np.ascontiguousarray(c.ends).tobytes())
        h.update(repr(sorted(c.lane_crossings.items())).encode())
    for o in town.scenery.objects:
        h.update(repr(dataclasses.astuple(o)).encode())
    return h.hexdigest()


def test_the_evaluation_town_keeps_its_geometry() -> None:
    assert EVAL_TOWN == "town05" and not TOWN_SPECS[EVAL_TOWN].irregular
    assert _geometry_digest(EVAL_TOWN) == TOWN05_GEOMETRY_SHA256


def test_at_least_two_training_towns_leave_the_grid() -> None:
    irregular = [n for n in TRAIN_TOWNS if TOWN_SPECS[n].irregular]
    assert len(irregular) >= 2
    assert any(TOWN_SPECS[n].roundabouts for n in irregular)
    assert any(TOWN_SPECS[n].diagonals for n in irregular)
    assert any(TOWN_SPECS[n].curves for n in irregular)


def _ring_lanes(town, centre: np.ndarray) -> list[int]:
    L, g = town.lanes, town.graph
    return [i for i in range(L.n) if L.street[i] >= 0 and g.streets[L.street[i]].plan.kind == RING_KIND
            and np.linalg.norm(L.polyline(i).mean(0) - centre) < 2.0 * town.spec.roundabout_radius]


@pytest.mark.parametrize("name", [n for n in TRAIN_TOWNS if TOWN_SPECS[n].roundabouts])
def test_roundabout_is_a_one_way_ring_traversable_in_its_direction(name: str) -> None:
    town = make_town(name)
    L, g = town.lanes, town.graph
    for ij in town.spec.roundabouts:
        c = np.array(roundabout_centre(town.spec, ij))
        ring = set(_ring_lanes(town, c))
        assert len(ring) >= 6
        # going round: ring lane → connector → next ring lane, back to the start after one turn
        start = min(ring)
        lane, swept = start, 0.0
        for _ in range(len(ring)):
            on = [c for c in L.successors[lane] if any(t in ring for t in L.successors[c])]
            assert len(on) == 1, f"lane {lane} does not continue round the ring"
            for part in (lane, on[0]):
                rel = L.polyline(part) - c
                phi = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
                assert np.all(np.diff(phi) < 1e-9), "the ring runs counter-clockwise seen from above (φ falls)"
                assert np.all(np.abs(np.linalg.norm(rel, axis=1) - town.spec.roundabout_radius) < 1.5)
                swept += phi[-1] - phi[0]
            lane = next(t for t in L.successors[on[0]] if t in ring)
            if lane == start:
                break
        assert lane == start and swept == pytest.approx(-2.0 * math.pi, abs=0.2)
        # entries yield as on-ramps do: they end at merge nodes, as one-way 'ramp' streets
        r = town.spec.roundabout_radius
        merges = [j for j in g.junctions if j.kind == MERGE and np.linalg.norm(j.pos - c) < 1.5 * r]
        assert len(merges) == 4
        for j in merges:
            kinds = sorted(g.streets[g.street_index[a.street]].plan.kind for a in j.arms)
            assert kinds == ["ramp", RING_KIND, RING_KIND]
        # every approach reaches every other approach (and its own, turning back) through the ring
        approaches = [st for st in g.streets if st.plan.kind in ("minor", "arterial")
                      and (st.plan.a.startswith(ROUNDABOUT) or st.plan.b.startswith(ROUNDABOUT))]
        assert len(approaches) == 4
        local = {i for i in range(L.n) if np.linalg.norm(L.polyline(i) - c, axis=1).min() < 2.5 * r}
        approach_lanes = {x for st in approaches for x in st.lanes_ab + st.lanes_ba}
        for a in approaches:
            lane_in = (a.lanes_ab if a.plan.b.startswith(ROUNDABOUT) else a.lanes_ba)[0]
            seen, todo = {lane_in}, [lane_in]
            while todo:
                for v in L.successors[todo.pop()]:
                    if v in local and v not in seen:
                        seen.add(v)
                        if v not in approach_lanes:  # stop where the path leaves the roundabout
                            todo.append(v)
            for b in approaches:
                lane_out = (b.lanes_ba if b.plan.b.startswith(ROUNDABOUT) else b.lanes_ab)[0]
                assert lane_out in seen, f"{a.plan.id} does not reach {b.plan.id} round the ring"
            assert ring <= seen


@pytest.mark.parametrize("name", [n for n in TRAIN_TOWNS if TOWN_SPECS[n].curves])
def test_curved_streets_bend_with_straight_ends_and_a_safe_speed(name: str) -> None:
    town = make_town(name)
    L, g = town.lanes, town.graph
    for sid, amplitude in town.spec.curves:
        st = g.streets[g.street_index[sid]]
        for lane in st.lanes_ab + st.lanes_ba:
            h = np.unwrap(L.heading_samples[L.offset[lane]: L.offset[lane] + L.count[lane]])
            swing = np.abs(h - h[0]).max()
            assert swing > math.radians(8.0), f"{sid} lane {lane} does not bend"
            assert abs(h[-1] - h[0]) < math.radians(1.0)  # both ends keep the grid direction
            assert math.remainder(h[0], math.pi / 2) == pytest.approx(0.0, abs=math.radians(1.0))
            # curvature (over 2 m: the samples' headings step at the centreline points): the heading
            # turns along most of the lane, never tighter than the bump's radius allows
            k = np.abs(np.convolve(np.diff(h) / L.ds, np.ones(4) / 4.0, mode="valid"))
            assert k.max() < 1.0 / (_curve_min(town, st, amplitude) - town.spec.lane_width)
            assert (k > 1.0 / 400.0).sum() * L.ds > 0.3 * L.length[lane]
        lateral = np.abs((st.centerline - st.centerline[0]) @ np.array([-np.sin(h[0]), np.cos(h[0])]))
        assert lateral.max() == pytest.approx(abs(amplitude), abs=0.5)
        assert st.plan.speed_limit ** 2 <= TURN_LATERAL_ACCEL * _curve_min(town, st, amplitude) + 1e-9


def _curve_min(town, street, amplitude: float) -> float:
    """The smallest centreline radius [m] of a curved street, from its end nodes' distance."""
    pa, pb = (town.graph.junctions[town.graph.node_index[x]].pos for x in (street.plan.a, street.plan.b))
    return curve_min_radius(float(np.linalg.norm(pb - pa)), amplitude)


@pytest.mark.parametrize("name", [n for n in TRAIN_TOWNS if TOWN_SPECS[n].diagonals])
def test_diagonal_streets_cross_blocks_into_triangles(name: str) -> None:
    town = make_town(name)
    g, spec = town.graph, town.spec
    diagonals = [st for st in g.streets if st.plan.id.startswith("D")]
    assert len(diagonals) == len(spec.diagonals)
    for st in diagonals:
        d = st.centerline[-1] - st.centerline[0]
        angle = math.degrees(math.atan2(abs(d[1]), abs(d[0])))
        assert 20.0 < angle < 70.0
        for node in (st.plan.a, st.plan.b):
            j = g.junctions[g.node_index[node]]
            assert j.is_intersection and len(j.arms) >= 4
            # traffic turns onto and off the diagonal
            arm = next(k for k, a in enumerate(j.arms) if a.street == st.plan.id)
            assert any(b == arm for _, b, _ in j.movement_of.values())
            assert any(a == arm for a, _, _ in j.movement_of.values())
    # each diagonal halves its block: two more blocks than the grid, three-cornered ones among them
    assert len(town.sidewalks.blocks) == (spec.n_cols - 1) * (spec.n_rows - 1) + len(spec.diagonals)


@pytest.mark.parametrize("name", [n for n in TRAIN_TOWNS if TOWN_SPECS[n].irregular])
def test_found_blocks_lie_off_the_road_with_sidewalks_and_crosswalks(name: str) -> None:
    town = make_town(name)
    L = town.lanes
    sw = town.sidewalks
    assert sw.blocks and all(b.frontage is not None for b in sw.blocks)
    for b in sw.blocks:
        # no lane sample inside a block's kerb (lanes are half a lane width from the road edge)
        near = L.points[np.all(np.abs(L.points - b.outline.mean(0)) < np.ptp(b.outline, axis=0), axis=1)]
        assert not _inside_polygon(b.outline, near).any()
        assert _inside_polygon(b.outline, b.walk_loop).all() and _inside_polygon(b.outline, b.inner).all()
        assert b.loop_length > 100.0
    # every junction has crosswalks; a four-way crossing of grid streets has all four (only arms
    # with a block on both sides have one: not along the town's edge, nor across acute corners)
    for j in town.graph.junctions:
        if not (j.is_intersection and j.crosswalks):
            continue
        n = sum(cw.junction == j.id for cw in sw.crosswalks)
        if all(a.street[0] in "HVC" for a in j.arms):
            assert n >= 1, j.name
            if len(j.arms) == 4:
                assert n == 4, j.name
    for cw in sw.crosswalks:
        assert cw.lane_crossings


def test_found_blocks_are_deterministic() -> None:
    spec = TOWN_SPECS["town02"]
    g1, g2 = build_road_graph(*town_plan(spec)), build_road_graph(*town_plan(spec))
    s1, s2 = build_sidewalks(spec, g1), build_sidewalks(spec, g2)
    assert [b.outline.tobytes() for b in s1.blocks] == [b.outline.tobytes() for b in s2.blocks]


def test_triangulation_covers_a_concave_polygon() -> None:
    # an L shape, both orientations
    poly = np.array([[0, 0], [10, 0], [10, 4], [4, 4], [4, 10], [0, 10]], np.float64)
    for p in (poly, poly[::-1]):
        tris = triangulate_polygon(p)
        assert tris.shape == (len(p) - 2, 3)
        a, b, c = p[tris[:, 0]], p[tris[:, 1]], p[tris[:, 2]]
        area = 0.5 * np.abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
        assert area.sum() == pytest.approx(64.0)
        assert _inside_polygon(p, (a + b + c) / 3.0).all()


def test_bad_layout_features_name_the_problem() -> None:
    base = TOWN_SPECS["town06"]
    with pytest.raises(ValueError, match="not a straight one-lane street"):
        town_plan(dataclasses.replace(base, roundabouts=((2, 1),), diagonals=(), curves=()))
    with pytest.raises(ValueError, match="no grid street 'H9_9'"):
        town_plan(dataclasses.replace(base, curves=(("H9_9", 5.0),)))
    with pytest.raises(ValueError, match="not opposite corners"):
        town_plan(dataclasses.replace(base, diagonals=(((1, 1), (3, 2)),)))
    with pytest.raises(ValueError, match="bends too tightly"):
        town_plan(dataclasses.replace(base, curves=(("H0_1", 100.0),)))
