"""Route files: shipped sets, densification, commands, global plan, parser errors."""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from envs.world.routing import CHANGELANELEFT, CHANGELANERIGHT, LANEFOLLOW, LEFT, RIGHT, STRAIGHT, downsample_indices
from envs.world.town import make_town
from letfuser_bench.evaluator import global_plans
from letfuser_bench.routes import RouteFileError, load_route_set, parse_route_file, plan


@pytest.fixture(scope="module")
def short():
    return load_route_set("short")[1]


def _junctions(p) -> int:
    j = p.dense.junction
    return int(np.sum((j[1:] >= 0) & (j[:-1] < 0)))


def test_shipped_sets_have_the_asked_shape(short) -> None:
    assert len(short) == 32
    assert all(100 <= p.dense.length <= 500 for p in short)
    assert 2.0 <= np.mean([_junctions(p) for p in short]) <= 4.0
    moves = Counter(make_town("town05").lanes.movement[int(l)] for p in short for l in np.unique(p.dense.lanes)
                    if make_town("town05").lanes.junction[int(l)] >= 0)
    assert moves["left"] > 5 and moves["right"] > 5 and moves["straight"] > 5
    long = load_route_set("long")[1]
    assert len(long) == 10 and all(1000 <= p.dense.length <= 2000 for p in long)
    assert np.mean([_junctions(p) for p in long]) >= 7
    town = make_town("town05")
    highway = [p for p in long if any(town.graph.streets[town.lanes.street[int(l)]].plan.kind == "highway"
                                      for l in np.unique(p.dense.lanes) if town.lanes.street[int(l)] >= 0)]
    assert len(highway) >= 3
    smoke = load_route_set("smoke")[1]
    assert len(smoke) == 3 and all(p.dense.length <= 150 for p in smoke)
    # every route carries 1WA triggers
    assert all(p.events for p in short)


def test_training_sets_are_on_training_towns() -> None:
    for name in ("train_town01", "train_town02", "train_town03", "train_town04", "train_town06"):
        _, routes = load_route_set(name)
        assert len(routes) >= 30
        assert all(p.town == name.split("_")[1] for p in routes)


def test_dense_route_is_1m_with_commands(short) -> None:
    p = short[0]
    d = np.linalg.norm(np.diff(p.dense.points, axis=0), axis=1)
    assert np.allclose(d[:-1], 1.0, atol=1e-6)
    opts = set(np.unique(np.concatenate([q.dense.options for q in short])).tolist())
    assert {LEFT, RIGHT, STRAIGHT, LANEFOLLOW} <= opts
    # junction points carry the turn, streets LANEFOLLOW (or lane changes)
    for q in short:
        inside = q.dense.junction >= 0
        assert set(q.dense.options[inside]) <= {LEFT, RIGHT, STRAIGHT}
        assert set(q.dense.options[~inside]) <= {LANEFOLLOW, CHANGELANELEFT, CHANGELANERIGHT, LEFT, RIGHT, STRAIGHT}


def test_global_plan_is_downsampled_keeping_command_changes(short) -> None:
    p = short[3].dense
    ids = downsample_indices(p)
    assert ids[0] == 0 and ids[-1] == len(p) - 1
    gaps = np.diff(p.cum[ids])
    assert gaps.max() <= 52.0
    for k in range(1, len(p)):
        if p.options[k] != p.options[k - 1] and p.options[k - 1] not in (CHANGELANELEFT, CHANGELANERIGHT):
            assert k in ids
    gps, world = global_plans(p)
    assert len(gps) == len(world) == len(ids)
    assert set(gps[0][0]) == {"lat", "lon", "z"}
    # GPS increases northwards (−y) as CARLA's Mercator does
    north = [g for g, _ in gps]
    ys = [w.location.y for w, _ in world]
    assert (north[1]["lat"] - north[0]["lat"]) * (ys[1] - ys[0]) <= 0


def _write(tmp: Path, body: str) -> Path:
    f = tmp / "r.xml"
    f.write_text(body)
    return f


GOOD_WP = '<waypoint x="111.75" y="322.58" z="0"/><waypoint x="111.75" y="250.0" z="0"/>'


@pytest.mark.parametrize("body, needle", [
    ('<routes><route id="0" town="Town99">' + GOOD_WP + '</route></routes>', "unknown town"),
    ('<routes><route id="0" town="Town05"><waypoint x="108.25" y="322.58"/></route></routes>', "at least 2"),
    ('<routes><route id="0" town="Town05"><waypoint x="55" y="55"/><waypoint x="108.25" y="250"/></route></routes>',
     "from the nearest lane"),
    ('<routes><route id="0" town="Town05">' + GOOD_WP +
     '<scenarios><scenario name="a" type="S42"><trigger_point x="111.75" y="300"/></scenario></scenarios></route></routes>',
     "unknown scenario type"),
    ('<routes><route id="0" town="Town05">' + GOOD_WP +
     '<scenarios><scenario name="a" type="S2"><trigger_point x="400" y="300"/></scenario></scenarios></route></routes>',
     "from the route"),
    ('<routes><route id="0" town="Town05"><waypoint x="1" y=/></route></routes>', "malformed XML"),
    ('<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;">]><routes>&lol2;</routes>',
     "entity"),
    ('<routes><route id="0" town="Town05"><waypoint x="abc" y="2"/><waypoint x="1" y="2"/></route></routes>',
     "not a number"),
])
def test_parser_errors_name_file_route_and_problem(tmp_path: Path, body: str, needle: str) -> None:
    f = _write(tmp_path, body)
    with pytest.raises(RouteFileError) as e:
        for d in parse_route_file(f):
            plan(d, f)
    msg = str(e.value)
    assert needle in msg and str(f) in msg
    if "route" in body and "DOCTYPE" not in body and "malformed" not in needle:
        assert "route 0" in msg


def test_scenario_aliases_and_trigger_placement(tmp_path: Path) -> None:
    f = _write(tmp_path, '<routes><route id="7" town="Town05">' + GOOD_WP +
               '<scenarios><scenario name="lead" type="Scenario2"><trigger_point x="111.75" y="300" z="0"/>'
               '</scenario></scenarios></route></routes>')
    (d,) = parse_route_file(f)
    p = plan(d, f)
    assert p.events[0].type == "S2"
    assert np.linalg.norm(p.dense.points[p.events[0].trigger] - [111.75, 300.0]) < 1.0
