"""DrivingEnv ends its episodes with the thresholds it is given (default: LB1_EPISODE)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from letfuser_bench.envs.driving_env import DrivingEnv
from letfuser_bench.envs.episode import LB1_EPISODE

BRAKE = np.array([0.0, 0.0, 1.0], np.float32)


def _env(**kw) -> DrivingEnv:
    return DrivingEnv(town="town05", scenario="1WN", density="none", sensors=[], **kw)


def test_default_is_lb1_and_timeout_follows_it() -> None:
    env = _env()
    assert env.episode is LB1_EPISODE
    env.reset(seed=3)
    assert env._timeout == LB1_EPISODE.route_timeout_s(env.route.length)
    _, _, terminated, truncated, _ = env.step(BRAKE)
    assert not terminated and not truncated


def test_blocked_time_ends_the_episode() -> None:
    env = _env(episode=dataclasses.replace(LB1_EPISODE, blocked_time_s=0.1))
    env.reset(seed=3)
    _, _, _, truncated, _ = env.step(BRAKE)  # 0.05 s standing still
    assert not truncated
    _, _, terminated, truncated, _ = env.step(BRAKE)  # 0.10 s
    assert truncated and not terminated


def test_route_timeout_ends_the_episode() -> None:
    env = _env(episode=dataclasses.replace(LB1_EPISODE, timeout_seconds_per_metre=0.0, timeout_initial_s=0.0))
    env.reset(seed=3)
    assert env._timeout == 0
    _, _, _, truncated, _ = env.step(BRAKE)
    assert truncated


def test_route_deviation_distance_ends_the_episode() -> None:
    env = _env(episode=dataclasses.replace(LB1_EPISODE, route_deviation_max_m=0.0))
    env.reset(seed=3)
    _, reward, terminated, _, _ = env.step(BRAKE)
    assert terminated and reward <= -20.0


def test_episode_must_be_thresholds() -> None:
    with pytest.raises(TypeError, match="EpisodeThresholds"):
        _env(episode={"blocked_time_s": 1.0})
