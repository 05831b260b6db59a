"""Route planning over the lane graph: keypoints → a dense route at 1 m with RoadOptions.

Consecutive keypoints are joined by the metrically shortest lane path
(Dijkstra over lane successors plus lane changes to parallel lanes), unlike
highway-env's hop-count BFS. The dense route carries, per point, the lane,
arc length, heading and the navigation command (CARLA's RoadOption values):
LEFT / RIGHT / STRAIGHT on junction connectors, CHANGELANELEFT / -RIGHT where
the route changes lane, LANEFOLLOW elsewhere.
"""
from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, replace

import numpy as np

from letfuser_bench.envs.world.commands import (
    CHANGELANELEFT,
    CHANGELANERIGHT,
    LANEFOLLOW,
    LEFT,
    N_COMMANDS,
    RIGHT,
    STRAIGHT,
    VOID,
    RoadOption,
    command_index,
)
from letfuser_bench.envs.world.town import Town

__all__ = ["RoadOption", "command_index", "N_COMMANDS",
           "VOID", "LEFT", "RIGHT", "STRAIGHT", "LANEFOLLOW", "CHANGELANELEFT", "CHANGELANERIGHT",
           "DenseRoute", "RoutingError", "plan_route", "random_route", "downsample_indices",
           "keypoint_route_length", "MIN_KEYPOINT_SEPARATION"]


LANE_CHANGE_COST = 25.0  #: extra cost of a lane change in the shortest-path search [m]
LANE_CHANGE_LENGTH = 20.0  #: distance over which the dense route moves to the next lane [m]
SNAP_DISTANCE = 5.0  #: keypoints farther than this from every lane are rejected [m]
MIN_KEYPOINT_SEPARATION = 0.1  #: consecutive keypoints closer than this along their lane coincide [m]


class RoutingError(ValueError):
    """A keypoint is off every lane, or two keypoints are not connected."""


@dataclass(frozen=True)
class DenseRoute:
    """A route sampled every ``spacing`` metres along its lanes.

    Attributes:
        points: (N, 2) positions [m]; yaw: (N,) headings [rad].
        options: (N,) RoadOption values; lanes: (N,) lane ids; s: (N,) arc length on that lane [m].
        cum: (N,) distance along the route from the start [m].
        junction: (N,) id of the intersection the point is in, -1 outside.
        keypoints: (K, 2) the keypoints the route was planned from [m] (None for a random route).
    """

    points: np.ndarray
    yaw: np.ndarray
    options: np.ndarray
    lanes: np.ndarray
    s: np.ndarray
    cum: np.ndarray
    junction: np.ndarray
    keypoints: np.ndarray | None = None

    @property
    def length(self) -> float:
        """Route length along the lanes [m] (RC, the route timeout and the criteria use it)."""
        return float(self.cum[-1])

    @property
    def keypoint_length(self) -> float:
        """The leaderboard's ``route_length`` [m]: straight lines between the keypoints
        (:func:`keypoint_route_length`); the lane length for a route planned from none."""
        return self.length if self.keypoints is None else keypoint_route_length(self.keypoints)

    def __len__(self) -> int:
        return int(self.points.shape[0])


def keypoint_route_length(keypoints: np.ndarray) -> float:
    """Sum of the straight lines between consecutive keypoints (K, 2) or (K, 3) [m], as leaderboard
    1.0's ``statistics_manager.compute_route_length`` measures a route for its records."""
    k = np.asarray(keypoints, np.float64)
    if k.ndim != 2 or k.shape[0] < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(k, axis=0), axis=1).sum())


def _snap(town: Town, xy: np.ndarray, heading: float | None) -> tuple[int, float, float]:
    """(lane, s [m], distance [m]) of the lane a keypoint snaps to; lane -1 when no lane is near."""
    lane, s, _, dist = town.lanes.project(np.asarray(xy, np.float64), heading)
    return lane, s, dist


