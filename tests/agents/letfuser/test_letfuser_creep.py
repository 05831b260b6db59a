"""The opt-in stuck detector (creep): its timer, its obstacle check and its use by the agent."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from agents.base import RoadOption
from agents.letfuser import AgentConfigError, LeTFuserAgent
from agents.letfuser.creep import CreepConfig, StuckCreeper, front_obstacle, nearest_road_depth
from agents.letfuser.sensors import DEFAULT_RIG, encode_depth
from agents.letfuser.synthetic import ground_plane_depth, synthetic_input_data

from .test_letfuser_agent import plan, write_config

DT = 0.05  # [s]


def run(creeper: StuckCreeper, t0: float, t1: float, speed: float, blocked: bool = False) -> list[bool]:
    """Creep decisions at every tick in [t0, t1) [s]."""
    return [creeper.update(round(t0 + k * DT, 6), speed, blocked) for k in range(round((t1 - t0) / DT))]


def test_creeps_after_the_stand_time_for_the_creep_duration() -> None:
    c = StuckCreeper(CreepConfig(after_s=10.0, duration_s=2.0))
    assert not any(run(c, 0.0, 10.0, speed=0.0))  # 0 .. 9.95 s standing
    assert run(c, 10.0, 12.0, speed=0.0) == [True] * 40  # the creep lasts 2 s
    assert c.creeps == 1
    assert not any(run(c, 12.0, 22.0, speed=0.0))  # the stand timer starts again
    assert run(c, 22.0, 22.05, speed=0.0) == [True] and c.creeps == 2


def test_moving_resets_the_stand_timer() -> None:
    c = StuckCreeper(CreepConfig(after_s=10.0))
    run(c, 0.0, 9.0, speed=0.0)
    run(c, 9.0, 9.5, speed=0.5)  # moved
    assert not any(run(c, 9.5, 19.45, speed=0.05))  # below standing_speed: standing again, from 9.5 s
    assert run(c, 19.5, 19.55, speed=0.05) == [True]


def test_an_obstacle_ahead_blocks_and_stops_a_creep() -> None:
    c = StuckCreeper(CreepConfig(after_s=5.0, duration_s=2.0))
    assert not any(run(c, 0.0, 8.0, speed=0.0, blocked=True))  # waits while something is ahead
    assert run(c, 8.0, 8.5, speed=0.0) == [True] * 10  # clear: creeps at once
    assert run(c, 8.5, 8.55, speed=0.3, blocked=True) == [False]  # something appears: stop creeping
    assert not any(run(c, 8.55, 13.5, speed=0.0))  # and wait the full stand time again
    assert run(c, 13.55, 13.6, speed=0.0) == [True]


def test_reset_forgets_the_route() -> None:
    c = StuckCreeper(CreepConfig(after_s=5.0))
    run(c, 0.0, 5.05, speed=0.0)
    assert c.creeps == 1
    c.reset()
    assert c.creeps == 0 and not c.update(100.0, 0.0, False)


@pytest.mark.parametrize("bad", [{"after_s": 0}, {"duration_s": -1.0}, {"throttle": 1.5}, {"throttle": 0},
                                 {"clear_distance": float("nan")}, {"half_width": "wide"}, {"throttle": True},
                                 {"after_s": True}])
def test_config_is_checked(bad: dict) -> None:
    with pytest.raises(ValueError, match="creep"):
        CreepConfig(**bad)


def strip_with(depth_front: np.ndarray) -> np.ndarray:
    """A 160×768 depth strip [m]: ground in the side cameras, ``depth_front`` in the front one."""
    rig = DEFAULT_RIG
    side = ground_plane_depth(rig)
    return np.concatenate([side[:, -rig.side_keep:], depth_front, side[:, :rig.side_keep]], axis=1)


def test_front_obstacle_sees_things_in_the_corridor_but_not_the_road() -> None:
    rig = DEFAULT_RIG
    ground = ground_plane_depth(rig)
    assert ground.min() > 7.5  # a level camera at 2.3 m sees no road closer than ~7.9 m
    assert not front_obstacle(strip_with(ground), rig, clear_distance=6.0, half_width=1.5)
    ahead = ground.copy()
    ahead[60:100, 150:170] = 4.0  # a car's rear 4 m ahead, on the axis
    assert front_obstacle(strip_with(ahead), rig, 6.0, 1.5)
    assert not front_obstacle(strip_with(ahead), rig, 3.5, 1.5)  # beyond a shorter clear distance
    aside = ground.copy()
    aside[60:100, 300:320] = 4.0  # 4 m ahead but 2.0–2.3 m to the right of the axis
    assert not front_obstacle(strip_with(aside), rig, 6.0, 1.5)
    assert front_obstacle(strip_with(aside), rig, 6.0, 2.5)
    near_side = np.full((rig.height, rig.side_keep), 2.0)  # a wall beside the ego, in a side camera
    strip = np.concatenate([near_side, ground, ground_plane_depth(rig)[:, :rig.side_keep]], axis=1)
    assert not front_obstacle(strip, rig, 6.0, 1.5)


def standing_input(t: float, obstacle: bool) -> dict:
    data = synthetic_input_data(0.0, 0.0, 0.0, speed=0.0, frame=int(round(t / DT)))
    if obstacle:
        depth = ground_plane_depth(DEFAULT_RIG)
        depth[60:100, 140:180] = 3.0
        data["depth_front"] = (data["depth_front"][0], encode_depth(depth))
    return data


ROUTE = [(0.0, 0.0, RoadOption.LANEFOLLOW), (0.0, -60.0, RoadOption.VOID)]


def test_agent_creeps_only_when_configured(tmp_path: Path) -> None:
    """A random-init network stands (or not); the creep's control comes only after the stand time."""
    on = LeTFuserAgent(write_config(tmp_path, creep={"after_s": 0.5, "duration_s": 0.2, "throttle": 0.33}))
    on.set_global_plan(*plan(ROUTE))
    controls = [on.run_step(standing_input(k * DT, obstacle=False), k * DT) for k in range(14)]
    creeping = [c.throttle == pytest.approx(0.33) and c.brake == 0.0 for c in controls]
    assert creeping == [False] * 10 + [True] * 4 and on.creeper.creeps == 1
    assert controls[-1].steer == on.last_decision.pid_steer  # steered by the PID on the waypoints
    on.set_global_plan(*plan(ROUTE))  # a new route: the stand timer starts again
    assert not on.creeping and on.creeper.creeps == 0
    on.run_step(standing_input(100.0, obstacle=False), 100.0)
    assert not on.creeping
    blocked = LeTFuserAgent(write_config(tmp_path, creep={"after_s": 0.5}))
    blocked.set_global_plan(*plan(ROUTE))
    for k in range(14):
        blocked.run_step(standing_input(k * DT, obstacle=True), k * DT)
    assert blocked.creeper.creeps == 0 and not blocked.creeping
    off = LeTFuserAgent(write_config(tmp_path))
    assert off.creeper is None and off.settings["creep"] is None
    off.set_global_plan(*plan(ROUTE))
    for k in range(14):  # the controller's own decision, untouched
        control = off.run_step(standing_input(k * DT, obstacle=False), k * DT)
        d = off.last_decision
        assert (control.steer, control.throttle, control.brake) == (d.steer, d.throttle, d.brake)


