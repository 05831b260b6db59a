"""The Gymnasium environment: contract, observation, determinism, rendering, vector envs."""
from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import letfuser_bench.envs as envs
from letfuser_bench.envs.driving_env import DrivingEnv
from letfuser_bench.envs.world.routing import plan_route
from letfuser_bench.envs.world.town import make_town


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
    # the state observation: reward and timeout do not depend on what the agent sees, and the
    # camera rig would render each of the ~800 steps
    e = DrivingEnv(town="town05", route=route, density="none", config={"observation": "state"})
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
    from letfuser_bench.envs.sensors import SensorSpecError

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


# ---------------------------------------------------------------------- config (highway-env's way)
SMALL = {"observation": "state", "action": {"type": "ContinuousAction", "normalised": True},
         "route_length": (30.0, 60.0), "density": "none"}


def test_default_config_and_merged_config() -> None:
    defaults = DrivingEnv.default_config()
    assert defaults is not DrivingEnv.default_config(), "a fresh dict per call"
    for key in ("town", "scenario", "route", "route_length", "sensors", "density", "lighting", "observation",
                "action", "decision_repeat", "episode", "progress_reward", "collision_reward",
                "red_light_reward", "off_route_reward"):
        assert key in defaults
    e = gym.make(envs.ENV_ID, config=SMALL)
    c = e.unwrapped.config
    assert c["observation"] == "state" and c["route_length"] == (30.0, 60.0) and c["town"] == "town05"
    assert c["action"] == {"type": "ContinuousAction", "normalised": True}
    assert c["collision_reward"] == defaults["collision_reward"]
    e.close()
    # the old keyword arguments fill the config
    k = DrivingEnv(town="town05", scenario="1WA", density="none", sensors=[])
    assert k.config["scenario"] == "1WA" and k.config["density"] == "none" and k.config["sensors"] == []
    assert k.observation_mode == "sensors"


def test_config_errors_name_the_key() -> None:
    with pytest.raises(ValueError, match=r"unknown DrivingEnv config key\(s\) 'collision_penalty'; valid keys: town, "):
        DrivingEnv(config={"collision_penalty": -1.0})
    with pytest.raises(ValueError, match="density given both"):
        DrivingEnv(density="none", config={"density": "light"})
    with pytest.raises(ValueError, match="decision_repeat"):
        DrivingEnv(config={"decision_repeat": 0})
    with pytest.raises(ValueError, match="collision_reward"):
        DrivingEnv(config={"collision_reward": float("nan")})
    with pytest.raises(ValueError, match="route_length"):
        DrivingEnv(config={"route_length": (60.0, 30.0)})
    with pytest.raises(ValueError, match="unknown action config key"):
        DrivingEnv(config={"action": {"normalized": True}})
    with pytest.raises(ValueError, match="action type"):
        DrivingEnv(config={"action": {"type": "DiscreteMetaAction"}})
    with pytest.raises(TypeError, match="config must be a dict"):
        DrivingEnv(config=[("town", "town05")])  # type: ignore[arg-type]


def test_subclass_composes_default_config_through_super() -> None:
    class ShortRoutes(DrivingEnv):
        @classmethod
        def default_config(cls):
            config = super().default_config()
            config.update({"route_length": (30.0, 60.0), "observation": "state"})
            return config

    e = ShortRoutes(density="none")
    assert e.config["route_length"] == (30.0, 60.0) and e.observation_mode == "state"
    assert e.config["progress_reward"] == DrivingEnv.default_config()["progress_reward"]
    lengths = []
    for seed in range(12):
        e.reset(seed=seed)
        lengths.append(e.route.length)
    assert min(lengths) >= 30.0 and float(np.median(lengths)) < 100.0, lengths
    e.reset(seed=0)
    default = DrivingEnv(density="none", observation="state")
    default.reset(seed=0)
    assert default.route.length >= 200.0, "without route_length: random_route's own range"


def test_gymnasium_check_env_is_clean_for_the_small_config() -> None:
    from gymnasium.utils.env_checker import check_env

    e = gym.make(envs.ENV_ID, config=SMALL)
    assert e.observation_space.shape == (9,) and e.action_space.shape == (2,)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(e.unwrapped, skip_render_check=True)
    assert not caught, [str(w.message) for w in caught]
    obs, _ = e.reset(seed=0)
    assert obs[0] == 0.0 and obs[2] < 0.0 and obs[3:].sum() == 1.0  # standing, target ahead, one command
    e.close()


