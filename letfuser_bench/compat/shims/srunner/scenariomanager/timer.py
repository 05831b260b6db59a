"""``srunner.scenariomanager.timer.GameTime``: the simulated clock of the route being driven.

The harness sets it every tick (:func:`GameTime.on_carla_tick`); an agent reads
``GameTime.get_time()`` [s], ``get_frame()`` and ``get_wallclocktime()``.
"""
from __future__ import annotations

import datetime

__all__ = ["GameTime"]


class GameTime:
    """Class-level clock, as scenario_runner's."""

    _current_game_time: float = 0.0
    _frame: int = 0
    _platform_timestamp: float = 0.0

    @classmethod
    def on_carla_tick(cls, game_time: float, frame: int) -> None:
        """Advance the clock to ``game_time`` [s], tick ``frame``."""
        cls._current_game_time = float(game_time)
        cls._frame = int(frame)
        cls._platform_timestamp = datetime.datetime.now().timestamp()

    @classmethod
    def restart(cls) -> None:
        """Back to 0 s (a new route)."""
        cls._current_game_time, cls._frame = 0.0, 0

    @classmethod
    def get_time(cls) -> float:
        """Simulated time since the route started [s]."""
        return cls._current_game_time

    @classmethod
    def get_frame(cls) -> int:
        """Tick count since the route started."""
        return cls._frame

    @staticmethod
    def get_wallclocktime() -> datetime.datetime:
        """The wall-clock time now."""
        return datetime.datetime.now()
