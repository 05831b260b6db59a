"""Route records, IP factors, global aggregation, entry statuses."""
import json
import math

import pytest

from letfuser_bench.scoring.rules import LB1
from letfuser_bench.scoring.statistics import (
    INFRACTION_KEYS,
    ROUTE_STATUSES,
    Failure,
    InfractionEvent,
    build_global_record,
    build_route_record,
    collision_message,
    final_entry_status,
    global_labels_values,
    infraction_penalty,
    km_driven,
    outside_lanes_message,
    red_light_message,
    route_status,
)
from letfuser_bench.scoring.statistics import InfractionType as T


def ev(kind, pct=None):
    msg = outside_lanes_message(10.0, pct) if kind is T.OUTSIDE_ROUTE_LANES else f"{kind.value} happened"
    return InfractionEvent(kind, msg, percentage=pct)


def record(index, rc, events, status, length=100.0, game=10.0, system=1.0, route_id=None):
    return build_route_record(index=index, route_id=index if route_id is None else route_id, status=status,
                              route_completion=rc, events=events, route_length_m=length,
                              duration_game_s=game, duration_system_s=system)


@pytest.mark.parametrize("events, ip", [
    ([], 1.0),
    ([ev(T.COLLISION_PEDESTRIAN)], 0.5),
    ([ev(T.COLLISION_VEHICLE)], 0.6),
    ([ev(T.COLLISION_LAYOUT)], 0.65),
    ([ev(T.RED_LIGHT)], 0.7),
    ([ev(T.STOP_SIGN)], 0.8),
    ([ev(T.COLLISION_VEHICLE), ev(T.COLLISION_VEHICLE)], 0.36),
    ([ev(T.COLLISION_VEHICLE), ev(T.COLLISION_VEHICLE), ev(T.RED_LIGHT)], 0.252),
    ([ev(T.OUTSIDE_ROUTE_LANES, 20.0)], 0.8),
    ([ev(T.ROUTE_DEVIATION), ev(T.ROUTE_TIMEOUT), ev(T.VEHICLE_BLOCKED)], 1.0),
])
def test_infraction_penalty_factors(events, ip):
    assert infraction_penalty(events, LB1) == pytest.approx(ip)


def test_route_record_layout_and_scores():
    events = [ev(T.COLLISION_VEHICLE), ev(T.RED_LIGHT), ev(T.VEHICLE_BLOCKED)]
    r = record(3, 42.5, events, "Failed - Agent got blocked", length=250.0, game=33.0, system=4.5, route_id=7)
    assert list(r) == ["index", "route_id", "status", "infractions", "scores", "meta"]
    assert r["index"] == 3 and r["route_id"] == "RouteScenario_7"
    assert list(r["infractions"]) == list(INFRACTION_KEYS)
    assert r["infractions"]["collisions_vehicle"] == ["collisions_vehicle happened"]
    assert r["infractions"]["vehicle_blocked"] == ["vehicle_blocked happened"]
    assert r["infractions"]["collisions_pedestrian"] == []
    assert r["scores"]["score_route"] == 42.5
    assert r["scores"]["score_penalty"] == pytest.approx(0.42)
    assert r["scores"]["score_composed"] == pytest.approx(42.5 * 0.42)
    assert r["meta"] == {"route_length": 250.0, "duration_game": 33.0, "duration_system": 4.5}
    json.dumps(r, allow_nan=False)


def test_completed_route_gets_rc_100_and_needs_rc_above_99():
    r = record(0, 99.6, [ev(T.COLLISION_PEDESTRIAN)], "Completed")
    assert r["scores"]["score_route"] == 100.0
    assert r["scores"]["score_composed"] == pytest.approx(50.0)
    with pytest.raises(ValueError, match="route_completion > 99"):
        record(0, 80.0, [], "Completed")


def test_route_record_rejects_bad_input():
    with pytest.raises(ValueError, match="unknown route status"):
        record(0, 10.0, [], "Failed - Something")
    with pytest.raises(ValueError, match="route_completion"):
        record(0, 120.0, [], "Failed")
    with pytest.raises(ValueError, match="percentage"):
        InfractionEvent(T.OUTSIDE_ROUTE_LANES, "x")
    with pytest.raises(ValueError, match="takes no percentage"):
        InfractionEvent(T.RED_LIGHT, "x", percentage=3.0)
    with pytest.raises(ValueError, match="unknown infraction type"):
        InfractionEvent("speeding", "x")  # type: ignore[arg-type]
    assert InfractionEvent("red_light", "x").type is T.RED_LIGHT


