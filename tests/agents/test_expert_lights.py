"""The expert's light rule: red always stops it; yellow only where it can still stop comfortably."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from letfuser_bench.agents.expert import ExpertAgent, ExpertConfig
from letfuser_bench.envs.world.signals import LightState

LENGTH = 4.9  # ego body length [m]


def _expert(state: LightState, d_front: float, speed: float) -> ExpertAgent:
    agent = ExpertAgent.__new__(ExpertAgent)
    agent.cfg = ExpertConfig()
    agent._world = SimpleNamespace(
        traffic=SimpleNamespace(lights=SimpleNamespace(lane_state=np.array([state], np.int8))),
        ego_params=SimpleNamespace(length=LENGTH), ego=SimpleNamespace(state=SimpleNamespace(speed=speed)))
    agent._upcoming_stop_lines = lambda kinds, horizon: [(0, d_front + 0.5 * LENGTH)]
    return agent


@pytest.mark.parametrize("state, d_front, speed, stops", [
    (LightState.RED, 2.0, 4.0, True),
    (LightState.RED, 14.0, 4.0, True),
    (LightState.YELLOW, 10.0, 4.0, True),  # 10 m ahead at 4 m/s: a 0.9 m/s² stop
    (LightState.YELLOW, 3.0, 4.0, False),  # 3 m ahead at 4 m/s would need 3.2 m/s²: drive through
    (LightState.YELLOW, 3.0, 0.5, True),  # crawling: it can stop
    (LightState.GREEN, 5.0, 4.0, False),
    (LightState.RED, 20.0, 4.0, False),  # beyond the light distance
])
def test_light_rule(state: LightState, d_front: float, speed: float, stops: bool) -> None:
    assert _expert(state, d_front, speed)._light_hazard(np.zeros(2)) is stops
