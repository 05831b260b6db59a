"""LeTFuser bench's simulator substitute: towns, traffic, sensors and the Gymnasium env.

``import letfuser_bench.envs`` registers ``LeTFuserBench/Driving-v0``
(:class:`letfuser_bench.envs.driving_env.DrivingEnv`).
Without the import, name this module in the id and ``gym.make`` imports it::

    gym.make("letfuser_bench.envs:LeTFuserBench/Driving-v0")

Gymnasium 1.x runs no third-party code at start-up (0.26–0.29 loaded the ``gymnasium.envs``
entry points, which this distribution still declares: ``__root__ = letfuser_bench.envs:register_envs``),
so a bare ``gym.make("LeTFuserBench/Driving-v0")`` in a fresh interpreter needs one of the two forms.
"""
from __future__ import annotations

import gymnasium as gym

ENV_ID = "LeTFuserBench/Driving-v0"  #: the Gymnasium id of :class:`~letfuser_bench.envs.driving_env.DrivingEnv`


def register_envs() -> None:
    """Register :data:`ENV_ID` with Gymnasium (idempotent; the ``gymnasium.envs`` entry point of this package)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="letfuser_bench.envs.driving_env:DrivingEnv")


register_envs()


def __getattr__(name: str):
    if name == "DrivingEnv":
        from letfuser_bench.envs.driving_env import DrivingEnv

        return DrivingEnv
    raise AttributeError(name)


__all__ = ["ENV_ID", "DrivingEnv", "register_envs"]
