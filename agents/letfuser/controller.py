"""LeTFuser's control policy: PID controllers on the predicted waypoints, the
MLP branch's controls, and the rules that combine them (``one_of``,
``both_must``, ``pid_only``, ``mlp_only``), as in the reference code's
``mlp_pid_control``. Defaults are the paper's gains and limits.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from letfuser_bench.agents.pid import PIDController


def _finite(value: Any) -> bool:
    """True for an int or float (not a bool) that is finite."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


ControlMode = Literal["one_of", "both_must", "pid_only", "mlp_only"]
CONTROL_MODES: tuple[str, ...] = ("one_of", "both_must", "pid_only", "mlp_only")

# Blend weights of the code: from the MGN loss weights at convergence
# lws = [wp, steer, throttle, brake]; cw_pid[i] = lws[0] / (lws[0] + lws[i+1]) ≈ 0.5.
_LWS = (0.999884128570556, 1.00005769729614, 0.999974191188812, 1.00002384185791)
_CW_PID = tuple(_LWS[0] / (_LWS[0] + w) for w in _LWS[1:])


@dataclass(frozen=True)
class ControllerConfig:
    """Gains, limits and blend weights (paper / code defaults).

    ``cw_pid`` and ``cw_mlp`` weight (steer, throttle, brake) when both
    controllers are blended; ``min_throttle`` is the activity threshold
    (``min_act_thrt``) below which a controller counts as asking to stop.
    """

    turn_kp: float = 1.25
    turn_ki: float = 0.75
    turn_kd: float = 0.3
    turn_n: int = 40
    speed_kp: float = 5.0
    speed_ki: float = 0.5
    speed_kd: float = 1.0
    speed_n: int = 40
    max_throttle: float = 0.75
    clip_delta: float = 0.25
    min_throttle: float = 0.2
    min_throttle_mlp: float | None = None
    """Activity threshold of the MLP's throttle; ``None``: ``min_throttle`` (the code's single threshold)."""
    cw_pid: tuple[float, float, float] = _CW_PID  # type: ignore[assignment]
    cw_mlp: tuple[float, float, float] = tuple(1.0 - w for w in _CW_PID)  # type: ignore[assignment]
    waypoint_period: float = 0.5
    """Time between predicted waypoints [s] (desired speed = gap / period)."""

    def __post_init__(self) -> None:
        for name in ("turn_kp", "turn_ki", "turn_kd", "speed_kp", "speed_ki", "speed_kd", "clip_delta",
                     "min_throttle"):
            if not _finite(getattr(self, name)):
                raise ValueError(f"{name} must be a finite number, not {getattr(self, name)!r}")
        for name in ("turn_n", "speed_n"):
            n = getattr(self, name)
            if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 10_000:
                raise ValueError(f"{name} must be an integer from 1 to 10000 (PID window, ticks), not {n!r}")
        if not (_finite(self.max_throttle) and 0.0 < self.max_throttle <= 1.0):
            raise ValueError(f"max_throttle must be a number in (0, 1], not {self.max_throttle!r}")
        if not (_finite(self.waypoint_period) and self.waypoint_period > 0.0):
            raise ValueError(f"waypoint_period must be a positive number of seconds, not {self.waypoint_period!r}")
        for name in ("cw_pid", "cw_mlp"):
            w = getattr(self, name)
            if not (isinstance(w, (tuple, list)) and len(w) == 3 and all(_finite(x) for x in w)):
                raise ValueError(f"{name} must be three finite numbers (steer, throttle, brake), not {w!r}")
        t = self.min_throttle_mlp
        if t is not None and not (
            isinstance(t, (int, float)) and not isinstance(t, bool) and 0.0 <= t <= self.max_throttle
        ):
            raise ValueError(f"min_throttle_mlp must be null or a number in [0, {self.max_throttle}], not {t!r}")


@dataclass(frozen=True)
class ControlDecision:
    """The chosen control and what led to it (for logs and tests)."""

    steer: float
    throttle: float
    brake: float
    pid_steer: float
    pid_throttle: float
    pid_brake: float
    mlp_steer: float
    mlp_throttle: float
    mlp_brake: float
    desired_speed: float
    angle: float
    mode: str

    def as_dict(self) -> dict[str, Any]:
        """A JSON-ready dict."""
        return dict(self.__dict__)


