"""City blocks, their sidewalks, and the crosswalks that join them.

Each grid block is enclosed by its kerb outline; the sidewalk is a band of
``SIDEWALK_WIDTH`` inside it, and pedestrians walk on a closed loop along the
band's middle. Crosswalks cross a junction arm between the stop line and the
junction box and join the loops of the two blocks on either side.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.world.lanes import resample_polyline
from letfuser_bench.envs.world.network import CROSSWALK_WIDTH, KERB_RADIUS, SIGNAL, STOP, STOP_LINE_GAP, RoadGraph
from letfuser_bench.envs.world.town_specs import TownSpec, grid_position

__all__ = ["Block", "Crosswalk", "Sidewalks", "build_sidewalks", "SIDEWALK_WIDTH", "KERB_HEIGHT"]

SIDEWALK_WIDTH = 3.0  #: [m]
KERB_HEIGHT = 0.15  #: [m]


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
        grid: (i, j) grid index of the block.
    """

    id: int
    outline: np.ndarray
    walk_loop: np.ndarray
    walk_cum: np.ndarray
    inner: np.ndarray
    grid: tuple[int, int]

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


def build_sidewalks(spec: TownSpec, graph: RoadGraph) -> Sidewalks:
    """Blocks with sidewalks for every grid block, and crosswalks between them."""
    blocks: list[Block] = []
    for j in range(spec.n_rows - 1):
        for i in range(spec.n_cols - 1):
            outline = _block_outline(spec, graph, i, j)
            walk_coarse = _closed_inset(outline, 0.5 * SIDEWALK_WIDTH)
            walk = resample_polyline(np.vstack([walk_coarse, walk_coarse[:1]]), 0.5)[:-1]
            closed = np.vstack([walk, walk[:1]])
            cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(closed, axis=0), axis=1))])
            inner = _closed_inset(outline, SIDEWALK_WIDTH)
            blocks.append(Block(len(blocks), outline, walk, cum, inner, (i, j)))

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
