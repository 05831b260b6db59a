"""Route planning from keypoints: the leaderboard's keypoint route length, and the one-line
refusals of keypoints that coincide or lie on no lane of the town."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from letfuser_bench.envs.world.routing import RoutingError, keypoint_route_length, plan_route
from letfuser_bench.envs.world.town import make_town


def _lane_point(town, lane: int, s: float, lateral: float = 0.0) -> np.ndarray:
    return town.lanes.position(np.array([lane]), np.array([s]), lateral)[0]


def _street_lane(town) -> int:
    L = town.lanes
    return next(i for i in range(L.n) if L.junction[i] < 0 and L.length[i] > 90.0)


def test_keypoint_route_length_is_the_sum_of_straight_lines() -> None:
    """compute_route_length (leaderboard 1.0): straight lines between the keypoints, z included."""
    assert keypoint_route_length(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 10.0]])) == pytest.approx(11.0)
    assert keypoint_route_length(np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 2.0]])) == pytest.approx(2.0)
    assert keypoint_route_length(np.zeros((1, 2))) == 0.0


def test_a_turning_route_is_shorter_by_its_keypoints_than_along_its_lanes() -> None:
    """A route around a corner: its record length (the chord between the keypoints) is shorter than
    the lane length that RC and the timeout use; the planned route keeps both."""
    town = make_town("town05")
    L = town.lanes
    lane = next(i for i in range(L.n) if L.junction[i] < 0 and L.length[i] > 40
                and any(L.movement[c] == "left" for c in L.successors[i]))
    conn = next(int(c) for c in L.successors[lane] if L.movement[c] == "left")
    out = int(L.successors[conn][0])
    a, b = _lane_point(town, lane, L.length[lane] - 30.0), _lane_point(town, out, 20.0)
    route = plan_route(town, np.array([a, b]))
    assert route.keypoints is not None and np.allclose(route.keypoints, [a, b])
    assert route.keypoint_length == pytest.approx(float(np.linalg.norm(b - a)))
    assert route.keypoint_length < 0.9 * route.length


def test_coinciding_keypoints_are_refused_in_one_line() -> None:
    """Two keypoints at one place of their lane used to crash the planner (numpy's 'need at least
    one array to concatenate', exit 1)."""
    town = make_town("town05")
    lane = _street_lane(town)
    a = _lane_point(town, lane, 10.0)
    for second in (a, _lane_point(town, lane, 10.0, 0.5)):  # the same point; 0.5 m aside, the same s
        with pytest.raises(RoutingError, match=r"keypoints 0 .* and 1 .* lie at the same place.*remove one"):
            plan_route(town, np.array([a, second]))


def test_keypoints_of_another_map_name_the_town_mismatch() -> None:
    """A CARLA route file (CARLA's own Town05 coordinates) lies on no lane here: the line says the
    route is for another map instead of 'inf m from the nearest lane'."""
    town = make_town("town05")
    x0, y0, x1, y1 = town.bounds
    far = np.array([[x1 + 500.0, y1 + 500.0], [x1 + 600.0, y1 + 500.0], [x1 + 700.0, y1 + 500.0]])
    with pytest.raises(RoutingError) as err:
        plan_route(town, far)
    msg = str(err.value)
    assert "3 of the 3 keypoints lie on no lane of town05" in msg and "another map" in msg
    assert "inf" not in msg and "\n" not in msg
    lane = _street_lane(town)
    one_off = np.array([_lane_point(town, lane, 10.0), far[0], _lane_point(town, lane, 60.0)])
    with pytest.raises(RoutingError, match=r"keypoint 1 .* is more than 5 m from the nearest lane of town05: move it"):
        plan_route(town, one_off)


def test_run_exits_2_with_one_line_for_keypoints_at_one_place(tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    """Through ``python -m letfuser_bench.run``: exit status 2 and one line naming the route."""
    from letfuser_bench.run import main

    town = make_town("town05")
    lane = _street_lane(town)
    a, b = _lane_point(town, lane, 10.0), _lane_point(town, lane, 10.0, 0.5)
    yaw = float(np.degrees(town.lanes.heading(np.array([lane]), np.array([10.0]))[0]))
    routes = tmp_path / "r.xml"
    routes.write_text(
        '<routes><route id="4" town="Town05">'
        f'<waypoint x="{a[0]:.3f}" y="{a[1]:.3f}" z="0.0" yaw="{yaw:.3f}"/>'
        f'<waypoint x="{b[0]:.3f}" y="{b[1]:.3f}" z="0.0" yaw="0.0"/>'
        '</route></routes>')
    capsys.readouterr()
    status = main(["--scenario", "1WN", "--routes", str(routes), "--agent", "blind",
                   "--results", str(tmp_path / "x.json"), "--quiet"])
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and "route 4" in lines[0] and "same place" in lines[0], lines
    assert not (tmp_path / "x.json").exists()
