"""Background traffic around the ego: vehicles, cyclists and pedestrians held at a
chosen density within a radius, spawned and retired as the ego moves.

Nothing appears or vanishes where the ego's cameras could see it: after the first
tick an actor is spawned, and a far one retired, only where :class:`CameraView`
says no camera of the LeTFuser rig draws it: outside every camera's horizontal
field of view, beyond the cameras' culling radius (the renderer draws no actor
farther away), or behind a building on every sight line.
"""
from __future__ import annotations

import inspect
import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.actors.kinds import KIND_SPECS, Kind
from letfuser_bench.envs.actors.pedestrians import Pedestrians, PedState
from letfuser_bench.envs.actors.vehicles import ObstacleEntry, VehicleFleet
from letfuser_bench.envs.sensors.letfuser_rig import DEFAULT_RIG, CameraRig
from letfuser_bench.envs.sensors.suite import SensorSuite
from letfuser_bench.envs.world.geometry import BoxSet
from letfuser_bench.envs.world.scenery import StaticObject
from letfuser_bench.envs.world.signals import SignalTiming, TrafficLights
from letfuser_bench.envs.world.town import Town

__all__ = ["TrafficDensity", "Traffic", "CameraView", "MAX_VEHICLES_PER_KM", "CAMERA_VIEW_RANGE"]

MAX_VEHICLES_PER_KM = 8.0  #: cap on background vehicles per km of street lanes in the whole town
#: the cameras' culling radius [m]: the renderer draws no box whose footprint circle lies
#: wholly farther than this from the camera (the default of :class:`SensorSuite`, which the
#: environment's cameras use)
CAMERA_VIEW_RANGE: float = float(inspect.signature(SensorSuite).parameters["view_range"].default)
#: [m] kept between where an actor appears or vanishes and the edge of any camera's view
#: (its range and its sides, as an arc at the actor's distance): a tick's motion and rounding
VIEW_MARGIN = 2.0
#: [m] a building at least this tall hides what is behind it: taller than the tallest actor
#: (a 3.4 m truck) seen from the cameras' 2.3 m, with room for the towns' gentle grades
OCCLUDER_MIN_HEIGHT = 6.0
SIGHT_LINES = 5  #: sight lines from the camera across an actor's width; it is hidden when a building cuts all
PEDESTRIAN_RADIUS = 0.5  #: [m] a pedestrian's extent around its centre, for the view test
SPAWN_TRIES = 8  #: draws of a spawn place per actor wanted (most places near the ego are in view) [-]


