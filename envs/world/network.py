"""Road topology and geometry: nodes, streets, junction connectors.

A town plan is a set of :class:`NodePlan` (junctions, ramp merges/diverges)
joined by :class:`StreetPlan` (a centreline with lanes in each direction). The
builder turns a plan into lanes: street lanes offset from the centreline, and
inside every node one connector lane per allowed movement (left / straight /
right). Every lane is a highway-env :class:`~envs.world.lanes.SampledLane`
registered in a :class:`TownRoadNetwork`; the network is the source of the
geometry, and the :class:`~envs.world.lanes.LaneTable` is compiled from the
network's lanes (the same samples, the same pose rule).

highway-env topology: a carriageway (one direction of a street) is a
highway-env road from node ``"<street>:<ab|ba>:start"`` to
``"<street>:<ab|ba>:end"`` whose lanes are numbered from the innermost
(leftmost) as highway-env numbers them; a junction connector is a lane of the
road from the end node of the carriageway it leaves to the start node of the
carriageway it joins (connectors between the same two carriageways are
parallel lanes of one road). ``LaneInfo.index`` is each lane's index in it.

Conventions: world x east, y south [m]; headings [rad] clockwise from +x;
right-hand traffic, so a carriageway's lanes lie to the right of its
centreline; lane 0 is the innermost (leftmost).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from highway_env.road.road import LaneIndex, RoadNetwork

from letfuser_bench.envs.world.lanes import LaneInfo, LaneTable, SampledLane, resample_polyline

__all__ = [
    "NodePlan", "StreetPlan", "Arm", "Junction", "Street", "RoadGraph", "TownRoadNetwork", "build_road_graph",
    "SIGNAL", "STOP", "MERGE", "DIVERGE", "SPLIT", "JUNCTION_KINDS",
]

SIGNAL, STOP, MERGE, DIVERGE, SPLIT = "signal", "stop", "merge", "diverge", "split"
JUNCTION_KINDS = (SIGNAL, STOP, MERGE, DIVERGE, SPLIT)
CROSSWALK_WIDTH = 3.0  #: [m]
STOP_LINE_GAP = 1.0  #: gap between the stop line and the crosswalk [m]
KERB_RADIUS = 4.0  #: radius of the rounded kerb at junction corners [m]
TURN_LATERAL_ACCEL = 2.5  #: lateral acceleration that sets connector speed limits [m/s²]
CONFLICT_DISTANCE = 4.0  #: connector centrelines closer than this conflict (wide, long vehicles swing out) [m]


@dataclass(frozen=True)
class NodePlan:
    """A place where streets meet.

    Attributes:
        id: unique name.
        pos: (x, y) [m].
        kind: one of :data:`JUNCTION_KINDS`.
        crosswalks: draw crosswalks across the arms (grid junctions).
        setback: distance from the node to the street ends [m]; None = from geometry.
    """

    id: str
    pos: tuple[float, float]
    kind: str
    crosswalks: bool = True
    setback: float | None = None


@dataclass(frozen=True)
class StreetPlan:
    """A street between two nodes.

    The centreline runs from node ``a`` through ``via`` points to node ``b``;
    corners at via points are rounded with ``corner_radius`` [m], unless ``smooth``
    says the via points already sample a smooth centreline (about a metre apart),
    which is then followed as it is.

    Attributes:
        lanes_ab / lanes_ba: lanes travelling a→b / b→a.
        lane_width [m], median [m] (gap between the two carriageways),
        speed_limit [m/s], kind: 'arterial', 'minor', 'highway' or 'ramp'.
    """

    id: str
    a: str
    b: str
    lanes_ab: int
    lanes_ba: int
    lane_width: float = 3.5
    median: float = 0.0
    speed_limit: float = 13.9
    kind: str = "minor"
    via: tuple[tuple[float, float], ...] = ()
    corner_radius: float = 30.0
    offset_a: float = 0.0
    offset_b: float = 0.0
    smooth: bool = False

    @property
    def half_width(self) -> float:
        """Distance from the centreline to the road edge [m] (widest side)."""
        if self.lanes_ab == 0 or self.lanes_ba == 0:
            return 0.5 * max(self.lanes_ab, self.lanes_ba) * self.lane_width
        return 0.5 * self.median + max(self.lanes_ab, self.lanes_ba) * self.lane_width


@dataclass
class Arm:
    """One street end at a junction.

    Attributes:
        street: street id; end: 'a' or 'b' (which end of the street is here).
        direction: unit vector from the node along the street [-].
        point: where the street's lanes end/start (stop line) [m].
        half_width: road half-width [m].
        in_lanes / out_lanes: lane ids arriving at / leaving the node, innermost first.
    """

    street: str
    end: str
    direction: np.ndarray
    point: np.ndarray
    half_width: float
    in_lanes: list[int] = field(default_factory=list)
    out_lanes: list[int] = field(default_factory=list)
    setback: float = 0.0

    @property
    def angle(self) -> float:
        return math.atan2(self.direction[1], self.direction[0])


@dataclass
class Junction:
    """A node with its arms and connector lanes.

    Attributes:
        conflicts: connector lane id → set of connector ids whose paths cross or merge.
        connectors: all connector lane ids.
        movement_of: connector id → (in arm index, out arm index, 'left'|'straight'|'right').
    """

    id: int
    name: str
    kind: str
    pos: np.ndarray
    arms: list[Arm]
    crosswalks: bool
    connectors: list[int] = field(default_factory=list)
    movement_of: dict[int, tuple[int, int, str]] = field(default_factory=dict)
    conflicts: dict[int, set[int]] = field(default_factory=dict)

    @property
    def is_intersection(self) -> bool:
        """True for real crossings (signal/stop); False for ramp merges and splits."""
        return self.kind in (SIGNAL, STOP)

    def box_polygon(self) -> np.ndarray:
        """Convex outline (K, 2) of the junction interior [m] (arm points and road edges)."""
        pts = []
        for arm in self.arms:
            n = np.array([-arm.direction[1], arm.direction[0]])
            inner = arm.point - arm.direction * (arm.setback - self.inner_setback(arm))
            for p in (arm.point, inner):
                pts.append(p + n * arm.half_width)
                pts.append(p - n * arm.half_width)
        return _convex_hull(np.array(pts))

    def inner_setback(self, arm: Arm) -> float:
        """Distance from the node to the edge of the crossing box along an arm [m]."""
        others = [a.half_width for a in self.arms if a is not arm]
        return max(others) if others else 0.0


@dataclass
class Street:
    """A built street: its plan, centreline, and lane ids per direction (innermost first)."""

    id: int
    plan: StreetPlan
    centerline: np.ndarray
    lanes_ab: list[int]
    lanes_ba: list[int]
    offsets_ab: list[float]
    offsets_ba: list[float]


class TownRoadNetwork(RoadNetwork):
    """highway-env's ``RoadNetwork`` of a town, with nearest-lane queries answered by the
    compiled :class:`LaneTable`'s spatial hash (highway-env's own scan visits every lane).

    Attributes:
        lane_indices: highway-env lane index of each lane id.
        lane_id: lane id of each highway-env lane index.
        table: the table compiled from this network (set by :func:`build_road_graph`).
    """

    def __init__(self) -> None:
        super().__init__()
        self.lane_indices: list[LaneIndex] = []
        self.lane_id: dict[LaneIndex, int] = {}
        self.table: LaneTable | None = None

    def add_lane(self, _from: str, _to: str, lane: SampledLane) -> None:
        """Register ``lane`` as the next lane id (and the next lane of road ``_from → _to``)."""
        super().add_lane(_from, _to, lane)
        index = (_from, _to, len(self.graph[_from][_to]) - 1)
        self.lane_id[index] = len(self.lane_indices)
        self.lane_indices.append(index)

    def lanes_by_id(self) -> list[SampledLane]:
        """Every lane, in lane-id order."""
        return [self.get_lane(index) for index in self.lane_indices]

    def get_closest_lane_index(self, position: np.ndarray, heading: float | None = None) -> LaneIndex:
        """The lane nearest to ``position`` [m] (heading [rad] breaks ties, as highway-env's
        ``distance_with_heading`` does), through the table's spatial hash when it finds one."""
        if self.table is not None:
            lane = self.table.project(np.asarray(position, np.float64)[:2], heading, heading_weight=1.0)[0]
            if lane >= 0:
                return self.lane_indices[lane]
        return super().get_closest_lane_index(position, heading)


