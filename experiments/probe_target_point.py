"""The LeTFuser agent, driving exactly as the shipped one, re-asking its network with the target
point moved: does the network steer for the road or for the route point?

    PROBE_OUT=probe.jsonl PROBE_FROM=30 PROBE_TO=45 python -m letfuser_bench.run --scenario 1WN \\
        --routes short --routes-subset 3 --track letfuser --agent experiments/probe_target_point.py \\
        --agent-config agents/letfuser/configs/lite.json

Every 5 ticks with ``PROBE_FROM`` ≤ t ≤ ``PROBE_TO`` [s] (default the whole route), one JSON row:
time [s]; the target point fed (ego frame: x right, y = −forward) [m]; the applied steer; the
network's MLP steer and waypoints [m]; and the same two outputs with the target point moved
straight ahead at the same distance (``straight``) and mirrored to the other side (``mirrored``).
The extra forward passes do not change the driving: the record equals the shipped agent's.
``--track letfuser`` is needed because this plug-in is not the registered ``letfuser`` agent.
"""
from __future__ import annotations

import json
import math
import os
from typing import Any

import numpy as np
import torch

from letfuser_bench.agents.base import AgentInputError, VehicleControl
from letfuser_bench.agents.letfuser.agent import LeTFuserAgent


def get_entry_point() -> str:
    return "TargetPointProbeAgent"


def _seconds(name: str, default: float) -> float:
    text = os.environ.get(name)
    if text is None:
        return default
    try:
        return float(text)
    except ValueError:
        raise AgentInputError(f"{name}={text!r}: give a number of seconds") from None


class TargetPointProbeAgent(LeTFuserAgent):
    """:class:`LeTFuserAgent` that logs its network's answer to moved target points."""

    def setup(self, path_to_conf_file: str) -> None:
        self.probe_out = os.environ.get("PROBE_OUT")
        if not self.probe_out:
            raise AgentInputError("set PROBE_OUT to the JSON-lines file for the probe rows")
        self.probe_from, self.probe_to = _seconds("PROBE_FROM", 0.0), _seconds("PROBE_TO", math.inf)
        super().setup(path_to_conf_file)

    def model_inputs(self, input_data: dict[str, tuple[int, Any]]) -> tuple[tuple[torch.Tensor, ...], float]:
        tensors, speed = super().model_inputs(input_data)
        self._probe_inputs = tensors
        return tensors, speed

    def _answer(self, target: list[float]) -> dict[str, Any]:
        rgb, depth, _, speed, command = self._probe_inputs
        with torch.inference_mode():
            out = self.model(rgb, depth, torch.tensor([target], dtype=torch.float32), speed, command)
        return {"mlp_steer": round(float(out["steer"][0]), 4),
                "waypoints": np.round(out["waypoints"][0].numpy().astype(np.float64), 3).tolist()}

    def run_step(self, input_data: dict[str, Any], timestamp: float) -> VehicleControl:
        control = super().run_step(input_data, timestamp)
        t = float(timestamp)
        if self.probe_from <= t <= self.probe_to and self.step % 5 == 0:
            right, minus_ahead = (float(v) for v in self._probe_inputs[2][0])
            row = {"t": round(t, 3), "target_point": [round(right, 3), round(minus_ahead, 3)],
                   "steer": control.steer,
                   "mlp_steer": round(float(self.last_outputs["steer"][0]), 4),
                   "waypoints": np.round(self.last_outputs["waypoints"][0].numpy().astype(np.float64), 3).tolist(),
                   "straight": self._answer([0.0, -math.hypot(right, minus_ahead)]),
                   "mirrored": self._answer([-right, minus_ahead])}
            with open(self.probe_out, "a") as f:
                f.write(json.dumps(row) + "\n")
        return control
