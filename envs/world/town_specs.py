"""Town layouts: a grid of blocks, junction mix, optional ring highway with links,
and layout features that break the grid (roundabouts, curved and diagonal streets).

``TOWN_SPECS`` holds the named towns. ``town05`` is the evaluation town (a
Town05 analogue: a 5×5-node grid of 110 m × 100 m blocks with arterials, minor
streets, signalised and stop-sign junctions, enclosed by a two-lane-per-direction
ring highway joined to the grid by two signalised at-grade junctions and two
on/off-ramp pairs). ``town01``..``town04`` and ``town06`` are training towns
that differ in grid size, block length, lane counts, junction mix and look;
``town02`` has a roundabout and curved streets, ``town06`` diagonal avenues
(five-arm junctions, triangular blocks) and curved streets.

Layout features on top of the grid:

* a *roundabout* replaces a grid node whose streets are all one-lane: a one-way
  ring (travel counter-clockwise seen from above, as right-hand traffic
  circulates) with, per arm, an exit (a diverge) and an entry (a merge, where
  entering traffic yields to the ring as on-ramp traffic does) that split from
  the arm's two-way street at a splitter island;
* a *curved* street keeps its straight ends at both junctions and swings
  sideways in between (a smooth ``sin²`` bump of the given amplitude);
* a *diagonal* street joins two grid nodes across a block, cutting it into two
  triangular blocks;
* *hills* raise or lower the ground under the layout (height data only, see
  :mod:`envs.world.terrain`; the lanes stay where the plan puts them in x, y).

Blocks of towns with any of these features are found from the road surface
(see :mod:`envs.world.sidewalks`) rather than from the grid.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.world.network import (
    DIVERGE,
    MERGE,
    SIGNAL,
    SPLIT,
    STOP,
    TURN_LATERAL_ACCEL,
    NodePlan,
    StreetPlan,
)

__all__ = ["TownLook", "TownSpec", "TOWN_SPECS", "town_plan", "grid_position", "ROUNDABOUT", "RING_KIND"]

ROUNDABOUT = "roundabout"  #: name prefix of a roundabout's nodes and streets
RING_KIND = "roundabout"  #: StreetPlan.kind of a roundabout's circulating carriageway
ROUNDABOUT_EXIT_ANGLE = math.radians(25.0)
"""Angle [rad] about the ring centre between an arm and its exit (before it) / entry (after it)."""
ROUNDABOUT_SPLIT_DISTANCE = 22.0  #: from the ring centreline to the splitter node on each arm [m]
ROUNDABOUT_FLARE = math.radians(35.0)  #: angle [rad] between the ring and an entry/exit where they meet
ROUNDABOUT_FLARE_LENGTH = 12.0  #: length of the flared part of an entry/exit next to the ring [m]
ROUNDABOUT_RING_SETBACK = 4.0  #: setback of the ring's merge/diverge nodes [m]
ROUNDABOUT_SPLIT_SETBACK = 6.0  #: setback of the splitter node [m]
CURVE_FLAT = 0.15  #: fraction of a curved street, at each end, that stays straight [-]
SMOOTH_VIA_STEP = 1.0  #: spacing of the centreline points of curved streets and rings [m]


@dataclass(frozen=True)
class TownLook:
    """Appearance parameters of a town (colours RGB uint8, heights [m])."""

    building_height: tuple[float, float] = (8.0, 30.0)
    building_colors: tuple[tuple[int, int, int], ...] = ((150, 120, 100), (170, 160, 150), (120, 110, 120),
                                                         (190, 170, 130))
    road_color: tuple[int, int, int] = (80, 80, 84)
    sidewalk_color: tuple[int, int, int] = (165, 160, 150)
    terrain_color: tuple[int, int, int] = (95, 130, 70)
    tree_spacing: float = 18.0  #: [m] along sidewalks; 0 = none
    lamp_spacing: float = 30.0  #: [m]
    building_gap: float = 4.0  #: [m] between buildings
    fence_color: tuple[int, int, int] = (120, 90, 70)


@dataclass(frozen=True)
class TownSpec:
    """A grid town, optionally with layout features that break the grid (module docstring).

    Attributes:
        n_cols / n_rows: junction nodes across / down (blocks = nodes − 1).
        block_x / block_y: node spacing [m].
        arterial_cols / arterial_rows: grid lines with ``arterial_lanes`` lanes per direction.
        stop_nodes: (i, j) nodes forced to all-way stop (T-junctions with a minor stem are stops).
        highway_margin: distance from the grid edge to the ring highway centreline [m], 0 = no ring.
        signal_links / ramp_links: sides ('N','E','S','W') where the grid joins the ring,
            with the grid line index used.
        roundabouts: grid nodes (i, j) replaced by a roundabout (every street there one-lane).
        roundabout_radius: radius of the ring's lane centreline [m].
        curves: (street id, amplitude [m]) of curved grid streets; positive swings to the right
            of the street's a→b direction.
        diagonals: pairs of grid nodes joined by a one-lane-per-direction diagonal street.
        hills: (x, y, radius, height) [m] of gentle bumps of the ground (``Town.ground``; the
            layout itself stays in the plane, see :mod:`envs.world.terrain`).
    """

    name: str
    n_cols: int
    n_rows: int
    block_x: float
    block_y: float
    arterial_cols: frozenset[int]
    arterial_rows: frozenset[int]
    arterial_lanes: int = 2
    minor_lanes: int = 1
    lane_width: float = 3.5
    stop_nodes: frozenset[tuple[int, int]] = frozenset()
    highway_margin: float = 0.0
    highway_lanes: int = 2
    highway_radius: float = 60.0
    highway_speed: float = 22.0
    signal_links: tuple[tuple[str, int], ...] = ()
    ramp_links: tuple[tuple[str, int], ...] = ()
    arterial_speed: float = 13.9
    minor_speed: float = 11.1
    look: TownLook = field(default_factory=TownLook)
    seed: int = 0
    roundabouts: tuple[tuple[int, int], ...] = ()
    roundabout_radius: float = 26.0
    curves: tuple[tuple[str, float], ...] = ()
    diagonals: tuple[tuple[tuple[int, int], tuple[int, int]], ...] = ()
    hills: tuple[tuple[float, float, float, float], ...] = ()

    @property
    def irregular(self) -> bool:
        """Whether any layout feature breaks the grid (blocks are then found from the road surface)."""
        return bool(self.roundabouts or self.curves or self.diagonals)


TOWN_SPECS: dict[str, TownSpec] = {
    "town05": TownSpec(
        "town05", 5, 5, 110.0, 100.0, frozenset({0, 2, 4}), frozenset({0, 2, 4}),
        stop_nodes=frozenset({(1, 1), (3, 3)}), highway_margin=110.0,
        signal_links=(("N", 2), ("S", 2)), ramp_links=(("E", 2), ("W", 2)), seed=5,
    ),
    "town01": TownSpec(
        "town01", 4, 3, 120.0, 90.0, frozenset({0, 3}), frozenset({0, 2}), minor_lanes=1,
        stop_nodes=frozenset({(1, 1)}), seed=1, lane_width=3.25,
        look=TownLook(building_height=(5.0, 12.0), building_colors=((180, 90, 70), (200, 180, 150), (150, 80, 60)),
                      road_color=(70, 70, 70), sidewalk_color=(150, 145, 140), terrain_color=(110, 140, 60),
                      tree_spacing=12.0),
    ),
    "town02": TownSpec(
        "town02", 4, 3, 115.0, 110.0, frozenset(), frozenset(), minor_lanes=1,
        seed=2, lane_width=3.0, minor_speed=8.3, roundabouts=((1, 1),), curves=(("V2_0", 10.0), ("V2_1", -10.0)),
        hills=((300.0, 40.0, 160.0, 6.0), (20.0, 230.0, 120.0, -3.0)),
        look=TownLook(building_height=(4.0, 9.0), building_colors=((210, 200, 170), (160, 60, 50), (230, 230, 220)),
                      road_color=(95, 92, 90), sidewalk_color=(185, 175, 160), terrain_color=(120, 150, 80),
                      tree_spacing=10.0, lamp_spacing=25.0),
    ),
    "town03": TownSpec(
        "town03", 6, 4, 100.0, 120.0, frozenset({0, 2, 5}), frozenset({0, 3}), arterial_lanes=3,
        stop_nodes=frozenset({(2, 1), (3, 2)}), highway_margin=120.0, highway_radius=80.0,
        signal_links=(("N", 1),), ramp_links=(("E", 2),), seed=3, lane_width=3.5,
        look=TownLook(building_height=(15.0, 60.0), building_colors=((90, 100, 120), (140, 150, 160), (60, 70, 80)),
                      road_color=(60, 60, 65), sidewalk_color=(140, 140, 145), terrain_color=(80, 110, 70),
                      tree_spacing=30.0),
    ),
    "town04": TownSpec(
        "town04", 4, 4, 150.0, 140.0, frozenset({0, 3}), frozenset({0, 3}),
        stop_nodes=frozenset({(1, 2)}), highway_margin=130.0, highway_radius=90.0, highway_speed=25.0,
        signal_links=(("S", 1),), ramp_links=(("W", 1), ("E", 2)), seed=4,
        look=TownLook(building_height=(6.0, 20.0), building_colors=((200, 200, 190), (120, 140, 160), (170, 130, 90)),
                      road_color=(88, 86, 84), sidewalk_color=(175, 168, 155), terrain_color=(130, 150, 90),
                      tree_spacing=22.0, building_gap=10.0),
    ),
    "town06": TownSpec(
        "town06", 5, 3, 130.0, 110.0, frozenset({0, 2, 4}), frozenset({0, 2}),
        stop_nodes=frozenset({(1, 1), (3, 1)}), seed=6, lane_width=3.3,
        diagonals=(((1, 1), (2, 2)), ((2, 0), (3, 1))), curves=(("H0_1", 8.0), ("H3_1", -8.0)),
        hills=((390.0, 0.0, 200.0, 8.0), (130.0, 220.0, 150.0, 4.0)),
        look=TownLook(building_height=(10.0, 25.0), building_colors=((210, 180, 120), (150, 170, 140), (200, 120, 90)),
                      road_color=(75, 75, 78), sidewalk_color=(160, 150, 135), terrain_color=(100, 125, 75),
                      tree_spacing=15.0),
    ),
}


def _node_id(i: int, j: int) -> str:
    return f"J{i}_{j}"


def grid_position(spec: TownSpec, i: int, j: int) -> tuple[float, float]:
    """World position [m] of grid node (i, j)."""
    return (i * spec.block_x, j * spec.block_y)


def town_plan(spec: TownSpec) -> tuple[list[NodePlan], list[StreetPlan]]:
    """Nodes and streets of a grid town, deterministic in ``spec``."""
    nc, nr = spec.n_cols, spec.n_rows
    corners = {(0, 0), (nc - 1, 0), (nc - 1, nr - 1), (0, nr - 1)}

    def lanes_col(i: int) -> int:
        return spec.arterial_lanes if i in spec.arterial_cols else spec.minor_lanes

    def lanes_row(j: int) -> int:
        return spec.arterial_lanes if j in spec.arterial_rows else spec.minor_lanes

    def speed(lanes: int) -> float:
        return spec.arterial_speed if lanes >= 2 else spec.minor_speed

    def kind(lanes: int) -> str:
        return "arterial" if lanes >= 2 else "minor"

    links: dict[tuple[int, int], str] = {}
    for side, k in spec.signal_links + spec.ramp_links:
        ij = {"N": (k, 0), "S": (k, nr - 1), "W": (0, k), "E": (nc - 1, k)}[side]
        if ij in corners:
            raise ValueError(f"{spec.name}: a link cannot start at a grid corner {ij}")
        links[ij] = side

    nodes: list[NodePlan] = []
    streets: list[StreetPlan] = []
    for j in range(nr):
        for i in range(nc):
            if (i, j) in corners:
                continue
            on_edge = i in (0, nc - 1) or j in (0, nr - 1)
            four_way = not on_edge or (i, j) in links
            if (i, j) in spec.stop_nodes:
                k = STOP
            elif four_way:
                k = SIGNAL
            else:
                stem_lanes = lanes_col(i) if j in (0, nr - 1) else lanes_row(j)
                k = STOP if stem_lanes == 1 else SIGNAL
            nodes.append(NodePlan(_node_id(i, j), grid_position(spec, i, j), k))

    w = spec.lane_width

    def street(sid: str, a: str, b: str, lanes: int, via=(), radius: float = 25.0) -> StreetPlan:
        return StreetPlan(sid, a, b, lanes, lanes, w, 0.0, speed(lanes), kind(lanes), tuple(via), radius)

    # horizontal streets
    for j in range(nr):
        for i in range(nc - 1):
            a, b = (i, j), (i + 1, j)
            if a in corners or b in corners:
                continue
            streets.append(street(f"H{i}_{j}", _node_id(*a), _node_id(*b), lanes_row(j)))
    for i in range(nc):
        for j in range(nr - 1):
            a, b = (i, j), (i, j + 1)
            if a in corners or b in corners:
                continue
            streets.append(street(f"V{i}_{j}", _node_id(*a), _node_id(*b), lanes_col(i)))
    # grid corners become bends of one street
    for (ci, cj) in sorted(corners):
        di = 1 if ci == 0 else -1
        dj = 1 if cj == 0 else -1
        a, b = (ci + di, cj), (ci, cj + dj)
        lanes = lanes_row(cj)
        if lanes != lanes_col(ci):
            raise ValueError(f"{spec.name}: the corner {(ci, cj)} joins streets of different lane counts")
        streets.append(street(f"C{ci}_{cj}", _node_id(*a), _node_id(*b), lanes, via=(grid_position(spec, ci, cj),),
                              radius=min(spec.block_x, spec.block_y) * 0.3))

    if spec.highway_margin > 0:
        _add_ring(spec, nodes, streets, links)
    elif links:
        raise ValueError(f"{spec.name}: links need a ring highway (highway_margin > 0)")
    _add_curves(spec, streets)
    _add_diagonals(spec, streets, corners, speed, kind)
    for ij in spec.roundabouts:
        _add_roundabout(spec, nodes, streets, ij, corners | set(links))
    return nodes, streets


def curve_min_radius(length: float, amplitude: float) -> float:
    """Smallest radius [m] of a curved street's centreline: the ``sin²`` bump of ``amplitude`` [m]
    over the middle ``(1 − 2·CURVE_FLAT)`` of a street ``length`` [m] long bends most at its ends
    and crest, where the curvature is 2π²·A / L'² (L' the bump's length)."""
    bump = (1.0 - 2.0 * CURVE_FLAT) * length
    return bump * bump / (2.0 * math.pi**2 * max(abs(amplitude), 1e-9))