def _clip(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else hi if v > hi else v


class LeTFuserController:
    """Turns predicted waypoints and MLP controls into one control per tick.

    :meth:`step` takes waypoints ``(3, 2)`` [m] in the model's frame
    (x right, y = −forward), the measured speed [m/s] and the raw MLP outputs.
    """

    def __init__(self, mode: str = "one_of", config: ControllerConfig | None = None) -> None:
        if mode not in CONTROL_MODES:
            raise ValueError(f"unknown control mode {mode!r}; choose one of {list(CONTROL_MODES)}")
        self.mode = mode
        self.config = config or ControllerConfig()
        c = self.config
        self.turn_controller = PIDController(c.turn_kp, c.turn_ki, c.turn_kd, c.turn_n)
        self.speed_controller = PIDController(c.speed_kp, c.speed_ki, c.speed_kd, c.speed_n)

    def reset(self) -> None:
        """Clear both PID histories."""
        self.turn_controller.reset()
        self.speed_controller.reset()

    def pid(self, waypoints: np.ndarray, speed: float) -> tuple[float, float, float, float, float]:
        """PID on the waypoints: ``(steer, throttle, brake, desired_speed, angle)``.

        Aim at the mean of the first two waypoints (forward made +y); the
        steering error is the aim's bearing in units of 90°; the speed error is
        ``clip(desired − speed, 0, clip_delta)`` with desired = ‖wp0 − wp1‖ / period.
        """
        c = self.config
        wp = np.asarray(waypoints, dtype=np.float64).reshape(-1, 2).copy()
        wp[:, 1] *= -1.0
        aim = (wp[0] + wp[1]) / 2.0
        angle = math.degrees(math.pi / 2.0 - math.atan2(aim[1], aim[0])) / 90.0
        desired = float(np.linalg.norm(wp[0] - wp[1])) / c.waypoint_period
        steer = _clip(self.turn_controller.step(angle), -1.0, 1.0)
        delta = _clip(desired - float(speed), 0.0, c.clip_delta)
        throttle = _clip(self.speed_controller.step(delta), 0.0, c.max_throttle)
        return steer, throttle, 0.0, desired, angle

    def mlp(self, steer: float, throttle: float, brake: float) -> tuple[float, float, float]:
        """The MLP's controls as the agent uses them: steer ∈ [−1, 1],
        throttle ∈ [0, max_throttle], brake rounded to 0 or 1."""
        return (
            _clip(float(steer), -1.0, 1.0),
            _clip(float(throttle), 0.0, self.config.max_throttle),
            _clip(float(np.round(brake)), 0.0, 1.0),
        )

    def combine(
        self, pid: tuple[float, float, float], mlp: tuple[float, float, float]
    ) -> tuple[float, float, float, float]:
        """Apply the mode's rule: ``(steer, throttle, brake, pid_brake)``."""
        c = self.config
        p_s, p_t, p_b = pid
        m_s, m_t, m_b = mlp
        lo = c.min_throttle
        lo_mlp = c.min_throttle if c.min_throttle_mlp is None else c.min_throttle_mlp
        blend_steer = _clip(c.cw_pid[0] * p_s + c.cw_mlp[0] * m_s, -1.0, 1.0)
        blend_throttle = _clip(c.cw_pid[1] * p_t + c.cw_mlp[1] * m_t, 0.0, c.max_throttle)

        def stop_brake(pid_brake: float) -> float:
            return _clip(c.cw_pid[2] * pid_brake + c.cw_mlp[2] * m_b, 0.0, 1.0)

        if self.mode == "one_of":
            # move if either controller is active; stop only if both ask to
            if p_t >= lo and m_t >= lo_mlp:
                return blend_steer, blend_throttle, 0.0, p_b
            if p_t >= lo:
                return p_s, p_t, 0.0, p_b
            if m_t >= lo_mlp:
                return m_s, m_t, 0.0, 1.0
            return blend_steer, 0.0, stop_brake(1.0), 1.0
        if self.mode == "both_must":
            # move only if both controllers are active
            if p_t < lo or m_t < lo_mlp:
                return blend_steer, 0.0, stop_brake(1.0), 1.0
            return blend_steer, blend_throttle, 0.0, p_b
        if self.mode == "pid_only":
            if p_t < lo:
                return p_s, 0.0, 1.0, 1.0
            return p_s, p_t, 0.0, p_b
        # mlp_only
        if m_t < lo_mlp:
            return m_s, 0.0, m_b, p_b
        return m_s, m_t, 0.0, p_b

    def step(
        self, waypoints: np.ndarray, speed: float, mlp_steer: float, mlp_throttle: float, mlp_brake: float
    ) -> ControlDecision:
        """One tick: PID on the waypoints (stateful), MLP post-processing, combination."""
        p_s, p_t, p_b, desired, angle = self.pid(waypoints, speed)
        m = self.mlp(mlp_steer, mlp_throttle, mlp_brake)
        steer, throttle, brake, pid_brake = self.combine((p_s, p_t, p_b), m)
        return ControlDecision(
            steer=float(steer), throttle=float(throttle), brake=float(brake),
            pid_steer=p_s, pid_throttle=p_t, pid_brake=pid_brake,
            mlp_steer=m[0], mlp_throttle=m[1], mlp_brake=m[2],
            desired_speed=desired, angle=angle, mode=self.mode,
        )
