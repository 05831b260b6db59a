"""The LeTFuser agent: six cameras + GNSS/IMU/speedometer in, a VehicleControl out.

Config file (JSON)::

    {
      "model": "lite",                 # named model config ("paper" | "lite")
      "model_options": {},             # e.g. {"no_side_sdc": true} (see named_config)
      "weights": "weights/lite.safetensors",   # relative to this file; null = none
      "allow_random_init": false,      # required (true) for "weights": null
      "seed": 0,                       # random init seed
      "control_mode": "one_of",        # one_of | both_must | pid_only | mlp_only
      "controller": {},                # ControllerConfig overrides
      "creep": null,                   # null: off (the paper); {} or CreepConfig overrides: on
      "red_light_stop": null,          # null: off (the paper); p in (0, 1): brake while red_light >= p
      "num_threads": null,             # torch intra-op threads (null: the harness's 1, evaluator.AGENT_TORCH_THREADS)
      "tune_allocator": true           # keep freed memory in the process (faster on CPU)
    }

Problems with the file raise :class:`AgentConfigError`; problems with the
weights :class:`agents.letfuser.weights.WeightsError`; both name the file.
"""
from __future__ import annotations

import hashlib
import json
import os
from dataclasses import fields, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from agents.base import AgentInputError, AutonomousAgent, RoadOption, Track, Transform, VehicleControl

from .config import named_config
from .controller import CONTROL_MODES, ControlDecision, ControllerConfig, LeTFuserController
from .creep import CreepConfig, StuckCreeper, front_obstacle, nearest_road_depth
from .model import LeTFuser
from .planner import RoutePlanner, command_index, gps_to_metres, target_to_local
from .runtime import tune_cpu_allocator
from .sensors import DEFAULT_RIG, depth_strip, letfuser_sensors, rgb_strip
from .weights import WeightsError, load_weights


def get_entry_point() -> str:
    """Leaderboard convention: the agent class name of this module."""
    return "LeTFuserAgent"


class AgentConfigError(AgentInputError):
    """The agent's config file is missing, malformed or inconsistent."""

    def __init__(self, path: str, problem: str) -> None:
        self.path = path
        self.problem = problem
        super().__init__(f"LeTFuser agent config '{path}': {problem}")


_KEYS = {
    "model", "model_options", "weights", "allow_random_init", "seed", "control_mode", "controller",
    "num_threads", "tune_allocator", "creep", "red_light_stop",
}


DEFAULT_CONFIG = Path(__file__).resolve().parent / "configs" / "lite.json"
"""The shipped agent: ``lite`` with the weights trained by this project (see weights/MODEL_CARD.md)."""


def load_agent_settings(path: str | Path) -> dict[str, Any]:
    """Read and check the agent config file (``""``: :data:`DEFAULT_CONFIG`); returns the
    settings with defaults filled."""
    p = Path(path) if str(path) else DEFAULT_CONFIG
    try:
        data = json.loads(p.read_text())
    except FileNotFoundError:
        raise AgentConfigError(str(p), "not found") from None
    except (OSError, json.JSONDecodeError) as exc:
        raise AgentConfigError(str(p), f"not readable JSON ({exc})") from None
    if not isinstance(data, dict):
        raise AgentConfigError(str(p), "must hold a JSON object")
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise AgentConfigError(str(p), f"unknown keys {unknown}; known: {sorted(_KEYS)}")
    settings = {
        "model": "lite", "model_options": {}, "weights": None, "allow_random_init": False, "seed": 0,
        "control_mode": "one_of", "controller": {}, "num_threads": None, "tune_allocator": True,
        "creep": None, "red_light_stop": None,
    }
    settings.update(data)
    stop = settings["red_light_stop"]
    if stop is not None and (isinstance(stop, bool) or not isinstance(stop, (int, float)) or not 0.0 < stop < 1.0):
        raise AgentConfigError(str(p), f'"red_light_stop" {stop!r}: give null (off, the paper) or a probability '
                                       f'in (0, 1) of the red-light head above which the car brakes')
    if settings["control_mode"] not in CONTROL_MODES:
        raise AgentConfigError(str(p), f"control_mode {settings['control_mode']!r} not in {list(CONTROL_MODES)}")
    if settings["weights"] is None and not settings["allow_random_init"]:
        raise AgentConfigError(
            str(p), '"weights" is null: give a weights file, or set "allow_random_init": true (tests only)'
        )
    if settings["weights"] is not None:
        w = Path(settings["weights"])
        settings["weights"] = os.path.normpath(w if w.is_absolute() else (p.parent / w))
    return settings


