"""A synthetic, town-like scene for the sensor tests and the sensor benchmark.

Not a driving town (no road network): only geometry, semantics and colours
that look and cost like one. A square grid of ``blocks × blocks`` city blocks
(``pitch`` metres apart) separated by 4-lane streets (right-hand traffic,
3.5 m lanes) with: lane markings as decals (double yellow centre line,
dashed white lane lines, stop lines, zebra crossings), raised sidewalks with
kerbs (0.15 m), buildings with window decals on their facades, courtyards
with grass decals, trees, street lamps, traffic-light poles with housings,
bins and fences, and terrain around the town. Dynamic content is a
:class:`BoxSet`: vehicles of several sizes and colours in the lanes,
pedestrians and cyclists near the focus point, and traffic-light lamps
coloured by state.

World frame as CARLA: x east, y south, z up; driving on the right means an
eastbound car (yaw 0) keeps to y > road centre.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.world.geometry import (
    SHAPE_BOX,
    SHAPE_CYCLIST,
    SHAPE_PEDESTRIAN,
    SHAPE_VEHICLE,
    BoxSet,
    Mesh,
    MeshBuilder,
)
from letfuser_bench.envs.world.semantics import Tag

__all__ = ["TestTown", "EgoPose", "make_test_town", "add_ground_grid", "box_set"]

ROAD_HALF = 7.0  # m, two 3.5 m lanes per direction
SIDEWALK = 4.0  # m
KERB = 0.15  # m
LANE = 3.5  # m

ASPHALT = (70, 70, 74)
WHITE = (225, 225, 220)
YELLOW = (220, 180, 40)
PAVEMENT = (150, 145, 140)
GRASS = (80, 120, 50)
TERRAIN = (120, 125, 90)
TRUNK = (90, 65, 40)
LEAVES = (50, 100, 40)
POLE_GREY = (110, 110, 115)
TL_HOUSING = (40, 40, 40)
WINDOW = (60, 80, 100)
FENCE_COL = (120, 100, 80)


@dataclass(frozen=True)
class EgoPose:
    """A vehicle pose: x, y, z [m], yaw [rad] (CARLA signs)."""

    x: float
    y: float
    z: float = 0.0
    yaw: float = 0.0


@dataclass
class TestTown:
    """The generated scene.

    Attributes:
        mesh: static geometry.
        boxes: dynamic boxes (vehicles, pedestrians, cyclists, lamps).
        ego: a pose in an eastbound lane in the middle of the town.
        pitch: distance between street centre lines [m].
        blocks: blocks per side.
    """

    mesh: Mesh
    boxes: BoxSet
    ego: EgoPose
    pitch: float
    blocks: int
    meta: dict = field(default_factory=dict)

    def route_poses(self, n: int, step: float = 1.0) -> list[EgoPose]:
        """``n`` poses ``step`` metres apart driving east from :attr:`ego` (along its street)."""
        return [EgoPose(self.ego.x + k * step, self.ego.y, self.ego.z, self.ego.yaw) for k in range(n)]


def add_ground_grid(mb: MeshBuilder, half: float = 500.0, tile: float = 25.0, tag: int = Tag.ROAD,
                    color: tuple[int, int, int] = (100, 100, 100), z: float = 0.0) -> None:
    """A square of ground ``2·half`` metres wide around the origin, tessellated in ``tile``-metre quads.

    Many shared edges: exercises crack-free rasterisation.
    """
    xs = np.arange(-half, half + 1e-9, tile)
    for x0 in xs[:-1]:
        left = np.column_stack([np.full(xs.size, x0), xs, np.full(xs.size, z)])
        right = np.column_stack([np.full(xs.size, x0 + tile), xs, np.full(xs.size, z)])
        mb.add_quad_strip(left, right, tag, color)


def box_set(rows: list[tuple]) -> BoxSet:
    """A :class:`BoxSet` from rows ``(cx, cy, z0, length, width, height, yaw, tag, (r, g, b))`` [m, rad]."""
    if not rows:
        return BoxSet.empty()
    a = np.array([r[:7] for r in rows], np.float64)
    return BoxSet(a[:, 0:2].copy(), a[:, 2].copy(), a[:, 3].copy(), a[:, 4].copy(), a[:, 5].copy(),
                  a[:, 6].copy(), np.array([r[7] for r in rows], np.uint8),
                  np.array([r[8] for r in rows], np.uint8).reshape(-1, 3))


def _rect(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], np.float64)


def _strip_along_x(mb: MeshBuilder, x0: float, x1: float, y0: float, y1: float, z: float,
                   sem: int, col: tuple[int, int, int], layer: int, seg: float = 10.0) -> None:
    """A flat rectangle subdivided every ``seg`` metres along x."""
    n = max(1, int(math.ceil((x1 - x0) / seg)))
    xs = np.linspace(x0, x1, n + 1)
    left = np.column_stack([xs, np.full(n + 1, y0), np.full(n + 1, z)])
    right = np.column_stack([xs, np.full(n + 1, y1), np.full(n + 1, z)])
    mb.add_quad_strip(left, right, sem, col, layer)


def _strip_along_y(mb: MeshBuilder, y0: float, y1: float, x0: float, x1: float, z: float,
                   sem: int, col: tuple[int, int, int], layer: int, seg: float = 10.0) -> None:
    n = max(1, int(math.ceil((y1 - y0) / seg)))
    ys = np.linspace(y0, y1, n + 1)
    left = np.column_stack([np.full(n + 1, x0), ys, np.full(n + 1, z)])
    right = np.column_stack([np.full(n + 1, x1), ys, np.full(n + 1, z)])
    mb.add_quad_strip(left, right, sem, col, layer)


def _mark(mb: MeshBuilder, along_x: bool, a0: float, a1: float, c0: float, c1: float,
          col: tuple[int, int, int], sem: int = Tag.ROADLINE, z: float = 0.0) -> None:
    """A marking rectangle (decal, layer 1): along-road extent a0..a1, across c0..c1."""
    xy = _rect(a0, c0, a1, c1) if along_x else _rect(c0, a0, c1, a1)
    mb.add_polygon(xy, z, sem, col, layer=1)


def _prism_poly(n: int, r: float, x: float, y: float, phase: float = 0.0) -> np.ndarray:
    a = phase + np.arange(n) * 2 * np.pi / n
    return np.column_stack([x + r * np.cos(a), y + r * np.sin(a)])


def _road_markings(mb: MeshBuilder, along_x: bool, centre: float, s0: float, s1: float) -> None:
    """Markings of one street segment between junction edges s0 < s1 (road coordinate)."""
    a0, a1 = s0 + 4.0, s1 - 4.0  # crossings occupy the last 4 m before the junction
    for off in (-0.2, 0.08):  # double yellow centre line
        _mark(mb, along_x, a0, a1, centre + off, centre + off + 0.12, YELLOW)
    for side in (-1.0, 1.0):  # dashed lane lines (3 m dash, 6 m gap)
        c = centre + side * LANE
        s = a0 + 1.0
        while s + 3.0 < a1:
            _mark(mb, along_x, s, s + 3.0, c - 0.06, c + 0.06, WHITE)
            s += 9.0
        # edge line
        e = centre + side * (ROAD_HALF - 0.3)
        _mark(mb, along_x, a0, a1, min(e, e + side * 0.12), max(e, e + side * 0.12), WHITE)
    # stop lines, right-hand traffic: lanes driving towards +s lie at across > centre on
    # along-x streets (south of the centre line) and at across < centre on along-y streets
    plus = 1.0 if along_x else -1.0
    e0, e1 = sorted((centre + plus * 0.3, centre + plus * (ROAD_HALF - 0.3)))
    _mark(mb, along_x, a1 - 0.5, a1, e0, e1, WHITE)
    e0, e1 = sorted((centre - plus * 0.3, centre - plus * (ROAD_HALF - 0.3)))
    _mark(mb, along_x, a0, a0 + 0.5, e0, e1, WHITE)
    # zebra crossings: stripes parallel to the road, across its width
    for z0, z1 in ((a1 + 0.5, a1 + 3.5), (a0 - 3.5, a0 - 0.5)):
        c = centre - ROAD_HALF + 0.5
        while c + 0.5 <= centre + ROAD_HALF - 0.4:
            _mark(mb, along_x, z0, z1, c, c + 0.5, WHITE)
            c += 1.0


def _building(mb: MeshBuilder, rng: np.random.Generator, cx: float, cy: float, sx: float, sy: float,
              yaw: float) -> None:
    """A box building with window decals on its four facades."""
    h = float(rng.choice([rng.uniform(7, 14), rng.uniform(14, 30), rng.uniform(30, 50)], p=[0.45, 0.4, 0.15]))
    base = rng.integers(90, 200, 3)
    col = tuple(int(c) for c in base)
    roof = tuple(int(c * 0.7) for c in base)
    c, s = math.cos(yaw), math.sin(yaw)
    loc = np.array([[sx, -sy], [sx, sy], [-sx, sy], [-sx, -sy]]) * 0.5
    xy = np.column_stack([cx + c * loc[:, 0] - s * loc[:, 1], cy + s * loc[:, 0] + c * loc[:, 1]])
    mb.add_prism(xy, KERB, KERB + h, Tag.BUILDING, col, roof)
    win = tuple(int(v) for v in np.clip(np.array(WINDOW) + rng.integers(-15, 15, 3), 0, 255))
    floors = np.arange(KERB + 1.8, KERB + h - 1.8, 3.5)
    for k in range(4):
        a, b = xy[k], xy[(k + 1) % 4]
        length = float(np.hypot(*(b - a)))
        ncol = int((length - 1.0) // 3.0)
        if ncol <= 0:
            continue
        ts = (np.arange(ncol) + 0.5) / ncol
        quads = []
        for t in ts:
            hw = 0.7 / length
            p0 = a + (b - a) * (t - hw)
            p1 = a + (b - a) * (t + hw)
            for z in floors:
                quads.append([[p0[0], p0[1], z], [p1[0], p1[1], z], [p1[0], p1[1], z + 1.6], [p0[0], p0[1], z + 1.6]])
        if not quads:
            continue
        verts = np.asarray(quads, np.float64).reshape(-1, 3)
        i = np.arange(len(quads)) * 4
        faces = np.concatenate([np.stack([i, i + 1, i + 2], 1), np.stack([i, i + 2, i + 3], 1)])
        mb.add_triangles(verts, faces, Tag.BUILDING, win, layer=1)


def _tree(mb: MeshBuilder, rng: np.random.Generator, x: float, y: float, z: float) -> None:
    mb.add_prism(_prism_poly(6, 0.2, x, y), z, z + 2.6, Tag.VEGETATION, TRUNK)
    r = float(rng.uniform(1.6, 2.6))
    top = z + 2.6 + float(rng.uniform(2.5, 4.0))
    leaves = tuple(int(v) for v in np.clip(np.array(LEAVES) + rng.integers(-20, 20, 3), 0, 255))
    mb.add_prism(_prism_poly(8, r, x, y, 0.3), z + 2.2, top, Tag.VEGETATION, leaves)
    mb.add_prism(_prism_poly(8, 0.6 * r, x, y), top, top + 1.0, Tag.VEGETATION, leaves)


def _lamp(mb: MeshBuilder, x: float, y: float, z: float, dx: float, dy: float) -> None:
    """A street lamp: pole and an arm reaching over the road by (dx, dy)."""
    mb.add_prism(_rect(x - 0.1, y - 0.1, x + 0.1, y + 0.1), z, z + 7.5, Tag.POLE, POLE_GREY)
    ax, ay = x + dx * 1.8, y + dy * 1.8
    xs, xe = sorted((x, ax))
    ys, ye = sorted((y, ay))
    mb.add_prism(_rect(xs - 0.06, ys - 0.06, xe + 0.06, ye + 0.06), z + 7.3, z + 7.45, Tag.POLE, POLE_GREY)


def _lane_slots(blocks: int, pitch: float) -> list[tuple[bool, float, int, float, float]]:
    """(along_x, road centre, direction ±1, lane offset, segment start, segment end) per street segment lane."""
    out = []
    for k in range(blocks + 1):
        centre = k * pitch
        for seg in range(blocks):
            s0 = seg * pitch + ROAD_HALF + SIDEWALK * 0 + 6.0
            s1 = (seg + 1) * pitch - ROAD_HALF - 6.0
            for along_x in (True, False):
                for direction in (1, -1):
                    for lane in (0.5, 1.5):
                        out.append((along_x, centre, direction, direction * lane * LANE, s0, s1))
    return out


def make_test_town(
    seed: int = 0,
    blocks: int = 5,
    pitch: float = 100.0,
    n_vehicles: int = 40,
    n_pedestrians: int = 30,
    n_cyclists: int = 6,
    traffic_radius: float = 130.0,
    ego: EgoPose | None = None,
) -> TestTown:
    """Build a deterministic town-like scene.

    Args:
        seed: generator seed; same seed → identical scene.
        blocks: blocks per side (the town spans ``blocks * pitch`` metres).
        pitch: distance between parallel street centre lines [m].
        n_vehicles, n_pedestrians, n_cyclists: dynamic actors, placed within
            ``traffic_radius`` [m] of the ego (a busy neighbourhood).
        ego: ego pose; default: eastbound inner lane of street y = pitch·(blocks//2),
            mid-block.
    """
    rng = np.random.default_rng(seed)
    mb = MeshBuilder()
    size = blocks * pitch
    lo, hi = -ROAD_HALF, size + ROAD_HALF
    # terrain around the town
    m = 400.0
    for xy in (_rect(lo - m, lo - m, hi + m, lo), _rect(lo - m, hi, hi + m, hi + m),
               _rect(lo - m, lo, lo, hi), _rect(hi, lo, hi + m, hi)):
        mb.add_polygon(xy, 0.0, Tag.TERRAIN, TERRAIN)
    # streets: along-x streets span the whole town (they cover the junctions)
    for k in range(blocks + 1):
        c = k * pitch
        _strip_along_x(mb, lo, hi, c - ROAD_HALF, c + ROAD_HALF, 0.0, Tag.ROAD, ASPHALT, 0)
        for seg in range(blocks):
            s0, s1 = seg * pitch + ROAD_HALF, (seg + 1) * pitch - ROAD_HALF
            _strip_along_y(mb, s0, s1, c - ROAD_HALF, c + ROAD_HALF, 0.0, Tag.ROAD, ASPHALT, 0)
            _road_markings(mb, True, c, s0, s1)
            _road_markings(mb, False, c, s0, s1)
    # blocks: raised sidewalk slab with kerbs, then buildings / courtyards on top
    traffic_lights = []
    for bx in range(blocks):
        for by in range(blocks):
            x0, y0 = bx * pitch + ROAD_HALF, by * pitch + ROAD_HALF
            x1, y1 = (bx + 1) * pitch - ROAD_HALF, (by + 1) * pitch - ROAD_HALF
            mb.add_prism(_rect(x0, y0, x1, y1), 0.0, KERB, Tag.SIDEWALK, (125, 120, 115), PAVEMENT)
            inner0x, inner0y, inner1x = x0 + SIDEWALK, y0 + SIDEWALK, x1 - SIDEWALK
            cell = (inner1x - inner0x) / 3.0
            for gx in range(3):
                for gy in range(3):
                    cx = inner0x + (gx + 0.5) * cell
                    cy = inner0y + (gy + 0.5) * cell
                    if (gx, gy) == (1, 1) or rng.uniform() < 0.2:
                        # courtyard: grass decal, a tree or two, a fence
                        mb.add_polygon(_rect(cx - cell * 0.4, cy - cell * 0.4, cx + cell * 0.4, cy + cell * 0.4),
                                       KERB, Tag.TERRAIN, GRASS, layer=1)
                        for _ in range(int(rng.integers(1, 4))):
                            _tree(mb, rng, cx + rng.uniform(-6, 6), cy + rng.uniform(-6, 6), KERB)
                        mb.add_prism(_rect(cx - cell * 0.42, cy - cell * 0.42, cx + cell * 0.42, cy - cell * 0.41),
                                     KERB, KERB + 1.2, Tag.FENCE, FENCE_COL)
                        continue
                    sx = cell - rng.uniform(2.0, 8.0)
                    sy = cell - rng.uniform(2.0, 8.0)
                    yaw = float(rng.uniform(-0.15, 0.15)) if rng.uniform() < 0.2 else 0.0
                    _building(mb, rng, cx, cy, sx, sy, yaw)
            # sidewalk furniture along the four kerbs
            for side in range(4):
                n_items = int((x1 - x0) // 12.0)
                for k in range(1, n_items):
                    t = x0 + k * 12.0
                    if side == 0:
                        px, py, dx, dy = t, y0 + 1.2, 0.0, -1.0
                    elif side == 1:
                        px, py, dx, dy = t, y1 - 1.2, 0.0, 1.0
                    elif side == 2:
                        px, py, dx, dy = x0 + 1.2, t, -1.0, 0.0
                    else:
                        px, py, dx, dy = x1 - 1.2, t, 1.0, 0.0
                    if k % 3 == 0:
                        _lamp(mb, px, py, KERB, dx, dy)
                    elif k % 3 == 1:
                        _tree(mb, rng, px - dx * 0.6, py - dy * 0.6, KERB)
                    elif rng.uniform() < 0.3:
                        mb.add_box(px - dx * 2, py - dy * 2, KERB, 0.6, 0.6, 1.0, 0.0, Tag.STATIC, (60, 90, 60))
            # traffic lights at the block's four corners, facing approaching traffic
            for cxn, cyn, sx_, sy_ in ((x0, y0, 1, 1), (x1, y0, -1, 1), (x0, y1, 1, -1), (x1, y1, -1, -1)):
                px, py = cxn + 0.8 * sx_, cyn + 0.8 * sy_
                mb.add_prism(_rect(px - 0.12, py - 0.12, px + 0.12, py + 0.12), KERB, KERB + 5.0, Tag.POLE, POLE_GREY)
                hx, hy = px - 0.8 * sx_, py
                mb.add_box(hx, hy, KERB + 3.6, 0.35, 0.35, 1.1, 0.0, Tag.TRAFFIC_LIGHT, TL_HOUSING)
                traffic_lights.append((hx, hy, KERB + 3.6))
    mesh = mb.build()

    if ego is None:
        row = (blocks // 2) * pitch
        ego = EgoPose(x=(blocks // 2) * pitch + 0.5 * pitch, y=row + 0.5 * LANE, z=0.0, yaw=0.0)
    boxes = _dynamic_boxes(rng, blocks, pitch, ego, n_vehicles, n_pedestrians, n_cyclists,
                           traffic_radius, traffic_lights)
    return TestTown(mesh, boxes, ego, pitch, blocks, {"traffic_lights": len(traffic_lights)})


def _dynamic_boxes(rng, blocks, pitch, ego, n_vehicles, n_pedestrians, n_cyclists, radius, lights) -> BoxSet:
    rows: list[tuple] = []  # cx, cy, z0, length, width, height, yaw, tag, r, g, b
    shapes: list[int] = []  # BoxSet.shape per row: actors are drawn shaped in the detailed look
    slots = _lane_slots(blocks, pitch)
    placed: list[tuple[float, float]] = [(ego.x, ego.y)]
    kinds = [(4.6, 1.9, 1.5), (4.2, 1.8, 1.45), (5.4, 2.1, 2.2), (8.5, 2.5, 3.3), (3.8, 1.7, 1.5)]
    tries = 0
    while sum(1 for r in rows if r[7] == Tag.VEHICLE) < n_vehicles and tries < 20000:
        tries += 1
        along_x, centre, direction, off, s0, s1 = slots[int(rng.integers(len(slots)))]
        s = float(rng.uniform(s0, s1))
        x, y = (s, centre + off) if along_x else (centre - off, s)
        if math.hypot(x - ego.x, y - ego.y) > radius:
            continue
        ln, wd, ht = kinds[int(rng.choice(len(kinds), p=[0.35, 0.25, 0.2, 0.1, 0.1]))]
        if any(math.hypot(x - px, y - py) < 0.5 * ln + 4.5 for px, py in placed):
            continue
        yaw = (0.0 if direction > 0 else math.pi) if along_x else (math.pi / 2 if direction > 0 else -math.pi / 2)
        # along-y streets: +direction (south, +y) keeps to the right = west (-x)
        col = rng.integers(20, 235, 3)
        rows.append((x, y, 0.0, ln, wd, ht, yaw, Tag.VEHICLE, *col))
        shapes.append(SHAPE_VEHICLE)
        placed.append((x, y))
    # pedestrians on the sidewalks, cyclists at the lane edge
    tries = 0
    n_ped = 0
    while n_ped < n_pedestrians and tries < 20000:
        tries += 1
        x = ego.x + rng.uniform(-radius, radius)
        y = ego.y + rng.uniform(-radius, radius)
        u, v = x % pitch, y % pitch
        du, dv = min(u, pitch - u), min(v, pitch - v)  # distance to the nearest street centre lines
        walk_lo, walk_hi = ROAD_HALF + 0.5, ROAD_HALF + SIDEWALK - 0.5
        on_walk = (walk_lo < du < walk_hi) or (walk_lo < dv < walk_hi)
        if not on_walk or min(du, dv) < ROAD_HALF + 0.5:
            continue
        col = rng.integers(30, 220, 3)
        rows.append((x, y, KERB, 0.45, 0.5, float(rng.uniform(1.55, 1.9)), float(rng.uniform(-np.pi, np.pi)),
                     Tag.PEDESTRIAN, *col))
        shapes.append(SHAPE_PEDESTRIAN)
        n_ped += 1
    tries = 0
    n_cyc = 0
    while n_cyc < n_cyclists and tries < 20000:
        tries += 1
        along_x, centre, direction, off, s0, s1 = slots[int(rng.integers(len(slots)))]
        if abs(off) < LANE:
            continue
        s = float(rng.uniform(s0, s1))
        off = direction * (ROAD_HALF - 0.9)
        x, y = (s, centre + off) if along_x else (centre - off, s)
        if math.hypot(x - ego.x, y - ego.y) > radius or any(math.hypot(x - px, y - py) < 4 for px, py in placed):
            continue
        yaw = (0.0 if direction > 0 else math.pi) if along_x else (math.pi / 2 if direction > 0 else -math.pi / 2)
        rows.append((x, y, 0.0, 1.8, 0.6, 1.75, yaw, Tag.VEHICLE, 200, 40, 40))
        shapes.append(SHAPE_CYCLIST)
        placed.append((x, y))
        n_cyc += 1
    states = [(230, 30, 30), (240, 200, 30), (40, 220, 60)]
    for k, (hx, hy, hz) in enumerate(lights):
        col = states[(k // 4 + k) % 3]
        rows.append((hx, hy, hz + 0.75, 0.37, 0.37, 0.3, 0.0, Tag.TRAFFIC_LIGHT, *col))
        shapes.append(SHAPE_BOX)
    a = np.array(rows, np.float64).reshape(-1, 11)
    return BoxSet(
        center=a[:, 0:2].copy(), z0=a[:, 2].copy(), length=a[:, 3].copy(), width=a[:, 4].copy(),
        height=a[:, 5].copy(), yaw=a[:, 6].copy(), semantic=a[:, 7].astype(np.uint8),
        color=a[:, 8:11].astype(np.uint8), shape=np.array(shapes, np.uint8),
        variant=np.arange(len(rows), dtype=np.uint32),
        phase=(np.arange(len(rows)) * 1.3) % (2 * np.pi),
    )