def _add_curves(spec: TownSpec, streets: list[StreetPlan]) -> None:
    """Give the named grid streets a smooth sideways swing (their ends stay straight)."""
    index = {sp.id: k for k, sp in enumerate(streets)}
    nodes_at = {_node_id(i, j): grid_position(spec, i, j) for i in range(spec.n_cols) for j in range(spec.n_rows)}
    for sid, amplitude in spec.curves:
        if sid not in index:
            raise ValueError(f"{spec.name}: curves: no grid street {sid!r} (streets are H<i>_<j> and V<i>_<j>)")
        sp = streets[index[sid]]
        if sp.via or sid[0] not in "HV":
            raise ValueError(f"{spec.name}: curves: {sid} is not a straight grid street")
        pa, pb = np.array(nodes_at[sp.a]), np.array(nodes_at[sp.b])
        length = float(np.linalg.norm(pb - pa))
        t = (pb - pa) / length
        right = np.array([-t[1], t[0]])
        n = max(int(math.ceil((1.0 - 2.0 * CURVE_FLAT) * length / SMOOTH_VIA_STEP)), 4)
        v = np.linspace(0.0, 1.0, n + 1)
        u = CURVE_FLAT + (1.0 - 2.0 * CURVE_FLAT) * v
        offset = amplitude * np.sin(math.pi * v) ** 2
        via = tuple(tuple(pa + t * (uk * length) + right * ok) for uk, ok in zip(u, offset))
        # the inner edge of the lanes bends tighter than the centreline (by their width at most)
        r_lane = curve_min_radius(length, amplitude) - spec.lane_width * max(sp.lanes_ab, sp.lanes_ba)
        if r_lane <= spec.lane_width:
            raise ValueError(f"{spec.name}: curves: {sid} amplitude {amplitude} m bends too tightly; lower it")
        limit = min(sp.speed_limit, math.sqrt(TURN_LATERAL_ACCEL * r_lane))
        streets[index[sid]] = dataclasses.replace(sp, via=via, smooth=True, speed_limit=limit)


