"""The opt-in red-light stop: the agent brakes while its network's red-light head fires."""
from __future__ import annotations

import pytest
import torch

from agents.letfuser import AgentConfigError, LeTFuserAgent
from agents.letfuser.synthetic import synthetic_input_data

from .test_letfuser_agent import plan, write_config
from .test_letfuser_creep import ROUTE

DT = 0.05  # [s]


def set_head(agent: LeTFuserAgent, logit: float) -> None:
    """Make the red-light head output sigmoid(logit) whatever the image."""
    linear = agent.model.tls_predictor[2]
    with torch.no_grad():
        linear.weight.zero_()
        linear.bias.fill_(logit)


def drive(agent: LeTFuserAgent, ticks: int = 6, speed: float = 2.0) -> list:
    """Controls of ``ticks`` ticks at ``speed`` [m/s] on a fresh route."""
    agent.set_global_plan(*plan(ROUTE))
    return [agent.run_step(synthetic_input_data(0.0, 0.0, 0.0, speed=speed, frame=k), k * DT) for k in range(ticks)]


def test_brakes_only_while_the_head_fires_above_the_threshold(tmp_path) -> None:
    agent = LeTFuserAgent(write_config(tmp_path, red_light_stop=0.5, creep={"after_s": 0.01}))
    set_head(agent, 3.0)  # p = 0.95
    for control in drive(agent, speed=0.0):
        assert (control.throttle, control.brake) == (0.0, 1.0) and agent.red_light_stopped
    assert agent.creeping  # standing: the creep wants to go, and the red light wins
    set_head(agent, -3.0)  # p = 0.05: the controller's own decision, untouched
    for control in drive(agent):
        d = agent.last_decision
        assert (control.steer, control.throttle, control.brake) == (d.steer, d.throttle, d.brake)
        assert not agent.red_light_stopped
    off = LeTFuserAgent(write_config(tmp_path))  # the paper: the head is not read
    set_head(off, 3.0)
    for control in drive(off):
        d = off.last_decision
        assert (control.steer, control.throttle, control.brake) == (d.steer, d.throttle, d.brake)


@pytest.mark.parametrize("bad", [0, 1, 1.5, -0.2, True, "0.5", [0.5]])
def test_the_threshold_is_checked(tmp_path, bad) -> None:
    with pytest.raises(AgentConfigError, match="red_light_stop"):
        LeTFuserAgent(write_config(tmp_path, red_light_stop=bad))
