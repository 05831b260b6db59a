"""The LeTFuser agent end to end on synthetic sensor data."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from letfuser_bench.agents.base import AutonomousAgent, Location, RoadOption, Transform
from letfuser_bench.agents.letfuser import (
    AgentConfigError,
    LeTFuserAgent,
    WeightsError,
    build_model,
    get_entry_point,
    save_weights,
)
from letfuser_bench.agents.letfuser.planner import RoutePlanner, gps_to_metres, target_to_local
from letfuser_bench.agents.letfuser.sensors import decode_depth, depth_strip, encode_depth, rgb_strip
from letfuser_bench.agents.letfuser.synthetic import synthetic_input_data, world_to_gnss
from letfuser_bench.envs.world.commands import command_index

NORTH = 0.0  # compass [rad]: 0 = facing −y (north)


def write_config(tmp_path: Path, **settings) -> str:
    cfg = {"model": "lite", "weights": None, "allow_random_init": True, "num_threads": None}
    cfg.update(settings)
    path = tmp_path / "agent.json"
    path.write_text(json.dumps(cfg))
    return str(path)


def plan(points: list[tuple[float, float, RoadOption]]):
    gps = []
    world = []
    for x, y, cmd in points:
        lat, lon = world_to_gnss(x, y)
        gps.append(({"lat": lat, "lon": lon, "z": 0.0}, cmd))
        world.append((Transform(Location(x, y, 0.0)), cmd))
    return gps, world


ROUTE = [(0.0, 0.0, RoadOption.LANEFOLLOW), (0.0, -20.0, RoadOption.LEFT), (-30.0, -20.0, RoadOption.STRAIGHT),
         (-30.0, -60.0, RoadOption.VOID)]


@pytest.fixture(scope="module")
def agent(tmp_path_factory: pytest.TempPathFactory) -> LeTFuserAgent:
    a = LeTFuserAgent(write_config(tmp_path_factory.mktemp("agent")))
    a.set_global_plan(*plan(ROUTE))
    return a


def test_entry_point_and_base_class() -> None:
    assert get_entry_point() == "LeTFuserAgent"
    assert issubclass(LeTFuserAgent, AutonomousAgent)


def test_sensor_suite(agent: LeTFuserAgent) -> None:
    sensors = agent.sensors()
    ids = [s["id"] for s in sensors]
    assert len(ids) == len(set(ids)) == 9
    cams = [s for s in sensors if s["type"].startswith("sensor.camera.")]
    assert len(cams) == 6
    assert {s["type"] for s in cams} == {"sensor.camera.rgb", "sensor.camera.depth"}
    for s in cams:
        assert (s["x"], s["y"], s["z"], s["width"], s["height"], s["fov"]) == (1.3, 0.0, 2.3, 320, 160, 60)
        assert s["yaw"] == {"left": -60.0, "front": 0.0, "right": 60.0}[s["id"].split("_")[1]]
    assert {s["type"] for s in sensors} - {c["type"] for c in cams} == {
        "sensor.other.gnss", "sensor.other.imu", "sensor.speedometer"}
    for s in sensors:
        assert {"type", "id", "x", "y", "z", "roll", "pitch", "yaw"} <= set(s)


def test_run_step_returns_a_valid_control(agent: LeTFuserAgent) -> None:
    control = agent.run_step(synthetic_input_data(0.0, 0.0, NORTH, speed=2.0), timestamp=0.05)
    assert control.validation_error() is None
    assert agent.last_decision is not None and agent.last_decision.mode == "one_of"
    assert agent.last_outputs["segmentation"].shape == (1, 23, 160, 768)


def test_target_point_and_command_follow_the_route(tmp_path: Path) -> None:
    a = LeTFuserAgent(write_config(tmp_path))
    a.set_global_plan(*plan(ROUTE))
    a.run_step(synthetic_input_data(0.0, 0.0, NORTH), 0.05)
    # next point 20 m straight ahead (north): forward is −y in the model's frame
    np.testing.assert_allclose(a.last_target_point, [0.0, -20.0], atol=0.01)
    assert a.last_command == RoadOption.LEFT and command_index(a.last_command) == 0
    # within 4 m of that point: the planner moves on to the next one, 30 m to the left
    a.run_step(synthetic_input_data(0.0, -17.0, NORTH), 0.10)
    np.testing.assert_allclose(a.last_target_point, [-30.0, -3.0], atol=0.01)
    assert a.last_command == RoadOption.STRAIGHT
    # facing east (compass π/2) the same point is behind-left
    a.run_step(synthetic_input_data(0.0, -17.0, math.pi / 2), 0.15)
    np.testing.assert_allclose(a.last_target_point, [-3.0, 30.0], atol=0.01)


def test_void_maps_to_lanefollow() -> None:
    assert command_index(RoadOption.VOID) == command_index(RoadOption.LANEFOLLOW) == 3
    assert [command_index(c) for c in (1, 2, 3, 4, 5, 6)] == [0, 1, 2, 3, 4, 5]


def test_planner_keeps_the_last_point() -> None:
    gps, _ = plan(ROUTE[:2])
    p = RoutePlanner()
    p.set_route(gps)
    end = gps_to_metres(gps[1][0]["lat"], gps[1][0]["lon"])
    point, cmd = p.run_step(end)
    np.testing.assert_allclose(point, end)
    assert cmd == RoadOption.LEFT


def test_target_to_local_nan_compass_counts_as_north() -> None:
    np.testing.assert_allclose(target_to_local(np.array([10.0, 0.0]), np.zeros(2), float("nan")), [0.0, -10.0],
                               atol=1e-9)


def test_strip_assembly() -> None:
    data = synthetic_input_data()
    for pos, value in (("left", 10), ("front", 20), ("right", 30)):
        img = np.zeros((160, 320, 4), np.uint8)
        img[..., 0] = value  # blue
        img[..., 2] = (np.arange(320) % 256).astype(np.uint8)[None, :]  # red = camera column
        data[f"rgb_{pos}"] = (0, img)
        depth = np.zeros((160, 320))
        depth[:, :] = value + np.arange(320)[None, :] / 100.0
        data[f"depth_{pos}"] = (0, encode_depth(depth))
    rgb = rgb_strip(data)
    assert rgb.shape == (160, 768, 3)
    assert (rgb[0, :224, 2] == 10).all() and (rgb[0, 224:544, 2] == 20).all() and (rgb[0, 544:, 2] == 30).all()
    assert rgb[0, 0, 0] == 96 and rgb[0, 223, 0] == 319 % 256  # left keeps its right 224 columns
    assert rgb[0, 224, 0] == 0 and rgb[0, 543, 0] == 63  # front keeps all (319 % 256)
    assert rgb[0, 544, 0] == 0 and rgb[0, 767, 0] == 223  # right keeps its left 224
    d = depth_strip(data)
    np.testing.assert_allclose(d[0, [0, 224, 767]], [10.96, 20.0, 32.23], atol=1e-3)


def test_depth_decoding_formula() -> None:
    px = np.array([[[3, 2, 1, 255]]], np.uint8)  # B, G, R, A
    expected = 1000.0 * (1 + 256 * 2 + 65536 * 3) / (256**3 - 1)
    assert decode_depth(px)[0, 0] == pytest.approx(expected, rel=1e-6)
    np.testing.assert_allclose(decode_depth(encode_depth(np.array([[0.5, 10.0, 999.0]])))[0], [0.5, 10.0, 999.0],
                               atol=1e-4)


def test_run_step_needs_a_plan(tmp_path: Path) -> None:
    a = LeTFuserAgent(write_config(tmp_path))
    with pytest.raises(RuntimeError, match="set_global_plan"):
        a.run_step(synthetic_input_data(), 0.05)


def test_loads_weights(tmp_path: Path, inputs) -> None:
    torch.manual_seed(11)
    model = build_model("lite")
    save_weights(model, tmp_path / "w" / "lite.safetensors")
    a = LeTFuserAgent(write_config(tmp_path, weights="w/lite.safetensors", allow_random_init=False))
    batch = inputs(1)
    with torch.inference_mode():
        assert torch.equal(a.model(*batch)["waypoints"], model(*batch)["waypoints"])


def test_config_errors(tmp_path: Path) -> None:
    with pytest.raises(AgentConfigError, match="allow_random_init"):
        LeTFuserAgent(write_config(tmp_path, allow_random_init=False))
    with pytest.raises(WeightsError, match="not found"):
        LeTFuserAgent(write_config(tmp_path, weights="missing.safetensors"))
    with pytest.raises(AgentConfigError, match="pid_only"):
        LeTFuserAgent(write_config(tmp_path, model_options={"no_control_branch": True}))
    with pytest.raises(AgentConfigError, match="unknown keys"):
        LeTFuserAgent(write_config(tmp_path, wieghts="x"))
    with pytest.raises(AgentConfigError, match="control_mode"):
        LeTFuserAgent(write_config(tmp_path, control_mode="fastest"))
    with pytest.raises(AgentConfigError, match="not found"):
        LeTFuserAgent(str(tmp_path / "absent.json"))
    with pytest.raises(AgentConfigError, match="bad model config"):
        LeTFuserAgent(write_config(tmp_path, model="giant"))
    with pytest.raises(AgentConfigError, match="speed_input must be true or false"):
        LeTFuserAgent(write_config(tmp_path, model_options={"speed_input": "false"}))
    with pytest.raises(AgentConfigError, match=r"unknown controller keys \['standstill_guard'\]"):
        LeTFuserAgent(write_config(tmp_path, controller={"standstill_guard": True}))  # a retired trial


@pytest.mark.parametrize("key, value", [("creep", {}), ("red_light_stop", 0.5),
                                        ("lamp_stop", {"weights": "x.safetensors", "threshold": 0.5})])
def test_config_keys_of_retired_trials_are_refused_by_name(tmp_path: Path, key: str, value: object) -> None:
    with pytest.raises(AgentConfigError, match=f'"{key}" was .*a trial that was not shipped.*remove the key'):
        LeTFuserAgent(write_config(tmp_path, **{key: value}))
    with pytest.raises(AgentConfigError, match=f'"{key}" was'):  # null too: the key itself is gone
        LeTFuserAgent(write_config(tmp_path, **{key: None}))


def test_fingerprint_follows_the_weights_bytes_and_settings_not_the_paths(tmp_path: Path) -> None:
    torch.manual_seed(5)
    save_weights(build_model("lite"), tmp_path / "a" / "net.safetensors")
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "net.safetensors").write_bytes((tmp_path / "a" / "net.safetensors").read_bytes())
    one = LeTFuserAgent(write_config(tmp_path / "a", weights="net.safetensors", allow_random_init=False))
    two = LeTFuserAgent(write_config(tmp_path / "b", weights="net.safetensors", allow_random_init=False))
    assert one.fingerprint() == two.fingerprint() and len(one.fingerprint()) == 64
    torch.manual_seed(6)
    save_weights(build_model("lite"), tmp_path / "b" / "net.safetensors")  # same path, another network
    other = LeTFuserAgent(write_config(tmp_path / "b", weights="net.safetensors", allow_random_init=False))
    assert other.fingerprint() != one.fingerprint()
    mode = LeTFuserAgent(write_config(tmp_path / "a", weights="net.safetensors", allow_random_init=False,
                                      control_mode="pid_only"))
    assert mode.fingerprint() != one.fingerprint()


def test_the_shipped_agent_keeps_its_fingerprint() -> None:
    """The hash that results files of the shipped agent hold (written before the opt-in trials were
    retired: their null settings stay in the hash), so those files still resume."""
    assert LeTFuserAgent("").fingerprint() == "ae32bc40d3190083cc8086a54456cf4c7713b6680d022395e21364d3fa61fd4c"


def test_weights_for_another_config(tmp_path: Path) -> None:
    save_weights(build_model("lite", no_side_sdc=True), tmp_path / "other.safetensors")
    with pytest.raises(WeightsError, match="side_maps"):
        LeTFuserAgent(write_config(tmp_path, weights="other.safetensors", allow_random_init=False))
    save_weights(build_model("lite", speed_input=False), tmp_path / "no_speed.safetensors")
    with pytest.raises(WeightsError, match="speed_input: False != True.*model_options"):
        LeTFuserAgent(write_config(tmp_path, weights="no_speed.safetensors", allow_random_init=False))
    agent = LeTFuserAgent(write_config(tmp_path, weights="no_speed.safetensors", allow_random_init=False,
                                       model_options={"speed_input": False}))
    assert agent.model.config.speed_input is False


def test_shipped_configs() -> None:
    root = Path(__file__).resolve().parents[3] / "agents" / "letfuser" / "configs"
    a = LeTFuserAgent(str(root / "lite_random.json"))
    assert a.model.config.name == "lite" and a.controller.mode == "one_of"
    with pytest.raises(WeightsError, match="not found.*python -m letfuser_bench.train"):
        LeTFuserAgent(str(root / "paper.json"))  # no paper weights ship (CPU-only project)


def test_default_config_loads_the_shipped_lite_weights() -> None:
    """No config file: the shipped agent, its weights trained by this project (MODEL_CARD.md)."""
    from letfuser_bench.agents.letfuser.agent import DEFAULT_CONFIG

    a = LeTFuserAgent("")
    assert a.config_path == str(DEFAULT_CONFIG)
    assert a.model.config.name == "lite"
    shipped = Path(a.settings["weights"])
    assert shipped.is_file() and shipped.stat().st_size < 20e6
    assert (shipped.parent / "MODEL_CARD.md").is_file()
    meta = json.loads(shipped.with_suffix(".json").read_text())
    assert "Acc_TL" in json.dumps(meta) and "epoch" in json.dumps(meta), "the sidecar records its training"
    assert a.model.config.speed_input is False  # the shipped network does not read the speed (MODEL_CARD.md)


def test_the_shipped_network_with_the_speed_input_loads() -> None:
    """configs/lite_speed.json: the earlier shipped file, with the paper's inputs (the speed among them)."""
    root = Path(__file__).resolve().parents[3] / "agents" / "letfuser" / "configs"
    a = LeTFuserAgent(str(root / "lite_speed.json"))
    assert a.model.config.speed_input is True and a.model.config.name == "lite"
    assert json.loads(Path(a.settings["weights"]).with_suffix(".json").read_text())["extra"]["epoch"] == 13


def test_depth_decoding_without_image_shape() -> None:
    px = np.array([3, 2, 1, 255], np.uint8)  # a lone pixel: the numpy path
    assert decode_depth(px) == pytest.approx(1000.0 * (1 + 256 * 2 + 65536 * 3) / (256**3 - 1), rel=1e-6)
