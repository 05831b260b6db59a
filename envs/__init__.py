"""LeTFuser bench's simulator substitute: towns, traffic, sensors and the Gymnasium env.

``import envs`` registers ``LeTFuserBench/Driving-v0`` (:class:`envs.driving_env.DrivingEnv`).
"""
from __future__ import annotations

import gymnasium as gym

ENV_ID = "LeTFuserBench/Driving-v0"

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="envs.driving_env:DrivingEnv")


def __getattr__(name: str):
    if name == "DrivingEnv":
        from envs.driving_env import DrivingEnv

        return DrivingEnv
    raise AttributeError(name)


__all__ = ["ENV_ID", "DrivingEnv"]
