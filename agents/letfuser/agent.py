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
      "num_threads": null,             # torch intra-op threads (null: the harness's 1, evaluator.AGENT_TORCH_THREADS)
      "tune_allocator": true           # keep freed memory in the process (faster on CPU)
    }

Problems with the file raise :class:`AgentConfigError` (also for the keys of retired
trials, :data:`RETIRED_KEYS`); problems with the weights
:class:`letfuser_bench.agents.letfuser.weights.WeightsError` (a missing file names how to
train one); both name the file.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
from dataclasses import fields, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from letfuser_bench.agents.base import AgentInputError, AutonomousAgent, RoadOption, Track, Transform, VehicleControl
from letfuser_bench.envs.world.commands import command_index

from .config import named_config
from .controller import CONTROL_MODES, ControlDecision, ControllerConfig, LeTFuserController
from .model import LeTFuser
from .planner import RoutePlanner, gps_to_metres, target_to_local
from .runtime import tune_cpu_allocator
from .sensors import DEFAULT_RIG, depth_strip, letfuser_sensors, rgb_strip
from .weights import WeightsError, load_weights, training_hint

if TYPE_CHECKING:
    from letfuser_bench.backends.inference import RemoteModel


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
    "num_threads", "tune_allocator",
}
RETIRED_KEYS: dict[str, str] = {
    "creep": "the stuck creeper (commit c4a91fd)",
    "red_light_stop": "the brake on the red-light head (commit aaeb440)",
    "lamp_stop": "the lamp detector's brake (commit 6458fb3)",
}
"""Config keys of opt-in trials that were not shipped and are no longer in the agent (see
docs/experiments.md); a config that sets one is refused with its name."""
_FINGERPRINT_LEGACY = {"creep": None, "red_light_stop": None}
"""Settings the fingerprint hashed, as null, before the trials were retired: kept in the hash so
that a results file written then still resumes with the same agent."""


DEFAULT_CONFIG = Path(__file__).resolve().parent / "configs" / "lite.json"
"""The shipped agent: ``lite`` with the weights trained by this project (see weights/MODEL_CARD.md)."""


MAX_CONFIG_BYTES = 1 << 20
"""Largest agent config file read [bytes]: a config is a few hundred bytes; a device such as
``/dev/zero`` would otherwise be read until memory runs out."""
MAX_THREADS = 256
"""Largest ``"num_threads"`` accepted."""
_SEED_LIMIT = 2 ** 63
"""``"seed"`` must lie in [0, 2**63) (torch.manual_seed's range)."""


def _read_config(p: Path) -> Any:
    """The JSON of a regular file of at most :data:`MAX_CONFIG_BYTES`."""
    try:
        if not p.is_file():
            raise AgentConfigError(str(p), "not found" if not p.exists() else "not a regular file")
        with open(p, "rb") as fd:
            raw = fd.read(MAX_CONFIG_BYTES + 1)
    except OSError as exc:
        raise AgentConfigError(str(p), f"not readable ({exc.strerror or exc})") from None
    if len(raw) > MAX_CONFIG_BYTES:
        raise AgentConfigError(str(p), f"larger than {MAX_CONFIG_BYTES} bytes; a config is a small JSON object")
    try:
        return json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise AgentConfigError(str(p), f"not readable JSON ({exc})") from None


def _check_types(p: Path, s: dict[str, Any]) -> None:
    """Each setting's type and range, named with the key (AgentConfigError)."""
    def bad(key: str, want: str) -> AgentConfigError:
        return AgentConfigError(str(p), f'"{key}" must be {want}, not {s[key]!r}')

    def is_int(v: Any) -> bool:
        return isinstance(v, int) and not isinstance(v, bool)

    if not isinstance(s["model"], str):
        raise bad("model", 'a model name ("lite" or "paper")')
    for key in ("model_options", "controller"):
        if not isinstance(s[key], dict):
            raise bad(key, "a JSON object")
    if s["weights"] is not None and (not isinstance(s["weights"], str) or not s["weights"]):
        raise bad("weights", "a file path or null")
    for key in ("allow_random_init", "tune_allocator"):
        if not isinstance(s[key], bool):
            raise bad(key, "true or false")
    if not (is_int(s["seed"]) and 0 <= s["seed"] < _SEED_LIMIT):
        raise bad("seed", "an integer from 0 to 2**63 - 1")
    if s["num_threads"] is not None and not (is_int(s["num_threads"]) and 1 <= s["num_threads"] <= MAX_THREADS):
        raise bad("num_threads", f"null or an integer from 1 to {MAX_THREADS}")
    if s["control_mode"] not in CONTROL_MODES:
        raise AgentConfigError(str(p), f"control_mode {s['control_mode']!r} not in {list(CONTROL_MODES)}")