def _add_diagonals(spec: TownSpec, streets: list[StreetPlan], corners: set[tuple[int, int]], speed, kind) -> None:
    """Join pairs of grid nodes across a block by a one-lane-per-direction street."""
    lanes = spec.minor_lanes
    for a, b in spec.diagonals:
        if abs(a[0] - b[0]) != 1 or abs(a[1] - b[1]) != 1:
            raise ValueError(f"{spec.name}: diagonals: {a} and {b} are not opposite corners of one block")
        for ij in (a, b):
            if ij in corners or not (0 <= ij[0] < spec.n_cols and 0 <= ij[1] < spec.n_rows):
                raise ValueError(f"{spec.name}: diagonals: {ij} is a grid corner or off the grid")
        streets.append(StreetPlan(f"D{a[0]}_{a[1]}_{b[0]}_{b[1]}", _node_id(*a), _node_id(*b), lanes, lanes,
                                  spec.lane_width, 0.0, speed(lanes), kind(lanes)))


def _ring_point(c: np.ndarray, r: float, phi: float) -> np.ndarray:
    return c + r * np.array([math.cos(phi), math.sin(phi)])


def _ring_tangent(phi: float) -> np.ndarray:
    """Direction of travel on a ring at angle ``phi`` [rad] (x east, y south): φ decreases along it,
    counter-clockwise seen from above."""
    return np.array([math.sin(phi), -math.cos(phi)])


