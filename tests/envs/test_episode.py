"""Episode thresholds (envs.episode): the one home of the numbers that end an episode."""
from __future__ import annotations

import dataclasses
import subprocess
import sys

import pytest

from letfuser_bench.envs.episode import LB1_EPISODE, EpisodeThresholds


def test_lb1_values_are_leaderboard_1() -> None:
    e = LB1_EPISODE
    assert (e.timeout_seconds_per_metre, e.timeout_initial_s) == (0.8, 5.0)
    assert e.collision_dedup_time_s == 5.0
    assert (e.route_deviation_max_m, e.route_deviation_window_points) == (30.0, 5)
    assert (e.blocked_time_s, e.blocked_speed_mps) == (180.0, 0.1)
    assert e.completion_distance_m == 10.0


def test_route_timeout_formula() -> None:
    assert LB1_EPISODE.route_timeout_s(0.0) == 5
    assert LB1_EPISODE.route_timeout_s(100.0) == 85
    assert LB1_EPISODE.route_timeout_s(123.4) == int(0.8 * 123.4 + 5)
    with pytest.raises(ValueError, match="negative"):
        LB1_EPISODE.route_timeout_s(-1.0)


def test_bad_thresholds_are_refused() -> None:
    with pytest.raises(ValueError, match="blocked_time_s"):
        dataclasses.replace(LB1_EPISODE, blocked_time_s=-1.0)
    with pytest.raises(ValueError, match="route_deviation_window_points"):
        dataclasses.replace(LB1_EPISODE, route_deviation_window_points=0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        LB1_EPISODE.blocked_time_s = 1.0  # type: ignore[misc]


def test_envs_episode_does_not_import_the_harness() -> None:
    code = ("import sys, letfuser_bench.envs.episode; "
            "print(any(m.startswith('letfuser_bench.scoring') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_thresholds_are_a_frozen_dataclass_with_every_field_set() -> None:
    assert dataclasses.is_dataclass(EpisodeThresholds)
    assert all(getattr(LB1_EPISODE, f.name) is not None for f in dataclasses.fields(EpisodeThresholds))
