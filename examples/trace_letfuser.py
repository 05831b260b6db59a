"""The LeTFuser agent, driving exactly as the shipped one, with a tick-by-tick trace.

    LETFUSER_TRACE_DIR=trace LETFUSER_TRACE_EVERY=10 python -m letfuser_bench.run --scenario 1WN \\
        --routes short --routes-subset 1 --track letfuser --agent examples/trace_letfuser.py \\
        --agent-config agents/letfuser/configs/lite.json

Each route run writes, under ``$LETFUSER_TRACE_DIR/<pid>-<n>/``:

* ``trace.jsonl``: one row per tick: time [s]; world position ``x``, ``y`` [m] and yaw [rad] (from
  the GNSS and the compass); speed [m/s]; the predicted waypoints and the target point (the
  model's ego frame: x right, y = −forward) [m]; the command; the applied steer, throttle and
  brake, and the parts they came from (PID, MLP, the desired speed [m/s]); the red-light
  head's probability;
* ``rgb_<tick>.png``: the network's 160×768 RGB strip every ``$LETFUSER_TRACE_EVERY`` ticks
  (default 10, i.e. 0.5 s at 20 Hz; 0 saves none).

``--track letfuser`` is needed because this plug-in is not the registered ``letfuser`` agent.
The trace does not change the driving: the record equals the shipped agent's.
"""
from __future__ import annotations

import itertools
import json
import os
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from letfuser_bench.agents.base import AgentInputError, VehicleControl
from letfuser_bench.agents.baselines import compass_to_yaw, gps_to_world
from letfuser_bench.agents.letfuser.agent import LeTFuserAgent
from letfuser_bench.agents.letfuser.sensors import rgb_strip

_RUNS = itertools.count()


def get_entry_point() -> str:
    return "TraceLeTFuserAgent"


class TraceLeTFuserAgent(LeTFuserAgent):
    """:class:`LeTFuserAgent` that appends each tick to a trace (see the module docstring)."""

    def setup(self, path_to_conf_file: str) -> None:
        root = os.environ.get("LETFUSER_TRACE_DIR")
        if not root:
            raise AgentInputError("set LETFUSER_TRACE_DIR to the folder for the traces")
        every = os.environ.get("LETFUSER_TRACE_EVERY", "10")
        if not every.isdigit():
            raise AgentInputError(f"LETFUSER_TRACE_EVERY={every!r}: give a whole number of ticks (0 = no images)")
        self.trace_every = int(every)
        self.trace_dir = Path(root) / f"{os.getpid()}-{next(_RUNS)}"  # made at the first tick: the
        super().setup(path_to_conf_file)  # harness also builds the agent once for its identity

    def run_step(self, input_data: dict[str, Any], timestamp: float) -> VehicleControl:
        control = super().run_step(input_data, timestamp)
        lat, lon = (float(v) for v in input_data["gps"][1][:2])
        x, y = gps_to_world(lat, lon)
        out, decision = self.last_outputs, self.last_decision
        row = {
            "t": round(float(timestamp), 3), "x": round(x, 3), "y": round(y, 3),
            "yaw": round(compass_to_yaw(float(np.asarray(input_data["imu"][1])[-1])), 4),
            "speed": round(float(input_data["speed"][1]["speed"]), 4),
            "waypoints": np.round(out["waypoints"][0].numpy().astype(np.float64), 3).tolist(),
            "target_point": np.round(np.asarray(self.last_target_point, dtype=np.float64), 3).tolist(),
            "command": int(self.last_command),
            "steer": control.steer, "throttle": control.throttle, "brake": control.brake,
            "pid_steer": decision.pid_steer, "pid_throttle": decision.pid_throttle,
            "mlp_steer": decision.mlp_steer, "mlp_throttle": decision.mlp_throttle,
            "desired_speed": decision.desired_speed, "red_light": round(float(out["red_light"][0]), 5),
        }
        self.trace_dir.mkdir(parents=True, exist_ok=True)
        with (self.trace_dir / "trace.jsonl").open("a") as f:
            f.write(json.dumps(row) + "\n")
        if self.trace_every and self.step % self.trace_every == 0:
            cv2.imwrite(str(self.trace_dir / f"rgb_{self.step:05d}.png"), rgb_strip(input_data, self.rig)[:, :, ::-1])
        return control