def _check_snapped(town: Town, keypoints: np.ndarray, snapped: list[tuple[int, float, float]]) -> None:
    """RoutingError for keypoints off every lane: naming the town mismatch when most are (a route
    file made for another map, e.g. CARLA's own towns), else naming the keypoint to move."""
    off = [k for k, (lane, _, dist) in enumerate(snapped) if lane < 0 or dist > SNAP_DISTANCE]
    if not off:
        return
    if 2 * len(off) > len(snapped):
        x0, y0, x1, y1 = town.bounds
        raise RoutingError(
            f"{len(off)} of the {len(snapped)} keypoints lie on no lane of {town.name} (its roads span x "
            f"{x0:.0f}..{x1:.0f} m, y {y0:.0f}..{y1:.0f} m): the route was made for another map (CARLA's own "
            f"towns do not share this benchmark's coordinates); use a route file made for this benchmark's "
            f"{town.name} (the shipped sets, or python -m letfuser_bench.route_generation)")
    k = off[0]
    xy, dist = keypoints[k], snapped[k][2]
    far = f"{dist:.1f} m" if math.isfinite(dist) else f"more than {SNAP_DISTANCE:.0f} m"
    limit = f" (more than {SNAP_DISTANCE:.0f} m)" if math.isfinite(dist) else ""
    raise RoutingError(f"keypoint {k} ({xy[0]:.1f}, {xy[1]:.1f}) is {far} from the nearest lane of {town.name}"
                       f"{limit}: move it onto a road")


def _shortest(town: Town, start: tuple[int, float], goal: tuple[int, float]) -> list[tuple[int, str]]:
    """Lane sequence from start to goal: [(lane, how it was entered: 'start'|'next'|'left'|'right')].

    Costs are metres driven (plus a penalty per lane change); ``dist[u]`` is the
    cost to reach the end of lane ``u``.
    """
    L = town.lanes
    la, sa = start
    lb, sb = goal
    if la == lb and sb >= sa:
        return [(la, "start")]
    dist = {la: L.length[la] - sa}
    prev: dict[int, tuple[int, str]] = {}
    heap = [(dist[la], la)]
    done: set[int] = set()
    best, best_prev = math.inf, None
    while heap:
        d, u = heapq.heappop(heap)
        if d >= best:
            break
        if u in done:
            continue
        done.add(u)
        edges = [(int(v), "next", L.length[v]) for v in L.successors[u]]
        for side, v in (("left", L.left[u]), ("right", L.right[u])):
            if v >= 0:
                edges.append((int(v), side, LANE_CHANGE_COST))
        for v, how, w in edges:
            if v == lb:
                arrive = d + (sb if how == "next" else LANE_CHANGE_COST - (L.length[v] - sb))
                if how != "next" and u == la and sb * L.length[u] / max(L.length[v], 1e-6) < sa:
                    arrive = math.inf  # a lane change cannot go backwards
                if arrive < best:
                    best, best_prev = arrive, (u, how)
            nd = d + w
            if v != la and (v not in dist or nd < dist[v] - 1e-9):
                dist[v] = nd
                prev[v] = (u, how)
                heapq.heappush(heap, (nd, v))
    if best_prev is None:
        raise RoutingError("no lane path joins the keypoints")
    seq = [(lb, best_prev[1])]
    u = best_prev[0]
    while u != la:
        seq.append((u, prev[u][1]))
        u = prev[u][0]
    seq.append((la, "start"))
    return seq[::-1]


def plan_route(town: Town, keypoints: np.ndarray, spacing: float = 1.0,
               first_heading: float | None = None) -> DenseRoute:
    """Join keypoints (K, 2) [m] along lanes and sample every ``spacing`` metres.

    Raises:
        RoutingError: a keypoint off every lane (most of them: the town does not match), two
            consecutive keypoints at the same place, or two keypoints not connected.
    """
    keypoints = np.asarray(keypoints, np.float64).reshape(-1, 2)
    if keypoints.shape[0] < 2:
        raise RoutingError("a route needs at least 2 keypoints")
    if not np.isfinite(keypoints).all():
        raise RoutingError("keypoint coordinates must be finite numbers")
    L = town.lanes
    headings = []
    for k in range(keypoints.shape[0]):
        if k == 0 and first_heading is not None:
            headings.append(first_heading)
            continue
        d = keypoints[min(k + 1, len(keypoints) - 1)] - keypoints[max(k - 1, 0)] if len(keypoints) > 1 else None
        headings.append(math.atan2(d[1], d[0]) if d is not None and np.linalg.norm(d) > 1e-6 else None)
    snapped3 = [_snap(town, keypoints[k], headings[k]) for k in range(len(keypoints))]
    _check_snapped(town, keypoints, snapped3)
    snapped = [(lane, s) for lane, s, _ in snapped3]
    for k in range(len(snapped) - 1):
        (la, sa), (lb, sb) = snapped[k], snapped[k + 1]
        if la == lb and abs(sb - sa) < MIN_KEYPOINT_SEPARATION:
            raise RoutingError(
                f"keypoints {k} ({keypoints[k, 0]:.3f}, {keypoints[k, 1]:.3f}) and {k + 1} "
                f"({keypoints[k + 1, 0]:.3f}, {keypoints[k + 1, 1]:.3f}) lie at the same place of their lane "
                f"(less than {MIN_KEYPOINT_SEPARATION:g} m apart along it): remove one of them")
    # pieces: (lane, s_from, s_to, entered_by)
    pieces: list[tuple[int, float, float, str]] = []
    for k in range(len(snapped) - 1):
        (la, sa), (lb, sb) = snapped[k], snapped[k + 1]
        if k > 0 and pieces:
            # continue from the start of the last piece (the keypoint lies on it)
            la, sa = pieces[-1][0], pieces[-1][1]
            pieces.pop()
        try:
            seq = _shortest(town, (la, sa), (lb, sb))
        except RoutingError as e:
            raise RoutingError(f"keypoints {k} and {k + 1}: {e}") from None
        for n, (lane, how) in enumerate(seq):
            s0 = sa if n == 0 else 0.0
            s1 = sb if n == len(seq) - 1 else L.length[lane]
            pieces.append((lane, s0, s1, how))
        if pieces[-1][0] != lb:
            pieces.append((lb, 0.0, sb, "next"))
    pieces = _place_lane_changes(town, pieces)
    return replace(_sample(town, pieces, spacing), keypoints=keypoints.copy())


