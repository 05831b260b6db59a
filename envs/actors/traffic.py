"""Background traffic around the ego: vehicles, cyclists and pedestrians held at a
chosen density within a radius, spawned and retired as the ego moves."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.actors.kinds import KIND_SPECS, Kind
from letfuser_bench.envs.actors.pedestrians import Pedestrians, PedState
from letfuser_bench.envs.actors.vehicles import ObstacleEntry, VehicleFleet
from letfuser_bench.envs.world.geometry import BoxSet
from letfuser_bench.envs.world.signals import SignalTiming, TrafficLights
from letfuser_bench.envs.world.town import Town

__all__ = ["TrafficDensity", "Traffic", "MAX_VEHICLES_PER_KM"]

MAX_VEHICLES_PER_KM = 8.0  #: cap on background vehicles per km of street lanes in the whole town


@dataclass(frozen=True)
class TrafficDensity:
    """How much background traffic to hold near the ego.

    Attributes:
        vehicles / cyclists / pedestrians: target counts within ``radius``.
        radius: [m]; actors beyond ``radius + retire_margin`` are removed.
        spawn_min_distance: new actors appear at least this far from the ego after
            the first tick [m] (so nothing pops up in front of the cameras).
    """

    vehicles: int = 40
    cyclists: int = 10
    pedestrians: int = 40
    radius: float = 200.0
    retire_margin: float = 30.0
    spawn_min_distance: float = 70.0

    def __post_init__(self) -> None:
        for name in ("vehicles", "cyclists", "pedestrians"):
            value = getattr(self, name)
            if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < 0:
                raise ValueError(f"traffic density: {name} must be a non-negative integer, got {value!r}")
        for name in ("radius", "retire_margin", "spawn_min_distance"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not np.isfinite(value) or value < 0:
                raise ValueError(f"traffic density: {name} must be a non-negative number of metres, got {value!r}")
        if self.radius <= 0:
            raise ValueError("traffic density: radius must be > 0 m")
        if self.vehicles + self.cyclists > 480 or self.pedestrians > 480:
            raise ValueError("traffic density: at most 480 vehicles+cyclists and 480 pedestrians")

    @staticmethod
    def named(name: str) -> TrafficDensity:
        """Presets: 'none', 'light', 'normal' (1WN), 'busy'."""
        presets = {
            "none": TrafficDensity(0, 0, 0),
            "light": TrafficDensity(20, 5, 20),
            "normal": TrafficDensity(40, 10, 40),
            "busy": TrafficDensity(80, 15, 80),
        }
        if name not in presets:
            raise ValueError(f"unknown traffic density {name!r}; valid: {', '.join(presets)}")
        return presets[name]


class Traffic:
    """Lights, NPC vehicles, cyclists and pedestrians of one world.

    Args:
        town: the static town.
        rng: the world's generator; every random choice of the traffic comes from it.
        density: background traffic to hold around the ego.
    """

    def __init__(self, town: Town, rng: np.random.Generator, density: TrafficDensity,
                 timing: SignalTiming | None = None) -> None:
        if not isinstance(rng, np.random.Generator):
            raise TypeError("Traffic needs a numpy Generator (np.random.default_rng(seed))")
        self.town = town
        self.rng = rng
        self.density = density
        self.lights = TrafficLights(town.graph, rng, timing)
        cap = max(64, density.vehicles + density.cyclists + 64)
        self.vehicles = VehicleFleet(town.graph, self.lights, rng, capacity=cap)
        self.vehicles.crosswalk_lanes = town.sidewalks.lane_crosswalks
        self.pedestrians = Pedestrians(town.sidewalks, self.lights, rng, capacity=max(64, density.pedestrians + 64))
        self.time = 0.0
        self.frame = 0
        self._obstacles: list[ObstacleEntry] = []
        self._ego_xy: np.ndarray | None = None
        # small towns cannot hold a big town's traffic: at most MAX_VEHICLES_PER_KM per km of street lanes
        street_km = float(town.graph.lanes.length[town.graph.lanes.junction < 0].sum()) / 1000.0
        self._vehicle_caps = (max(1, int(MAX_VEHICLES_PER_KM * street_km)),
                              max(1, int(0.25 * MAX_VEHICLES_PER_KM * street_km)))
        cws = town.sidewalks.crosswalks
        self._cw_centres = np.array([c.ends.mean(axis=0) for c in cws]).reshape(-1, 2)
        self._cw_unsignalised = np.array([not c.signalised for c in cws], bool)
        lanes = town.graph.lanes
        # spawn candidates: lane samples every ~5 m
        step = max(int(5.0 / lanes.ds), 1)
        cand = np.arange(0, lanes.points.shape[0], step)
        lane_of = lanes.lane_of_sample[cand]
        s_of = lanes.s_of_sample[cand]
        keep = (s_of > 6.0) & (s_of < lanes.length[lane_of] - 12.0)
        self._veh_lane = lane_of[keep & self.vehicles.spawnable[lane_of]]
        self._veh_s = s_of[keep & self.vehicles.spawnable[lane_of]]
        self._veh_xy = lanes.points[cand][keep & self.vehicles.spawnable[lane_of]]
        cyc = keep & self.vehicles.cyclable[lane_of]
        self._cyc_lane, self._cyc_s, self._cyc_xy = lane_of[cyc], s_of[cyc], lanes.points[cand][cyc]
        blocks = town.sidewalks.blocks
        ped_b, ped_p, ped_xy = [], [], []
        for b in blocks:
            ps = np.arange(0.0, b.loop_length, 6.0)
            ped_b.append(np.full(ps.size, b.id))
            ped_p.append(ps)
            ped_xy.append(b.point_at(ps))
        self._ped_block = np.concatenate(ped_b) if ped_b else np.zeros(0, np.int64)
        self._ped_p = np.concatenate(ped_p) if ped_p else np.zeros(0)
        self._ped_xy = np.concatenate(ped_xy) if ped_xy else np.zeros((0, 2))

    # ----------------------------------------------------------------- population
    def populate(self, centre: np.ndarray, first: bool = False) -> None:
        """Retire far actors and spawn new ones to reach the target density around ``centre``."""
        d = self.density
        centre = np.asarray(centre, np.float64)
        veh = self.vehicles
        idx = veh.active
        if idx.size:
            far = np.hypot(veh.x[idx] - centre[0], veh.y[idx] - centre[1]) > d.radius + d.retire_margin
            veh.retire(idx[far])
        ped = self.pedestrians
        pidx = ped.active
        if pidx.size:
            far = np.hypot(ped.x[pidx] - centre[0], ped.y[pidx] - centre[1]) > d.radius + d.retire_margin
            far &= ped.state[pidx] != PedState.FREE
            ped.retire(pidx[far])
        min_d = 12.0 if first else d.spawn_min_distance
        idx = veh.active
        cap_v, cap_c = self._vehicle_caps
        n_cyc = int(np.sum(veh.kind[idx] == Kind.CYCLIST))
        n_motor = idx.size - n_cyc
        budget = 200 if first else 2  # spawns per call
        self._spawn_vehicles(centre, min(d.vehicles, cap_v) - n_motor, min_d, cyclist=False, budget=budget)
        self._spawn_vehicles(centre, min(d.cyclists, cap_c) - n_cyc, min_d, cyclist=True, budget=budget)
        self._spawn_pedestrians(centre, d.pedestrians - ped.active.size, min_d, budget=budget)

    def _spawn_vehicles(self, centre: np.ndarray, missing: int, min_d: float, cyclist: bool, budget: int) -> None:
        if missing <= 0:
            return
        lanes_c, s_c, xy_c = ((self._cyc_lane, self._cyc_s, self._cyc_xy) if cyclist
                              else (self._veh_lane, self._veh_s, self._veh_xy))
        dist = np.hypot(xy_c[:, 0] - centre[0], xy_c[:, 1] - centre[1])
        ok = np.flatnonzero((dist <= self.density.radius) & (dist >= min_d))
        if ok.size == 0:
            return
        veh = self.vehicles
        attempts = 0
        spawned = 0
        while spawned < min(missing, budget) and attempts < 4 * min(missing, budget) + 4:
            attempts += 1
            k = ok[int(self.rng.integers(ok.size))]
            lane, s = int(lanes_c[k]), float(s_c[k])
            if cyclist:
                kind = Kind.CYCLIST
            else:
                r = self.rng.random()
                kind = Kind.CAR if r < KIND_SPECS[Kind.CAR].weight else (
                    Kind.VAN if r < KIND_SPECS[Kind.CAR].weight + KIND_SPECS[Kind.VAN].weight else Kind.TRUCK)
            if not self._lane_free(lane, s, KIND_SPECS[kind].length):
                continue
            # enter at a speed from which the vehicle can stop before what is ahead
            ahead = self._free_distance_ahead(lane, s)
            slot = veh.spawn(lane, s, kind)
            veh.v[slot] = min(veh.v[slot], np.sqrt(2.0 * 2.5 * max(ahead - 8.0, 0.0)))
            spawned += 1

    def _lane_free(self, lane: int, s: float, length: float) -> bool:
        veh = self.vehicles
        idx = veh.active
        lanes = self.town.graph.lanes
        same = idx[(veh.lane[idx] == lane) | (veh.prev_lane[idx] == lane)]
        if same.size and np.any(np.abs(veh.s[same] - s) < 0.5 * (veh.length[same] + length) + 10.0):
            return False
        # also keep clear of lanes that overlap this spot (parallel lane changes, merges)
        xy = lanes.position(np.array([lane]), np.array([s]))[0]
        if idx.size and np.any(np.hypot(veh.x[idx] - xy[0], veh.y[idx] - xy[1]) < 0.5 * length + 6.0):
            return False
        for ob in self._obstacles:
            if ob.lane == lane and abs(ob.s - s) < ob.half_length + 0.5 * length + 15.0:
                return False
        if self._ego_xy is not None and np.hypot(*(xy - self._ego_xy)) < 15.0:
            return False
        return True

    def _free_distance_ahead(self, lane: int, s: float) -> float:
        veh = self.vehicles
        idx = veh.active
        lanes = self.town.graph.lanes
        same = idx[(veh.lane[idx] == lane) & (veh.s[idx] > s)]
        d = float(np.min(veh.s[same]) - s) if same.size else np.inf
        for ob in self._obstacles:  # the ego
            if ob.lane == lane and ob.s > s:
                d = min(d, ob.s - ob.half_length - s)
            elif ob.lane in lanes.successors[lane]:
                d = min(d, lanes.length[lane] - s + ob.s - ob.half_length)
        d_end = float(lanes.length[lane] - s)
        if veh.stop_kind[lane] != "none":
            d = min(d, d_end)
        return d if np.isfinite(d) else 200.0

    def _spawn_pedestrians(self, centre: np.ndarray, missing: int, min_d: float, budget: int) -> None:
        if missing <= 0 or self._ped_xy.shape[0] == 0:
            return
        dist = np.hypot(self._ped_xy[:, 0] - centre[0], self._ped_xy[:, 1] - centre[1])
        ok = np.flatnonzero((dist <= self.density.radius) & (dist >= min_d))
        if ok.size == 0:
            return
        for _ in range(min(missing, budget)):
            k = ok[int(self.rng.integers(ok.size))]
            self.pedestrians.spawn(int(self._ped_block[k]), float(self._ped_p[k] + self.rng.uniform(0, 6.0)))

    # ----------------------------------------------------------------- stepping
    def reset(self, ego_xy: np.ndarray, obstacles: list[ObstacleEntry] | None = None) -> None:
        """Populate around the ego's start and settle lights at time 0."""
        self._obstacles = list(obstacles or [])
        self._ego_xy = np.asarray(ego_xy, np.float64)
        self.lights.update(0.0)
        self.populate(self._ego_xy, first=True)

    def step(self, dt: float, ego_xy: np.ndarray, obstacles: list[ObstacleEntry] | None = None,
             ego_connectors: list[int] | None = None) -> None:
        """Advance lights, vehicles and pedestrians by ``dt`` [s].

        ``ego_connectors``: junction connector lanes the ego occupies or is about to enter
        (NPCs do not enter conflicting ones)."""
        self.frame += 1
        self.time += dt
        self._ego_xy = np.asarray(ego_xy, np.float64)
        self._obstacles = list(obstacles or [])
        self.lights.update(self.time)
        blocked, people = self.pedestrians.crosswalk_occupancy()
        extra = np.array(ego_connectors, np.int64) if ego_connectors else None
        self.vehicles.step(dt, self.time, self._obstacles, blocked, people, extra)
        near = self._vehicles_near_crosswalks()
        self.pedestrians.step(dt, self.time, near)
        if self.frame % 10 == 0:
            self.populate(self._ego_xy)

    def _vehicles_near_crosswalks(self) -> np.ndarray:
        """(n_crosswalks,) a vehicle (or the ego) will reach an unsignalised crosswalk within ~4 s."""
        near = np.zeros(self._cw_centres.shape[0], bool)
        if near.size == 0:
            return near
        veh = self.vehicles
        idx = veh.active
        c = self._cw_centres[self._cw_unsignalised]
        if idx.size:
            d = np.hypot(c[:, None, 0] - veh.x[idx][None], c[:, None, 1] - veh.y[idx][None])
            near[self._cw_unsignalised] = (d < np.maximum(12.0, veh.v[idx] * 4.0 + 8.0)[None]).any(axis=1)
        if self._ego_xy is not None:
            near[self._cw_unsignalised] |= np.hypot(c[:, 0] - self._ego_xy[0], c[:, 1] - self._ego_xy[1]) < 14.0
        return near

    def boxes(self) -> BoxSet:
        """Render boxes of every NPC vehicle, cyclist and pedestrian."""
        return BoxSet.concat([self.vehicles.boxes(), self.pedestrians.boxes()])
