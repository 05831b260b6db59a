"""highway-env's own observation types on a LeTFuser-bench town.

``DrivingEnv(observation={"type": "Kinematics", ...})`` (or ``"OccupancyGrid"``,
``"TimeToCollision"``, ``"LidarObservation"``) observes through the class of
``highway_env.envs.common.observation`` of that name, unchanged: the config's
other keys go to it as highway-env passes them, and the env's observation
space is the one that type reports.

How the road is fed (one :class:`HighwayObservation` per env):

1. The town's ``TownRoadNetwork`` is the highway-env network: its lanes are
   the ``SampledLane`` objects the town's ``LaneTable`` was compiled from, so
   lane coordinates (``lane_distance_to``, ``long_off``/``lat_off``/``ang_off``,
   the occupancy grid's ``on_road`` layer) are the simulator's own geometry.
2. A highway-env ``Road`` over that network holds a mirror ``Vehicle`` per
   simulated vehicle: the ego is an ``MDPVehicle`` (``TimeToCollision`` needs
   its ``target_speeds`` and ``speed_index``), every alive NPC vehicle (cars,
   vans, trucks, cyclists) a ``Vehicle`` from a pool that is reused, never
   re-allocated per step.
3. Each observation first syncs the mirrors from the fleet's arrays: position
   [m], heading [rad], speed [m/s], ``LENGTH``/``WIDTH`` [m], and the lane
   (``lane_index``, ``lane``) the simulator already knows (no nearest-lane
   search, no highway-env physics: the mirrors are never stepped). The ego's
   ``route`` is its planned lanes ahead, so TTC follows the route through
   junctions as highway-env's ``is_connected_road`` does.

Frames: highway-env's world frame is x to the right and y *down* the screen,
headings clockwise from +x: the same handedness as CARLA's (x east, y south,
yaw clockwise from +x seen from above). The mirror therefore uses the world
coordinates as they are: highway-env ``position = (x, y)`` [m],
``heading = yaw`` [rad], lateral lane coordinates positive to the right of
travel, lane 0 the leftmost. Consequences, as in highway-env: Kinematics
``x, y, vx, vy`` are world-frame offsets from the ego (``absolute=False``), so
"x" is "ahead" only for an ego heading east (+x) as highway-env's highway runs;
``long_off``/``lat_off``/``ang_off`` and ``OccupancyGrid(align_to_vehicle_axes=True)``
give ego/lane-frame values on any heading. Lidar sector 0 points east and
sectors go clockwise (east, south, west, north), as highway-env documents.

The env object highway-env's types read is this bridge: ``road``, ``vehicle``,
``config`` (``policy_frequency`` = ``simulation_frequency`` = 20 Hz, the
benchmark's tick), ``np_random`` (the driving env's generator, for
``order="shuffled"``) and ``PERCEPTION_DISTANCE`` (highway-env's 200 m).
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from gymnasium import spaces
from highway_env.envs.common.abstract import AbstractEnv
from highway_env.envs.common.observation import ObservationType, OccupancyGridObservation, observation_factory
from highway_env.road.road import Road
from highway_env.vehicle.controller import MDPVehicle
from highway_env.vehicle.kinematics import Vehicle

from letfuser_bench.envs.world.town import Town

__all__ = ["HighwayObservation", "HIGHWAY_OBSERVATION_TYPES", "TICK_HZ", "DEFAULT_TARGET_SPEEDS"]

#: the observation types a driving env accepts in ``observation={"type": ...}``
HIGHWAY_OBSERVATION_TYPES: tuple[str, ...] = ("Kinematics", "OccupancyGrid", "TimeToCollision", "LidarObservation")
TICK_HZ = 20  #: policy and simulation frequency the mirrored env reports [Hz] (the 0.05 s tick)
#: speeds [m/s] the ego mirror "can track" (rows of the TTC grid); town speeds, not highway-env's 20–30 m/s.
#: Override with the observation config key ``target_speeds``.
DEFAULT_TARGET_SPEEDS: tuple[float, ...] = (0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0)
ROUTE_LANES_AHEAD = 4  #: planned lanes given to the ego mirror as its highway-env route


class TownOccupancyGridObservation(OccupancyGridObservation):
    """highway-env's ``OccupancyGrid`` with its ``on_road`` layer filled in one vectorised pass.

    highway-env's ``fill_road_layer_by_lanes`` walks every lane of the network in
    Python (≈ 18 000 scalar ``lane.position`` calls per step on town05). This fills
    the same cells: for each lane, the same waypoints (``lane_waypoints_spacing``
    apart within ±``lane_perception_distance`` of the observer's projection,
    clipped to the lane), their positions in one array call, the same cell rule.
    Lanes whose bounding box lies farther from the observer than the grid reaches
    cannot mark a cell and are skipped.
    """

    def __init__(self, env: HighwayObservation, **kwargs: Any) -> None:
        super().__init__(env, **kwargs)
        pts, off = env.town.lanes.points, env.town.lanes.offset
        self._lane_lo = np.minimum.reduceat(pts, off, axis=0)  # (n_lanes, 2) bounding boxes [m]
        self._lane_hi = np.maximum.reduceat(pts, off, axis=0)
        corners = np.array([[x, y] for x in self.grid_size[0] for y in self.grid_size[1]], np.float64)
        #: farthest a cell of the grid reaches from the observer [m] (any rotation), plus a sample gap
        self._reach = float(np.hypot(corners[:, 0], corners[:, 1]).max()) + env.town.lanes.ds

    def fill_road_layer_by_lanes(self, layer_index: int, lane_perception_distance: float = 100) -> None:
        spacing = np.amin(self.grid_step)
        observer = self.observer_vehicle
        centre = observer.position
        gap = np.maximum(np.maximum(self._lane_lo - centre, centre - self._lane_hi), 0.0)
        near = np.flatnonzero(np.hypot(gap[:, 0], gap[:, 1]) <= self._reach)
        if near.size == 0:
            return
        lanes = self.env._lanes
        positions = []
        for k in near:
            lane = lanes[k]
            origin, _ = lane.local_coordinates(centre)
            waypoints = np.arange(origin - lane_perception_distance, origin + lane_perception_distance,
                                  spacing).clip(0, lane.length)
            if waypoints.size:
                positions.append(lane.position(waypoints, np.zeros_like(waypoints)))
        if not positions:
            return
        rel = np.concatenate(positions) - centre
        if self.align_to_vehicle_axes:
            c, s = np.cos(observer.heading), np.sin(observer.heading)
            rel = rel @ np.array([[c, s], [-s, c]]).T
        i = np.floor((rel[:, 0] - self.grid_size[0, 0]) / self.grid_step[0]).astype(np.int64)
        j = np.floor((rel[:, 1] - self.grid_size[1, 0]) / self.grid_step[1]).astype(np.int64)
        ok = (i >= 0) & (i < self.grid.shape[-2]) & (j >= 0) & (j < self.grid.shape[-1])
        self.grid[layer_index, i[ok], j[ok]] = 1


class HighwayObservation:
    """A highway-env observation type fed by a mirrored highway-env ``Road``.

    Args:
        town: the town (its ``graph.network`` is the mirrored road's network).
        config: highway-env observation config; ``config["type"]`` is one of
            :data:`HIGHWAY_OBSERVATION_TYPES`, every other key passes through to
            the type (``target_speeds`` also sets the ego mirror's speeds).
        ego_size: ego (length, width) [m].
        np_random: returns the generator highway-env may draw from (the driving env's).

    Raises:
        ValueError: not a dict with a supported ``type`` (the message lists them).
    """

    PERCEPTION_DISTANCE: float = AbstractEnv.PERCEPTION_DISTANCE  #: [m], highway-env's

    def __init__(self, town: Town, config: dict[str, Any], ego_size: tuple[float, float] = (4.9, 2.1),
                 np_random: Callable[[], np.random.Generator] | None = None) -> None:
        if not isinstance(config, dict) or config.get("type") not in HIGHWAY_OBSERVATION_TYPES:
            got = config.get("type") if isinstance(config, dict) else config
            raise ValueError(f"observation type must be one of {', '.join(HIGHWAY_OBSERVATION_TYPES)}, got {got!r}")
        self.town = town
        self.network = town.graph.network
        self._lane_index = self.network.lane_indices
        self._lanes = self.network.lanes_by_id()
        self.config: dict[str, Any] = {"policy_frequency": TICK_HZ, "simulation_frequency": TICK_HZ,
                                       "observation": dict(config)}
        self._np_random = np_random or (lambda: np.random.default_rng(0))
        self.road = Road(network=self.network, np_random=np.random.RandomState(0))
        speeds = np.asarray(config.get("target_speeds", DEFAULT_TARGET_SPEEDS), np.float64)
        lane0 = self._lane_index[0]
        self.vehicle = MDPVehicle(self.road, self._lanes[0].position(0.0, 0.0), self._lanes[0].heading_at(0.0), 0.0,
                                  target_lane_index=lane0, target_speed=float(speeds[0]), target_speeds=speeds)
        self.vehicle.LENGTH, self.vehicle.WIDTH = float(ego_size[0]), float(ego_size[1])
        self.vehicle.diagonal = float(np.hypot(*ego_size))
        self._pool: list[Vehicle] = []
        self.road.vehicles = [self.vehicle]
        self.controlled_vehicles = [self.vehicle]
        self.observation_type: ObservationType = (
            TownOccupancyGridObservation(self, **config) if config["type"] == "OccupancyGrid"
            else observation_factory(self, dict(config)))
        self.space: spaces.Space = self.observation_type.space()

    @property
    def np_random(self) -> np.random.Generator:
        """The driving env's generator (highway-env shuffles Kinematics rows with it)."""
        return self._np_random()

    # ------------------------------------------------------------------ mirroring
    def sync(self, world: Any, route_lanes: np.ndarray | None = None) -> None:
        """Copy the world's ego and alive NPC vehicles onto the mirrored road.

        Args:
            world: a :class:`~letfuser_bench.envs.simulation.World` after reset/step.
            route_lanes: lane ids of the ego's plan from its current lane on (optional).
        """
        ego, s = self.vehicle, world.ego.state
        ego.position = np.array([s.x, s.y], np.float64)
        ego.heading = float(s.yaw)
        ego.speed = float(s.speed)
        lane = int(world.ego_lane)
        if lane < 0:  # off every lane: the nearest one, whatever the distance
            lane = int(self.town.lanes.project(ego.position, ego.heading)[0])
        if lane >= 0:
            ego.lane_index, ego.lane = self._lane_index[lane], self._lanes[lane]
            ego.target_lane_index = ego.lane_index
        ego.speed_index = int(ego.speed_to_index(ego.speed))
        ego.target_speed = float(ego.index_to_speed(ego.speed_index))
        if route_lanes is not None and len(route_lanes):
            ego.route = [self._lane_index[int(k)] for k in route_lanes[:ROUTE_LANES_AHEAD]]
        else:
            ego.route = [ego.lane_index]

        veh = world.traffic.vehicles
        idx = veh.active
        while len(self._pool) < idx.size:
            v = Vehicle(None, (0.0, 0.0))
            v.road = self.road
            self._pool.append(v)
        mirrors = self._pool[: idx.size]
        xs, ys, yaws, speeds = veh.x[idx].tolist(), veh.y[idx].tolist(), veh.yaw[idx].tolist(), veh.v[idx].tolist()
        lengths, widths, lanes = veh.length[idx].tolist(), veh.width[idx].tolist(), veh.lane[idx].tolist()
        for k, v in enumerate(mirrors):
            v.position = np.array((xs[k], ys[k]))
            v.heading, v.speed = yaws[k], speeds[k]
            v.LENGTH, v.WIDTH = lengths[k], widths[k]
            v.diagonal = float(np.hypot(lengths[k], widths[k]))
            v.lane_index, v.lane = self._lane_index[lanes[k]], self._lanes[lanes[k]]
        self.road.vehicles = [ego, *mirrors]

    def observe(self, world: Any, route_lanes: np.ndarray | None = None) -> Any:
        """Sync the mirrors, then the observation of the highway-env type (in :attr:`space`)."""
        self.sync(world, route_lanes)
        return self.observation_type.observe()