def roundabout_centre(spec: TownSpec, ij: tuple[int, int]) -> tuple[float, float]:
    """World position [m] of the centre of the roundabout at grid node ``ij``."""
    return grid_position(spec, *ij)


def _add_roundabout(spec: TownSpec, nodes: list[NodePlan], streets: list[StreetPlan], ij: tuple[int, int],
                    reserved: set[tuple[int, int]]) -> None:
    """Replace grid node ``ij`` by a roundabout (see the module docstring)."""
    nid = _node_id(*ij)
    if ij in reserved or not any(n.id == nid for n in nodes):
        raise ValueError(f"{spec.name}: roundabouts: {ij} is a grid corner, a highway link or not a grid node")
    pre = f"{ROUNDABOUT}{ij[0]}_{ij[1]}"
    c = np.array(grid_position(spec, *ij))
    r = spec.roundabout_radius
    w = spec.lane_width
    speed = math.sqrt(TURN_LATERAL_ACCEL * (r - 0.5 * w))
    arms = []
    for k, sp in enumerate(streets):
        if nid not in (sp.a, sp.b):
            continue
        if max(sp.lanes_ab, sp.lanes_ba) != 1 or sp.via:
            raise ValueError(f"{spec.name}: roundabouts: {ij} joins {sp.id}, which is not a straight one-lane street")
        other = sp.b if sp.a == nid else sp.a
        o = next(n for n in nodes if n.id == other)
        d = np.array(o.pos) - c
        arms.append((math.atan2(d[1], d[0]), k, d / np.linalg.norm(d)))
    if len(arms) < 3:
        raise ValueError(f"{spec.name}: roundabouts: {ij} has {len(arms)} streets; a roundabout needs 3 or more")
    arms.sort()
    nodes[:] = [n for n in nodes if n.id != nid]
    alpha, beta, flare = ROUNDABOUT_EXIT_ANGLE, ROUNDABOUT_FLARE, ROUNDABOUT_FLARE_LENGTH
    ring_nodes: list[tuple[float, str]] = []
    for m, (theta, k, d) in enumerate(arms):
        split = c + d * (r + ROUNDABOUT_SPLIT_DISTANCE)
        sid, eid, mid = f"{pre}S{m}", f"{pre}X{m}", f"{pre}N{m}"
        nodes.append(NodePlan(sid, tuple(split), SPLIT, crosswalks=False, setback=ROUNDABOUT_SPLIT_SETBACK))
        sp = streets[k]
        streets[k] = dataclasses.replace(sp, a=sid) if sp.a == nid else dataclasses.replace(sp, b=sid)
        phi_x, phi_n = theta + alpha, theta - alpha
        ex, en = _ring_point(c, r, phi_x), _ring_point(c, r, phi_n)
        nodes.append(NodePlan(eid, tuple(ex), DIVERGE, crosswalks=False, setback=ROUNDABOUT_RING_SETBACK))
        nodes.append(NodePlan(mid, tuple(en), MERGE, crosswalks=False, setback=ROUNDABOUT_RING_SETBACK))
        out_x = np.array([math.cos(phi_x), math.sin(phi_x)])
        out_n = np.array([math.cos(phi_n), math.sin(phi_n)])
        via_x = ex + flare * (math.cos(beta) * _ring_tangent(phi_x) + math.sin(beta) * out_x)
        via_n = en + flare * (-math.cos(beta) * _ring_tangent(phi_n) + math.sin(beta) * out_n)
        streets.append(StreetPlan(f"{pre}X{m}", eid, sid, 1, 0, w, 0.0, speed, "ramp", (tuple(via_x),), flare))
        streets.append(StreetPlan(f"{pre}N{m}", sid, mid, 1, 0, w, 0.0, speed, "ramp", (tuple(via_n),), flare))
        ring_nodes += [(phi_x, eid), (phi_n, mid)]
    ring_nodes.sort(reverse=True)  # travel order: φ decreases
    # the ring's centreline points start a metre past the nodes' setbacks (where its lanes begin)
    skip = (ROUNDABOUT_RING_SETBACK + SMOOTH_VIA_STEP) / r
    for q, (pa, na) in enumerate(ring_nodes):
        pb, nb = ring_nodes[(q + 1) % len(ring_nodes)]
        if q + 1 == len(ring_nodes):
            pb -= 2.0 * math.pi
        n_via = max(int(math.ceil((pa - pb - 2.0 * skip) * r / SMOOTH_VIA_STEP)), 1) + 1
        via = tuple(tuple(_ring_point(c, r, phi)) for phi in np.linspace(pa - skip, pb + skip, n_via))
        streets.append(StreetPlan(f"{pre}R{q}", na, nb, 1, 0, w, 0.0, speed, RING_KIND, via, smooth=True))


