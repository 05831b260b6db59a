"""``leaderboard.envs.sensor_interface``: the names agents import from it.

Here the harness hands ``input_data`` to ``run_step`` itself; the interface
is a plain store an agent may use as the leaderboard's (``get_data`` returns
what was last put per sensor id, as ``(frame, data)``).
"""
from __future__ import annotations

from typing import Any

__all__ = ["SensorInterface", "SensorConfigurationInvalid", "SensorReceivedNoData"]


class SensorConfigurationInvalid(Exception):
    """The agent's sensor list breaks the track's rules."""


class SensorReceivedNoData(Exception):
    """A sensor gave no data in time."""


class SensorInterface:
    """Latest ``(frame, data)`` per sensor id."""

    def __init__(self) -> None:
        self._sensors_objects: dict[str, Any] = {}
        self._data: dict[str, tuple[int, Any]] = {}

    def register_sensor(self, tag: str, sensor_type: str, sensor: Any) -> None:
        """Register a sensor id; registering one twice is the leaderboard's configuration error."""
        if tag in self._sensors_objects:
            raise SensorConfigurationInvalid(f"Duplicated sensor tag [{tag}]")
        self._sensors_objects[tag] = sensor

    def update_sensor(self, tag: str, data: Any, frame: int) -> None:
        """Store the data of sensor ``tag`` for ``frame``."""
        if tag not in self._sensors_objects:
            raise SensorConfigurationInvalid(f"The sensor with tag [{tag}] has not been created!")
        self._data[tag] = (frame, data)

    def get_data(self, frame: int | None = None) -> dict[str, tuple[int, Any]]:
        """Every registered sensor's latest ``(frame, data)``; raises when one has none."""
        missing = [t for t in self._sensors_objects if t not in self._data]
        if missing:
            raise SensorReceivedNoData(f"A sensor took too long to send their data: {missing}")
        return dict(self._data)
