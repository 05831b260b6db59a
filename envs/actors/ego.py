"""The ego vehicle: a kinematic bicycle driven by CARLA-style controls.

Controls are ``steer ∈ [-1, 1]`` (positive turns right, towards +y, as in
CARLA), ``throttle ∈ [0, 1]`` and ``brake ∈ [0, 1]``. The longitudinal model is
an engine whose damping falls with throttle (as PhysX's, which CARLA drives), so
that the steady speed is a steep, non-linear function of throttle, with a lag,
drivetrain losses, air drag and brakes up to the tyres' grip; the car never
reverses. :class:`EgoParams` holds the constants, calibrated against what CARLA
users report for the leaderboard's Lincoln MKZ (see ``docs/vehicle.md``).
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
    """Vehicle constants, calibrated so that the car answers throttle and brake as CARLA's
    leaderboard ego car (Lincoln MKZ 2017) is reported to (``docs/vehicle.md`` has the table,
    measured by ``benchmarks/vehicle_response.py``, and the sources).

    Longitudinal model (per unit mass, while moving forward)::

        a = t·drive_accel − D(t)·v − drivetrain_loss − air_drag·v² − brake·max_brake
        D(t) = damping_full + (damping_zero − damping_full)·(1 − t)²

    with ``t`` the throttle after a first-order lag of ``throttle_time_constant``. ``D`` is
    PhysX's engine damping, which CARLA interpolates between its full-throttle and
    zero-throttle (clutch engaged) rates; the square stands in for the automatic gearbox,
    which makes the steady speed grow much faster than linearly with throttle. The engine
    part ``t·drive_accel − D(t)·v`` never brakes harder than ``max_engine_brake``, and the
    total deceleration never exceeds ``max_decel`` (tyre grip).

    Attributes:
        wheelbase: [m]; rear_overhang: rear axle to the rear bumper [m].
        length, width, height: body box [m].
        max_steer_deg: front-wheel angle at ``steer = ±1`` when standing [deg] (CARLA MKZ: 70°).
        steer_fade_speed: speed at which the reachable wheel angle has halved [m/s].
        steer_time_constant: first-order lag of the wheel angle [s].
        drive_accel: engine drive per unit (lagged) throttle, before losses [m/s²].
        damping_full: engine damping at full throttle [1/s].
        damping_zero: engine damping at zero throttle, clutch engaged [1/s].
        throttle_time_constant: first-order lag of the engine's response to throttle [s].
        drivetrain_loss: speed-independent resistance (rolling, drivetrain friction) [m/s²];
            with ``drive_accel`` it sets the throttle below which the car does not move
            (``drivetrain_loss / drive_accel`` = 0.15).
        air_drag: [1/m] (a = air_drag·v²; ½·ρ·c_d·A/m with c_d 0.3, A 2.3 m², m 1845 kg).
        max_engine_brake: strongest engine braking (throttle released) [m/s²].
        max_brake: deceleration from the brakes alone at ``brake = 1`` [m/s²].
        max_decel: strongest total deceleration (tyre grip) [m/s²].
    """

    wheelbase: float = 2.85
    rear_overhang: float = 1.0
    length: float = 4.9
    width: float = 2.1
    height: float = 1.5
    max_steer_deg: float = 70.0
    steer_fade_speed: float = 25.0
    steer_time_constant: float = 0.1
    drive_accel: float = 4.5
    damping_full: float = 0.0787
    damping_zero: float = 0.808
    throttle_time_constant: float = 0.25
    drivetrain_loss: float = 0.675
    air_drag: float = 2.3e-4
    max_engine_brake: float = 2.0
    max_brake: float = 8.0
    max_decel: float = 8.0

    def engine_damping(self, throttle: float) -> float:
        """Engine damping ``D(t)`` [1/s] at (lagged) throttle ``t ∈ [0, 1]``."""
        return self.damping_full + (self.damping_zero - self.damping_full) * (1.0 - throttle) ** 2


@dataclass(frozen=True)
class EgoState:
    """Ego kinematics at one instant (world frame).

    Attributes:
        x, y: centre of the body box [m]; z: ground height [m].
        yaw: heading [rad]; speed: forward speed [m/s] (never negative).
        accel: longitudinal acceleration [m/s²]; lateral_accel: [m/s²]; yaw_rate: [rad/s].
        steer_angle: front-wheel angle [rad].
        z: ground height [m]; engine_throttle: the engine's lagged throttle response [0, 1].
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
    engine_throttle: float = 0.0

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
    def longitudinal_accel(self, speed: float, engine_throttle: float, brake: float) -> float:
        """Acceleration [m/s²] at ``speed`` [m/s] (≥ 0) under lagged throttle and brake.

        At standstill the result is never negative (the car does not reverse) and is zero
        unless the drive beats the losses and the brake.
        """
        p = self.params
        engine = max(engine_throttle * p.drive_accel - p.engine_damping(engine_throttle) * speed, -p.max_engine_brake)
        acc = engine - p.drivetrain_loss - p.air_drag * speed * speed - brake * p.max_brake
        if speed <= 0.0:
            return max(acc, 0.0)
        return max(acc, -p.max_decel)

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
        beta = 1.0 - math.exp(-dt / p.throttle_time_constant)
        engine = s.engine_throttle + (throttle - s.engine_throttle) * beta
        acc = self.longitudinal_accel(v, engine, brake)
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
                              delta, s.z, engine)
        return self.state

    def stop_against(self, x: float, y: float, yaw: float, dt: float, speed_before: float) -> None:
        """Rigid contact: put the body at pose (``x``, ``y`` [m], ``yaw`` [rad]) touching what it
        hit and take away all its speed (it has no sideways freedom, so no part of the speed can
        slide along the obstacle). ``speed_before`` [m/s] is the speed at the start of the tick,
        so that the reported acceleration is the tick's mean."""
        s = self.state
        self.state = EgoState(float(x), float(y), float(yaw), 0.0, -speed_before / dt, 0.0, 0.0, s.steer_angle, s.z,
                              s.engine_throttle)
