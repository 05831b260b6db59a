"""``leaderboard.autoagents.autonomous_agent`` of leaderboard 1.0: ``AutonomousAgent`` and ``Track``.

The class is this project's :class:`letfuser_bench.agents.base.AutonomousAgent`
(constructor ``(path_to_conf_file)`` calling ``setup``, the global plan handed
by ``set_global_plan``, one point per 50 m as leaderboard 1.0 downsamples it)
with the attributes the leaderboard's base class adds.
"""
from __future__ import annotations

from leaderboard.envs.sensor_interface import SensorInterface
from letfuser_bench.agents.base import AutonomousAgent as _BaseAgent
from letfuser_bench.agents.base import Track

__all__ = ["AutonomousAgent", "Track"]


class AutonomousAgent(_BaseAgent):
    """Leaderboard 1.0's agent base class; subclasses override ``setup``, ``sensors``,
    ``run_step`` and ``destroy``."""

    def __init__(self, path_to_conf_file: str = "") -> None:
        self.sensor_interface = SensorInterface()
        self.wallclock_t0 = None
        super().__init__(path_to_conf_file)
