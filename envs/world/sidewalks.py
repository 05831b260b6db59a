"""City blocks, their sidewalks, and the crosswalks that join them.

Each block is enclosed by its kerb outline; the sidewalk is a band of
``SIDEWALK_WIDTH`` inside it, and pedestrians walk on a closed loop along the
band's middle. Crosswalks cross a junction arm between the stop line and the
junction box and join the loops of the two blocks on either side.

Blocks of a plain grid town are the grid's rectangles. Blocks of a town with
roundabouts, curved or diagonal streets (``TownSpec.irregular``) are the areas
the road surface encloses: the lanes, connectors and junction boxes are drawn
into a raster of ``BLOCK_RASTER`` metres per pixel, the free space is opened
with a disc of ``KERB_RADIUS`` (so every convex kerb corner is rounded as the
grid's are), and each enclosed free area of at least ``MIN_BLOCK_AREA`` that
touches neither the ring highway nor a roundabout's central island is a block.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from letfuser_bench.envs.world.lanes import resample_polyline
from letfuser_bench.envs.world.network import CROSSWALK_WIDTH, KERB_RADIUS, SIGNAL, STOP, STOP_LINE_GAP, RoadGraph
from letfuser_bench.envs.world.town_specs import TownSpec, grid_position, roundabout_centre

__all__ = ["Block", "Crosswalk", "Sidewalks", "build_sidewalks", "SIDEWALK_WIDTH", "KERB_HEIGHT", "BLOCK_RASTER",
           "MIN_BLOCK_AREA"]

SIDEWALK_WIDTH = 3.0  #: [m]
KERB_HEIGHT = 0.15  #: [m]
BLOCK_RASTER = 0.2  #: resolution of the road-surface raster irregular towns' blocks are found in [m/px]
MIN_BLOCK_AREA = 400.0  #: smaller enclosed areas (splitter islands) are traffic islands, not blocks [m²]
OUTLINE_SPACING = 2.0  #: vertex spacing of a found block's kerb outline [m]
OUTLINE_SMOOTHING = 1.0  #: length of the moving average that removes the raster's steps from an outline [m]
FRONTAGE_TOLERANCE = 1.0  #: a found block's frontage polygon (where buildings line up) stays this close [m]
CONNECTOR_SURFACE_MARGIN = 0.4  #: paved width beyond a junction connector's lane width (as the scenery draws it) [m]
ONE_WAY_SURFACE_MARGIN = 0.6  #: paved width beyond a one-way street's or highway's lanes (as drawn) [m]


def _closed_inset(loop: np.ndarray, inset: float) -> np.ndarray:
    """Mitred inward offset [m] of a closed convex polygon (any orientation)."""
    loop = np.asarray(loop, np.float64)
    edge = np.roll(loop, -1, axis=0) - loop
    edge /= np.maximum(np.linalg.norm(edge, axis=1, keepdims=True), 1e-12)
    # positive signed area in x-right/y-down: the inside lies to the right of each edge
    sign = 1.0 if _signed_area(loop) > 0 else -1.0
    normal = sign * np.column_stack([-edge[:, 1], edge[:, 0]])
    n_prev = np.roll(normal, 1, axis=0)
    denom = np.maximum(1.0 + (normal * n_prev).sum(1), 1e-6)
    return loop + inset * (normal + n_prev) / denom[:, None]


def _signed_area(loop: np.ndarray) -> float:
    x, y = loop[:, 0], loop[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


@dataclass
class Block:
    """A city block.

    Attributes:
        outline: (N, 2) kerb line, closed, positive signed area [m].
        walk_loop: (M, 2) the pedestrians' loop (middle of the sidewalk), resampled at 0.5 m.
        walk_cum: (M + 1,) arc length along ``walk_loop`` including the closing segment [m].
        inner: (K, 2) the block's interior outline (back of the sidewalk) [m].
        grid: (i, j) grid index of the block; (-1, -1) for a block found from the road surface.
        frontage: for a found block, a simplified (possibly concave) ``inner`` whose sides buildings
            line up along [m]; None for a grid block (convex: ``inner`` itself).
    """

    id: int
    outline: np.ndarray
    walk_loop: np.ndarray
    walk_cum: np.ndarray
    inner: np.ndarray
    grid: tuple[int, int]
    frontage: np.ndarray | None = None

    @property
    def loop_length(self) -> float:
        return float(self.walk_cum[-1])

    def point_at(self, p: np.ndarray) -> np.ndarray:
        """Positions (..., 2) at loop parameters ``p`` [m] (wrapped)."""
        p = np.mod(p, self.loop_length)
        closed = np.vstack([self.walk_loop, self.walk_loop[:1]])
        x = np.interp(p, self.walk_cum, closed[:, 0])
        y = np.interp(p, self.walk_cum, closed[:, 1])
        return np.stack([x, y], -1)

    def nearest_param(self, xy: np.ndarray) -> tuple[float, float]:
        """(loop parameter [m], distance [m]) of the loop point nearest ``xy``."""
        d = np.linalg.norm(self.walk_loop - xy, axis=1)
        k = int(np.argmin(d))
        return float(self.walk_cum[k]), float(d[k])


@dataclass
class Crosswalk:
    """A zebra crossing across one junction arm.

    Attributes:
        ends: (2, 2) endpoints on the two sidewalks' walk loops [m].
        corners: (4, 2) painted area [m].
        blocks / params: block id and loop parameter [m] of each end.
        lane_crossings: lane id → (s_enter, s_exit, q) where the lane crosses the band:
            arc length along the lane [m] and position along the crosswalk from end 0 [m].
        signalised: pedestrians follow the junction's walk signal.
    """

    id: int
    junction: int
    arm: int
    ends: np.ndarray
    corners: np.ndarray
    blocks: tuple[int, int]
    params: tuple[float, float]
    signalised: bool
    lane_crossings: dict[int, tuple[float, float, float]] = field(default_factory=dict)

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.ends[1] - self.ends[0]))


@dataclass
class Sidewalks:
    """All blocks and crosswalks of a town, with per-lane crosswalk look-ups."""

    blocks: list[Block]
    crosswalks: list[Crosswalk]
    lane_crosswalks: dict[int, list[tuple[int, float, float, float]]]  # lane → [(cw, s_in, s_out, q)]
    block_crosswalk_params: list[list[tuple[float, int, int]]]  # block → sorted [(param, cw id, end)]


def _block_outline(spec: TownSpec, graph: RoadGraph, i: int, j: int) -> np.ndarray:
    nc, nr = spec.n_cols, spec.n_rows
    w = spec.lane_width

    def hw_col(c: int) -> float:
        return (spec.arterial_lanes if c in spec.arterial_cols else spec.minor_lanes) * w

    def hw_row(r: int) -> float:
        return (spec.arterial_lanes if r in spec.arterial_rows else spec.minor_lanes) * w

    x0 = grid_position(spec, i, j)[0] + hw_col(i)
    x1 = grid_position(spec, i + 1, j)[0] - hw_col(i + 1)
    y0 = grid_position(spec, i, j)[1] + hw_row(j)
    y1 = grid_position(spec, i, j + 1)[1] - hw_row(j + 1)
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]  # positive area in x-right/y-down
    grid_corner = {(0, 0): 0, (nc - 2, 0): 1, (nc - 2, nr - 2): 2, (0, nr - 2): 3}
    pts: list[np.ndarray] = []
    for k, c in enumerate(corners):
        is_round = False
        for (bi, bj), ck in grid_corner.items():
            if (i, j) == (bi, bj) and ck == k:
                is_round = True
        if not is_round:
            # a junction corner: kerb rounded with KERB_RADIUS (turn lanes hug it)
            into = np.array([1.0 if k in (0, 3) else -1.0, 1.0 if k in (0, 1) else -1.0])
            centre = np.array(c) + into * KERB_RADIUS
            a_corner = math.atan2(-into[1], -into[0])
            for a in np.linspace(a_corner - math.pi / 4, a_corner + math.pi / 4, 7):
                pts.append(centre + KERB_RADIUS * np.array([math.cos(a), math.sin(a)]))
            continue
        # the bend street's kerb: an arc concentric with its filleted centreline
        gi = 0 if k in (0, 3) else nc - 1
        gj = 0 if k in (0, 1) else nr - 1
        g = np.array(grid_position(spec, gi, gj))
        street = graph.streets[graph.street_index[f"C{gi}_{gj}"]]
        hw = street.plan.half_width
        r_c = street.plan.corner_radius
        sx = 1.0 if gi == 0 else -1.0
        sy = 1.0 if gj == 0 else -1.0
        centre = g + np.array([sx * r_c, sy * r_c])
        r = r_c - hw
        a_corner = math.atan2(-sy, -sx)
        for a in np.linspace(a_corner - math.pi / 4, a_corner + math.pi / 4, 12):
            pts.append(centre + r * np.array([math.cos(a), math.sin(a)]))
    loop = np.array(pts)
    # order by angle about the centroid so the outline stays simple and positive
    c = loop.mean(axis=0)
    ang = np.arctan2(loop[:, 1] - c[1], loop[:, 0] - c[0])
    loop = loop[np.argsort(ang)]
    if _signed_area(loop) < 0:
        loop = loop[::-1]
    return loop


def _walk_loop(walk_coarse: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pedestrians' loop resampled at 0.5 m and its arc length (closing segment included) [m]."""
    walk = resample_polyline(np.vstack([walk_coarse, walk_coarse[:1]]), 0.5)[:-1]
    closed = np.vstack([walk, walk[:1]])
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(closed, axis=0), axis=1))])
    return walk, cum


