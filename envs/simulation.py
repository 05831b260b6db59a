"""One simulated world: a town, its traffic, the ego, rigid collisions; stepped at 20 Hz.

This is the physics layer under :class:`letfuser_bench.envs.driving_env.DrivingEnv` (which
adds sensors, routes and the Gymnasium contract). It knows nothing of agents
or scores; it reports what happened (collisions with their other party) and
exposes the privileged state criteria and the expert read.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.actors.collision import CollisionClass, Footprints, boxes_overlap, separation_vector
from letfuser_bench.envs.actors.ego import EgoParams, EgoState, EgoVehicle
from letfuser_bench.envs.actors.traffic import Traffic, TrafficDensity
from letfuser_bench.envs.actors.vehicles import ObstacleEntry
from letfuser_bench.envs.world.geometry import BoxSet, box_corners_2d
from letfuser_bench.envs.world.town import Town, make_town

__all__ = ["DT", "Collision", "World"]

DT = 0.05  #: simulation step [s] (20 Hz, as the leaderboard runs)
#: Contact resolution: the ego is put back to within this fraction of its tick's motion from
#: the obstacle it drove into (2⁻¹⁶: under 0.04 mm at 150 km/h), so that, pressed against it
#: under throttle, it reads a speed of 0 (below the leaderboard's 0.1 m/s "blocked" speed).
CONTACT_TOLERANCE = 2.0 ** -16
CONTACT_MARGIN = 1e-3  #: clearance added when something pushes into the ego [m]
#: below this share of its motion along an obstacle's face the ego does not slide but stands
#: (a car driven square into a wall; cos 84°) [-]
CONTACT_MIN_SLIDE = 0.1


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
PROP_ID_BASE = 1_000_000  #: ids of scripted props in collision reports


@dataclass(eq=False)
class Prop:
    """A scripted box placed by a scenario: a parked occluder, a barrier, a crossing cyclist.

    Attributes:
        center: (x, y) [m]; length, width, height [m]; yaw [rad];
        velocity: (vx, vy) [m/s], applied every tick while ``moving``;
        cls: collision class; kind: name used in messages; semantic: CARLA tag; color: RGB.
    """

    center: np.ndarray
    length: float
    width: float
    height: float
    yaw: float
    cls: CollisionClass
    kind: str
    semantic: int
    color: tuple[int, int, int]
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(2))
    moving: bool = False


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
        self.ego = EgoVehicle(EgoState(0.0, 0.0, 0.0, 0.0), self.ego_params, self.town.ground)
        self.time = 0.0
        self.frame = 0
        self.extra_obstacles: list[ObstacleEntry] = []
        self.props: list[Prop] = []
        #: the junction connector the ego is about to enter (set by whoever knows its route), -1 if none
        self.ego_intent = -1
        self.ego_lane = -1
        self.ego_s = 0.0

    # ------------------------------------------------------------------ life cycle
    def reset(self, ego: EgoState) -> None:
        """Place the ego and populate the traffic around it (time 0)."""
        self.ego = EgoVehicle(ego, self.ego_params, self.town.ground)
        self.time = 0.0
        self.frame = 0
        self.props = []
        self.extra_obstacles = []
        self._locate_ego()
        self.traffic.reset(self.ego.state.position, self._ego_obstacles(), ego_yaw=self.ego.state.yaw)

    def step(self, steer: float, throttle: float, brake: float) -> StepReport:
        """Advance the world by one tick of :data:`DT` under the ego's control."""
        report = StepReport()
        previous = self.ego.state
        self.ego.step(steer, throttle, brake, DT)
        self.frame += 1
        self.time += DT
        self._locate_ego()
        for p in self.props:
            if p.moving:
                p.center = p.center + p.velocity * DT
        obstacles = self._ego_obstacles() + self.extra_obstacles + self._prop_obstacles()
        occupied = [self.ego_lane] if self.ego_lane >= 0 and self.town.lanes.junction[self.ego_lane] >= 0 else []
        if self.ego_intent >= 0:
            occupied.append(self.ego_intent)
        self.traffic.step(DT, self.ego.state.position, obstacles, occupied, ego_yaw=self.ego.state.yaw)
        report.collisions = self.ego_collisions()
        solid = [c for c in report.collisions if c.cls != CollisionClass.PEDESTRIAN]
        if solid:
            self._rigid_contact(previous, self._solid_corners(solid))
            self._locate_ego()
        return report

    def _rigid_contact(self, previous: EgoState, obstacles: list[np.ndarray]) -> None:
        """Stop the ego against what it hit this tick, as a rigid contact does.

        If the ego drove into the obstacles (its pose at the start of the tick was clear of
        them), it is put back along this tick's motion to the last clear pose (found by
        bisection to within :data:`CONTACT_TOLERANCE` of the tick's motion) and loses the part
        of its speed that points into them: the rest of the tick's motion and of the speed keep
        only their component along the contact face (when that pose is clear), so a car pressing
        into a wall stands still against it while a car scraping a guard rail slides along it
        and can steer away, as a CARLA car does. If something moved into
        a clear-standing ego instead (a vehicle), the ego is pushed out of it by the least
        translation plus :data:`CONTACT_MARGIN`.
        """
        if not obstacles:
            return
        moved = self.ego.state
        params = self.ego_params
        others = np.array(obstacles)
        d_yaw = float((moved.yaw - previous.yaw + np.pi) % (2 * np.pi) - np.pi)
        kept = 0.0  # speed left after the contact [m/s]: only a slide along the face keeps some

        def pose(f: float) -> tuple[float, float, float]:
            return (previous.x + f * (moved.x - previous.x), previous.y + f * (moved.y - previous.y),
                    previous.yaw + f * d_yaw)

        def touches(x: float, y: float, yaw: float) -> bool:
            c = box_corners_2d(np.array([[x, y]]), np.array([params.length]), np.array([params.width]),
                               np.array([yaw]))
            return bool(boxes_overlap(np.repeat(c, len(others), 0), others).any())

        if not touches(*pose(0.0)):
            clear, hit = 0.0, 1.0
            while hit - clear > CONTACT_TOLERANCE:
                mid = 0.5 * (clear + hit)
                if touches(*pose(mid)):
                    hit = mid
                else:
                    clear = mid
            x, y, yaw = pose(clear)
            slid = self._slide(pose(clear), pose(hit), clear, (moved.x - previous.x, moved.y - previous.y),
                               previous.yaw + d_yaw, others, touches)
            if slid is not None:
                (x, y, yaw), share = slid
                kept = share * moved.speed
        else:
            x, y, yaw = moved.x, moved.y, moved.yaw
            push = np.zeros(2)
            corners = self.ego.corners()
            for other in obstacles:
                push += separation_vector(corners + push, other)
            norm = float(np.linalg.norm(push))
            if norm > 0:
                push *= 1.0 + CONTACT_MARGIN / norm
            x, y = x + float(push[0]), y + float(push[1])
        self.ego.stop_against(x, y, yaw, DT, previous.speed, speed_after=kept)

    def _slide(self, clear_pose: tuple[float, float, float], hit_pose: tuple[float, float, float], clear: float,
               motion: tuple[float, float], end_yaw: float, others: np.ndarray,
               touches: Callable[[float, float, float], bool]) -> tuple[tuple[float, float, float], float] | None:
        """Where the ego ends and the share of its speed it keeps when, stopped at ``clear_pose``
        (the fraction ``clear`` of the tick's ``motion`` (dx, dy) [m]) by the obstacles it meets
        at ``hit_pose``, it slides along their face for the rest of the tick: ((x, y [m], yaw
        [rad]), share), with the tick's yaw ``end_yaw`` where that pose is clear (a car steering
        away from the face), else the clear pose's; None when too little of the motion runs along
        the face (:data:`CONTACT_MIN_SLIDE`) or the slid pose would touch again."""
        params = self.ego_params
        at_hit = box_corners_2d(np.array([hit_pose[:2]]), np.array([params.length]), np.array([params.width]),
                                np.array([hit_pose[2]]))[0]
        push = np.zeros(2)
        for other in others:
            push += separation_vector(at_hit, other)
        step = np.asarray(motion, dtype=float)
        norm, length = float(np.linalg.norm(push)), float(np.linalg.norm(step))
        if norm == 0.0 or length == 0.0:
            return None
        normal = push / norm  # out of the obstacles
        tangent = step - min(float(step @ normal), 0.0) * normal  # the motion less its part into the face
        share = float(np.linalg.norm(tangent)) / length
        if share < CONTACT_MIN_SLIDE:
            return None
        x = clear_pose[0] + (1.0 - clear) * float(tangent[0])
        y = clear_pose[1] + (1.0 - clear) * float(tangent[1])
        for yaw in (end_yaw, clear_pose[2]):  # the tick's full turn if it clears the face (steering away)
            if not touches(x, y, yaw):
                return (x, y, yaw), share
        return None

    def _solid_corners(self, hits: list[Collision]) -> list[np.ndarray]:
        out = []
        scenery = self.town.scenery
        veh = self.traffic.vehicles
        for c in hits:
            if c.other_id >= PROP_ID_BASE:
                p = self.props[c.other_id - PROP_ID_BASE]
                out.append(box_corners_2d(p.center[None], np.array([p.length]), np.array([p.width]),
                                          np.array([p.yaw]))[0])
            elif c.cls == CollisionClass.LAYOUT:
                out.append(scenery.collision._corners[c.other_id])
            else:
                slot = np.flatnonzero(veh.alive & (veh.uid == c.other_id))
                if slot.size:
                    i = slot[0]
                    out.append(box_corners_2d(np.array([[veh.x[i], veh.y[i]]]), veh.length[i:i + 1], veh.width[i:i + 1],
                                              veh.yaw[i:i + 1])[0])
        return out

    # ------------------------------------------------------------------ queries
    def _locate_ego(self) -> None:
        s = self.ego.state
        lane, ss, _, dist = self.town.lanes.project(s.position, s.yaw)
        if dist > 3.0:
            lane = -1
        self.ego_lane, self.ego_s = lane, ss

    def _ego_obstacles(self) -> list[ObstacleEntry]:
        """The ego as an obstacle for NPCs: on every lane it overlaps, and on the lane of any
        nearby NPC whose path over the next 2 s would sweep into it (turning trucks)."""
        s = self.ego.state
        half = 0.5 * self.ego_params.length
        out = [ObstacleEntry(lane, ss, half, s.speed)
               for lane, ss, lat, dist in self.town.lanes.project_per_lane(s.position, 2.2)]
        veh = self.traffic.vehicles
        idx = veh.active
        if idx.size == 0:
            return out
        near = idx[np.hypot(veh.x[idx] - s.x, veh.y[idx] - s.y) < 20.0]
        if near.size == 0:
            return out
        L = self.town.lanes
        ego_c = box_corners_2d(np.array([[s.x, s.y]]), np.array([self.ego_params.length + 0.6]),
                               np.array([self.ego_params.width + 0.6]), np.array([s.yaw]))[0]
        ahead = np.array([0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0])
        m, t = near.size, ahead.size
        lane = np.repeat(veh.lane[near], t)
        s_f = np.minimum(np.repeat(veh.s[near], t) + np.tile(ahead, m), L.length[lane])
        pos, yaw = L.pose(lane, s_f, np.repeat(veh.lat[near] + veh.lat_bias[near], t))
        c = box_corners_2d(pos, np.repeat(veh.length[near], t), np.repeat(veh.width[near], t), yaw)
        hit = boxes_overlap(np.repeat(ego_c[None], m * t, 0), c).reshape(m, t)
        # an NPC already inside a junction must clear it: against a standing ego it only
        # yields to a real (unenlarged) overlap, or the two would wait for each other
        inside = L.junction[veh.lane[near]] >= 0
        if s.speed < 0.1 and inside.any():
            tight = box_corners_2d(np.array([[s.x, s.y]]), np.array([self.ego_params.length + 0.1]),
                                   np.array([self.ego_params.width + 0.1]), np.array([s.yaw]))[0]
            hit_tight = boxes_overlap(np.repeat(tight[None], m * t, 0), c).reshape(m, t)
            hit = np.where(inside[:, None], hit_tight, hit)
        for row in np.flatnonzero(hit.any(axis=1)):
            k = row * t + int(np.argmax(hit[row]))
            out.append(ObstacleEntry(int(lane[k]), float(s_f[k]) + 0.5 * veh.length[near[row]] + 0.1, 0.1, 0.0))
        return out

    def _prop_obstacles(self) -> list[ObstacleEntry]:
        """Props and scripted pedestrians on the road, as obstacles for NPCs."""
        out = []
        for p in self.props:
            for lane, ss, _lat, _dist in self.town.lanes.project_per_lane(p.center, 0.5 * p.width + 1.6):
                out.append(ObstacleEntry(lane, ss, 0.5 * p.length, 0.0))
        ped = self.traffic.pedestrians
        for i in ped.active[ped.state[ped.active] == 3]:  # PedState.FREE
            for lane, ss, _lat, _dist in self.town.lanes.project_per_lane(np.array([ped.x[i], ped.y[i]]), 2.2):
                out.append(ObstacleEntry(lane, ss, 0.5, 0.0))
        return out

    def prop_footprints(self) -> Footprints:
        """Footprints of the scripted props."""
        n = len(self.props)
        if n == 0:
            return Footprints.concat([])
        return Footprints(np.array([p.center for p in self.props]), np.array([p.length for p in self.props]),
                          np.array([p.width for p in self.props]), np.array([p.yaw for p in self.props]),
                          np.array([int(p.cls) for p in self.props], np.int8), PROP_ID_BASE + np.arange(n))

    def actor_footprints(self) -> Footprints:
        """Footprints of every NPC vehicle, cyclist, pedestrian and scripted prop."""
        return Footprints.concat([self.traffic.vehicles.footprints(), self.traffic.pedestrians.footprints(),
                                  self.prop_footprints()])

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
                    if uid >= PROP_ID_BASE:
                        kind = self.props[uid - PROP_ID_BASE].kind
                    elif fp.cls[k] == CollisionClass.VEHICLE:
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
        """Everything dynamic to render: NPCs, pedestrians, traffic-light lamps (and the ego), standing
        on the town's ground (the lamps and the ego are placed by the scenery and the ego itself)."""
        ground = self.town.ground
        parts = [ground.place(self.traffic.boxes()), self.town.scenery.light_boxes(self.traffic.lights.lane_state)]
        if self.props:
            parts.append(BoxSet(np.array([p.center for p in self.props]), np.zeros(len(self.props)),
                                np.array([p.length for p in self.props]), np.array([p.width for p in self.props]),
                                np.array([p.height for p in self.props]), np.array([p.yaw for p in self.props]),
                                np.array([p.semantic for p in self.props], np.uint8),
                                np.array([p.color for p in self.props], np.uint8)))
            parts[-1] = ground.place(parts[-1])
        if include_ego:
            parts.append(self.ego.boxes())
        return BoxSet.concat(parts)

