"""Navigation commands: CARLA's ``RoadOption`` and the model's command index.

The one home of the command values (a shared type: ``letfuser_bench.agents.base``
re-exports :class:`RoadOption`). Dense routes store them as int64
(:mod:`letfuser_bench.envs.world.routing`), the global plan hands them to
agents, and the network's one-hot input and the environment's ``command``
observation use :func:`command_index`.
"""
from __future__ import annotations

from enum import IntEnum

__all__ = ["RoadOption", "command_index", "N_COMMANDS",
           "VOID", "LEFT", "RIGHT", "STRAIGHT", "LANEFOLLOW", "CHANGELANELEFT", "CHANGELANERIGHT"]


class RoadOption(IntEnum):
    """Navigation commands (CARLA ``agents.navigation.local_planner.RoadOption``).

    The one home of the values: dense routes store them as int64, the global
    plan hands them to agents, and the model input is :func:`command_index`.
    """

    VOID = -1
    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    LANEFOLLOW = 4
    CHANGELANELEFT = 5
    CHANGELANERIGHT = 6


VOID, LEFT, RIGHT, STRAIGHT, LANEFOLLOW, CHANGELANELEFT, CHANGELANERIGHT = (
    RoadOption.VOID, RoadOption.LEFT, RoadOption.RIGHT, RoadOption.STRAIGHT, RoadOption.LANEFOLLOW,
    RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT,
)
N_COMMANDS: int = len(RoadOption) - 1
"""Number of model command indices (LEFT .. CHANGELANERIGHT; VOID reads as LANEFOLLOW)."""


def command_index(command: RoadOption | int) -> int:
    """Model / observation index of a navigation command: ``RoadOption.value − 1`` in 0..5,
    VOID → LANEFOLLOW (TransFuser's one-hot convention). ValueError for a value that is no RoadOption."""
    option = RoadOption(int(command))
    if option == RoadOption.VOID:
        option = RoadOption.LANEFOLLOW
    return int(option) - 1
