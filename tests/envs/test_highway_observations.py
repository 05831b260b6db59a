"""highway-env's observation types on a town: spaces, the Gymnasium contract, sensible values."""
from __future__ import annotations

import math
import warnings

import gymnasium as gym
import numpy as np
import pytest
from highway_env.envs.common.observation import (
    KinematicObservation,
    LidarObservation,
    OccupancyGridObservation,
    TimeToCollisionObservation,
)

import letfuser_bench.envs as envs
from letfuser_bench.envs.actors.kinds import Kind
from letfuser_bench.envs.driving_env import DrivingEnv
from letfuser_bench.envs.highway_observations import HIGHWAY_OBSERVATION_TYPES
from letfuser_bench.envs.world.routing import plan_route
from letfuser_bench.envs.world.town import make_town

TYPES = {"Kinematics": KinematicObservation, "OccupancyGrid": OccupancyGridObservation,
         "TimeToCollision": TimeToCollisionObservation, "LidarObservation": LidarObservation}
GAP = 20.0  #: centre-to-centre distance of the hand-placed car ahead [m]


def _route_along(heading: float, min_length: float = 90.0) -> tuple[int, np.ndarray]:
    """A town05 street lane pointing along ``heading`` [rad] and a route on it."""
    town = make_town("town05")
    L = town.lanes
    for lane in range(L.n):
        if L.junction[lane] >= 0 or L.length[lane] < min_length:
            continue
        h = L.heading(np.full(40, lane), np.linspace(0.0, min_length, 40))
        if np.all(np.abs((h - heading + np.pi) % (2 * np.pi) - np.pi) < 1e-3):
            p = L.position(np.array([lane, lane]), np.array([5.0, min_length - 5.0]))
            return lane, plan_route(town, p)
    raise LookupError("no straight lane along that heading")


def _env_with_car_ahead(config: dict, heading: float = 0.0) -> tuple[DrivingEnv, int]:
    lane, route = _route_along(heading)
    env = DrivingEnv(route=route, density="none", observation=config)
    env.reset(seed=0)
    w = env.world
    assert w.ego_lane == lane and len(w.traffic.vehicles.active) == 0
    w.traffic.vehicles.spawn(lane, w.ego_s + GAP, Kind.CAR, speed=0.0)
    return env, lane


@pytest.mark.parametrize("kind", HIGHWAY_OBSERVATION_TYPES)
def test_each_type_through_the_env_and_gym_make(kind: str) -> None:
    env = DrivingEnv(density="light", observation={"type": kind})
    assert isinstance(env.highway_observation.observation_type, TYPES[kind])
    assert env.observation_space == env.highway_observation.observation_type.space()
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    for _ in range(3):
        obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.5, 0.0], np.float32))
        assert env.observation_space.contains(obs)
    assert len(env.highway_observation.road.vehicles) == 1 + env.world.traffic.vehicles.active.size
    made = gym.make(envs.ENV_ID, density="none", observation={"type": kind})
    assert made.observation_space == env.observation_space
    obs2, _ = made.reset(seed=3)
    assert made.observation_space.contains(obs2)
    made.close()


@pytest.mark.parametrize("kind", HIGHWAY_OBSERVATION_TYPES)
def test_check_env_passes(kind: str) -> None:
    """The only warnings allowed are highway-env's own unbounded Box spaces (Kinematics,
    OccupancyGrid report (-inf, inf): the space is the type's, so that warning is unavoidable)."""
    from gymnasium.utils.env_checker import check_env

    env = gym.make(envs.ENV_ID, density="light", observation={"type": kind})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
    unbounded = kind in ("Kinematics", "OccupancyGrid")
    serious = [str(w.message) for w in caught
               if "precision" not in str(w.message).lower()
               and not (unbounded and "infinity" in str(w.message).lower())]
    assert not serious, serious
    env.close()


def test_extra_config_keys_reach_the_type() -> None:
    env = DrivingEnv(density="none", observation={"type": "Kinematics", "vehicles_count": 7,
                                                  "features": ["presence", "x", "y", "cos_h"]})
    assert env.observation_space.shape == (7, 4)
    env = DrivingEnv(density="none", observation={"type": "OccupancyGrid", "grid_size": [[-20, 20], [-10, 10]],
                                                  "grid_step": [2, 2], "features": ["presence", "on_road"]})
    assert env.observation_space.shape == (2, 20, 10)
    env = DrivingEnv(density="none", observation={"type": "LidarObservation", "cells": 36})
    assert env.observation_space.shape == (36, 2)
    env = DrivingEnv(density="none", observation={"type": "TimeToCollision", "horizon": 3})
    assert env.observation_space.shape == (3, 3, 3 * 20)
    with pytest.raises(ValueError, match="Kinematics"):
        DrivingEnv(observation={"type": "GrayscaleObservation"})


@pytest.mark.parametrize("heading", [0.0, -math.pi / 2])
def test_kinematics_sees_the_car_ahead(heading: float) -> None:
    """Row 1 is the car ahead, at the world-frame offset (x east, y south) from the ego."""
    env, _ = _env_with_car_ahead({"type": "Kinematics", "normalize": False, "absolute": False,
                                  "features": ["presence", "x", "y", "vx", "vy", "long_off", "lat_off"]}, heading)
    obs = env._observe()
    ego = env.world.ego.state
    car = env.world.traffic.vehicles
    i = car.active[0]
    assert obs[0, 0] == 1 and obs[1, 0] == 1 and obs[2:, 0].sum() == 0
    assert obs[1, 1] == pytest.approx(car.x[i] - ego.x, abs=1e-4)
    assert obs[1, 2] == pytest.approx(car.y[i] - ego.y, abs=1e-4)
    fwd = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    assert float(obs[1, 1:3] @ fwd) == pytest.approx(GAP, abs=0.05)  # ahead, 20 m
    assert obs[1, 5] == pytest.approx(car.s[i], abs=1e-3)  # its own lane coordinate
    assert obs[1, 6] == pytest.approx(0.0, abs=1e-6)