def load_agent_settings(path: str | Path) -> dict[str, Any]:
    """Read and check the agent config file (``""``: :data:`DEFAULT_CONFIG`); returns the
    settings with defaults filled. Every value is checked here (type, range), so a bad
    config is one AgentConfigError before the first route, not a failed setup per route."""
    p = Path(path) if str(path) else DEFAULT_CONFIG
    data = _read_config(p)
    if not isinstance(data, dict):
        raise AgentConfigError(str(p), "must hold a JSON object")
    retired = sorted(set(data) & set(RETIRED_KEYS))
    if retired:
        raise AgentConfigError(str(p), f'"{retired[0]}" was {RETIRED_KEYS[retired[0]]}, a trial that was not '
                                       f"shipped and is no longer in the agent; remove the key")
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise AgentConfigError(str(p), f"unknown keys {unknown}; known: {sorted(_KEYS)}")
    settings = {
        "model": "lite", "model_options": {}, "weights": None, "allow_random_init": False, "seed": 0,
        "control_mode": "one_of", "controller": {}, "num_threads": None, "tune_allocator": True,
    }
    settings.update(data)
    _check_types(p, settings)
    try:
        controller_config(settings["controller"])
    except (TypeError, ValueError) as exc:
        raise AgentConfigError(str(p), f'"controller": {exc}') from None
    if settings["weights"] is None and not settings["allow_random_init"]:
        raise AgentConfigError(
            str(p), '"weights" is null: give a weights file, or set "allow_random_init": true (tests only)'
        )
    if settings["weights"] is not None:
        w = Path(settings["weights"])
        settings["weights"] = os.path.normpath(w if w.is_absolute() else (p.parent / w))
    return settings


def controller_config(overrides: dict[str, Any]) -> ControllerConfig:
    """:class:`ControllerConfig` with ``overrides`` (lists become tuples); ValueError names an
    unknown key, TypeError or ValueError a bad value."""
    known = {f.name for f in fields(ControllerConfig)}
    if set(overrides) - known:
        raise ValueError(f"unknown controller keys {sorted(set(overrides) - known)}")
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in overrides.items()}
    return replace(ControllerConfig(), **values)


NETWORK_KEYS = ("model", "model_options", "weights", "seed")
"""The settings that make the network (the rest configure the controller and the process)."""
RUN_STEP_OUTPUTS = ("waypoints", "steer", "throttle", "brake")
"""The network outputs :meth:`LeTFuserAgent.run_step` uses: all that a shared network returns
(``last_outputs`` then holds only these)."""


def network_settings(settings: dict[str, Any]) -> dict[str, Any]:
    """The part of checked agent settings that :func:`build_network` needs."""
    return {k: settings[k] for k in NETWORK_KEYS}


def build_network(settings: dict[str, Any], tune_allocator: bool = False) -> LeTFuser:
    """The network of checked agent settings (:func:`network_settings`): built from its named
    config with the seeded random init, the weights loaded, in eval mode. Picklable (with
    ``functools.partial``), so that a shared inference server builds the same network;
    ``tune_allocator``: apply :func:`tune_cpu_allocator` in the process that runs it."""
    if tune_allocator:
        tune_cpu_allocator()
    model_cfg = named_config(settings["model"], **dict(settings["model_options"]))
    with torch.random.fork_rng():
        torch.manual_seed(int(settings["seed"]))
        model = LeTFuser(model_cfg)
    if settings["weights"] is not None:
        load_weights(model, settings["weights"])
    return model.eval()


def network_key(settings: dict[str, Any]) -> str:
    """The identity of the network of ``settings``: equal keys, equal networks (the weights by
    their bytes' sha256, not by path)."""
    net = network_settings(settings)
    if net["weights"] is not None:
        net["weights"] = _file_digest(net["weights"])
    return hashlib.sha256(json.dumps(net, sort_keys=True, default=str).encode()).hexdigest()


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
    controls (``control_mode``): that combination is the control, with no override.
    ``last_decision`` keeps the controller's decision (its PID and MLP parts).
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
            # before building a large model for nothing
            raise WeightsError(s["weights"], "not found", training_hint(str(s["model"])))
        from letfuser_bench.backends.inference import RemoteModel, shared_model_available

        self.model: LeTFuser | RemoteModel
        if shared_model_available():
            factory = functools.partial(build_network, network_settings(s), tune_allocator=s["tune_allocator"])
            self.model = RemoteModel(network_key(s), factory, keep=RUN_STEP_OUTPUTS)
        else:
            self.model = build_network(network_settings(s))
        self.controller = LeTFuserController(s["control_mode"], controller_config(s["controller"]))
        self.rig = DEFAULT_RIG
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
        return VehicleControl(steer=decision.steer, throttle=decision.throttle, brake=decision.brake)

    def fingerprint(self) -> str:
        """sha256 of the resolved settings (defaults filled in), with the weights files' paths
        replaced by the sha256 of their bytes: two agents with the same fingerprint drive
        the same network with the same rules, wherever their files lie (the hash also holds
        :data:`_FINGERPRINT_LEGACY`, so it is the one results files written before hold)."""
        settings = {**_FINGERPRINT_LEGACY, **self.settings}
        if settings["weights"] is not None:
            settings["weights"] = _file_digest(settings["weights"])
        return hashlib.sha256(json.dumps(settings, sort_keys=True, default=str).encode()).hexdigest()

    def destroy(self) -> None:
        self.last_outputs = None
        self._planner = None
