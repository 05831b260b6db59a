"""The agent interface, as the CARLA leaderboard 1.0 defines it.

An agent is a subclass of :class:`AutonomousAgent`. The harness makes a fresh
instance per route (the constructor calls :meth:`AutonomousAgent.setup` with
the config path), hands it the downsampled route with
:meth:`AutonomousAgent.set_global_plan`, asks :meth:`AutonomousAgent.sensors`
once, then calls :meth:`AutonomousAgent.run_step` every simulation tick (20 Hz)
and :meth:`AutonomousAgent.destroy` when the route ends, however it ends.

``input_data`` maps each sensor id to ``(frame, data)``: cameras give H×W×4
BGRA uint8 arrays, ``sensor.other.gnss`` ``[lat, lon, alt]``,
``sensor.other.imu`` ``[ax, ay, az, gx, gy, gz, compass]`` and
``sensor.speedometer`` ``{'speed': m/s}``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import Any

from letfuser_bench.envs.world.commands import RoadOption  # the one home of the commands (a shared type)


class AgentInputError(ValueError):
    """A file the user hands an agent (config, weights) is missing or wrong.

    The harness refuses such a run up front (one message, exit status 2) instead of
    recording every route as "Agent couldn't be set up"."""


class Track(Enum):
    """Leaderboard tracks: SENSORS forbids privileged inputs, MAP would allow the HD map."""

    SENSORS = "SENSORS"
    MAP = "MAP"


@dataclass
class VehicleControl:
    """CARLA-style control: steer in [-1, 1], throttle in [0, 1], brake in [0, 1]."""

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0
    hand_brake: bool = False
    reverse: bool = False

    def validation_error(self) -> str | None:
        """A message naming the first NaN or out-of-range value, or None if the control is valid."""
        for name, lo, hi in (("steer", -1.0, 1.0), ("throttle", 0.0, 1.0), ("brake", 0.0, 1.0)):
            value = getattr(self, name)
            try:
                v = float(value)
            except (TypeError, ValueError):
                return f"{name}={value!r} is not a number"
            if math.isnan(v) or math.isinf(v):
                return f"{name}={v} is not finite"
            if v < lo - 1e-6 or v > hi + 1e-6:
                return f"{name}={v:.6g} is outside [{lo:g}, {hi:g}]"
        return None


@dataclass(frozen=True)
class Location:
    """A world position [m] (x east, y south, z up)."""

    x: float
    y: float
    z: float = 0.0


@dataclass(frozen=True)
class Rotation:
    """Orientation [deg]; yaw positive from +x towards +y."""

    pitch: float = 0.0
    yaw: float = 0.0
    roll: float = 0.0


@dataclass(frozen=True)
class Transform:
    """A location and rotation, as ``carla.Transform``."""

    location: Location
    rotation: Rotation = Rotation()


class AutonomousAgent:
    """Base class of every agent the harness can run.

    Subclasses override :meth:`setup`, :meth:`sensors` and :meth:`run_step`
    (and :meth:`destroy` if they hold resources).
    """

    track: Track = Track.SENSORS

    def __init__(self, path_to_conf_file: str = "") -> None:
        self.track = Track.SENSORS
        self._global_plan: list[tuple[dict[str, float], RoadOption]] | None = None
        self._global_plan_world_coord: list[tuple[Transform, RoadOption]] | None = None
        self.setup(path_to_conf_file)

    def setup(self, path_to_conf_file: str) -> None:
        """Read the agent's config file (may be empty)."""

    def sensors(self) -> list[dict[str, Any]]:
        """The sensor suite: dicts with ``type``, ``id`` and the mount
        ``x, y, z`` [m], ``roll, pitch, yaw`` [deg]; cameras add ``width,
        height, fov`` [px, px, deg]."""
        return []

    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        """Return the control for this tick. ``timestamp`` is simulated time [s]."""
        return VehicleControl(steer=0.0, throttle=0.0, brake=1.0)

    def destroy(self) -> None:
        """Release resources; called once when the route ends."""

    def fingerprint(self) -> str:
        """A digest of what this agent drives with beyond its config file's bytes (the
        resolved defaults, model weights), or ``""``. The harness stores it with a digest
        of the config file in the results file, so ``--resume`` never continues a run
        with a different network. Called once, on the agent the harness builds to check
        the config."""
        return ""

    def set_global_plan(
        self,
        global_plan_gps: list[tuple[dict[str, float], RoadOption]],
        global_plan_world_coord: list[tuple[Transform, RoadOption]],
    ) -> None:
        """Receive the route, downsampled to about one point per 50 m."""
        self._global_plan = global_plan_gps
        self._global_plan_world_coord = global_plan_world_coord

    def __call__(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        return self.run_step(input_data, timestamp)