@dataclass
class RoadGraph:
    """Everything the lanes of a town are: highway-env network + compiled table + topology."""

    network: TownRoadNetwork
    lanes: LaneTable
    streets: list[Street]
    junctions: list[Junction]
    street_index: dict[str, int]
    node_index: dict[str, int]
    lane_street_dir: np.ndarray  # (n_lanes,) +1 a→b, -1 b→a, 0 connector
    stop_line_junction: np.ndarray  # (n_lanes,) junction id whose stop line ends this lane, -1 otherwise


# --------------------------------------------------------------------------- geometry helpers
def _convex_hull(points: np.ndarray) -> np.ndarray:
    pts = sorted(map(tuple, np.round(points, 6)))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def filleted_polyline(points: list[np.ndarray], radius: float, ds: float = 0.5,
                      max_leg_fraction: float = 0.45) -> np.ndarray:
    """A polyline through ``points`` whose interior corners are rounded by circular arcs."""
    pts = [np.asarray(p, np.float64) for p in points]
    out = [pts[0]]
    for i in range(1, len(pts) - 1):
        p_prev, p, p_next = out[-1], pts[i], pts[i + 1]
        d0 = p - p_prev
        d1 = p_next - p
        l0, l1 = np.linalg.norm(d0), np.linalg.norm(d1)
        d0, d1 = d0 / l0, d1 / l1
        turn = math.atan2(d0[0] * d1[1] - d0[1] * d1[0], float(np.dot(d0, d1)))
        if abs(turn) < 1e-6:
            out.append(p)
            continue
        r = min(radius, max_leg_fraction * min(l0, l1) / max(math.tan(abs(turn) / 2), 1e-6))
        t = r * math.tan(abs(turn) / 2)
        start = p - d0 * t
        normal = np.array([-d0[1], d0[0]]) * (1 if turn > 0 else -1)
        centre = start + normal * r
        a0 = math.atan2(start[1] - centre[1], start[0] - centre[0])
        n = max(int(abs(turn) * r / ds), 2)
        angles = a0 + np.linspace(0.0, turn, n + 1)
        arc = centre + r * np.column_stack([np.cos(angles), np.sin(angles)])
        out.extend(list(arc))
    out.append(pts[-1])
    return resample_polyline(np.array(out), ds)