def _add_ring(spec: TownSpec, nodes: list[NodePlan], streets: list[StreetPlan],
              links: dict[tuple[int, int], str]) -> None:
    nc, nr = spec.n_cols, spec.n_rows
    m = spec.highway_margin
    x0, y0 = -m, -m
    x1, y1 = (nc - 1) * spec.block_x + m, (nr - 1) * spec.block_y + m
    w = spec.lane_width
    median = 3.0
    hl = spec.highway_lanes
    ring_corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]  # clockwise on screen (y down)
    side_len = [x1 - x0, y1 - y0, x1 - x0, y1 - y0]

    def ring_param(p: tuple[float, float]) -> float:
        x, y = p
        if abs(y - y0) < 1e-6:
            return x - x0
        if abs(x - x1) < 1e-6:
            return side_len[0] + (y - y0)
        if abs(y - y1) < 1e-6:
            return side_len[0] + side_len[1] + (x1 - x)
        return side_len[0] + side_len[1] + side_len[2] + (y1 - y)

    ring_nodes: list[tuple[float, str]] = []
    ramp_offset = 0.5 * median + hl * w + 0.5 * w + 0.8
    inner = {"N": (0.0, 1.0), "E": (-1.0, 0.0), "S": (0.0, -1.0), "W": (1.0, 0.0)}  # towards the grid
    along = {"N": (1.0, 0.0), "E": (0.0, 1.0), "S": (-1.0, 0.0), "W": (0.0, -1.0)}  # inner carriageway travel
    for (i, j), side in sorted(links.items()):
        g = np.array(grid_position(spec, i, j))
        o = -np.array(inner[side])
        t = np.array(along[side])
        h = {"N": np.array([g[0], y0]), "S": np.array([g[0], y1]),
             "W": np.array([x0, g[1]]), "E": np.array([x1, g[1]])}[side]
        grid_node = _node_id(i, j)
        if (side, i if side in "NS" else j) in spec.signal_links:
            hid = f"HX{side}"
            nodes.append(NodePlan(hid, tuple(h), SIGNAL, crosswalks=False))
            ring_nodes.append((ring_param(tuple(h)), hid))
            streets.append(StreetPlan(f"L{side}", grid_node, hid, spec.arterial_lanes, spec.arterial_lanes, w, 0.0,
                                      spec.arterial_speed, "arterial"))
        else:
            sp_pos = g + o * (0.5 * float(np.linalg.norm(h - g)))
            d_pos, m_pos = h - t * 70.0, h + t * 70.0
            sid, did, mid = f"RS{side}", f"RD{side}", f"RM{side}"
            nodes.append(NodePlan(sid, tuple(sp_pos), SPLIT, crosswalks=False, setback=8.0))
            nodes.append(NodePlan(did, tuple(d_pos), DIVERGE, crosswalks=False, setback=12.0))
            nodes.append(NodePlan(mid, tuple(m_pos), MERGE, crosswalks=False, setback=12.0))
            ring_nodes += [(ring_param(tuple(d_pos)), did), (ring_param(tuple(m_pos)), mid)]
            streets.append(StreetPlan(f"L{side}", sid, grid_node, 1, 1, w, 0.0, spec.minor_speed, "minor"))
            i_dir = np.array(inner[side])
            lat = i_dir * ramp_offset
            off_via = (tuple(d_pos + lat + t * 40.0), tuple(sp_pos - t * 10.0 + o * 12.0))
            on_via = (tuple(sp_pos + t * 10.0 + o * 12.0), tuple(m_pos + lat - t * 40.0))
            streets.append(StreetPlan(f"OFF{side}", did, sid, 1, 0, w, 0.0, 16.0, "ramp", off_via, 20.0,
                                      offset_a=ramp_offset))
            streets.append(StreetPlan(f"ON{side}", sid, mid, 1, 0, w, 0.0, 16.0, "ramp", on_via, 20.0,
                                      offset_b=ramp_offset))
    if not ring_nodes:
        # a closed ring needs at least one node to start and end on
        nodes.append(NodePlan("HX0", ring_corners[0], DIVERGE, crosswalks=False, setback=5.0))
        ring_nodes.append((0.0, "HX0"))
    ring_nodes.sort()
    perim = sum(side_len)
    corner_params = [0.0, side_len[0], side_len[0] + side_len[1], side_len[0] + side_len[1] + side_len[2]]
    for k, (pa, na) in enumerate(ring_nodes):
        pb, nb = ring_nodes[(k + 1) % len(ring_nodes)]
        if k + 1 == len(ring_nodes):
            pb += perim
        via = []
        for c, cp in enumerate(corner_params + [cp + perim for cp in corner_params]):
            if pa + 1e-6 < cp < pb - 1e-6:
                via.append(ring_corners[c % 4])
        streets.append(StreetPlan(f"R{k}", na, nb, hl, hl, w, median, spec.highway_speed, "highway", tuple(via),
                                  spec.highway_radius))