class CameraView:
    """Where the ego's cameras can see an actor: the horizontal fields of view of the
    LeTFuser rig (left, front and right cameras), out to :data:`CAMERA_VIEW_RANGE`, with
    buildings of the town hiding what lies behind them.

    Args:
        objects: the town's static objects (those of kind 'building' at least
            :data:`OCCLUDER_MIN_HEIGHT` tall occlude).
        rig: the camera rig (mount [m] in the vehicle frame, yaws and fov [deg]).
        view_range: culling radius [m].
    """

    def __init__(self, objects: list[StaticObject], rig: CameraRig = DEFAULT_RIG,
                 view_range: float = CAMERA_VIEW_RANGE) -> None:
        self.rig = rig
        self.view_range = float(view_range)
        self.half_fov = math.radians(0.5 * rig.fov)
        self.cam_yaw = np.radians([yaw for _, yaw in rig.sides()])
        occ = [o for o in objects if o.kind == "building" and o.z1 - o.z0 >= OCCLUDER_MIN_HEIGHT]
        self._bc = np.array([o.center for o in occ], np.float64).reshape(-1, 2)
        yaw = np.array([o.yaw for o in occ], np.float64)
        self._bu = np.column_stack([np.cos(yaw), np.sin(yaw)]) if occ else np.zeros((0, 2))
        self._bh = np.array([[0.5 * o.length, 0.5 * o.width] for o in occ], np.float64).reshape(-1, 2)
        self._br = np.hypot(self._bh[:, 0], self._bh[:, 1])

    def origin(self, ego_xy: np.ndarray, ego_yaw: float) -> np.ndarray:
        """The cameras' position (2,) [m] for an ego at ``ego_xy`` [m] heading ``ego_yaw`` [rad]."""
        c, s = math.cos(ego_yaw), math.sin(ego_yaw)
        # vehicle frame: x forward, y right (right of the heading is (−sin, cos) with y south)
        x, y = self.rig.x, self.rig.y
        return np.asarray(ego_xy, np.float64) + np.array([c * x - s * y, s * x + c * y])

    def in_fov(self, points: np.ndarray, radius: np.ndarray, ego_xy: np.ndarray, ego_yaw: float | None) -> np.ndarray:
        """(N,) whether any part of discs of ``radius`` [m] at ``points`` (N, 2) [m] lies within
        the view range and inside some camera's horizontal field of view (all directions count
        when ``ego_yaw`` is None), occluders aside."""
        points = np.asarray(points, np.float64).reshape(-1, 2)
        r = np.broadcast_to(np.asarray(radius, np.float64), (points.shape[0],)) + VIEW_MARGIN
        if ego_yaw is None:  # the cameras are somewhere within the mount's reach of the ego
            rel = points - np.asarray(ego_xy, np.float64)
            return np.hypot(rel[:, 0], rel[:, 1]) <= self.view_range + r + math.hypot(self.rig.x, self.rig.y)
        rel = points - self.origin(ego_xy, ego_yaw)
        d = np.hypot(rel[:, 0], rel[:, 1])
        near = d <= self.view_range + r
        bearing = np.arctan2(rel[:, 1], rel[:, 0]) - ego_yaw
        spread = np.arcsin(np.clip(r / np.maximum(d, 1e-9), 0.0, 1.0))
        off = np.abs((bearing[:, None] - self.cam_yaw[None, :] + np.pi) % (2 * np.pi) - np.pi)
        inside = (off <= self.half_fov + spread[:, None]).any(axis=1)
        return near & (inside | (d <= r))

    def hidden(self, origin: np.ndarray, points: np.ndarray, radius: np.ndarray) -> np.ndarray:
        """(N,) whether buildings cut every one of :data:`SIGHT_LINES` sight lines from ``origin``
        [m] to points across the width (2 ``radius`` [m]) of each disc at ``points`` (N, 2) [m]."""
        points = np.asarray(points, np.float64).reshape(-1, 2)
        n = points.shape[0]
        if n == 0 or self._bc.shape[0] == 0:
            return np.zeros(n, bool)
        r = np.broadcast_to(np.asarray(radius, np.float64), (n,)) + VIEW_MARGIN
        rel = points - origin
        d = np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-9)
        across = np.column_stack([-rel[:, 1], rel[:, 0]]) / d[:, None]
        k = np.linspace(-1.0, 1.0, SIGHT_LINES)
        ends = points[:, None, :] + across[:, None, :] * (r[:, None] * k[None, :])[..., None]  # (N, K, 2)
        seg = ends.reshape(-1, 2) - origin  # (R, 2) sight lines from the origin
        # buildings whose bounding circle comes near any sight line's span
        reach = float(np.max(d + r))
        cand = np.flatnonzero(np.hypot(*(self._bc - origin).T) <= reach + self._br)
        if cand.size == 0:
            return np.zeros(n, bool)
        u = self._bu[cand]
        w = np.column_stack([-u[:, 1], u[:, 0]])
        rel0 = origin - self._bc[cand]  # (B, 2)
        # origin and direction in each building's frame, then a slab test over t in [0, 1]
        ox, oy = np.einsum("bi,bi->b", rel0, u), np.einsum("bi,bi->b", rel0, w)
        dx, dy = seg @ u.T, seg @ w.T  # (R, B)
        hl, hw = self._bh[cand, 0], self._bh[cand, 1]
        t_lo = np.zeros(dx.shape)
        t_hi = np.ones(dx.shape)
        for o_, d_, h_ in ((ox, dx, hl), (oy, dy, hw)):
            with np.errstate(divide="ignore", invalid="ignore"):
                t1 = (-h_[None, :] - o_[None, :]) / d_
                t2 = (h_[None, :] - o_[None, :]) / d_
            par = np.abs(d_) < 1e-12
            inside = np.abs(o_)[None, :] <= h_[None, :]
            lo = np.where(par, np.where(inside, -np.inf, np.inf), np.minimum(t1, t2))
            hi = np.where(par, np.where(inside, np.inf, -np.inf), np.maximum(t1, t2))
            t_lo = np.maximum(t_lo, lo)
            t_hi = np.minimum(t_hi, hi)
        cut = (t_lo <= t_hi).any(axis=1)  # (R,)
        return cut.reshape(n, SIGHT_LINES).all(axis=1)

    def visible(self, points: np.ndarray, radius: np.ndarray, ego_xy: np.ndarray | None,
                ego_yaw: float | None) -> np.ndarray:
        """(N,) whether a camera may draw any part of discs of ``radius`` [m] at ``points`` (N, 2)
        [m] (every point counts as visible while the ego is unknown)."""
        points = np.asarray(points, np.float64).reshape(-1, 2)
        if ego_xy is None:
            return np.ones(points.shape[0], bool)
        r = np.broadcast_to(np.asarray(radius, np.float64), (points.shape[0],))
        seen = self.in_fov(points, r, ego_xy, ego_yaw)
        if seen.any() and ego_yaw is not None:  # (without a heading the mount is unknown: no occlusion)
            seen[seen] = ~self.hidden(self.origin(ego_xy, ego_yaw), points[seen], r[seen])
        return seen