def test_kinematics_frame_heading_east_and_north() -> None:
    """Heading east the car ahead is at +x; heading north (yaw −90°) at −y (y is south)."""
    for heading, axis, sign in ((0.0, 1, +1), (-math.pi / 2, 2, -1)):
        env, _ = _env_with_car_ahead({"type": "Kinematics", "normalize": False}, heading)
        obs = env._observe()
        assert sign * obs[1, axis] == pytest.approx(GAP, abs=0.05)
        assert abs(obs[1, 3 - axis]) < 0.05


def test_time_to_collision_sees_the_car_on_the_ego_lane() -> None:
    env, _ = _env_with_car_ahead({"type": "TimeToCollision", "horizon": 10})
    env.world.ego.state = type(env.world.ego.state)(env.world.ego.state.x, env.world.ego.state.y,
                                                    env.world.ego.state.yaw, 10.0)
    obs = env._observe()
    ego = env.highway_observation.vehicle
    assert ego.speed == 10.0 and ego.target_speeds[ego.speed_index] == 10.0
    # middle speed row (the ego's own speed), middle lane row (the ego's lane)
    row = obs[1, 1]
    hits = np.flatnonzero(row > 0)
    assert hits.size, "the stopped car ahead is a collision risk on the ego lane"
    length = env.world.traffic.vehicles.length[env.world.traffic.vehicles.active[0]]
    t_first = (GAP - 0.5 * (length + env.world.ego_params.length)) / 10.0  # bumpers meet [s]
    assert hits[0] / 20 == pytest.approx(t_first, abs=0.1)
    # nothing on the side lanes: a neighbour lane of the same road is empty, a missing one is padded with 1
    side = obs[1, [0, 2]]
    assert all(np.all(s == 0) or np.all(s == 1) for s in side)


def test_occupancy_grid_cell_of_the_car_ahead() -> None:
    cfg = {"type": "OccupancyGrid", "features": ["presence", "on_road"], "grid_size": [[-30, 30], [-30, 30]],
           "grid_step": [5, 5], "align_to_vehicle_axes": True}
    env, _ = _env_with_car_ahead(cfg, heading=-math.pi / 2)  # heading north: the grid turns with the ego
    obs = env._observe()
    presence = obs[0]
    cells = np.argwhere(presence == 1)
    ego_cell = (6, 6)  # (0 − (−30)) / 5
    car_cell = (int((GAP + 30) // 5), 6)  # ahead along the ego's x axis
    assert {tuple(c) for c in cells} == {ego_cell, car_cell}
    assert obs[1, 6, 6] == 1 and obs[1].sum() >= 10  # the ego stands on a road


def test_occupancy_on_road_layer_matches_highway_env() -> None:
    """The vectorised on_road layer marks exactly the cells highway-env's lane walk marks."""
    env = DrivingEnv(density="light", observation={"type": "OccupancyGrid", "grid_size": [[-40, 40], [-40, 40]],
                                                   "grid_step": [2, 2], "align_to_vehicle_axes": True})
    env.reset(seed=5)
    ot = env.highway_observation.observation_type
    for _ in range(3):
        for _ in range(15):
            env.step(np.array([0.0, 0.6, 0.0], np.float32))
        env.highway_observation.sync(env.world)
        ot.grid.fill(0)
        ot.fill_road_layer_by_lanes(3)
        mine = ot.grid[3].copy()
        ot.grid.fill(0)
        OccupancyGridObservation.fill_road_layer_by_lanes(ot, 3)
        np.testing.assert_array_equal(mine, ot.grid[3])
        assert mine.sum() > 20


def test_lidar_sees_the_car_ahead() -> None:
    env, _ = _env_with_car_ahead({"type": "LidarObservation", "cells": 16, "maximum_range": 60, "normalize": False})
    obs = env._observe()
    # heading east: sector 0 (east); the rear bumper is GAP − length/2 ahead
    length = env.world.traffic.vehicles.length[env.world.traffic.vehicles.active[0]]
    assert obs[0, 0] == pytest.approx(GAP - 0.5 * length, abs=0.05)
    assert np.all(obs[4:13, 0] == 60)  # nothing behind or beside


def test_mirrors_follow_the_fleet_and_are_reused() -> None:
    env = DrivingEnv(density="normal", observation={"type": "Kinematics"})
    env.reset(seed=1)
    hw = env.highway_observation
    pool = list(hw._pool)
    for _ in range(5):
        env.step(np.array([0.0, 0.5, 0.0], np.float32))
    veh = env.world.traffic.vehicles
    idx = veh.active
    mirrors = hw.road.vehicles[1:]
    assert len(mirrors) == idx.size
    assert all(m is p for m, p in zip(mirrors, hw._pool))
    assert all(p in hw._pool for p in pool)
    for m, i in zip(mirrors, idx):
        assert tuple(m.position) == (veh.x[i], veh.y[i]) and m.heading == veh.yaw[i] and m.speed == veh.v[i]
        assert m.lane_index == env.town.lanes.infos[veh.lane[i]].index and m.LENGTH == veh.length[i]
    s = env.world.ego.state
    assert tuple(hw.vehicle.position) == (s.x, s.y) and hw.vehicle.heading == s.yaw