def offset_polyline(points: np.ndarray, offset: float) -> np.ndarray:
    """Offset a polyline to its right (in the direction of travel) by ``offset`` [m]."""
    d = np.gradient(points, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
    normal = np.column_stack([-d[:, 1], d[:, 0]])
    return points + normal * offset


def hermite(p0: np.ndarray, h0: float, p1: np.ndarray, h1: float, ds: float = 0.5) -> np.ndarray:
    """A cubic Hermite curve from p0 (heading h0) to p1 (heading h1) [m, rad]."""
    chord = float(np.linalg.norm(p1 - p0))
    turn = abs((h1 - h0 + math.pi) % (2 * math.pi) - math.pi)
    k = chord * (1.0 + 0.17 * min(turn / (math.pi / 2), 1.5))
    t0 = np.array([math.cos(h0), math.sin(h0)]) * k
    t1 = np.array([math.cos(h1), math.sin(h1)]) * k
    n = max(int(chord * 1.6 / ds), 8)
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    h00, h10 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t
    h01, h11 = -2 * t**3 + 3 * t**2, t**3 - t**2
    pts = h00 * p0 + h10 * t0 + h01 * p1 + h11 * t1
    return resample_polyline(pts, ds)


def _line_intersection(p0: np.ndarray, h0: float, p1: np.ndarray, h1: float) -> np.ndarray | None:
    """Where the ray from p0 (heading h0) meets the line through p1 (heading h1), if ahead of p0
    and behind p1."""
    d0 = np.array([math.cos(h0), math.sin(h0)])
    d1 = np.array([math.cos(h1), math.sin(h1)])
    den = d0[0] * d1[1] - d0[1] * d1[0]
    if abs(den) < 1e-6:
        return None
    r = p1 - p0
    t = (r[0] * d1[1] - r[1] * d1[0]) / den
    u = (r[0] * d0[1] - r[1] * d0[0]) / den
    if t <= 0.1 or u >= -0.1:
        return None
    return p0 + d0 * t


def _min_radius(poly: np.ndarray) -> float:
    """Smallest turning radius along a polyline [m] (inf for a straight one)."""
    if len(poly) < 3:
        return float("inf")
    d = np.diff(poly, axis=0)
    h = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    seg = np.linalg.norm(d, axis=1)
    k = np.abs(np.diff(h)) / np.maximum(0.5 * (seg[1:] + seg[:-1]), 1e-6)
    # smooth over ~2 m so sampling noise does not look like a kink
    w = max(1, int(2.0 / max(float(seg.mean()), 1e-3)))
    k = np.convolve(k, np.ones(w) / w, mode="same")
    return float(1.0 / max(k.max(), 1e-6))


def _min_polyline_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """For each point of a, the distance to the nearest point of b (both (N, 2))."""
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    return d.min(axis=1)


# --------------------------------------------------------------------------- builder
class _LaneCollector:
    def __init__(self) -> None:
        self.polylines: list[np.ndarray] = []
        self.infos: list[LaneInfo] = []
        self.succ: list[list[int]] = []
        self.left: list[int] = []
        self.right: list[int] = []
        self.street_dir: list[int] = []
        self.road_lanes: dict[tuple[str, str], int] = {}  # lanes so far per highway-env road

    def add(self, poly: np.ndarray, info: LaneInfo, street_dir: int) -> int:
        self.polylines.append(poly)
        self.infos.append(info)
        self.succ.append([])
        self.left.append(-1)
        self.right.append(-1)
        self.street_dir.append(street_dir)
        road = info.index[:2]
        self.road_lanes[road] = self.road_lanes.get(road, 0) + 1
        return len(self.polylines) - 1


def _movement(h_in: float, h_out: float) -> str | None:
    turn = (h_out - h_in + math.pi) % (2 * math.pi) - math.pi
    if abs(turn) > math.radians(135):
        return None  # U-turns are not offered
    if turn > math.radians(30):
        return "right"
    if turn < -math.radians(30):
        return "left"
    return "straight"


def build_road_graph(nodes: list[NodePlan], streets: list[StreetPlan], ds: float = 0.5) -> RoadGraph:
    """Build lanes, connectors and junction topology from a plan (deterministic)."""
    node_index = {n.id: i for i, n in enumerate(nodes)}
    street_index = {s.id: i for i, s in enumerate(streets)}
    if len(node_index) != len(nodes) or len(street_index) != len(streets):
        raise ValueError("node and street ids must be unique")

    # arms: direction from node to first point along the street
    arms_of: dict[str, list[Arm]] = {n.id: [] for n in nodes}
    for sp in streets:
        for end, node, nxt in (("a", sp.a, sp.via[0] if sp.via else None), ("b", sp.b, sp.via[-1] if sp.via else None)):
            other = sp.b if end == "a" else sp.a
            p_node = np.array(nodes[node_index[node]].pos, np.float64)
            target = np.array(nxt if nxt is not None else nodes[node_index[other]].pos, np.float64)
            lateral = sp.offset_a if end == "a" else sp.offset_b
            base = p_node
            for _ in range(2):
                d = target - base
                d /= np.linalg.norm(d)
                right = np.array([-d[1], d[0]]) if end == "a" else np.array([d[1], -d[0]])
                base = p_node + right * lateral
            arm = Arm(sp.id, end, d, base.copy(), sp.half_width)
            arms_of[node].append(arm)

    # setbacks
    for n in nodes:
        arms = arms_of[n.id]
        for arm in arms:
            if n.setback is not None:
                sb = n.setback
            else:
                others = [a.half_width for a in arms if a is not arm]
                sb = (max(others) if others else 0.0) + 1.0
                if n.kind in (SIGNAL, STOP):
                    sb += KERB_RADIUS
                    if n.crosswalks:
                        sb += CROSSWALK_WIDTH + STOP_LINE_GAP - 1.0
            arm.setback = sb
            arm.point = arm.point + arm.direction * sb

    col = _LaneCollector()
    built_streets: list[Street] = []
    for si, sp in enumerate(streets):
        arm_a = next(a for a in arms_of[sp.a] if a.street == sp.id and a.end == "a")
        arm_b = next(a for a in arms_of[sp.b] if a.street == sp.id and a.end == "b")
        pts = [arm_a.point] + [np.array(v, np.float64) for v in sp.via] + [arm_b.point]
        centre = resample_polyline(np.array(pts), ds) if sp.smooth else filleted_polyline(pts, sp.corner_radius, ds)
        w = sp.lane_width
        one_way = sp.lanes_ab == 0 or sp.lanes_ba == 0

        def offsets(n: int, one_way: bool = one_way, w: float = w, sp: StreetPlan = sp) -> list[float]:
            if one_way:
                return [(k + 0.5) * w - 0.5 * n * w for k in range(n)]
            return [0.5 * sp.median + (k + 0.5) * w for k in range(n)]

        ids = {}
        offs = {}
        for direction, n, poly_c in (("ab", sp.lanes_ab, centre), ("ba", sp.lanes_ba, centre[::-1])):
            lane_ids = []
            offs[direction] = offsets(n)
            for k, off in enumerate(offs[direction]):
                poly = offset_polyline(poly_c, off)
                info = LaneInfo(
                    index=(f"{sp.id}:{direction}:start", f"{sp.id}:{direction}:end", k), street=si, junction=-1,
                    movement="follow",
                    width=w, speed_limit=sp.speed_limit, lane_pos=k, n_lanes=n,
                )
                lane_ids.append(col.add(poly, info, +1 if direction == "ab" else -1))
            for k in range(n - 1):
                col.right[lane_ids[k]] = lane_ids[k + 1]
                col.left[lane_ids[k + 1]] = lane_ids[k]
            ids[direction] = lane_ids
        arm_a.out_lanes, arm_a.in_lanes = ids["ab"], ids["ba"]
        arm_b.out_lanes, arm_b.in_lanes = ids["ba"], ids["ab"]
        built_streets.append(Street(si, sp, centre, ids["ab"], ids["ba"], offs["ab"], offs["ba"]))

    # junction connectors
    junctions: list[Junction] = []
    for ni, n in enumerate(nodes):
        arms = arms_of[n.id]
        j = Junction(ni, n.id, n.kind, np.array(n.pos, np.float64), arms, n.crosswalks)
        for ai, arm_in in enumerate(arms):
            if not arm_in.in_lanes:
                continue
            h_in = math.atan2(-arm_in.direction[1], -arm_in.direction[0])
            moves: list[tuple[int, str, list[tuple[int, int]]]] = []
            for bi, arm_out in enumerate(arms):
                if bi == ai or not arm_out.out_lanes:
                    continue
                mv = _movement(h_in, arm_out.angle)
                if mv is None:
                    continue
                if n.kind == SPLIT and streets[street_index[arm_in.street]].kind == "ramp" \
                        and streets[street_index[arm_out.street]].kind == "ramp":
                    continue  # no ramp-to-ramp loop at an interchange
                n_in, n_out = len(arm_in.in_lanes), len(arm_out.out_lanes)
                if n.kind in (SIGNAL, STOP):
                    if mv == "left":
                        pairs = [(0, 0)]
                    elif mv == "right":
                        pairs = [(n_in - 1, n_out - 1)]
                    else:
                        pairs = [(k, k) for k in range(min(n_in, n_out))]
                elif n_in == n_out:
                    pairs = [(k, k) for k in range(n_in)]
                else:  # merges/diverges/splits: ramp lanes join the nearest (rightmost) lanes
                    pairs = [(n_in - 1, n_out - 1)]
                moves.append((bi, mv, pairs))
            # a lane with no movement (middle lanes at a T) turns like its neighbour
            n_in = len(arm_in.in_lanes)
            covered = {k for _, _, pairs in moves for k, _ in pairs}
            for k in range(n_in):
                if k in covered or not moves:
                    continue
                pref = ("left", "right") if k < n_in / 2 else ("right", "left")
                for want in pref + ("straight",):
                    m = next((x for x in moves if x[1] == want), None)
                    if m is None:
                        continue
                    n_out = len(arms[m[0]].out_lanes)
                    k_out = min(k, n_out - 1) if want != "right" else max(n_out - (n_in - k), 0)
                    if any(ko == k_out for _, ko in m[2]):
                        continue
                    m[2].append((k, k_out))
                    break
            for bi, mv, pairs in moves:
                arm_out = arms[bi]
                for k_in, k_out in pairs:
                    lin, lout = arm_in.in_lanes[k_in], arm_out.out_lanes[k_out]
                    p0 = col.polylines[lin][-1]
                    p1 = col.polylines[lout][0]
                    d0 = col.polylines[lin][-1] - col.polylines[lin][-2]
                    d1 = col.polylines[lout][1] - col.polylines[lout][0]
                    h0, h1 = math.atan2(d0[1], d0[0]), math.atan2(d1[1], d1[0])
                    w_lane = col.infos[lin].width
                    corner = _line_intersection(p0, h0, p1, h1) if mv != "straight" else None
                    if corner is not None and n.kind in (SIGNAL, STOP):
                        # turns are circular arcs; right turns hug the rounded kerb
                        radius = KERB_RADIUS + 0.5 * w_lane if mv == "right" else 1.0e3
                        poly = filleted_polyline([p0, corner, p1], radius, ds, max_leg_fraction=0.999)
                    else:
                        poly = hermite(p0, h0, p1, h1, ds)
                    curv_limit = math.sqrt(TURN_LATERAL_ACCEL * _min_radius(poly))
                    road = (col.infos[lin].index[1], col.infos[lout].index[0])
                    info = LaneInfo(
                        index=(*road, col.road_lanes.get(road, 0)), street=-1, junction=ni,
                        movement=mv, width=w_lane,
                        speed_limit=min(col.infos[lin].speed_limit, col.infos[lout].speed_limit, curv_limit),
                        lane_pos=0, n_lanes=1,
                    )
                    c = col.add(poly, info, 0)
                    col.succ[lin].append(c)
                    col.succ[c].append(lout)
                    j.connectors.append(c)
                    j.movement_of[c] = (ai, bi, mv)
        junctions.append(j)

    # conflicts between connectors of the same junction (crossing or merging paths)
    pred_of = {c: i for i, succ in enumerate(col.succ) for c in succ if col.infos[c].junction >= 0}
    for j in junctions:
        cs = j.connectors
        j.conflicts = {c: set() for c in cs}
        coarse = {c: col.polylines[c][::3] for c in cs}
        for x in range(len(cs)):
            for y in range(x + 1, len(cs)):
                a, b = cs[x], cs[y]
                if pred_of[a] == pred_of[b]:
                    continue  # siblings diverge from one lane: car-following handles them
                if _min_polyline_distance(coarse[a], coarse[b]).min() < CONFLICT_DISTANCE:
                    j.conflicts[a].add(b)
                    j.conflicts[b].add(a)

    # the highway-env network is the source of the geometry; the table is compiled from its lanes
    network = TownRoadNetwork()
    for poly, info in zip(col.polylines, col.infos):
        network.add_lane(info.index[0], info.index[1],
                         SampledLane.from_polyline(poly, ds, width=info.width, speed_limit=info.speed_limit))
    if network.lane_indices != [info.index for info in col.infos]:
        raise AssertionError("lane indices of the network and the lane infos disagree")
    table = LaneTable.from_lanes(network.lanes_by_id(), col.infos, col.succ, col.left, col.right)
    network.table = table

    stop_line_junction = np.full(table.n, -1, np.int64)
    for j in junctions:
        if j.kind in (SIGNAL, STOP):
            for arm in j.arms:
                for lane in arm.in_lanes:
                    stop_line_junction[lane] = j.id
    return RoadGraph(network, table, built_streets, junctions, street_index, node_index,
                     np.array(col.street_dir, np.int64), stop_line_junction)