def test_agent_creep_config_errors(tmp_path: Path) -> None:
    with pytest.raises(AgentConfigError, match="unknown creep keys"):
        LeTFuserAgent(write_config(tmp_path, creep={"after": 3}))
    with pytest.raises(AgentConfigError, match="null"):
        LeTFuserAgent(write_config(tmp_path, creep=True))
    with pytest.raises(AgentConfigError, match="after_s"):
        LeTFuserAgent(write_config(tmp_path, creep={"after_s": -3}))
    with pytest.raises(AgentConfigError, match="clear_distance 8.5 must be below 8.02 m"):
        LeTFuserAgent(write_config(tmp_path, creep={"clear_distance": 8.5}))  # the road would block every creep
    with pytest.raises(AgentConfigError, match="min_throttle_mlp"):
        LeTFuserAgent(write_config(tmp_path, controller={"min_throttle_mlp": "0.1"}))


def test_nearest_road_depth_matches_the_ground_plane() -> None:
    assert nearest_road_depth(DEFAULT_RIG) == pytest.approx(ground_plane_depth(DEFAULT_RIG).min())


def test_shipped_creep_config() -> None:
    root = Path(__file__).resolve().parents[3] / "agents" / "letfuser" / "configs"
    settings = json.loads((root / "lite_creep.json").read_text())
    default = json.loads((root / "lite.json").read_text())
    assert settings["creep"] == {} and {k: settings[k] for k in default} == default  # the default agent + creep
    a = LeTFuserAgent(str(root / "lite_creep.json"))
    assert a.creeper is not None and a.creeper.config == CreepConfig()
