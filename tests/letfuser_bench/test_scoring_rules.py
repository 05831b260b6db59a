"""The rule-set table: lb1 numbers, lookup, derived values."""
import dataclasses

import pytest

from letfuser_bench.scoring.rules import LB1, RULESETS, RuleSet, get_ruleset


def test_lb1_numbers_match_the_spec():
    r = get_ruleset("lb1")
    assert r is LB1
    assert (r.penalty_collision_pedestrian, r.penalty_collision_vehicle, r.penalty_collision_layout,
            r.penalty_red_light, r.penalty_stop_sign) == (0.50, 0.60, 0.65, 0.70, 0.80)
    assert r.outside_lanes_penalised
    # CollisionTest: MAX_ID_TIME, MIN_AREA_OF_COLLISION, MAX_AREA_OF_COLLISION
    assert (r.collision_dedup_time_s, r.collision_dedup_distance_m, r.collision_forget_distance_m) == (5.0, 3.0, 5.0)
    # RunningRedLightTest: DISTANCE_LIGHT, the tail segment -0.8 * extent.x .. -extent.x - 1, line 0.4 * width a side
    assert (r.red_light_distance_m, r.red_light_tail_near_fraction, r.red_light_tail_far_extra_m,
            r.red_light_line_half_width_fraction) == (15.0, 0.8, 1.0, 0.4)
    # RunningStopTest: SPEED_THRESHOLD, PROXIMITY_THRESHOLD, WAYPOINT_STEP, multi_step; CARLA 0.9.10's stop box
    assert (r.stop_speed_mps, r.stop_proximity_m, r.stop_waypoint_step_m, r.stop_lookahead_points,
            r.stop_box_lane_width_fraction) == (0.1, 50.0, 1.0, 20, 0.9)
    # OutsideRouteLanesTest: ALLOWED_OUT_DISTANCE, MAX_ALLOWED_WAYPOINT_ANGLE, MAX_ALLOWED_VEHICLE_ANGLE, WINDOWS_SIZE
    assert (r.outside_lane_margin_m, r.wrong_way_heading_deg, r.wrong_way_heading_after_junction_deg,
            r.outside_lanes_window_points) == (1.3, 150.0, 120.0, 3)
    assert (r.route_deviation_max_m, r.route_deviation_min_m, r.route_deviation_max_fraction) == (30.0, 15.0, 0.30)
    assert (r.blocked_time_s, r.blocked_speed_mps) == (180.0, 0.1)
    assert (r.completion_window_points, r.completion_min_percentage, r.completion_distance_m) == (2, 99.0, 10.0)
    assert r.densify_resolution_m == 1.0 and r.per_km_floor_km == 0.001
    # lb2 extras are off
    assert r.penalty_scenario_timeout is None and r.penalty_yield_emergency_vehicle is None
    assert r.min_speed_penalty_weight is None and r.min_speed_checkpoints == 0
    assert r.collision_min_ego_speed_mps == 0.0 and not r.perfect_status


def test_route_timeout_is_int_of_0_8_l_plus_5():
    assert LB1.route_timeout_s(0.0) == 5
    assert LB1.route_timeout_s(100.0) == 85
    assert LB1.route_timeout_s(123.4) == int(0.8 * 123.4 + 5)
    with pytest.raises(ValueError):
        LB1.route_timeout_s(-1.0)


def test_factor_helpers():
    assert LB1.penalty_factors() == {
        "collisions_pedestrian": 0.5, "collisions_vehicle": 0.6, "collisions_layout": 0.65,
        "red_light": 0.7, "stop_infraction": 0.8,
    }
    assert LB1.outside_lanes_factor(20.0) == pytest.approx(0.8)
    assert LB1.min_speed_factor(50.0) == 1.0  # off in lb1


def test_unknown_ruleset_lists_valid_names():
    with pytest.raises(ValueError, match=r"unknown rule set 'lb9'.*lb1"):
        get_ruleset("lb9")


def test_a_second_ruleset_is_a_table_entry():
    lb2 = dataclasses.replace(LB1, name="lb2", penalty_scenario_timeout=0.7, min_speed_penalty_weight=0.3,
                              min_speed_checkpoints=4, perfect_status=True, std_dev_single_route=0.0)
    assert lb2.penalty_factors()["scenario_timeouts"] == 0.7
    assert lb2.min_speed_factor(50.0) == pytest.approx(0.85)
    assert "lb2" not in RULESETS  # not registered yet


def test_ruleset_is_frozen_and_validated():
    with pytest.raises(dataclasses.FrozenInstanceError):
        LB1.penalty_red_light = 0.1  # type: ignore[misc]
    with pytest.raises(ValueError, match="penalty_red_light"):
        dataclasses.replace(LB1, penalty_red_light=1.5)
    with pytest.raises(ValueError, match="blocked_time_s"):
        dataclasses.replace(LB1, blocked_time_s=-1.0)
    assert isinstance(LB1, RuleSet)


def test_episode_thresholds_come_from_envs_episode():
    from letfuser_bench.envs.episode import LB1_EPISODE, EpisodeThresholds

    assert LB1.episode_thresholds() == LB1_EPISODE
    for f in dataclasses.fields(EpisodeThresholds):
        assert getattr(LB1, f.name) == getattr(LB1_EPISODE, f.name), f.name
    other = dataclasses.replace(LB1, name="x", blocked_time_s=60.0, timeout_initial_s=10.0)
    assert other.episode_thresholds() == dataclasses.replace(LB1_EPISODE, blocked_time_s=60.0, timeout_initial_s=10.0)
    assert other.route_timeout_s(100.0) == 90