class LeTFuserAgent(AutonomousAgent):
    """LeTFuser driving from three RGB-D cameras, GNSS, IMU and speedometer.

    After :meth:`set_global_plan`, each :meth:`run_step` builds the 160×768
    strip, finds the target point and command from the route, runs the
    network under ``torch.inference_mode()`` and combines its PID and MLP
    controls (``control_mode``). With ``"creep"`` set, a :class:`StuckCreeper`
    may override that control (``creeping`` is then true). With ``"red_light_stop"``
    p set, a red-light probability ≥ p from the network's head brakes fully
    (``red_light_stopped`` is then true; the paper's controller ignores the head), over
    the creep too. ``last_decision`` keeps the controller's own decision either way.
    """

    def setup(self, path_to_conf_file: str) -> None:
        self.track = Track.SENSORS
        self.config_path = str(path_to_conf_file) or str(DEFAULT_CONFIG)
        s = load_agent_settings(path_to_conf_file)
        self.settings = s
        if s["tune_allocator"]:
            tune_cpu_allocator()
        if s["num_threads"] is not None:
            torch.set_num_threads(int(s["num_threads"]))
        try:
            model_cfg = named_config(s["model"], **dict(s["model_options"]))
        except (ValueError, TypeError) as exc:
            raise AgentConfigError(self.config_path, f"bad model config: {exc}") from None
        if not model_cfg.control_branch and s["control_mode"] != "pid_only":
            raise AgentConfigError(
                self.config_path, f"the model has no control branch; control_mode must be 'pid_only', "
                f"not {s['control_mode']!r}"
            )
        if s["weights"] is not None and not Path(s["weights"]).is_file():
            raise WeightsError(s["weights"], "not found")  # before building a large model for nothing
        with torch.random.fork_rng():
            torch.manual_seed(int(s["seed"]))
            self.model = LeTFuser(model_cfg)
        if s["weights"] is not None:
            load_weights(self.model, s["weights"])
        self.model.eval()
        try:
            known = {f.name for f in fields(ControllerConfig)}
            overrides = dict(s["controller"])
            if set(overrides) - known:
                raise ValueError(f"unknown controller keys {sorted(set(overrides) - known)}")
            ctrl_cfg = replace(ControllerConfig(), **overrides)
        except (TypeError, ValueError) as exc:
            raise AgentConfigError(self.config_path, str(exc)) from None
        self.controller = LeTFuserController(s["control_mode"], ctrl_cfg)
        self.rig = DEFAULT_RIG
        self.creeper: StuckCreeper | None = None
        if s["creep"] is not None:
            try:
                if not isinstance(s["creep"], dict):
                    raise ValueError('"creep" must be null (off) or an object of creep settings')
                known = {f.name for f in fields(CreepConfig)}
                if set(s["creep"]) - known:
                    raise ValueError(f"unknown creep keys {sorted(set(s['creep']) - known)}; known: {sorted(known)}")
                creep = CreepConfig(**s["creep"])
                road = nearest_road_depth(self.rig)
                if creep.clear_distance >= road:
                    raise ValueError(f"creep clear_distance {creep.clear_distance} must be below {road:.2f} m, "
                                     "where the front camera starts to see the road")
                self.creeper = StuckCreeper(creep)
            except (TypeError, ValueError) as exc:
                raise AgentConfigError(self.config_path, str(exc)) from None
        self.creeping = False
        self.red_light_stopped = False
        self._planner: RoutePlanner | None = None
        self.step = -1
        self.last_decision: ControlDecision | None = None
        self.last_target_point: np.ndarray | None = None
        self.last_command: RoadOption | None = None
        self.last_outputs: dict[str, torch.Tensor] | None = None

    def sensors(self) -> list[dict[str, Any]]:
        return letfuser_sensors(self.rig)

    def set_global_plan(
        self,
        global_plan_gps: list[tuple[dict[str, float], RoadOption]],
        global_plan_world_coord: list[tuple[Transform, RoadOption]],
    ) -> None:
        super().set_global_plan(global_plan_gps, global_plan_world_coord)
        self._planner = RoutePlanner(min_distance=4.0, max_distance=50.0)
        self._planner.set_route(global_plan_gps)
        self.creeping = False
        if self.creeper is not None:
            self.creeper.reset()

    def route_target(self, gps: Any, compass: float) -> tuple[np.ndarray, RoadOption]:
        """Target point (ego frame: x right, y = −forward) [m] and command for this tick."""
        if self._planner is None:
            raise RuntimeError("LeTFuserAgent.run_step called before set_global_plan")
        position = gps_to_metres(float(gps[0]), float(gps[1]))
        next_point, command = self._planner.run_step(position)
        return target_to_local(next_point, position, compass), command

    def model_inputs(self, input_data: dict[str, tuple[int, Any]]) -> tuple[tuple[torch.Tensor, ...], float]:
        """The model's five input tensors (batch 1) and the measured speed [m/s]."""
        rgb = rgb_strip(input_data, self.rig)
        depth = depth_strip(input_data, self.rig)
        compass = float(np.asarray(input_data["imu"][1])[-1])
        speed = float(input_data["speed"][1]["speed"])
        target, command = self.route_target(input_data["gps"][1], compass)
        self.last_target_point, self.last_command = target, command
        tensors = (
            torch.from_numpy(rgb).permute(2, 0, 1).unsqueeze(0),
            torch.from_numpy(depth).view(1, 1, *depth.shape),
            torch.from_numpy(np.asarray(target, dtype=np.float32)).view(1, 2),
            torch.tensor([[speed]], dtype=torch.float32),
            torch.tensor([command_index(command)], dtype=torch.long),
        )
        return tensors, speed

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        self.step += 1
        inputs, speed = self.model_inputs(input_data)
        with torch.inference_mode():
            out = self.model(*inputs)
        self.last_outputs = out
        decision = self.controller.step(
            out["waypoints"][0].numpy(), speed,
            float(out["steer"][0]), float(out["throttle"][0]), float(out["brake"][0]),
        )
        self.last_decision = decision
        steer, throttle, brake = decision.steer, decision.throttle, decision.brake
        if self.creeper is not None:
            c = self.creeper.config
            blocked = front_obstacle(inputs[1][0, 0].numpy(), self.rig, c.clear_distance, c.half_width)
            self.creeping = self.creeper.update(float(timestamp), speed, blocked)
            if self.creeping:
                steer, throttle, brake = decision.pid_steer, c.throttle, 0.0
        stop = self.settings["red_light_stop"]
        self.red_light_stopped = stop is not None and float(out["red_light"][0]) >= stop
        if self.red_light_stopped:
            throttle, brake = 0.0, 1.0
        return VehicleControl(steer=steer, throttle=throttle, brake=brake)

    def fingerprint(self) -> str:
        """sha256 of the resolved settings (defaults filled in), with the weights file's path
        replaced by the sha256 of its bytes: two agents with the same fingerprint drive
        the same network with the same rules, wherever their files lie."""
        settings = dict(self.settings)
        if settings["weights"] is not None:
            digest = hashlib.sha256()
            with open(settings["weights"], "rb") as fd:
                for chunk in iter(lambda: fd.read(1 << 20), b""):
                    digest.update(chunk)
            settings["weights"] = "sha256:" + digest.hexdigest()
        return hashlib.sha256(json.dumps(settings, sort_keys=True, default=str).encode()).hexdigest()

    def destroy(self) -> None:
        self.last_outputs = None
        self._planner = None
