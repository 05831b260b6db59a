"""``srunner.scenariomanager.carla_data_provider.CarlaDataProvider``, for sensor-only agents.

A SENSORS-track agent may import the class but must not use the world through
it: the leaderboard forbids privileged access on that track, and this
benchmark's world is no CARLA world. Every query raises
:class:`PrivilegedAccessError` naming the method; the two that concern no
world state answer.
"""
from __future__ import annotations

from typing import Any

__all__ = ["CarlaDataProvider", "PrivilegedAccessError"]


class PrivilegedAccessError(RuntimeError):
    """A sensor-only agent asked for the world (recorded as an agent crash)."""


class _Refusing(type):
    def __getattr__(cls, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)

        def refuse(*args: Any, **kwargs: Any) -> Any:
            raise PrivilegedAccessError(
                f"CarlaDataProvider.{name}(): LeTFuser bench runs the SENSORS track; an agent gets the world "
                f"only through its sensors and the global plan")

        return refuse


class CarlaDataProvider(metaclass=_Refusing):
    """Refuses every world query; see the module docstring."""

    _rng_seed: int = 2000

    @staticmethod
    def is_sync_mode() -> bool:
        """The simulation is synchronous (fixed 20 Hz steps)."""
        return True

    @classmethod
    def get_random_seed(cls) -> int:
        """The traffic manager seed the leaderboard would report."""
        return cls._rng_seed
