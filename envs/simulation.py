"""One simulated world: a town, its traffic, the ego, collisions; stepped at 20 Hz.

This is the physics layer under :class:`envs.driving_env.DrivingEnv` (which
adds sensors, routes and the Gymnasium contract). It knows nothing of agents
or scores; it reports what happened (collisions with their other party) and
exposes the privileged state criteria and the expert read.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from envs.actors.collision import CollisionClass, Footprints, boxes_overlap
from envs.actors.ego import EgoParams, EgoState, EgoVehicle
from envs.actors.traffic import Traffic, TrafficDensity
from envs.actors.vehicles import ObstacleEntry
from envs.world.geometry import BoxSet
from envs.world.town import Town, make_town

__all__ = ["DT", "Collision", "World"]

DT = 0.05  #: simulation step [s] (20 Hz, as the leaderboard runs)


@dataclass(frozen=True)
class Collision:
    """The ego touched something this tick.

    Attributes:
        cls: pedestrian, vehicle or layout.
        other_id: actor uid (vehicles, pedestrians) or static object index (layout).
        other_kind: e.g. 'car', 'cyclist', 'pedestrian', 'building'.
        position: ego position at the hit [m].
    """

    cls: CollisionClass
    other_id: int
    other_kind: str
    position: tuple[float, float]


@dataclass
class StepReport:
    """What happened during one tick."""

    collisions: list[Collision] = field(default_factory=list)


_KIND_NAMES = {0: "car", 1: "van", 2: "truck", 3: "cyclist"}


def validate_seed(seed: object) -> int:
    """Return ``seed`` as an int, or raise a clear TypeError/ValueError."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"seed must be a non-negative integer, got {type(seed).__name__} {seed!r}")
    if seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed}")
    return int(seed)


class World:
    """A town with traffic and an ego vehicle.

    Args:
        town: a :class:`Town` or its name (``make_town`` is called).
        density: background traffic (default: 1WN's 40 vehicles, 10 cyclists, 40 pedestrians).
        seed: every random choice derives from ``np.random.default_rng(seed)``.
        ego_params: ego vehicle constants.
    """

    def __init__(self, town: Town | str, density: TrafficDensity | None = None, seed: int = 0,
                 ego_params: EgoParams | None = None) -> None:
        self.town = make_town(town) if isinstance(town, str) else town
        if density is not None and not isinstance(density, TrafficDensity):
            raise TypeError(f"density must be a TrafficDensity, got {type(density).__name__}")
        self.density = density or TrafficDensity()
        self.seed = validate_seed(seed)
        self.rng = np.random.default_rng(self.seed)
        self.traffic = Traffic(self.town, self.rng, self.density)
        self.ego_params = ego_params or EgoParams()
        self.ego = EgoVehicle(EgoState(0.0, 0.0, 0.0, 0.0), self.ego_params)
        self.time = 0.0
        self.frame = 0
        self.extra_obstacles: list[ObstacleEntry] = []
        self.ego_lane = -1
        self.ego_s = 0.0

    # ------------------------------------------------------------------ life cycle
    def reset(self, ego: EgoState) -> None:
        """Place the ego and populate the traffic around it (time 0)."""
        self.ego = EgoVehicle(ego, self.ego_params)
        self.time = 0.0
        self.frame = 0
        self._locate_ego()
        self.traffic.reset(self.ego.state.position)

    def step(self, steer: float, throttle: float, brake: float) -> StepReport:
        """Advance the world by one tick of :data:`DT` under the ego's control."""
        report = StepReport()
        previous = self.ego.state
        self.ego.step(steer, throttle, brake, DT)
        self.frame += 1
        self.time += DT
        self._locate_ego()
        obstacles = self._ego_obstacles() + self.extra_obstacles
        connector = self.ego_lane if self.ego_lane >= 0 and self.town.lanes.junction[self.ego_lane] >= 0 else -1
        self.traffic.step(DT, self.ego.state.position, obstacles, connector)
        report.collisions = self.ego_collisions()
        if any(c.cls == CollisionClass.LAYOUT or c.cls == CollisionClass.VEHICLE for c in report.collisions):
            self.ego.crash_stop(previous)
        return report

    # ------------------------------------------------------------------ queries
    def _locate_ego(self) -> None:
        s = self.ego.state
        lane, ss, _, dist = self.town.lanes.project(s.position, s.yaw)
        if dist > 3.0:
            lane = -1
        self.ego_lane, self.ego_s = lane, ss

    def _ego_obstacles(self) -> list[ObstacleEntry]:
        """The ego as an obstacle on every lane it overlaps (so NPCs stop behind it)."""
        s = self.ego.state
        half = 0.5 * self.ego_params.length
        out = []
        for lane, ss, lat, dist in self.town.lanes.project_per_lane(s.position, 2.8):
            out.append(ObstacleEntry(lane, ss, half, s.speed))
        return out

    def actor_footprints(self) -> Footprints:
        """Footprints of every NPC vehicle, cyclist and pedestrian."""
        return Footprints.concat([self.traffic.vehicles.footprints(), self.traffic.pedestrians.footprints()])

    def ego_collisions(self) -> list[Collision]:
        """Everything the ego's footprint overlaps now."""
        corners = self.ego.corners()
        out: list[Collision] = []
        pos = (self.ego.state.x, self.ego.state.y)
        fp = self.actor_footprints()
        if len(fp):
            d = np.hypot(fp.center[:, 0] - pos[0], fp.center[:, 1] - pos[1])
            cand = np.flatnonzero(d < 0.5 * np.hypot(fp.length, fp.width) + 3.0)
            if cand.size:
                c = fp.corners()[cand]
                hit = cand[boxes_overlap(np.repeat(corners[None], cand.size, 0), c)]
                veh = self.traffic.vehicles
                for k in hit:
                    uid = int(fp.ids[k])
                    if fp.cls[k] == CollisionClass.VEHICLE:
                        slot = np.flatnonzero(veh.alive & (veh.uid == uid))
                        kind = _KIND_NAMES.get(int(veh.kind[slot[0]]), "vehicle") if slot.size else "vehicle"
                    else:
                        kind = "pedestrian"
                    out.append(Collision(CollisionClass(int(fp.cls[k])), uid, kind, pos))
        scenery = self.town.scenery
        for k in scenery.collision.hits(corners):
            out.append(Collision(CollisionClass.LAYOUT, int(k), scenery.collidable[int(k)].kind, pos))
        return out

    def boxes(self, include_ego: bool = False) -> BoxSet:
        """Everything dynamic to render: NPCs, pedestrians, traffic-light lamps (and the ego)."""
        parts = [self.traffic.boxes(), self.town.scenery.light_boxes(self.traffic.lights.lane_state)]
        if include_ego:
            parts.append(self.ego.boxes())
        return BoxSet.concat(parts)

