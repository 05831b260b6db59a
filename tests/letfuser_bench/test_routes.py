"""Route files: shipped sets, densification, commands, global plan, parser errors."""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from letfuser_bench.envs.world.routing import (
    CHANGELANELEFT,
    CHANGELANERIGHT,
    LANEFOLLOW,
    LEFT,
    RIGHT,
    STRAIGHT,
    downsample_indices,
)
from letfuser_bench.envs.world.town import make_town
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
     '<scenarios><scenario name="a" type="S42"><trigger_point x="111.75" y="300"/></scenario></scenarios>'
     '</route></routes>',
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


@pytest.mark.parametrize("waypoints, keypoint", [
    ('<waypoint x="221.75" y="448.806"/><waypoint x="221.75" y="448.806"/>', 1),    # every keypoint the same
    ('<waypoint x="221.75" y="448.806"/><waypoint x="221.75" y="400"/><waypoint x="221.75" y="400.05"/>', 2),
])
def test_coincident_keypoints_are_refused_naming_route_and_keypoint(tmp_path: Path, waypoints: str,
                                                                    keypoint: int) -> None:
    f = _write(tmp_path, f'<routes><route id="r9" town="Town05">{waypoints}</route></routes>')
    with pytest.raises(RouteFileError) as e:
        parse_route_file(f)
    msg = str(e.value)
    assert str(f) in msg and "route r9" in msg and f"keypoint {keypoint} " in msg and "coincides" in msg


def test_a_loop_back_to_the_first_keypoint_is_not_coincident(tmp_path: Path) -> None:
    f = _write(tmp_path, '<routes><route id="0" town="Town05"><waypoint x="221.75" y="448.806"/>'
                         '<waypoint x="221.75" y="344.626"/><waypoint x="221.75" y="448.806"/></route></routes>')
    (d,) = parse_route_file(f)
    assert d.keypoints.shape == (3, 2)


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-be", "utf-8"])
def test_dtd_and_entities_are_refused_in_every_encoding(tmp_path: Path, encoding: str) -> None:
    header = f'<?xml version="1.0" encoding="{encoding.upper()}"?>'
    body = (header + '<!DOCTYPE r [<!ENTITY a "expanded">]><routes><route id="&a;" town="Town05">'
            '<waypoint x="221.75" y="448.806"/><waypoint x="221.75" y="344.626"/></route></routes>')
    f = tmp_path / "r.xml"
    f.write_bytes(body.encode(encoding) if encoding != "utf-16" else body.encode("utf-16"))
    with pytest.raises(RouteFileError) as e:
        parse_route_file(f)
    # UTF-16 without a byte-order mark cannot be decoded at all: refused before any DTD is read
    assert ("DTD" if encoding != "utf-16-be" else "save it as UTF-8") in str(e.value)
    assert "expanded" not in str(e.value)


def test_external_entities_are_refused(tmp_path: Path) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("s3cret")
    f = _write(tmp_path, f'<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file://{secret}">]>'
                         '<routes><route id="&x;" town="Town05"/></routes>')
    with pytest.raises(RouteFileError) as e:
        parse_route_file(f)
    assert "s3cret" not in str(e.value)


def test_route_parsing_uses_defusedxml_only() -> None:
    """Every parse goes through defusedxml: the module never calls the stdlib parser."""
    import inspect
    import re

    import letfuser_bench.routes as routes

    src = inspect.getsource(routes)
    assert not re.search(r"(?<!Safe)ET\.(fromstring|parse|XML|iterparse|XMLParser)\b", src)
    assert "SafeET.fromstring" in src
