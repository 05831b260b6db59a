"""The PID controllers and the four ways of combining PID and MLP controls."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.agents.letfuser import ControllerConfig, LeTFuserController, PIDController

CW = ControllerConfig().cw_pid
MW = ControllerConfig().cw_mlp
STRAIGHT = np.array([[0.0, -1.0], [0.0, -2.0], [0.0, -3.0]])  # model frame: forward is −y


def blend(pid: float, mlp: float, i: int) -> float:
    return CW[i] * pid + MW[i] * mlp


def test_paper_defaults() -> None:
    c = ControllerConfig()
    assert (c.turn_kp, c.turn_ki, c.turn_kd, c.turn_n) == (1.25, 0.75, 0.3, 40)
    assert (c.speed_kp, c.speed_ki, c.speed_kd, c.speed_n) == (5.0, 0.5, 1.0, 40)
    assert (c.max_throttle, c.clip_delta, c.min_throttle) == (0.75, 0.25, 0.2)
    assert all(w == pytest.approx(0.5, abs=1e-4) for w in CW + MW)
    assert all(a + b == pytest.approx(1.0) for a, b in zip(CW, MW))


def test_pid_window_mean_and_last_difference() -> None:
    pid = PIDController(k_p=2.0, k_i=1.0, k_d=0.5, n=4)
    assert pid.step(1.0) == pytest.approx(2.0 + 1.0 / 4 + 0.5 * 1.0)  # window [0, 0, 0, 1]
    assert pid.step(3.0) == pytest.approx(6.0 + 4.0 / 4 + 0.5 * 2.0)  # window [0, 0, 1, 3]
    for e in (3.0, 3.0, 3.0):
        out = pid.step(e)
    assert out == pytest.approx(6.0 + 3.0 + 0.0)  # window full of 3s, no change
    pid.reset()
    assert pid.step(1.0) == pytest.approx(2.0 + 0.25 + 0.5)


def test_pid_straight_ahead_accelerates_without_steering() -> None:
    ctl = LeTFuserController("pid_only")
    steer, throttle, brake, desired, angle = ctl.pid(STRAIGHT, speed=0.0)
    assert angle == pytest.approx(0.0) and steer == pytest.approx(0.0)
    assert desired == pytest.approx(2.0)  # 1 m per 0.5 s
    # delta clipped to 0.25: 5·0.25 + 0.5·0.25/40 + 1.0·0.25 > 0.75 → clipped
    assert throttle == pytest.approx(0.75) and brake == 0.0


def test_pid_steers_towards_the_aim_point() -> None:
    right = np.array([[1.0, -1.0], [2.0, -2.0], [3.0, -3.0]])
    steer, *_, angle = LeTFuserController("pid_only").pid(right, speed=1.0)
    assert angle == pytest.approx(0.5)  # aim at 45° right → 45/90
    assert steer == pytest.approx(np.clip(1.25 * 0.5 + 0.75 * 0.5 / 40 + 0.3 * 0.5, -1, 1))
    left = right * np.array([-1.0, 1.0])
    steer_left, *_ = LeTFuserController("pid_only").pid(left, speed=1.0)
    assert steer_left == pytest.approx(-steer)


def test_pid_does_not_accelerate_above_the_desired_speed() -> None:
    _, throttle, *_ = LeTFuserController("pid_only").pid(STRAIGHT, speed=5.0)
    assert throttle == 0.0


def test_mlp_postprocessing() -> None:
    ctl = LeTFuserController()
    assert ctl.mlp(1.7, 0.9, 0.4) == (1.0, 0.75, 0.0)
    assert ctl.mlp(-3.0, -0.1, 0.6) == (-1.0, 0.0, 1.0)


@pytest.mark.parametrize(
    "pid, mlp, expected",
    [
        # both active → blended steer and throttle, no brake
        ((0.4, 0.5, 0.0), (-0.2, 0.3, 0.0), (blend(0.4, -0.2, 0), blend(0.5, 0.3, 1), 0.0)),
        # only PID active → PID controls
        ((0.4, 0.5, 0.0), (-0.2, 0.1, 1.0), (0.4, 0.5, 0.0)),
        # only MLP active → MLP controls
        ((0.4, 0.1, 0.0), (-0.2, 0.3, 0.0), (-0.2, 0.3, 0.0)),
        # neither → stop: brake = cw_pid·1 + cw_mlp·mlp_brake, blended steer
        ((0.4, 0.1, 0.0), (-0.2, 0.1, 0.0), (blend(0.4, -0.2, 0), 0.0, CW[2])),
        ((0.4, 0.1, 0.0), (-0.2, 0.1, 1.0), (blend(0.4, -0.2, 0), 0.0, 1.0)),
    ],
)
def test_one_of(pid, mlp, expected) -> None:
    out = LeTFuserController("one_of").combine(pid, mlp)[:3]
    assert out == pytest.approx(expected)


@pytest.mark.parametrize(
    "pid, mlp, expected",
    [
        ((0.4, 0.5, 0.0), (-0.2, 0.3, 0.0), (blend(0.4, -0.2, 0), blend(0.5, 0.3, 1), 0.0)),
        ((0.4, 0.5, 0.0), (-0.2, 0.1, 0.0), (blend(0.4, -0.2, 0), 0.0, CW[2])),
        ((0.4, 0.1, 0.0), (-0.2, 0.3, 1.0), (blend(0.4, -0.2, 0), 0.0, 1.0)),
    ],
)
def test_both_must(pid, mlp, expected) -> None:
    assert LeTFuserController("both_must").combine(pid, mlp)[:3] == pytest.approx(expected)


def test_pid_only() -> None:
    ctl = LeTFuserController("pid_only")
    assert ctl.combine((0.4, 0.5, 0.0), (-0.9, 0.7, 1.0))[:3] == pytest.approx((0.4, 0.5, 0.0))
    assert ctl.combine((0.4, 0.1, 0.0), (-0.9, 0.7, 0.0))[:3] == pytest.approx((0.4, 0.0, 1.0))


def test_mlp_only() -> None:
    ctl = LeTFuserController("mlp_only")
    assert ctl.combine((0.4, 0.5, 0.0), (-0.9, 0.7, 1.0))[:3] == pytest.approx((-0.9, 0.7, 0.0))
    assert ctl.combine((0.4, 0.5, 0.0), (-0.9, 0.1, 1.0))[:3] == pytest.approx((-0.9, 0.0, 1.0))
    assert ctl.combine((0.4, 0.5, 0.0), (-0.9, 0.1, 0.0))[:3] == pytest.approx((-0.9, 0.0, 0.0))


def test_a_separate_mlp_threshold() -> None:
    """``min_throttle_mlp`` moves only the MLP's activity threshold (a cruise throttle of 0.04 counts)."""
    assert ControllerConfig().min_throttle_mlp is None  # the code's single threshold
    cfg = ControllerConfig(min_throttle_mlp=0.02)
    one_of = LeTFuserController("one_of", cfg)
    cruise = (-0.1, 0.04, 0.0)
    assert one_of.combine((0.3, 0.1, 0.0), cruise)[:3] == pytest.approx((-0.1, 0.04, 0.0))  # MLP drives
    assert LeTFuserController("one_of").combine((0.3, 0.1, 0.0), cruise)[:3] == pytest.approx(
        (blend(0.3, -0.1, 0), 0.0, CW[2]))  # one threshold of 0.2: both ask to stop
    assert one_of.combine((0.3, 0.1, 0.0), (-0.1, 0.01, 1.0))[:3] == pytest.approx((blend(0.3, -0.1, 0), 0.0, 1.0))
    assert one_of.combine((0.3, 0.19, 0.0), (-0.1, 0.3, 0.0))[:3] == pytest.approx((-0.1, 0.3, 0.0))  # PID still 0.2
    both = LeTFuserController("both_must", cfg)
    assert both.combine((0.3, 0.5, 0.0), cruise)[1] == pytest.approx(blend(0.5, 0.04, 1))
    assert LeTFuserController("mlp_only", cfg).combine((0.3, 0.5, 0.0), cruise)[:3] == pytest.approx(cruise)
    for bad in (-0.1, 0.8, True, "0.1", float("nan")):
        with pytest.raises(ValueError, match="min_throttle_mlp"):
            ControllerConfig(min_throttle_mlp=bad)


def test_blended_values_are_clipped() -> None:
    cfg = ControllerConfig(cw_pid=(1.0, 1.0, 1.0), cw_mlp=(1.0, 1.0, 1.0))
    steer, throttle, brake, _ = LeTFuserController("one_of", cfg).combine((0.8, 0.6, 0.0), (0.7, 0.6, 0.0))
    assert (steer, throttle, brake) == (1.0, 0.75, 0.0)


def test_step_returns_a_decision_and_keeps_pid_state() -> None:
    ctl = LeTFuserController("one_of")
    first = ctl.step(STRAIGHT, 0.0, 0.0, 0.5, 0.0)
    second = ctl.step(STRAIGHT, 0.0, 0.0, 0.5, 0.0)
    assert first.pid_throttle == pytest.approx(0.75) and first.throttle == pytest.approx(blend(0.75, 0.5, 1))
    assert second.as_dict()["mode"] == "one_of"


def test_unknown_mode() -> None:
    with pytest.raises(ValueError, match="unknown control mode"):
        LeTFuserController("both")