def _grid_blocks(spec: TownSpec, graph: RoadGraph) -> list[Block]:
    blocks: list[Block] = []
    for j in range(spec.n_rows - 1):
        for i in range(spec.n_cols - 1):
            outline = _block_outline(spec, graph, i, j)
            walk, cum = _walk_loop(_closed_inset(outline, 0.5 * SIDEWALK_WIDTH))
            inner = _closed_inset(outline, SIDEWALK_WIDTH)
            blocks.append(Block(len(blocks), outline, walk, cum, inner, (i, j)))
    return blocks


def _disc(radius_px: float) -> np.ndarray:
    k = int(math.ceil(radius_px))
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * k + 1, 2 * k + 1))


def _road_raster(graph: RoadGraph, origin: np.ndarray, shape: tuple[int, int],
                 kinds: tuple[str, ...] | None = None) -> np.ndarray:
    """(H, W) uint8 raster, 1 where the paved surface is (streets of ``kinds`` only, if given,
    without connectors and junction boxes)."""
    lanes = graph.lanes
    mask = np.zeros(shape, np.uint8)
    shift = 4  # fractional bits of the drawn coordinates

    def px(xy: np.ndarray) -> np.ndarray:
        return np.round((xy - origin) / BLOCK_RASTER * (1 << shift) - 0.5 * (1 << shift)).astype(np.int32)

    for lane in range(lanes.n):
        street = lanes.street[lane]
        if street >= 0:
            plan = graph.streets[street].plan
            if kinds is not None and plan.kind not in kinds:
                continue
            one_way = plan.lanes_ab == 0 or plan.lanes_ba == 0
            margin = ONE_WAY_SURFACE_MARGIN if one_way or plan.kind == "highway" else 0.0
        elif kinds is not None:
            continue
        else:
            margin = CONNECTOR_SURFACE_MARGIN
        # a thick line of thickness t covers t + 1 pixels (t + 2 when t is odd)
        thick = max(int(round((lanes.width[lane] + margin) / BLOCK_RASTER)) - 1, 1)
        cv2.polylines(mask, [px(lanes.polyline(lane))], False, 1, thick, cv2.LINE_8, shift)
    if kinds is None:
        for jn in graph.junctions:
            if not jn.is_intersection:
                continue
            # the crossing box (between the arms' inner ends) and each arm's stub up to its stop line;
            # kerb corners between the arms follow the connectors (right turns hug them)
            ends = []
            for arm in jn.arms:
                n = np.array([-arm.direction[1], arm.direction[0]]) * arm.half_width
                inner = jn.pos + arm.direction * jn.inner_setback(arm)
                ends += [inner + n, inner - n]
                stub = np.array([inner + n, arm.point + n, arm.point - n, inner - n])
                cv2.fillConvexPoly(mask, px(stub), 1, cv2.LINE_8, shift)
            cv2.fillConvexPoly(mask, px(_convex_hull_points(np.array(ends))), 1, cv2.LINE_8, shift)
    return mask