def test_route_status_as_leaderboard_1_0():
    assert route_status(True) == "Completed"
    # leaderboard 1.0: a completed route with infractions is still "Completed"
    assert route_status(True, [ev(T.COLLISION_VEHICLE)]) == "Completed"
    assert route_status(False) == "Failed"
    assert route_status(False, [ev(T.RED_LIGHT)]) == "Failed"
    assert route_status(False, [ev(T.ROUTE_DEVIATION)]) == "Failed - Agent deviated from the route"
    assert route_status(False, [ev(T.VEHICLE_BLOCKED)]) == "Failed - Agent got blocked"
    assert route_status(False, [ev(T.ROUTE_TIMEOUT)]) == "Failed - Agent timed out"
    assert route_status(False, [], Failure.AGENT_CRASHED) == "Failed - Agent crashed"
    assert route_status(False, [], "Agent couldn't be set up") == "Failed - Agent couldn't be set up"
    assert route_status(False, [], Failure.SENSORS_INVALID) == "Failed - Agent's sensors were invalid"
    assert route_status(False, [], Failure.SIMULATION_CRASHED) == "Failed - Simulation crashed"
    # a criterion that ended the route wins over the harness's reason (leaderboard order)
    assert route_status(False, [ev(T.ROUTE_TIMEOUT)], Failure.AGENT_CRASHED) == "Failed - Agent timed out"
    assert set(ROUTE_STATUSES) == {
        "Completed", "Failed", "Failed - Agent deviated from the route", "Failed - Agent got blocked",
        "Failed - Agent timed out", "Failed - Agent crashed", "Failed - Agent couldn't be set up",
        "Failed - Agent's sensors were invalid", "Failed - Simulation crashed",
    }


def three_routes():
    """Route 0: completed, 200 m, one vehicle hit (IP 0.6, DS 60).
    Route 1: blocked at RC 50 of 400 m, a red light and 20 % out of lane (IP 0.56, DS 28).
    Route 2: never ran (counts 0)."""
    r0 = record(0, 100.0, [ev(T.COLLISION_VEHICLE)], "Completed", length=200.0, game=100.0, system=20.0)
    r1 = record(1, 50.0, [ev(T.RED_LIGHT), ev(T.OUTSIDE_ROUTE_LANES, 20.0), ev(T.VEHICLE_BLOCKED)],
                "Failed - Agent got blocked", length=400.0, game=200.0, system=30.0)
    return [r0, r1]


def test_global_record_hand_computed():
    g = build_global_record(three_routes(), total_routes=3)
    assert g["index"] == -1 and g["route_id"] == -1 and g["status"] == "Failed"
    assert g["scores"]["score_composed"] == pytest.approx((60 + 28 + 0) / 3)
    assert g["scores"]["score_route"] == pytest.approx(50.0)
    assert g["scores"]["score_penalty"] == pytest.approx((0.6 + 0.56 + 0) / 3)
    # DS is the mean of per-route products, not mean RC x mean IP
    assert g["scores"]["score_composed"] != pytest.approx(50.0 * (0.6 + 0.56) / 3)
    # leaderboard 1.0's deviations: the routes that ran, from the means over all 3, / (3 - 1);
    # the route that never ran is left out (it counted as 0 before: sqrt(1802.67 / 2) = 30.02 for DS)
    # DS: (60 - 29.333)^2 + (28 - 29.333)^2 = 942.222; / 2; sqrt
    assert g["scores_std_dev"]["score_composed"] == pytest.approx(math.sqrt(942.2222222 / 2))
    assert g["scores_std_dev"]["score_route"] == pytest.approx(math.sqrt(2500.0 / 2))
    # IP: mean 0.386667; squared deviations 0.045511 + 0.030044 = 0.075556; / 2; sqrt
    assert g["scores_std_dev"]["score_penalty"] == pytest.approx(0.194365, rel=1e-5)
    # km driven = 1.0 * 0.2 + 0.5 * 0.4 = 0.4 km; per km = count / 0.4
    assert km_driven(three_routes()) == pytest.approx(0.4)
    inf = g["infractions"]
    assert inf["collisions_vehicle"] == pytest.approx(2.5)
    assert inf["red_light"] == pytest.approx(2.5)
    assert inf["outside_route_lanes"] == pytest.approx(2.5)
    assert inf["vehicle_blocked"] == pytest.approx(2.5)
    assert inf["collisions_pedestrian"] == 0 and inf["route_dev"] == 0
    assert g["meta"] == {"total_length": 600.0, "duration_game": 300.0, "duration_system": 50.0,
                         "exceptions": [["RouteScenario_1", 1, "Failed - Agent got blocked"]]}
    labels, values = global_labels_values(g)
    assert labels[:3] == ["Avg. driving score", "Avg. route completion", "Avg. infraction penalty"]
    assert labels[-1] == "Agent blocked" and len(labels) == 12
    assert values == ["29.333", "50.000", "0.387", "0.000", "2.500", "0.000", "2.500", "0.000", "2.500",
                      "0.000", "0.000", "2.500"]
    json.dumps(g, allow_nan=False)


