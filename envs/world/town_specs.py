"""Town layouts: a grid of blocks, junction mix, optional ring highway with links.

``TOWN_SPECS`` holds the named towns. ``town05`` is the evaluation town (a
Town05 analogue: a 5×5-node grid of 110 m × 100 m blocks with arterials, minor
streets, signalised and stop-sign junctions, enclosed by a two-lane-per-direction
ring highway joined to the grid by two signalised at-grade junctions and two
on/off-ramp pairs). ``town01``..``town04`` and ``town06`` are training towns
that differ in grid size, block length, lane counts, junction mix and look.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.world.network import DIVERGE, MERGE, SIGNAL, SPLIT, STOP, NodePlan, StreetPlan

__all__ = ["TownLook", "TownSpec", "TOWN_SPECS", "town_plan"]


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
    """A grid town.

    Attributes:
        n_cols / n_rows: junction nodes across / down (blocks = nodes − 1).
        block_x / block_y: node spacing [m].
        arterial_cols / arterial_rows: grid lines with ``arterial_lanes`` lanes per direction.
        stop_nodes: (i, j) nodes forced to all-way stop (T-junctions with a minor stem are stops).
        highway_margin: distance from the grid edge to the ring highway centreline [m], 0 = no ring.
        signal_links / ramp_links: sides ('N','E','S','W') where the grid joins the ring,
            with the grid line index used.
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
        "town02", 3, 3, 85.0, 85.0, frozenset(), frozenset(), minor_lanes=1,
        seed=2, lane_width=3.0, minor_speed=8.3,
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
    return nodes, streets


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