def test_decision_repeat_holds_the_action_and_sums_the_reward() -> None:
    from letfuser_bench.envs.simulation import DT

    one = DrivingEnv(density="light", observation="state")
    three = DrivingEnv(density="light", observation="state", config={"decision_repeat": 3})
    one.reset(seed=4)
    three.reset(seed=4)
    a = np.array([0.0, 0.8, 0.0], np.float32)
    summed = 0.0
    for _ in range(10):
        total = sum(one.step(a)[1] for _ in range(3))
        obs, reward, term, trunc, _ = three.step(a)
        assert not (term or trunc)
        assert reward == pytest.approx(total, abs=1e-12)
        assert np.array_equal(obs, one._observe_state())
        summed += reward
    assert three.world.time == pytest.approx(30 * DT) and three.world.time == one.world.time
    assert three.metadata["render_fps"] == pytest.approx(one.metadata["render_fps"] / 3)
    assert summed > 0.0, "the held throttle moved the car along the route"


def test_normalised_action_maps_pedal_to_throttle_and_brake() -> None:
    raw = DrivingEnv(density="none", observation="state")
    norm = DrivingEnv(density="none", observation="state", config={"action": {"normalised": True}})
    assert norm.action_space.low.tolist() == [-1.0, -1.0] and norm.action_space.high.tolist() == [1.0, 1.0]
    raw.reset(seed=2)
    norm.reset(seed=2)
    for steer, pedal in [(0.1, 0.7), (0.1, 0.7), (-0.2, -0.4), (0.0, 2.0)]:
        a, *_ = raw.step(np.array([steer, max(min(pedal, 1.0), 0.0), max(-pedal, 0.0)], np.float32))
        b, *_ = norm.step(np.array([steer, pedal], np.float32))
        assert np.array_equal(a, b)
    with pytest.raises(ValueError, match="2 finite numbers"):
        norm.step(np.array([0.0, 0.5, 0.0]))


def test_reward_weights_are_config_keys() -> None:
    from letfuser_bench.envs.episode import LB1_EPISODE

    episode = __import__("dataclasses").replace(LB1_EPISODE, route_deviation_max_m=0.0)
    base = DrivingEnv(density="none", sensors=[], episode=episode)
    mine = DrivingEnv(density="none", sensors=[], episode=episode, config={"off_route_reward": -3.0})
    base.reset(seed=3)
    mine.reset(seed=3)
    brake = np.array([0.0, 0.0, 1.0], np.float32)
    _, r_base, term, _, _ = base.step(brake)
    _, r_mine, _, _, _ = mine.step(brake)
    assert term and r_base == pytest.approx(-20.0) and r_mine == pytest.approx(-3.0)


def test_gym_make_without_importing_the_package() -> None:
    """Gymnasium 1.x loads no plugins: the ``module:id`` form makes gym.make import the package."""
    import subprocess
    import sys

    code = ("import sys, gymnasium as gym; assert 'letfuser_bench' not in sys.modules; "
            f"e = gym.make('letfuser_bench.envs:{envs.ENV_ID}', config={{'observation': 'state', 'density': 'none'}}); "
            "obs, _ = e.reset(seed=0); print(type(e.unwrapped).__name__, obs.shape)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert res.stdout.split() == ["DrivingEnv", "(9,)"]


def test_pyproject_declares_the_gymnasium_entry_point() -> None:
    """For gymnasium 0.26–0.29, which load the ``gymnasium.envs`` entry points (``__root__`` namespace)."""
    import importlib
    from pathlib import Path

    tomllib = pytest.importorskip("tomllib")  # Python 3.11+

    project = tomllib.loads((Path(__file__).parents[2] / "pyproject.toml").read_text())["project"]
    target = project["entry-points"]["gymnasium.envs"]["__root__"]
    module, attr = target.split(":")
    register = getattr(importlib.import_module(module), attr)
    register()  # idempotent
    assert envs.ENV_ID in gym.registry