def test_global_record_single_route_std_is_nan_string_and_all_completed():
    r = record(0, 100.0, [], "Completed")
    g = build_global_record([r], total_routes=1)
    assert g["status"] == "Completed" and g["meta"]["exceptions"] == []
    assert g["scores_std_dev"] == {"score_composed": "NaN", "score_route": "NaN", "score_penalty": "NaN"}
    json.dumps(g, allow_nan=False)


def test_per_km_floor_and_no_records():
    r = record(0, 0.0, [ev(T.COLLISION_LAYOUT)], "Failed - Agent crashed", length=100.0)
    g = build_global_record([r], total_routes=2)
    assert g["infractions"]["collisions_layout"] == pytest.approx(1 / 0.001)
    empty = build_global_record([], total_routes=2)
    assert empty["scores"] == {"score_composed": 0.0, "score_route": 0.0, "score_penalty": 0.0}
    assert empty["status"] == "Completed"
    with pytest.raises(ValueError):
        build_global_record([r, r], total_routes=2)
    with pytest.raises(ValueError):
        build_global_record([], total_routes=0)


def test_final_entry_status():
    done = [record(0, 100.0, [], "Completed"), record(1, 30.0, [ev(T.RED_LIGHT)], "Failed")]
    assert final_entry_status(done, [2, 2], 2) == ("Finished", True)
    errs = [done[0], record(1, 30.0, [], "Failed - Agent timed out")]
    assert final_entry_status(errs, [2, 2], 2) == ("Finished with agent errors", True)
    assert final_entry_status(done[:1], [1, 2], 2) == ("Finished with missing data", False)
    assert final_entry_status(done, [1, 2], 2) == ("Finished with missing data", False)
    with pytest.raises(ValueError):
        final_entry_status(done, [2, 3], 2)


def test_messages_in_leaderboard_wording():
    assert collision_message("vehicle.car", 12, (1.0, 2.0, 0.0)) == \
        "Agent collided against object with type=vehicle.car and id=12 at (x=1.0, y=2.0, z=0.0)"
    assert red_light_message(5, (3.0, 4.0)) == "Agent ran a red light 5 at (x=3.0, y=4.0, z=0.0)"
    assert outside_lanes_message(12.0654, 39.5432) == \
        "Agent went outside its route lanes for about 12.065 meters (39.54% of the completed route)"


def test_std_dev_with_every_route_run_is_the_sample_deviation():
    """With no route missing, leaderboard 1.0's deviation is the plain sample (n - 1) deviation."""
    rs = [record(i, rc, [], "Failed - Agent timed out") for i, rc in enumerate((20.0, 40.0, 90.0))]
    g = build_global_record(rs, total_routes=3)
    mean = 50.0
    assert g["scores_std_dev"]["score_route"] == pytest.approx(
        math.sqrt(((20 - mean) ** 2 + (40 - mean) ** 2 + (90 - mean) ** 2) / 2))


def test_route_record_keeps_the_lane_length_as_an_extra_field():
    """meta.route_length is the leaderboard's (keypoint lines); the lane length rides along."""
    r = build_route_record(index=0, route_id=0, status="Completed", route_completion=100.0, events=[],
                           route_length_m=88.0, duration_game_s=1.0, duration_system_s=1.0, lane_length_m=100.0)
    assert r["meta"] == {"route_length": 88.0, "duration_game": 1.0, "duration_system": 1.0, "lane_length": 100.0}
    assert km_driven([r]) == pytest.approx(0.088)  # per-km rates use the leaderboard's length
    assert "lane_length" not in record(0, 100.0, [], "Completed")["meta"]
    with pytest.raises(ValueError, match="lane_length_m"):
        build_route_record(index=0, route_id=0, status="Completed", route_completion=100.0, events=[],
                           route_length_m=88.0, duration_game_s=1.0, duration_system_s=1.0, lane_length_m=-1.0)
