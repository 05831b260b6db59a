"""The Gymnasium environment: contract, observation, determinism, rendering, vector envs."""
from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import envs
from envs.driving_env import DrivingEnv
from envs.world.routing import plan_route
from envs.world.town import make_town


@pytest.fixture(scope="module")
def env() -> DrivingEnv:
    e = DrivingEnv(town="town05", scenario="1WN", density="light", render_mode="rgb_array")
    yield e
    e.close()


def test_registered_and_check_env_passes() -> None:
    from gymnasium.utils.env_checker import check_env

    e = gym.make(envs.ENV_ID, density="light")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(e.unwrapped, skip_render_check=True)
    serious = [w for w in caught if "precision" not in str(w.message).lower()]
    assert not serious, [str(w.message) for w in serious]
    e.close()


def test_default_observation_is_the_letfuser_rig(env: DrivingEnv) -> None:
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    assert obs["rgb"].shape == (160, 768, 3) and obs["rgb"].dtype == np.uint8
    assert obs["depth"].shape == (160, 768) and obs["depth"].dtype == np.float32
    assert 0 <= obs["command"] < 6
    assert info["semantics"].shape == (160, 768)
    # sky above the horizon, something near in the bottom rows
    assert obs["depth"][:20].mean() > 500.0
    assert obs["depth"][-10:].mean() < 20.0
    # the target point lies ahead (forward is −y in the LeTFuser frame)
    assert obs["target_point"][1] < 0.0


def test_same_seed_same_images_other_seed_differs(env: DrivingEnv) -> None:
    a, _ = env.reset(seed=7)
    for _ in range(5):
        a, *_ = env.step(np.array([0.0, 0.5, 0.0], np.float32))
    b, _ = env.reset(seed=7)
    for _ in range(5):
        b, *_ = env.step(np.array([0.0, 0.5, 0.0], np.float32))
    c, _ = env.reset(seed=8)
    assert np.array_equal(a["rgb"], b["rgb"]) and np.array_equal(a["depth"], b["depth"])
    assert not np.array_equal(a["rgb"], c["rgb"])


def test_render_composite_frame(env: DrivingEnv) -> None:
    env.reset(seed=2)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[0] >= 480 and frame.shape[1] >= 1000
    assert frame.std() > 10  # not a blank picture


def test_progress_reward_and_timeout_truncation() -> None:
    town = make_town("town05")
    lane = next(i for i in range(town.lanes.n) if town.lanes.junction[i] < 0 and town.lanes.length[i] > 70)
    start = town.lanes.position(np.array([lane]), np.array([5.0]))[0]
    end = town.lanes.position(np.array([lane]), np.array([45.0]))[0]
    route = plan_route(town, np.array([start, end]))
    e = DrivingEnv(town="town05", route=route, density="none")
    e.reset(seed=0)
    total = 0.0
    for _ in range(60):
        _, r, term, trunc, info = e.step(np.array([0.0, 0.6, 0.0], np.float32))
        total += r
    assert total > 0.5, "driving along the route is rewarded"
    assert info["route_completion"] > 5.0
    e.reset(seed=0)
    steps, done = 0, False
    while not done:
        _, _, term, trunc, _ = e.step(np.array([0.0, 0.0, 1.0], np.float32))
        steps += 1
        done = term or trunc
    assert trunc and not term
    assert steps * 0.05 == pytest.approx(int(0.8 * route.length + 5), abs=0.06)


def test_bad_actions_and_arguments_are_refused(env: DrivingEnv) -> None:
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(ValueError, match="scenario"):
        DrivingEnv(scenario="1WX")
    with pytest.raises(ValueError, match="valid towns"):
        DrivingEnv(town="nowhere")
    with pytest.raises(ValueError, match="density"):
        DrivingEnv(density="crowded")
    with pytest.raises(TypeError, match="seed"):
        env.reset(seed="3")  # type: ignore[arg-type]


def test_sensor_observation_mode_follows_the_sensor_list() -> None:
    sensors = [
        {"type": "sensor.camera.rgb", "id": "front", "x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0,
         "yaw": 0.0, "width": 160, "height": 80, "fov": 90},
        {"type": "sensor.other.gnss", "id": "gps", "x": 0.0, "y": 0.0, "z": 0.0, "roll": 0.0, "pitch": 0.0, "yaw": 0.0},
        {"type": "sensor.speedometer", "id": "speed"},
    ]
    e = DrivingEnv(sensors=sensors, density="none")
    obs, info = e.reset(seed=0)
    assert set(obs) == {"front", "gps", "speed"}
    assert obs["front"].shape == (80, 160, 4)
    frame, data = info["input_data"]["speed"]
    assert isinstance(data, dict) and "speed" in data
    from envs.sensors import SensorSpecError

    with pytest.raises(SensorSpecError, match="fov"):
        DrivingEnv(sensors=[dict(sensors[0], fov=200)])


def test_async_vector_env() -> None:
    vec = gym.make_vec(envs.ENV_ID, num_envs=2, vectorization_mode="async", density="none")
    try:
        obs, _ = vec.reset(seed=0)
        assert obs["rgb"].shape == (2, 160, 768, 3)
        obs, r, term, trunc, _ = vec.step(np.tile(np.array([0.0, 0.5, 0.0], np.float32), (2, 1)))
        assert r.shape == (2,)
    finally:
        vec.close()
