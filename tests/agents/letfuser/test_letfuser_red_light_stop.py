"""The opt-in red-light stops: the agent brakes while its network's red-light head, or the lamp detector, fires."""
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


def _lamp_file(tmp_path, logit: float) -> str:
    """A lamp-detector file whose red-light probability is sigmoid(logit) whatever the image."""
    from agents.letfuser.lamp_detector import LampDetector, save_lamp_detector

    detector = LampDetector()
    with torch.no_grad():
        detector.head[-1].weight.zero_()
        detector.head[-1].bias.fill_(logit)
    return str(save_lamp_detector(detector, tmp_path / f"lamps_{logit:+.0f}.safetensors"))


def test_lamp_stop_brakes_only_while_the_detector_fires(tmp_path) -> None:
    agent = LeTFuserAgent(write_config(tmp_path, lamp_stop={"weights": _lamp_file(tmp_path, 3.0), "threshold": 0.5},
                                       creep={"after_s": 0.01}))
    for control in drive(agent, speed=0.0):
        assert (control.throttle, control.brake) == (0.0, 1.0) and agent.lamp_stopped
        assert abs(agent.lamp_red_light - 0.9526) < 1e-3
    assert agent.creeping  # the creep wants to go, and the lamp wins
    quiet = LeTFuserAgent(write_config(tmp_path, lamp_stop={"weights": _lamp_file(tmp_path, -3.0), "threshold": 0.5}))
    for control in drive(quiet):
        d = quiet.last_decision
        assert (control.steer, control.throttle, control.brake) == (d.steer, d.throttle, d.brake)
        assert not quiet.lamp_stopped
    assert quiet.fingerprint() != agent.fingerprint()


def test_lamp_stop_yields_after_max_wait_standing_and_obeys_again_once_moving(tmp_path) -> None:
    lamp = {"weights": _lamp_file(tmp_path, 3.0), "threshold": 0.5, "max_wait_s": 0.12}
    agent = LeTFuserAgent(write_config(tmp_path, lamp_stop=lamp))
    agent.set_global_plan(*plan(ROUTE))
    stopped = [(agent.run_step(synthetic_input_data(0.0, 0.0, 0.0, speed=0.0, frame=k), k * DT), agent.lamp_stopped)[1]
               for k in range(6)]
    assert stopped == [True, True, True, False, False, False]  # stood 0, 0.05, 0.1, then > 0.12 s
    agent.run_step(synthetic_input_data(0.0, 0.0, 0.0, speed=1.0, frame=6), 6 * DT)
    assert agent.lamp_stopped  # moving again: the timer restarts
    agent.run_step(synthetic_input_data(0.0, 0.0, 0.0, speed=0.0, frame=7), 7 * DT)
    assert agent.lamp_stopped


def test_lamp_stop_weights_resolve_beside_the_config_and_change_the_fingerprint(tmp_path) -> None:
    from agents.letfuser.agent import load_agent_settings

    _lamp_file(tmp_path, 3.0)
    path = write_config(tmp_path, lamp_stop={"weights": "lamps_+3.safetensors", "threshold": 0.7})
    s = load_agent_settings(path)
    assert s["lamp_stop"] == {"weights": str(tmp_path / "lamps_+3.safetensors"), "threshold": 0.7, "max_wait_s": None}
    before = LeTFuserAgent(path).fingerprint()
    _lamp_file(tmp_path, -3.0)
    (tmp_path / "lamps_-3.safetensors").replace(tmp_path / "lamps_+3.safetensors")  # other bytes, same path
    assert LeTFuserAgent(path).fingerprint() != before


@pytest.mark.parametrize("bad, problem", [
    (0.5, '"lamp_stop"'), ({"weights": "x.safetensors"}, '"lamp_stop"'),
    ({"weights": "x.safetensors", "threshold": 1.0}, "threshold"),
    ({"weights": "x.safetensors", "threshold": True}, "threshold"),
    ({"weights": "", "threshold": 0.5}, "weights"),
    ({"weights": "x.safetensors", "threshold": 0.5, "hold": 1}, '"lamp_stop"'),
    ({"weights": "x.safetensors", "threshold": 0.5, "max_wait_s": 0}, "max_wait_s"),
    ({"weights": "x.safetensors", "threshold": 0.5, "max_wait_s": "70"}, "max_wait_s"),
])
def test_lamp_stop_settings_are_checked(tmp_path, bad, problem) -> None:
    with pytest.raises(AgentConfigError, match=problem):
        LeTFuserAgent(write_config(tmp_path, lamp_stop=bad))


def test_a_missing_lamp_file_is_named_with_how_to_train_one(tmp_path) -> None:
    from agents.letfuser.weights import WeightsError

    with pytest.raises(WeightsError, match="nowhere.safetensors.*not found.*train_lamps"):
        LeTFuserAgent(write_config(tmp_path, lamp_stop={"weights": "nowhere.safetensors", "threshold": 0.5}))


def test_the_shipped_lamp_config_drives_its_detector() -> None:
    from pathlib import Path

    from agents.letfuser.lamp_detector import load_lamp_detector

    configs = Path(__file__).resolve().parents[3] / "agents" / "letfuser" / "configs"
    agent = LeTFuserAgent(str(configs / "lite_lamps.json"))
    lamp = agent.settings["lamp_stop"]
    assert agent.lamp_detector is not None and lamp["threshold"] == 0.5 and lamp["max_wait_s"] == 70.0
    assert agent.creeper is not None
    _, extra = load_lamp_detector(lamp["weights"])
    assert extra["validation_town"] == "town05" and extra["metrics"]["red_light_recall"] > 0.9
    controls = drive(agent, ticks=2)
    assert len(controls) == 2 and 0.0 <= agent.lamp_red_light <= 1.0
