"""The ego vehicle: a kinematic bicycle driven by CARLA-style controls.

Controls are ``steer ∈ [-1, 1]`` (positive turns right, towards +y, as in
CARLA), ``throttle ∈ [0, 1]`` and ``brake ∈ [0, 1]``. The longitudinal model is
plain: throttle gives a bounded drive acceleration that fades with speed,
rolling and air drag slow the car, brake decelerates up to :data:`MAX_BRAKE`;
the car never reverses. Constants approximate CARLA's default Lincoln MKZ.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.world.geometry import BoxSet, box_corners_2d
from letfuser_bench.envs.world.semantics import Tag

__all__ = ["EgoParams", "EgoState", "EgoVehicle"]


@dataclass(frozen=True)
class EgoParams:
    """Vehicle constants.

    Attributes:
        wheelbase: [m]; rear_overhang: rear axle to the rear bumper [m].
        length, width, height: body box [m].
        max_steer_deg: front-wheel angle at ``steer = ±1`` when standing [deg] (CARLA MKZ: 70°).
        steer_fade_speed: speed at which the reachable wheel angle has halved [m/s].
        steer_time_constant: first-order lag of the wheel angle [s].
        max_drive_accel: acceleration at full throttle from standstill [m/s²].
        max_speed: speed at which the drive force vanishes [m/s].
        max_brake: deceleration at full brake [m/s²].
        rolling: rolling-resistance deceleration [m/s²]; air_drag: [1/m] (a = air_drag·v²).
        engine_brake: deceleration with throttle 0 while moving [m/s²].
    """

    wheelbase: float = 2.85
    rear_overhang: float = 1.0
    length: float = 4.9
    width: float = 2.1
    height: float = 1.5
    max_steer_deg: float = 70.0
    steer_fade_speed: float = 25.0
    steer_time_constant: float = 0.1
    max_drive_accel: float = 4.5
    max_speed: float = 45.0
    max_brake: float = 8.0
    rolling: float = 0.15
    air_drag: float = 3.0e-4
    engine_brake: float = 0.3


@dataclass(frozen=True)
class EgoState:
    """Ego kinematics at one instant (world frame).

    Attributes:
        x, y: centre of the body box [m]; z: ground height [m].
        yaw: heading [rad]; speed: forward speed [m/s] (never negative).
        accel: longitudinal acceleration [m/s²]; lateral_accel: [m/s²]; yaw_rate: [rad/s].
        steer_angle: front-wheel angle [rad].
    """

    x: float
    y: float
    yaw: float
    speed: float
    accel: float = 0.0
    lateral_accel: float = 0.0
    yaw_rate: float = 0.0
    steer_angle: float = 0.0
    z: float = 0.0

    @property
    def position(self) -> np.ndarray:
        return np.array([self.x, self.y])

    @property
    def forward(self) -> np.ndarray:
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])


class EgoVehicle:
    """Integrates the ego's motion at a fixed step.

    Args:
        state: initial state.
        params: vehicle constants.
    """

    def __init__(self, state: EgoState, params: EgoParams | None = None) -> None:
        self.params = params or EgoParams()
        self.state = state

    # -------------------------------------------------------------- geometry
    def rear_axle(self) -> np.ndarray:
        """Rear-axle centre [m]."""
        p = self.params
        back = 0.5 * p.length - p.rear_overhang
        return self.state.position - self.state.forward * back

    def corners(self) -> np.ndarray:
        """Footprint corners (4, 2) [m]."""
        s = self.state
        return box_corners_2d(np.array([[s.x, s.y]]), np.array([self.params.length]), np.array([self.params.width]),
                              np.array([s.yaw]))[0]

    def boxes(self, color: tuple[int, int, int] = (20, 90, 200)) -> BoxSet:
        """Body and cabin boxes for rendering (e.g. in other agents' cameras or top-down)."""
        s, p = self.state, self.params
        c = np.array([[s.x, s.y]])
        body = BoxSet(c, np.zeros(1), np.array([p.length]), np.array([p.width]), np.array([0.55 * p.height]),
                      np.array([s.yaw]), np.array([Tag.VEHICLE], np.uint8), np.array([color], np.uint8))
        cabin = BoxSet(c - s.forward * 0.3, np.array([0.55 * p.height]), np.array([0.55 * p.length]),
                       np.array([0.92 * p.width]), np.array([0.45 * p.height]), np.array([s.yaw]),
                       np.array([Tag.VEHICLE], np.uint8), np.array([[int(v * 0.6) for v in color]], np.uint8))
        return BoxSet.concat([body, cabin])

    # -------------------------------------------------------------- dynamics
    def step(self, steer: float, throttle: float, brake: float, dt: float) -> EgoState:
        """Advance by ``dt`` [s] under a (clipped) control; returns the new state."""
        p = self.params
        s = self.state
        steer = float(np.clip(steer, -1.0, 1.0))
        throttle = float(np.clip(throttle, 0.0, 1.0))
        brake = float(np.clip(brake, 0.0, 1.0))
        v = s.speed
        fade = 1.0 / (1.0 + (v / p.steer_fade_speed) ** 2)
        target = math.radians(p.max_steer_deg) * fade * steer
        alpha = 1.0 - math.exp(-dt / p.steer_time_constant)
        delta = s.steer_angle + (target - s.steer_angle) * alpha
        drive = throttle * p.max_drive_accel * max(0.0, 1.0 - v / p.max_speed)
        resist = (p.rolling + p.air_drag * v * v + (p.engine_brake if throttle < 1e-3 else 0.0)) if v > 0 else 0.0
        acc = drive - resist - brake * p.max_brake
        v_new = max(v + acc * dt, 0.0)
        acc_eff = (v_new - v) / dt
        v_mid = 0.5 * (v + v_new)
        # kinematic bicycle about the rear axle, then back to the body centre
        yaw_rate = v_mid * math.tan(delta) / p.wheelbase
        yaw_new = s.yaw + yaw_rate * dt
        back = 0.5 * p.length - p.rear_overhang
        rear = np.array([s.x, s.y]) - back * np.array([math.cos(s.yaw), math.sin(s.yaw)])
        h_mid = s.yaw + 0.5 * yaw_rate * dt
        rear = rear + v_mid * dt * np.array([math.cos(h_mid), math.sin(h_mid)])
        centre = rear + back * np.array([math.cos(yaw_new), math.sin(yaw_new)])
        yaw_new = float((yaw_new + math.pi) % (2 * math.pi) - math.pi)
        self.state = EgoState(float(centre[0]), float(centre[1]), yaw_new, v_new, acc_eff, v_mid * yaw_rate, yaw_rate,
                              delta, s.z)
        return self.state

    def crash_stop(self, push: np.ndarray, dt: float) -> None:
        """After hitting something solid: move out of it by ``push`` [m] and stop."""
        s = self.state
        self.state = EgoState(s.x + float(push[0]), s.y + float(push[1]), s.yaw, 0.0, -s.speed / dt, 0.0, 0.0,
                              s.steer_angle, s.z)
