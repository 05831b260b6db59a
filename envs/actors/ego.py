"""The ego vehicle: a kinematic bicycle driven by CARLA-style controls.

Controls are ``steer ∈ [-1, 1]`` (positive turns right, towards +y, as in
CARLA), ``throttle ∈ [0, 1]`` and ``brake ∈ [0, 1]``. The longitudinal model is
an engine whose damping falls with throttle (as PhysX's, which CARLA drives), so
that the steady speed is a steep, non-linear function of throttle, with a lag,
drivetrain losses, air drag and brakes up to the tyres' grip; the car never
reverses. :class:`EgoParams` holds the constants, calibrated against what CARLA
users report for the leaderboard's Lincoln MKZ (see ``docs/vehicle.md``).

On a town with hills (:class:`~letfuser_bench.envs.world.terrain.Ground`) the
car rides on the ground: its z, pitch and roll follow the ground under its
centre, gravity pulls it along the slope (``g·sin(pitch)``, so it rolls
downhill without throttle and needs more throttle uphill) and it covers
``speed·cos(pitch)`` of ground plane per second. On flat ground every figure is
exactly as without a ground.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from letfuser_bench.envs.sensors.transforms import rotation_matrix_rad
from letfuser_bench.envs.world.geometry import BoxSet, box_corners_2d
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.terrain import GRAVITY, Ground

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
        pitch, roll: attitude of the body on the ground [rad], CARLA signs (nose up, right side
            down); pitch_rate, roll_rate: their change over the last step [rad/s]. All 0 on flat ground.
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
    pitch: float = 0.0
    roll: float = 0.0
    pitch_rate: float = 0.0
    roll_rate: float = 0.0

    @property
    def position(self) -> np.ndarray:
        return np.array([self.x, self.y])

    @property
    def forward(self) -> np.ndarray:
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])


class EgoVehicle:
    """Integrates the ego's motion at a fixed step.

    Args:
        state: initial state (on a hilly ``ground`` its z, pitch and roll are set from the ground).
        params: vehicle constants.
        ground: the town's ground; None or flat: the plane z = 0.
    """

    def __init__(self, state: EgoState, params: EgoParams | None = None, ground: Ground | None = None) -> None:
        self.params = params or EgoParams()
        self.ground = ground if ground is not None and not ground.flat else None
        self.state = self._on_ground(state, state.x, state.y, state.yaw, None) if self.ground else state

    def _on_ground(self, s: EgoState, x: float, y: float, yaw: float, dt: float | None) -> EgoState:
        """``s`` with z, pitch and roll of the ground at (x, y) [m] heading ``yaw`` [rad]; their rates
        over ``dt`` [s] (None: 0)."""
        xy = np.array([x, y])
        pitch, roll = (float(a) for a in self.ground.attitude(xy, yaw))
        pr = 0.0 if dt is None else (pitch - s.pitch) / dt
        rr = 0.0 if dt is None else (roll - s.roll) / dt
        return replace(s, z=float(self.ground.height(xy)), pitch=pitch, roll=roll, pitch_rate=pr, roll_rate=rr)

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
        if self.ground is not None:
            return self._boxes_on_ground(color)
        c = np.array([[s.x, s.y]])
        body = BoxSet(c, np.zeros(1), np.array([p.length]), np.array([p.width]), np.array([0.55 * p.height]),
                      np.array([s.yaw]), np.array([Tag.VEHICLE], np.uint8), np.array([color], np.uint8))
        cabin = BoxSet(c - s.forward * 0.3, np.array([0.55 * p.height]), np.array([0.55 * p.length]),
                       np.array([0.92 * p.width]), np.array([0.45 * p.height]), np.array([s.yaw]),
                       np.array([Tag.VEHICLE], np.uint8), np.array([[int(v * 0.6) for v in color]], np.uint8))
        return BoxSet.concat([body, cabin])

    def _boxes_on_ground(self, color: tuple[int, int, int]) -> BoxSet:
        """The body and cabin of :meth:`boxes` standing on the ground, pitched and rolled with it."""
        s, p = self.state, self.params
        r = rotation_matrix_rad(s.roll, s.pitch, s.yaw)
        base = np.array([s.x, s.y, s.z])
        cabin = base + r @ np.array([-0.3, 0.0, 0.55 * p.height])  # the cabin's bottom centre
        return BoxSet(np.array([base[:2], cabin[:2]]), np.array([s.z, cabin[2]]),
                      np.array([p.length, 0.55 * p.length]), np.array([p.width, 0.92 * p.width]),
                      np.array([0.55 * p.height, 0.45 * p.height]), np.full(2, s.yaw),
                      np.full(2, Tag.VEHICLE, np.uint8),
                      np.array([color, [int(v * 0.6) for v in color]], np.uint8),
                      pitch=np.full(2, s.pitch), roll=np.full(2, s.roll))

    # -------------------------------------------------------------- dynamics
    def longitudinal_accel(self, speed: float, engine_throttle: float, brake: float, grade_pull: float = 0.0) -> float:
        """Acceleration [m/s²] at ``speed`` [m/s] (≥ 0) under lagged throttle and brake, with
        ``grade_pull`` = g·sin(pitch) [m/s²] the slope's pull against the motion (negative downhill).

        At standstill the result is never negative (the car does not reverse) and is zero
        unless the drive (and a downhill's pull) beats the losses and the brake.
        """
        p = self.params
        engine = max(engine_throttle * p.drive_accel - p.engine_damping(engine_throttle) * speed, -p.max_engine_brake)
        acc = engine - p.drivetrain_loss - p.air_drag * speed * speed - brake * p.max_brake
        if grade_pull != 0.0:
            acc -= grade_pull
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
        pull = GRAVITY * math.sin(s.pitch) if self.ground is not None else 0.0
        acc = self.longitudinal_accel(v, engine, brake, pull)
        v_new = max(v + acc * dt, 0.0)
        acc_eff = (v_new - v) / dt
        v_mid = 0.5 * (v + v_new)
        if self.ground is not None:
            v_mid *= math.cos(s.pitch)  # ground-plane share of the motion along the slope
        # kinematic bicycle about the rear axle, then back to the body centre
        yaw_rate = v_mid * math.tan(delta) / p.wheelbase
        yaw_new = s.yaw + yaw_rate * dt
        back = 0.5 * p.length - p.rear_overhang
        rear = np.array([s.x, s.y]) - back * np.array([math.cos(s.yaw), math.sin(s.yaw)])
        h_mid = s.yaw + 0.5 * yaw_rate * dt
        rear = rear + v_mid * dt * np.array([math.cos(h_mid), math.sin(h_mid)])
        centre = rear + back * np.array([math.cos(yaw_new), math.sin(yaw_new)])
        yaw_new = float((yaw_new + math.pi) % (2 * math.pi) - math.pi)
        new = EgoState(float(centre[0]), float(centre[1]), yaw_new, v_new, acc_eff, v_mid * yaw_rate, yaw_rate,
                       delta, s.z, engine, s.pitch, s.roll)
        self.state = self._on_ground(new, new.x, new.y, new.yaw, dt) if self.ground is not None else new
        return self.state

    def stop_against(self, x: float, y: float, yaw: float, dt: float, speed_before: float,
                     speed_after: float = 0.0) -> None:
        """Rigid contact: put the body at pose (``x``, ``y`` [m], ``yaw`` [rad]) against what it
        hit, with ``speed_after`` [m/s] left: 0 for a car stopped by the obstacle, the part of its
        speed along the contact face for one that slides along it. ``speed_before`` [m/s] is the
        speed at the start of the tick, so that the reported acceleration is the tick's mean."""
        s = self.state
        new = EgoState(float(x), float(y), float(yaw), float(speed_after), (float(speed_after) - speed_before) / dt,
                       0.0, 0.0, s.steer_angle, s.z, s.engine_throttle, s.pitch, s.roll)
        self.state = self._on_ground(new, new.x, new.y, new.yaw, None) if self.ground is not None else new
