"""The privileged expert (TransFuser 2022 autopilot, as used to collect LeTFuser's data).

It follows the dense route with the paper's PID gains at 4.0 m/s (3.0 m/s in
junctions) and sets its target speed to 0 when it predicts a hazard: a red or
yellow light within 15 m, a stop sign it has not yet stopped at, or a
collision with a vehicle or pedestrian forecast over 1 s (4 s in junctions)
for actors within 30 m. It reads the world directly (privileged), through
:meth:`ExpertAgent.set_privileged`, which the harness calls before the first
tick; it asks for no cameras.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from letfuser_bench.agents.base import AutonomousAgent, VehicleControl
from letfuser_bench.agents.pid import PIDController

__all__ = ["ExpertAgent", "ExpertDecision", "get_entry_point", "ExpertConfig"]


def get_entry_point() -> str:
    return "ExpertAgent"


class ExpertConfig:
    """Constants of the autopilot (TransFuser 2022 values)."""

    target_speed = 4.0  #: [m/s]
    junction_speed = 3.0  #: [m/s]
    light_distance = 15.0  #: [m]
    #: a yellow light is driven through when stopping before its line would need more than this [m/s²]
    #: (not a TransFuser constant: with the calibrated car, stopping for every yellow cost short route 23 a cycle)
    yellow_decel = 3.0
    hazard_range = 30.0  #: [m]
    horizon = 1.0  #: forecast horizon [s]
    junction_horizon = 4.0  #: [s]
    forecast_dt = 0.25  #: [s]
    aim_distance = 3.5  #: route points at least this far ahead steer the car [m]
    brake_steer_damping = 0.5
    max_throttle = 0.75
    max_delta = 0.25  #: [m/s]
    turn_gains = (1.25, 0.75, 0.3, 40)
    speed_gains = (5.0, 0.5, 1.0, 40)
    safety_length = 1.0  #: ego box lengthened by this in forecasts [m]
    safety_width = 0.6  #: and widened [m]


@dataclass(frozen=True)
class ExpertDecision:
    """What the expert decided at its last ``run_step`` (read by the data recorder).

    Attributes:
        target_speed: the speed it aimed for [m/s] (0 when a hazard stops it).
        light_hazard: a red or yellow light ahead stops it.
        stop_sign_hazard: a stop sign caps its speed.
        vehicle_hazard: a vehicle in its forecast path stops it.
        walker_hazard: a pedestrian or cyclist in its forecast path stops it.
        junction: the next route points lie in a junction.
        aim: the route point it steers for, world frame [m] (x, y).
        angle: its steering-angle input, the aim point's bearing / 90° (normalised).
    """

    target_speed: float
    light_hazard: bool
    stop_sign_hazard: bool
    vehicle_hazard: bool
    walker_hazard: bool
    junction: bool
    aim: tuple[float, float]
    angle: float


class ExpertAgent(AutonomousAgent):
    """Route-following autopilot with privileged hazard prediction."""

    def setup(self, path_to_conf_file: str) -> None:
        self.cfg = ExpertConfig()
        self._turn = PIDController(*self.cfg.turn_gains)
        self._speed = PIDController(*self.cfg.speed_gains)
        self._world: Any = None
        self._route: Any = None
        self._index = 0
        self._stopped_at: list[float] = []  # route metres [m] of the stop lines stopped at
        self._decision: ExpertDecision | None = None

    @property
    def decision(self) -> ExpertDecision | None:
        """The last ``run_step``'s decision (None before the first)."""
        return self._decision

    @property
    def route_index(self) -> int:
        """Index of the dense-route point the ego has reached (advances in ``run_step``)."""
        return self._index

    def sensors(self) -> list[dict[str, Any]]:
        return [{"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20}]

    def set_privileged(self, world: Any, route: Any) -> None:
        """Give the autopilot the world (read-only) and the dense route it must follow."""
        self._world = world
        self._route = route
        self._index = 0

    # ------------------------------------------------------------------ driving
    def run_step(self, input_data: dict[str, tuple[int, Any]], timestamp: float) -> VehicleControl:
        if self._world is None or self._route is None:
            raise RuntimeError("the expert is privileged: the harness must call set_privileged(world, route)")
        w, r, cfg = self._world, self._route, self.cfg
        ego = w.ego.state
        pos, yaw, speed = ego.position, ego.yaw, ego.speed
        self._advance(pos)
        in_junction = bool(np.any(r.junction[self._index : self._index + 4] >= 0))
        merging = self._merging_ahead()
        target = cfg.junction_speed if in_junction else cfg.target_speed
        light = self._light_hazard(pos)
        stop_cap = self._stop_sign_cap(speed)
        stop = stop_cap < target
        target = min(target, stop_cap)
        vehicle, walker = self._actor_hazards(in_junction or merging, max(speed, cfg.junction_speed), merging)
        if light or vehicle or walker:
            target = 0.0
        aim = self._aim_point(pos)
        angle = math.degrees(math.atan2(*(_to_local(aim - pos, yaw)[::-1]))) / 90.0
        steer = float(np.clip(self._turn.step(angle), -1.0, 1.0))
        delta = float(np.clip(target - speed, 0.0, cfg.max_delta))
        throttle = float(np.clip(self._speed.step(delta), 0.0, cfg.max_throttle))
        brake = target < 0.05
        brake_amount = 1.0
        if brake:
            steer *= cfg.brake_steer_damping
            throttle = 0.0
        elif speed > target + 0.5:  # well above the target (e.g. the stop-sign approach cap): brake gently
            brake, throttle = True, 0.0
            brake_amount = float(np.clip(0.4 * (speed - target), 0.0, 1.0))
        self._decision = ExpertDecision(float(target), bool(light), bool(stop), bool(vehicle), bool(walker),
                                        in_junction, (float(aim[0]), float(aim[1])), float(angle))
        return VehicleControl(steer=steer, throttle=throttle, brake=brake_amount if brake else 0.0)

    # ------------------------------------------------------------------ helpers
    def _advance(self, pos: np.ndarray) -> None:
        r = self._route
        n = len(r)
        k = self._index
        # the nearest route point within the next 30 m
        hi = min(n, k + 30)
        d = np.linalg.norm(r.points[k:hi] - pos, axis=1)
        self._index = k + int(np.argmin(d))

    def _aim_point(self, pos: np.ndarray) -> np.ndarray:
        r = self._route
        k = self._index
        while k < len(r) - 1 and np.linalg.norm(r.points[k] - pos) < self.cfg.aim_distance:
            k += 1
        return r.points[k]

    def _distance_along(self, k_target: int) -> float:
        r = self._route
        return float(r.cum[k_target] - r.cum[self._index])

    def _upcoming_stop_lines(self, kinds: tuple[str, ...], horizon: float) -> list[tuple[int, float]]:
        """(approach lane, route distance from the ego centre to its stop line [m]) ahead."""
        w, r = self._world, self._route
        L = w.town.lanes
        veh = w.traffic.vehicles
        out = []
        k = self._index
        seen = set()
        while k < len(r) and r.cum[k] - r.cum[self._index] <= horizon + 10.0:
            lane = int(r.lanes[k])
            if lane not in seen and veh.stop_kind[lane] in kinds:
                seen.add(lane)
                d = self._distance_along(k) + (L.length[lane] - float(r.s[k]))
                out.append((lane, d))
            k += 1
        return out

    def _light_hazard(self, pos: np.ndarray) -> bool:
        from letfuser_bench.envs.world.signals import LightState

        lights = self._world.traffic.lights
        half = 0.5 * self._world.ego_params.length
        speed = self._world.ego.state.speed
        committed = speed * speed / (2.0 * self.cfg.yellow_decel) + 1.0  # closer: cannot stop comfortably on yellow
        for lane, d in self._upcoming_stop_lines(("signal",), self.cfg.light_distance):
            d_front = d - half
            state = lights.lane_state[lane]
            if not 1.0 < d_front <= self.cfg.light_distance:
                continue
            if state == LightState.RED or (state == LightState.YELLOW and d_front > committed):
                return True
        return False

    def _stop_sign_cap(self, speed: float) -> float:
        """Speed cap [m/s] that brings the ego to a stop at the next stop line it has not stopped at."""
        half = 0.5 * self._world.ego_params.length
        cap = math.inf
        for lane, d in self._upcoming_stop_lines(("stop",), 10.0):
            line = float(self._route.cum[self._index]) + d  # its route metre: a line passed twice is two stops
            if any(abs(line - done) < 3.0 for done in self._stopped_at):
                continue
            d_front = d - half
            if d_front <= 2.4 and speed < 0.1:  # stopped inside the stop sign's trigger area
                if self._junction_busy(lane):
                    cap = 0.0  # wait: another vehicle has the junction
                    continue
                self._stopped_at.append(line)
                continue
            if -0.5 < d_front <= 10.0:
                cap = min(cap, math.sqrt(2.0 * 1.0 * max(d_front - 1.5, 0.0)))
        return cap

    def _junction_busy(self, approach_lane: int) -> bool:
        """Another vehicle is in, or has been let into, the stop junction ahead on a path crossing ours."""
        w, r = self._world, self._route
        L = w.town.lanes
        veh = w.traffic.vehicles
        nxt = [int(l) for l in r.lanes[self._index : self._index + 40] if L.junction[int(l)] >= 0]
        if not nxt:
            return False
        mine = nxt[0]
        junction = w.town.graph.junctions[int(L.junction[mine])]
        conflicts = junction.conflicts.get(mine, set())
        idx = veh.active
        for i in idx:
            lane = int(veh.lane[i])
            if lane in conflicts or (veh.released[i] and int(veh.next_lane[i]) in conflicts):
                return True
        return False

    def _merging_ahead(self) -> bool:
        """The route joins a highway at an on-ramp merge within the next 25 m."""
        w, r = self._world, self._route
        L = w.town.lanes
        end = int(np.searchsorted(r.cum, r.cum[self._index] + 25.0))
        for lane in np.unique(r.lanes[self._index : end + 1]):
            j = L.junction[int(lane)]
            if j >= 0 and w.town.graph.junctions[int(j)].kind == "merge" and L.movement[int(lane)] != "straight" \
                    or (j >= 0 and w.traffic.vehicles.yield_lane[L.predecessors[int(lane)][0]]):
                return True
        return False

    def _actor_hazards(self, in_junction: bool, forecast_speed: float, look_behind: bool = False) -> tuple[bool, bool]:
        """Forecast the ego along the route and every actor within range; any box overlap is a hazard."""
        from letfuser_bench.envs.actors.collision import boxes_overlap
        from letfuser_bench.envs.world.geometry import box_corners_2d

        w, r, cfg = self._world, self._route, self.cfg
        ego = w.ego.state
        horizon = cfg.junction_horizon if in_junction else cfg.horizon
        times = np.arange(0.0, horizon + 1e-9, cfg.forecast_dt)
        # ego along the route
        d = r.cum[self._index] + forecast_speed * times
        k = np.clip(np.searchsorted(r.cum, d), 0, len(r) - 1)
        e_pos = r.points[k].copy()
        e_pos[0] = ego.position  # now: where it is
        e_yaw = r.yaw[k].copy()
        e_yaw[0] = ego.yaw
        p = w.ego_params
        e_len = np.full(times.size, p.length + cfg.safety_length)
        e_wid = np.full(times.size, p.width + cfg.safety_width)
        e_corners = box_corners_2d(e_pos + 0.5 * cfg.safety_length * np.stack([np.cos(e_yaw), np.sin(e_yaw)], 1),
                                   e_len, e_wid, e_yaw)
        fwd = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
        hazards = [False, False]
        # vehicles: along their lanes at constant speed
        veh = w.traffic.vehicles
        idx = veh.active
        if idx.size:
            rel = np.column_stack([veh.x[idx], veh.y[idx]]) - ego.position
            dist = np.hypot(rel[:, 0], rel[:, 1])
            if look_behind:  # merging: traffic coming up from behind on the highway counts
                near = dist < 2.0 * cfg.hazard_range
            else:
                near = (dist < cfg.hazard_range) & (rel @ fwd > -1.0)
            for i in idx[near]:
                pos_t, yaw_t = _lane_forecast(w, i, times)
                c = box_corners_2d(pos_t, np.full(times.size, veh.length[i]), np.full(times.size, veh.width[i]), yaw_t)
                if boxes_overlap(e_corners, c).any():
                    hazards[0] = True
                    break
        ped = w.traffic.pedestrians
        pidx = ped.active
        if pidx.size:
            rel = np.column_stack([ped.x[pidx], ped.y[pidx]]) - ego.position
            near = (np.hypot(rel[:, 0], rel[:, 1]) < cfg.hazard_range) & (rel @ fwd > -1.0)
            for i in pidx[near]:
                pos_t = np.array([ped.x[i], ped.y[i]]) + np.outer(times, [ped.vx[i], ped.vy[i]])
                c = box_corners_2d(pos_t, np.full(times.size, 0.8), np.full(times.size, 0.8),
                                   np.full(times.size, ped.yaw[i]))
                if boxes_overlap(e_corners, c).any():
                    hazards[1] = True
                    break
        return hazards[0], hazards[1]


def _to_local(vec: np.ndarray, yaw: float) -> np.ndarray:
    """World vector → ego frame (x forward, y right)."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([c * vec[0] + s * vec[1], -s * vec[0] + c * vec[1]])


def _lane_forecast(world: Any, i: int, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positions and headings of NPC ``i`` following its lane (and the next) at constant speed;
    a free-pose actor (a cyclist crossing off the lanes) goes straight along its heading."""
    veh = world.traffic.vehicles
    L = world.town.lanes
    if veh.free_pose[i]:
        heading = np.array([math.cos(veh.yaw[i]), math.sin(veh.yaw[i])])
        pos = np.array([veh.x[i], veh.y[i]]) + np.outer(times * veh.v[i], heading)
        return pos, np.full(times.size, veh.yaw[i])
    s = veh.s[i] + veh.v[i] * times
    lane = np.full(times.size, veh.lane[i])
    over = s > L.length[veh.lane[i]]
    nxt = veh.next_lane[i]
    if over.any() and nxt >= 0:
        lane[over] = nxt
        s = np.where(over, s - L.length[veh.lane[i]], s)
        s = np.minimum(s, L.length[lane])
    pos, yaw = L.pose(lane, s, veh.lat[i] + veh.lat_bias[i])
    return pos, yaw
