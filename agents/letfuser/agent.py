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
      "lamp_stop": null,               # null: off (the paper); {"weights": FILE, "threshold": p}: brake
                                       # while the lamp detector's red-light probability >= p; an optional
                                       # "max_wait_s": s stops obeying it after s [s] standing still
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
from .lamp_detector import LampDetector, load_lamp_detector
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
    "num_threads", "tune_allocator", "creep", "red_light_stop", "lamp_stop",
}
_LAMP_KEYS = {"weights", "threshold"}
_LAMP_OPTIONAL = {"max_wait_s"}
STILL_SPEED = 0.1
"""[m/s] below which the car counts as standing for ``"lamp_stop"``'s ``max_wait_s``."""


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
        "creep": None, "red_light_stop": None, "lamp_stop": None,
    }
    settings.update(data)
    stop = settings["red_light_stop"]
    if stop is not None and (isinstance(stop, bool) or not isinstance(stop, (int, float)) or not 0.0 < stop < 1.0):
        raise AgentConfigError(str(p), f'"red_light_stop" {stop!r}: give null (off, the paper) or a probability '
                                       f'in (0, 1) of the red-light head above which the car brakes')
    lamp = settings["lamp_stop"]
    if lamp is not None:
        settings["lamp_stop"] = _lamp_stop_settings(p, lamp)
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


def _lamp_stop_settings(path: Path, lamp: Any) -> dict[str, Any]:
    """``"lamp_stop"`` checked, its weights path resolved against the config's folder."""
    if not isinstance(lamp, dict) or not _LAMP_KEYS <= set(lamp) <= _LAMP_KEYS | _LAMP_OPTIONAL:
        raise AgentConfigError(str(path), f'"lamp_stop" {lamp!r}: give null (off, the paper) or '
                                          f'{{"weights": "FILE.safetensors", "threshold": p}} with p in (0, 1), '
                                          f'optionally with "max_wait_s": s > 0')
    t = lamp["threshold"]
    if isinstance(t, bool) or not isinstance(t, (int, float)) or not 0.0 < t < 1.0:
        raise AgentConfigError(str(path), f'"lamp_stop" threshold {t!r}: give a probability in (0, 1)')
    if not isinstance(lamp["weights"], str) or not lamp["weights"]:
        raise AgentConfigError(str(path), f'"lamp_stop" weights {lamp["weights"]!r}: give the path of a '
                                          f'lamp-detector file (python -m letfuser_bench.train_lamps)')
    wait = lamp.get("max_wait_s")
    if wait is not None and (isinstance(wait, bool) or not isinstance(wait, (int, float)) or not wait > 0):
        raise AgentConfigError(str(path), f'"lamp_stop" max_wait_s {wait!r}: give null (obey it however long) or '
                                          f'seconds > 0, e.g. 70 (longer than any red light)')
    w = Path(lamp["weights"])
    return {"weights": os.path.normpath(w if w.is_absolute() else (path.parent / w)), "threshold": float(t),
            "max_wait_s": None if wait is None else float(wait)}


def _file_digest(path: str) -> str:
    """``"sha256:<hex>"`` of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as fd:
        for chunk in iter(lambda: fd.read(1 << 20), b""):
            digest.update(chunk)
    return "sha256:" + digest.hexdigest()


class LeTFuserAgent(AutonomousAgent):
    """LeTFuser driving from three RGB-D cameras, GNSS, IMU and speedometer.

    After :meth:`set_global_plan`, each :meth:`run_step` builds the 160×768
    strip, finds the target point and command from the route, runs the
    network under ``torch.inference_mode()`` and combines its PID and MLP
    controls (``control_mode``). With ``"creep"`` set, a :class:`StuckCreeper`
    may override that control (``creeping`` is then true). With ``"red_light_stop"``
    p set, a red-light probability ≥ p from the network's head brakes fully
    (``red_light_stopped`` is then true; the paper's controller ignores the head), over
    the creep too. With ``"lamp_stop"`` set, the lamp detector's red-light probability
    (``lamp_red_light``) at or above its threshold brakes the same way (``lamp_stopped``),
    unless the car has stood still for more than its ``max_wait_s`` (a false alarm: no red
    lasts that long), until it moves again.
    ``last_decision`` keeps the controller's own decision either way.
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
        self.lamp_detector: LampDetector | None = None
        if s["lamp_stop"] is not None:
            self.lamp_detector, _ = load_lamp_detector(s["lamp_stop"]["weights"])
        self.creeping = False
        self.red_light_stopped = False
        self.lamp_stopped = False
        self.lamp_red_light: float | None = None
        self._standing_since: float | None = None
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
        self._standing_since = None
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
        if self.lamp_detector is not None:
            with torch.inference_mode():
                self.lamp_red_light = float(self.lamp_detector(inputs[0])["red_light"][0])
            lamp = self.settings["lamp_stop"]
            if speed >= STILL_SPEED:
                self._standing_since = None
            elif self._standing_since is None:
                self._standing_since = float(timestamp)
            waited = 0.0 if self._standing_since is None else float(timestamp) - self._standing_since
            self.lamp_stopped = self.lamp_red_light >= lamp["threshold"] and not (
                lamp["max_wait_s"] is not None and waited > lamp["max_wait_s"])
            if self.lamp_stopped:
                throttle, brake = 0.0, 1.0
        return VehicleControl(steer=steer, throttle=throttle, brake=brake)

    def fingerprint(self) -> str:
        """sha256 of the resolved settings (defaults filled in), with the weights files' paths
        replaced by the sha256 of their bytes: two agents with the same fingerprint drive
        the same network with the same rules, wherever their files lie."""
        settings = dict(self.settings)
        if settings["weights"] is not None:
            settings["weights"] = _file_digest(settings["weights"])
        if settings["lamp_stop"] is None:
            del settings["lamp_stop"]  # so that results written before the setting existed still resume
        else:
            settings["lamp_stop"] = {**settings["lamp_stop"], "weights": _file_digest(settings["lamp_stop"]["weights"])}
        return hashlib.sha256(json.dumps(settings, sort_keys=True, default=str).encode()).hexdigest()

    def destroy(self) -> None:
        self.last_outputs = None
        self._planner = None