@dataclass(frozen=True)
class TrafficDensity:
    """How much background traffic to hold near the ego.

    Attributes:
        vehicles / cyclists / pedestrians: target counts within ``radius``.
        radius: [m]; actors beyond ``radius + retire_margin`` are removed.
        spawn_min_distance: new actors appear at least this far from the ego after
            the first tick [m], and only out of the cameras' view (:class:`CameraView`).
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
        self._ego_yaw: float | None = None
        self._view: CameraView | None = None  # built on first use (the town's scenery)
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
    @property
    def view(self) -> CameraView:
        """Where the ego's cameras see (the town's buildings occlude)."""
        if self._view is None:
            self._view = CameraView(self.town.scenery.objects)
        return self._view

    def visible(self, points: np.ndarray, radius: np.ndarray | float) -> np.ndarray:
        """(N,) whether the ego's cameras may draw any part of discs of ``radius`` [m] at
        ``points`` (N, 2) [m] now (see :class:`CameraView`)."""
        return self.view.visible(points, radius, self._ego_xy, self._ego_yaw)

    def populate(self, centre: np.ndarray, first: bool = False) -> None:
        """Retire far actors and spawn new ones to reach the target density around ``centre``.

        Except on the ``first`` call (the world's start, before any camera has seen it), an
        actor appears and a far one vanishes only out of the cameras' view."""
        d = self.density
        centre = np.asarray(centre, np.float64)
        veh = self.vehicles
        idx = veh.active
        if idx.size:
            far = np.hypot(veh.x[idx] - centre[0], veh.y[idx] - centre[1]) > d.radius + d.retire_margin
            if not first and far.any():
                f = idx[far]
                radius = 0.5 * np.hypot(veh.length[f], veh.width[f])
                far[far] = ~self.visible(np.column_stack([veh.x[f], veh.y[f]]), radius)
            veh.retire(idx[far])
        ped = self.pedestrians
        pidx = ped.active
        if pidx.size:
            far = np.hypot(ped.x[pidx] - centre[0], ped.y[pidx] - centre[1]) > d.radius + d.retire_margin
            far &= ped.state[pidx] != PedState.FREE
            if not first and far.any():
                f = pidx[far]
                far[far] = ~self.visible(np.column_stack([ped.x[f], ped.y[f]]), PEDESTRIAN_RADIUS)
            ped.retire(pidx[far])
        min_d = 12.0 if first else d.spawn_min_distance
        idx = veh.active
        cap_v, cap_c = self._vehicle_caps
        n_cyc = int(np.sum(veh.kind[idx] == Kind.CYCLIST))
        n_motor = idx.size - n_cyc
        budget = 200 if first else 2  # spawns per call
        self._spawn_vehicles(centre, min(d.vehicles, cap_v) - n_motor, min_d, cyclist=False, budget=budget,
                             unseen=not first)
        self._spawn_vehicles(centre, min(d.cyclists, cap_c) - n_cyc, min_d, cyclist=True, budget=budget,
                             unseen=not first)
        self._spawn_pedestrians(centre, d.pedestrians - ped.active.size, min_d, budget=budget, unseen=not first)

    def _spawn_vehicles(self, centre: np.ndarray, missing: int, min_d: float, cyclist: bool, budget: int,
                        unseen: bool = False) -> None:
        """Spawn up to ``min(missing, budget)`` vehicles (or cyclists) between ``min_d`` [m] and
        the density's radius of ``centre``; with ``unseen``, only out of the cameras' view."""
        if missing <= 0:
            return
        lanes_c, s_c, xy_c = ((self._cyc_lane, self._cyc_s, self._cyc_xy) if cyclist
                              else (self._veh_lane, self._veh_s, self._veh_xy))
        dist = np.hypot(xy_c[:, 0] - centre[0], xy_c[:, 1] - centre[1])
        ok = np.flatnonzero((dist <= self.density.radius) & (dist >= min_d))
        if ok.size == 0:
            return
        veh = self.vehicles
        lanes = self.town.graph.lanes
        attempts = 0
        spawned = 0
        wanted = min(missing, budget)
        while spawned < wanted and attempts < SPAWN_TRIES * wanted + 4:
            attempts += 1
            k = ok[int(self.rng.integers(ok.size))]
            lane, s = int(lanes_c[k]), float(s_c[k])
            if cyclist:
                kind = Kind.CYCLIST
            else:
                r = self.rng.random()
                kind = Kind.CAR if r < KIND_SPECS[Kind.CAR].weight else (
                    Kind.VAN if r < KIND_SPECS[Kind.CAR].weight + KIND_SPECS[Kind.VAN].weight else Kind.TRUCK)
            spec = KIND_SPECS[kind]
            if not self._lane_free(lane, s, spec.length):
                continue
            if unseen:
                at = lanes.position(np.array([lane]), np.array([s]), veh.lane_offset(kind, lane))
                if self.visible(at, 0.5 * math.hypot(spec.length, spec.width))[0]:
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

    def _spawn_pedestrians(self, centre: np.ndarray, missing: int, min_d: float, budget: int,
                           unseen: bool = False) -> None:
        """Spawn up to ``min(missing, budget)`` walkers between ``min_d`` [m] and the density's
        radius of ``centre``; with ``unseen``, only out of the cameras' view."""
        if missing <= 0 or self._ped_xy.shape[0] == 0:
            return
        dist = np.hypot(self._ped_xy[:, 0] - centre[0], self._ped_xy[:, 1] - centre[1])
        ok = np.flatnonzero((dist <= self.density.radius) & (dist >= min_d))
        if ok.size == 0:
            return
        blocks = self.town.sidewalks.blocks
        wanted = min(missing, budget)
        spawned = attempts = 0
        while spawned < wanted and attempts < (SPAWN_TRIES * wanted + 4 if unseen else wanted):
            attempts += 1
            k = ok[int(self.rng.integers(ok.size))]
            b, p = int(self._ped_block[k]), float(self._ped_p[k] + self.rng.uniform(0, 6.0))
            # (a walker keeps within the sidewalk band's 0.8 m of its loop)
            if unseen and self.visible(blocks[b].point_at(np.array([p])), PEDESTRIAN_RADIUS + 0.8)[0]:
                continue
            self.pedestrians.spawn(b, p)
            spawned += 1

    # ----------------------------------------------------------------- stepping
    def reset(self, ego_xy: np.ndarray, obstacles: list[ObstacleEntry] | None = None,
              ego_yaw: float | None = None) -> None:
        """Populate around the ego's start (heading ``ego_yaw`` [rad]; None: unknown, every
        direction counts as in the cameras' view) and settle lights at time 0."""
        self._obstacles = list(obstacles or [])
        self._ego_xy = np.asarray(ego_xy, np.float64)
        self._ego_yaw = None if ego_yaw is None else float(ego_yaw)
        self.lights.update(0.0)
        self.populate(self._ego_xy, first=True)

    def step(self, dt: float, ego_xy: np.ndarray, obstacles: list[ObstacleEntry] | None = None,
             ego_connectors: list[int] | None = None, ego_yaw: float | None = None) -> None:
        """Advance lights, vehicles and pedestrians by ``dt`` [s].

        ``ego_connectors``: junction connector lanes the ego occupies or is about to enter
        (NPCs do not enter conflicting ones). ``ego_yaw``: the ego's heading [rad], which
        points its cameras (None: unknown, every direction counts as in view)."""
        self.frame += 1
        self.time += dt
        self._ego_xy = np.asarray(ego_xy, np.float64)
        self._ego_yaw = None if ego_yaw is None else float(ego_yaw)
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