def _convex_hull_points(points: np.ndarray) -> np.ndarray:
    return cv2.convexHull(points.astype(np.float32))[:, 0, :].astype(np.float64)


def _smooth_closed(loop: np.ndarray, window: int) -> np.ndarray:
    """Circular moving average of a closed (N, 2) polyline over ``window`` points."""
    if window <= 1 or len(loop) <= window:
        return loop
    kernel = np.ones(window) / window
    pad = np.concatenate([loop[-window:], loop, loop[:window]])
    out = np.column_stack([np.convolve(pad[:, k], kernel, mode="same") for k in range(2)])
    return out[window:-window]


def _inward_normals(loop: np.ndarray) -> np.ndarray:
    """Unit normals (N, 2) pointing into a closed loop of positive signed area (x right, y down)."""
    t = np.roll(loop, -1, axis=0) - np.roll(loop, 1, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
    return np.column_stack([-t[:, 1], t[:, 0]])


def _found_blocks(spec: TownSpec, graph: RoadGraph) -> list[Block]:
    """Blocks of an irregular town: the free areas the road surface encloses (module docstring)."""
    pts = graph.lanes.points
    margin = 20.0  # [m] so the open land around the town touches the raster's border
    origin = pts.min(axis=0) - margin
    size = pts.max(axis=0) + margin - origin
    shape = (int(math.ceil(size[1] / BLOCK_RASTER)), int(math.ceil(size[0] / BLOCK_RASTER)))
    free = (1 - _road_raster(graph, origin, shape)).astype(np.uint8)
    free = cv2.morphologyEx(free, cv2.MORPH_OPEN, _disc(KERB_RADIUS / BLOCK_RASTER))
    n_labels, labels, stats, _ = cv2.connectedComponentsWithStats(free, connectivity=4)
    highway = _road_raster(graph, origin, shape, kinds=("highway",))
    if highway.any():
        highway = cv2.dilate(highway, _disc((KERB_RADIUS + 1.0) / BLOCK_RASTER))
    islands = [np.floor((np.array(roundabout_centre(spec, ij)) - origin) / BLOCK_RASTER).astype(int)
               for ij in spec.roundabouts]
    window = max(int(round(OUTLINE_SMOOTHING / BLOCK_RASTER)), 1)
    blocks: list[Block] = []
    for k in range(1, n_labels):
        x, y, w, h, area = (int(v) for v in stats[k])
        if x == 0 or y == 0 or x + w >= shape[1] or y + h >= shape[0] or area * BLOCK_RASTER**2 < MIN_BLOCK_AREA:
            continue
        if any(labels[c[1], c[0]] == k for c in islands):
            continue  # a roundabout's central island
        comp = (labels[y:y + h, x:x + w] == k).astype(np.uint8)
        if highway[y:y + h, x:x + w][comp > 0].any():
            continue  # open land along the ring highway
        contours, _ = cv2.findContours(np.pad(comp, 1), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
        contour = max(contours, key=len)[:, 0, :].astype(np.float64) - 1.0
        loop = origin + (contour + [x + 0.5, y + 0.5]) * BLOCK_RASTER
        if _signed_area(loop) < 0:
            loop = loop[::-1]
        loop = _smooth_closed(loop, window)
        loop = loop - _inward_normals(loop) * (0.5 * BLOCK_RASTER)  # pixel centres → the pixels' outer edge
        outline = resample_polyline(np.vstack([loop, loop[:1]]), OUTLINE_SPACING)[:-1]
        normals = _inward_normals(outline)
        walk, cum = _walk_loop(outline + normals * (0.5 * SIDEWALK_WIDTH))
        inner = outline + normals * SIDEWALK_WIDTH
        frontage = cv2.approxPolyDP(inner.astype(np.float32)[:, None, :], FRONTAGE_TOLERANCE, True)[:, 0, :]
        blocks.append(Block(len(blocks), outline, walk, cum, inner, (-1, -1), frontage.astype(np.float64)))
    return blocks


def build_sidewalks(spec: TownSpec, graph: RoadGraph) -> Sidewalks:
    """Blocks with sidewalks (the grid's, or those the road surface encloses in an irregular town),
    and crosswalks between them."""
    blocks = _found_blocks(spec, graph) if spec.irregular else _grid_blocks(spec, graph)

    crosswalks: list[Crosswalk] = []
    lane_cw: dict[int, list[tuple[int, float, float, float]]] = {}
    lanes = graph.lanes
    for jn in graph.junctions:
        if jn.kind not in (SIGNAL, STOP) or not jn.crosswalks:
            continue
        for ai, arm in enumerate(jn.arms):
            c = arm.setback - STOP_LINE_GAP - 0.5 * CROSSWALK_WIDTH
            centre = jn.pos + arm.direction * c
            n = np.array([-arm.direction[1], arm.direction[0]])
            reach = arm.half_width + 0.5 * SIDEWALK_WIDTH
            ends = np.array([centre + n * reach, centre - n * reach])
            found = []
            for e in ends:
                best = None
                for b in blocks:
                    p, d = b.nearest_param(e)
                    if d < 1.0 and (best is None or d < best[2]):
                        best = (b.id, p, d)
                found.append(best)
            if found[0] is None or found[1] is None:
                continue
            half = 0.5 * CROSSWALK_WIDTH
            corners = np.array([
                centre + n * arm.half_width - arm.direction * half, centre + n * arm.half_width + arm.direction * half,
                centre - n * arm.half_width + arm.direction * half, centre - n * arm.half_width - arm.direction * half,
            ])
            cw = Crosswalk(len(crosswalks), jn.id, ai, ends, corners, (found[0][0], found[1][0]),
                           (found[0][1], found[1][1]), jn.kind == SIGNAL)
            # lanes crossing the band: the connectors of this junction
            for lane in jn.connectors:
                poly = lanes.polyline(lane)
                rel = poly - centre
                along = rel @ arm.direction
                lat = rel @ n
                inside = (np.abs(along - 0.0) <= half + 0.3) & (np.abs(lat) <= arm.half_width)
                if not inside.any():
                    continue
                idx = np.flatnonzero(inside)
                s_in, s_out = idx[0] * lanes.ds, min(idx[-1] * lanes.ds, lanes.length[lane])
                q = float(reach - lat[idx].mean())  # from end 0 (at +n) to end 1
                cw.lane_crossings[lane] = (s_in, s_out, q)
                lane_cw.setdefault(lane, []).append((cw.id, s_in, s_out, q))
            crosswalks.append(cw)
    params: list[list[tuple[float, int, int]]] = [[] for _ in blocks]
    for cw in crosswalks:
        for end in (0, 1):
            params[cw.blocks[end]].append((cw.params[end], cw.id, end))
    for p in params:
        p.sort()
    return Sidewalks(blocks, crosswalks, lane_cw, params)