def _place_lane_changes(town: Town, pieces: list[tuple[int, float, float, str]]) -> list[tuple[int, float, float, str]]:
    """A lane change entered at s=0 of the parallel lane happens where the old lane was
    left: map the new piece's start onto the arc length reached on the old lane."""
    L = town.lanes
    out: list[tuple[int, float, float, str]] = []
    for lane, s0, s1, how in pieces:
        if how in ("left", "right") and out:
            pl, ps0, ps1, phow = out.pop()
            # change lanes early on the old lane, leaving room for the blend
            length = max(ps1 - ps0, 1e-3)
            change_at = ps0 + min(max(5.0, 0.25 * length), max(length - LANE_CHANGE_LENGTH - 2.0, 0.0))
            if change_at > ps0 + 1e-6:
                out.append((pl, ps0, change_at, phow))
            scale = L.length[lane] / max(L.length[pl], 1e-6)
            out.append((lane, change_at * scale, s1 if s1 > 0 else L.length[lane], how))
            continue
        out.append((lane, s0, s1, how))
    return out


def _sample(town: Town, pieces: list[tuple[int, float, float, str]], spacing: float) -> DenseRoute:
    L = town.lanes
    if not any(s1 > s0 + 1e-9 for _, s0, s1, _ in pieces):
        raise RoutingError("the keypoints give a route of zero length: move the last keypoint further along "
                           "the road")
    lanes, ss, opts = [], [], []
    pending = 0.0  # distance carried over between pieces so spacing stays uniform
    for lane, s0, s1, how in pieces:
        if s1 <= s0 + 1e-9:
            continue
        s_vals = np.arange(s0 + pending, s1, spacing)
        pending = (s_vals[-1] + spacing - s1) if s_vals.size else pending - (s1 - s0)
        pending = max(pending, 0.0)
        lanes.append(np.full(s_vals.size, lane))
        ss.append(s_vals)
        opt = np.full(s_vals.size, _option_of(town, lane))
        if how in ("left", "right"):
            change = s_vals < s0 + LANE_CHANGE_LENGTH
            opt[change] = CHANGELANELEFT if how == "left" else CHANGELANERIGHT
        opts.append(opt)
    lanes_a = np.concatenate(lanes)
    s_a = np.concatenate(ss)
    options = np.concatenate(opts)
    # last point exactly at the end
    last_lane, _, last_s, _ = pieces[-1]
    lanes_a = np.append(lanes_a, last_lane)
    s_a = np.append(s_a, last_s)
    options = np.append(options, options[-1] if options.size else LANEFOLLOW)
    pts, yaw = L.pose(lanes_a, s_a)
    # smooth lane changes: blend laterally from the old lane over LANE_CHANGE_LENGTH
    pts = pts.copy()
    for k in np.flatnonzero((options == CHANGELANELEFT) | (options == CHANGELANERIGHT)):
        start = k
        while start > 0 and options[start - 1] == options[k]:
            start -= 1
        if start == 0:
            continue
        prev_lane = lanes_a[start - 1]
        f = min((s_a[k] - s_a[start]) / LANE_CHANGE_LENGTH, 1.0)
        src_s = s_a[k] * L.length[prev_lane] / max(L.length[lanes_a[k]], 1e-6)
        src = L.position(np.array([prev_lane]), np.array([min(src_s, L.length[prev_lane])]))[0]
        w = 0.5 - 0.5 * math.cos(math.pi * f)
        pts[k] = src * (1 - w) + pts[k] * w
    d = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = np.concatenate([[True], d > 1e-3])
    pts, yaw, options, lanes_a, s_a = pts[keep], yaw[keep], options[keep], lanes_a[keep], s_a[keep]
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    # resample uniformly along the driven polyline
    grid = np.arange(0.0, cum[-1], spacing)
    if cum[-1] - grid[-1] > 1e-6:
        grid = np.append(grid, cum[-1])
    k = np.clip(np.searchsorted(cum, grid, side="right") - 1, 0, len(cum) - 2)
    f = np.clip((grid - cum[k]) / np.maximum(cum[k + 1] - cum[k], 1e-9), 0.0, 1.0)
    pts = pts[k] + (pts[k + 1] - pts[k]) * f[:, None]
    same = lanes_a[k] == lanes_a[k + 1]
    s_a = np.where(same, s_a[k] + (s_a[k + 1] - s_a[k]) * f, s_a[k])
    yaw = np.arctan2(*(np.gradient(pts, axis=0)[:, ::-1].T)) if len(pts) > 1 else yaw[k]
    options, lanes_a = options[k], lanes_a[k]
    cum = grid
    junction = np.where(np.isin(L.junction[lanes_a], [j.id for j in town.graph.junctions if j.is_intersection]),
                        L.junction[lanes_a], -1)
    return DenseRoute(pts, yaw, options.astype(np.int64), lanes_a.astype(np.int64), s_a, cum, junction)


def _option_of(town: Town, lane: int) -> int:
    L = town.lanes
    j = L.junction[lane]
    if j < 0 or not town.graph.junctions[j].is_intersection:
        return LANEFOLLOW
    return {"left": LEFT, "right": RIGHT, "straight": STRAIGHT}[L.movement[lane]]


def downsample_indices(route: DenseRoute, sample_distance: float = 50.0) -> list[int]:
    """Indices of the global plan handed to agents (about one point per ``sample_distance``
    metres), keeping the first and last points and every point where the command changes,
    as the leaderboard's ``downsample_route`` does."""
    ids = [0]
    dist = 0.0
    prev = route.options[0]
    lane_change = (CHANGELANELEFT, CHANGELANERIGHT)
    for i in range(1, len(route)):
        cur = route.options[i]
        dist += float(route.cum[i] - route.cum[i - 1])
        if cur in lane_change and cur != prev:
            ids.append(i)
            dist = 0.0
        elif cur != prev and prev not in lane_change:
            ids.append(i)
            dist = 0.0
        elif dist > sample_distance:
            ids.append(i)
            dist = 0.0
        prev = cur
    if ids[-1] != len(route) - 1:
        ids.append(len(route) - 1)
    return ids


def random_route(town: Town, rng: np.random.Generator, min_length: float = 200.0, max_length: float = 600.0,
                 grid_only: bool = False) -> DenseRoute:
    """A seeded random route: a random walk over lane successors from a random street lane."""
    L = town.lanes
    streets = np.flatnonzero((L.junction < 0) & (L.length > 30.0))
    if grid_only:
        kinds = np.array([town.graph.streets[L.street[i]].plan.kind for i in streets])
        streets = streets[np.isin(kinds, ["arterial", "minor"])]
    for _ in range(100):
        lane = int(streets[rng.integers(streets.size)])
        s0 = float(rng.uniform(5.0, max(L.length[lane] - 20.0, 6.0)))
        pieces = [(lane, s0, float(L.length[lane]), "start")]
        total = L.length[lane] - s0
        target = float(rng.uniform(min_length, max_length))
        cur = lane
        while total < target:
            succ = L.successors[cur]
            if not succ:
                break
            cur = int(succ[rng.integers(len(succ))])
            take = min(L.length[cur], target - total) if L.junction[cur] < 0 else L.length[cur]
            pieces.append((cur, 0.0, float(take), "next"))
            total += take
        if total >= min_length and L.junction[pieces[-1][0]] < 0:
            return _sample(town, pieces, 1.0)
    raise RoutingError("could not draw a random route")
