"""A compiled, vectorised view of every lane of a town.

Every lane (street lanes, junction connectors, ramps, curved highway lanes) is
resampled once into a polyline with uniform arc-length spacing ``ds`` [m], so
that pose look-ups for thousands of (lane, s, lateral) queries are a couple of
array gathers, and nearest-lane queries go through a spatial hash of the
samples instead of scanning the network.

The lanes themselves are highway-env lanes: :class:`SampledLane` is an
``AbstractLane`` over those same uniform samples, the road network of a town
holds one per lane, and :meth:`LaneTable.from_lanes` compiles the table from the
network's lanes. Both answer pose queries through one function,
:func:`interpolate_samples`, so a lane and its table row agree bit for bit.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from highway_env.road.lane import AbstractLane, LineType

__all__ = ["LaneTable", "LaneInfo", "SampledLane", "interpolate_samples", "resample_polyline"]

NO_JUNCTION = -1


def resample_polyline(points: np.ndarray, ds: float) -> np.ndarray:
    """Resample an (N, 2) polyline to uniform arc-length spacing ``ds`` [m] (the last
    point is kept; the final segment may be shorter)."""
    points = np.asarray(points, np.float64)
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])
    points = points[keep]
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    length = cum[-1]
    n = max(int(np.floor(length / ds)), 1)
    s = np.concatenate([np.arange(n) * ds, [length]]) if length - (n - 1) * ds > 1e-6 else np.arange(n + 1) * ds
    s = np.minimum(s, length)
    x = np.interp(s, cum, points[:, 0])
    y = np.interp(s, cum, points[:, 1])
    out = np.column_stack([x, y])
    # drop duplicate trailing samples
    d = np.linalg.norm(np.diff(out, axis=0), axis=1)
    return out[np.concatenate([[True], d > 1e-9])]


@dataclass(frozen=True)
class LaneInfo:
    """Static facts of one lane.

    Attributes:
        index: highway-env lane index ``(from_node, to_node, id)``.
        street: id of the street the lane belongs to, -1 for connectors.
        junction: id of the junction whose interior the lane crosses, -1 if none.
        movement: 'follow' on streets; 'straight', 'left', 'right' on connectors.
        width: lane width [m].
        speed_limit: [m/s].
        lane_pos: 0 = innermost (leftmost) lane of its carriageway.
        n_lanes: lanes of the same carriageway.
    """

    index: tuple[str, str, int]
    street: int
    junction: int
    movement: str
    width: float
    speed_limit: float
    lane_pos: int
    n_lanes: int


def interpolate_samples(
    points: np.ndarray,
    heading_samples: np.ndarray,
    offset: np.ndarray | int,
    count: np.ndarray | int,
    length: np.ndarray | float,
    ds: float,
    s: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray]:
    """Centreline pose at arc length ``s`` [m] on uniformly sampled lanes (THE pose rule).

    A lane's samples ``points[offset : offset + count]`` lie ``ds`` [m] apart
    along the centreline (the last segment may be shorter; ``length`` [m] is the
    sum of the segments). ``s`` is clipped to ``[0, length]``; the position is
    the linear interpolation on the segment containing ``s``, the heading [rad]
    that segment's direction. ``offset``, ``count``, ``length`` and ``s``
    broadcast together (one lane or many).

    Returns:
        ``(position (..., 2) [m], heading (...) [rad])``.
    """
    s = np.clip(np.asarray(s, np.float64), 0.0, length)
    k = np.minimum((s / ds).astype(np.int64), count - 2)
    k = np.maximum(k, 0)
    i0 = offset + k
    s0 = k * ds
    seg_len = np.where(k == count - 2, length - s0, ds)
    t = np.clip((s - s0) / np.maximum(seg_len, 1e-9), 0.0, 1.0)
    p0 = points[i0]
    p1 = points[i0 + 1]
    pos = p0 + (p1 - p0) * t[..., None]
    return pos, heading_samples[i0]


_MEMO_SIZE = 256  #: positions whose lane coordinates a SampledLane remembers


def _lateral_unit(heading: np.ndarray) -> np.ndarray:
    """Unit vector (..., 2) to the right of the driving direction (x east, y south)."""
    return np.stack([-np.sin(heading), np.cos(heading)], -1)


class SampledLane(AbstractLane):
    """A highway-env lane over a centreline resampled every ``ds`` metres.

    The samples are the ones :func:`resample_polyline` produces; the lane's pose
    rule is :func:`interpolate_samples`, the same one :class:`LaneTable` uses,
    so a town's highway-env network and its table describe one geometry.
    Frame: world x east, y south [m]; headings [rad] clockwise from +x (as
    highway-env's own); lateral coordinates positive to the right of travel.

    Args:
        samples: (N, 2) centreline points [m], N ≥ 2, uniform spacing ``ds``.
        ds: sample spacing [m].
        width: lane width [m].
        speed_limit: [m/s].
        line_types: highway-env side line types (markings are drawn by the scenery).
    """

    def __init__(
        self,
        samples: np.ndarray,
        ds: float,
        width: float = AbstractLane.DEFAULT_WIDTH,
        speed_limit: float = 20.0,
        line_types: tuple[LineType, LineType] = (LineType.NONE, LineType.NONE),
        forbidden: bool = False,
        priority: int = 0,
    ) -> None:
        self.samples = np.asarray(samples, np.float64)
        if self.samples.ndim != 2 or self.samples.shape[1] != 2 or len(self.samples) < 2:
            raise ValueError(f"a lane needs (N >= 2, 2) samples, got shape {self.samples.shape}")
        self.ds = float(ds)
        d = np.diff(self.samples, axis=0)
        self.segment_length = np.linalg.norm(d, axis=1)
        self.length = float(self.segment_length.sum())
        h = np.arctan2(d[:, 1], d[:, 0])
        #: heading of each sample [rad]: the direction of the segment it starts (last: previous)
        self.heading_samples = np.concatenate([h, h[-1:]])
        self._unit = d / np.maximum(self.segment_length, 1e-12)[:, None]
        # the pose rule's parametrisation: segment k spans s in [k·ds, k·ds + span_k] (the last one ends at length)
        self._s0 = np.arange(len(d)) * self.ds
        self._span = np.full(len(d), self.ds)
        self._span[-1] = self.length - self._s0[-1]
        self.width = float(width)
        self.speed_limit = float(speed_limit)
        self.line_types = list(line_types)
        self.forbidden = forbidden
        self.priority = priority
        self._memo: dict[tuple[float, float], tuple[float, float]] = {}
        self._lists: tuple[list[list[float]], list[float]] | None = None  # plain-float samples, on first use

    @classmethod
    def from_polyline(cls, polyline: np.ndarray, ds: float, **kwargs) -> SampledLane:
        """The lane over ``resample_polyline(polyline, ds)``."""
        return cls(resample_polyline(polyline, ds), ds, **kwargs)

    def _pose(self, longitudinal: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        return interpolate_samples(self.samples, self.heading_samples, 0, len(self.samples), self.length,
                                   self.ds, longitudinal)

    def _pose_scalar(self, s: float) -> tuple[float, float, float]:
        """:func:`interpolate_samples` for one ``s`` [m] in plain floats: the same IEEE
        operations in the same order (so the same bits), without numpy's per-call overhead
        (highway-env asks for one pose at a time, thousands of times per step)."""
        s = min(max(float(s), 0.0), self.length)
        last = len(self.samples) - 2
        k = max(min(int(s / self.ds), last), 0)
        s0 = k * self.ds
        seg_len = self.length - s0 if k == last else self.ds
        t = min(max((s - s0) / max(seg_len, 1e-9), 0.0), 1.0)
        if self._lists is None:
            self._lists = (self.samples.tolist(), self.heading_samples.tolist())
        points, headings = self._lists
        (x0, y0), (x1, y1) = points[k], points[k + 1]
        return x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, headings[k]

    def position(self, longitudinal: float, lateral: float) -> np.ndarray:
        """World position (2,) [m] at arc length ``longitudinal`` [m] (clipped to the lane)
        and ``lateral`` [m] to the right (either may be an array)."""
        if np.ndim(longitudinal) == 0 and np.ndim(lateral) == 0:
            x, y, h = self._pose_scalar(longitudinal)
            if lateral == 0:
                return np.array((x, y))
            lat = float(lateral)
            return np.array((x + float(-np.sin(h)) * lat, y + float(np.cos(h)) * lat))
        pos, h = self._pose(longitudinal)
        return pos + _lateral_unit(h) * np.asarray(lateral, np.float64)[..., None]

    def heading_at(self, longitudinal: float) -> float:
        """Lane heading [rad] at arc length ``longitudinal`` [m]."""
        if np.ndim(longitudinal) == 0:
            return self._pose_scalar(longitudinal)[2]
        return float(self._pose(longitudinal)[1])

    def width_at(self, longitudinal: float) -> float:
        """Lane width [m] (constant along the lane)."""
        return self.width

    def local_coordinates(self, position: np.ndarray) -> tuple[float, float]:
        """``(longitudinal, lateral)`` [m] of a world position: the foot on the nearest
        segment; before the first / past the last segment the end segments extend, as
        highway-env's straight lanes do, so positions off either end get s < 0 / s > length.

        highway-env asks this many times per step for the same few positions (every
        ``lane_distance_to``), so the answers of the last :data:`_MEMO_SIZE` distinct
        positions are kept (a pure function of the position: the cache cannot go stale).
        """
        key = (float(position[0]), float(position[1]))
        hit = self._memo.get(key)
        if hit is None:
            if len(self._memo) >= _MEMO_SIZE:
                self._memo.clear()
            hit = self._memo[key] = self._local_coordinates(np.array(key))
        return hit

    def _local_coordinates(self, xy: np.ndarray) -> tuple[float, float]:
        rel = xy - self.samples[:-1]
        along = (rel * self._unit).sum(1)
        t = np.clip(along, 0.0, self.segment_length)
        foot = rel - self._unit * t[:, None]
        k = int(np.argmin((foot * foot).sum(1)))
        u = self._unit[k]
        lateral = float(-rel[k, 0] * u[1] + rel[k, 1] * u[0])
        a, chord = float(along[k]), float(self.segment_length[k])
        if k == 0 and a < 0.0:  # before the start: the first segment extends
            return a, lateral
        if k == len(along) - 1 and a > chord:  # past the end: the last segment extends
            return self.length + (a - chord), lateral
        # on the segment: invert the pose rule (the fraction of the chord, times the segment's span in s)
        return float(self._s0[k] + float(t[k]) / max(chord, 1e-12) * self._span[k]), lateral

    def to_config(self) -> dict:
        return {"class_path": f"{type(self).__module__}.{type(self).__name__}",
                "config": {"samples": self.samples.tolist(), "ds": self.ds, "width": self.width,
                           "speed_limit": self.speed_limit, "line_types": [int(x) for x in self.line_types],
                           "forbidden": self.forbidden, "priority": self.priority}}


class LaneTable:
    """Uniformly resampled lane centrelines with vectorised pose and nearest-lane queries.

    Args:
        polylines: one (N_i, 2) centreline [m] per lane, in driving direction.
        infos: one :class:`LaneInfo` per lane.
        successors: lane ids reachable from each lane's end.
        left / right: id of the parallel lane to the left / right (-1 if none).
        ds: resampling step [m].
        cell: spatial hash cell size [m].
    """

    def __init__(
        self,
        polylines: list[np.ndarray],
        infos: list[LaneInfo],
        successors: list[list[int]],
        left: list[int],
        right: list[int],
        ds: float = 0.5,
        cell: float = 20.0,
    ) -> None:
        self._compile([SampledLane.from_polyline(p, ds, width=i.width, speed_limit=i.speed_limit)
                       for p, i in zip(polylines, infos)], infos, successors, left, right, ds, cell)

    @classmethod
    def from_lanes(
        cls,
        lanes: Sequence[SampledLane],
        infos: list[LaneInfo],
        successors: list[list[int]],
        left: list[int],
        right: list[int],
        cell: float = 20.0,
    ) -> LaneTable:
        """Compile the table from highway-env lanes (a town's network is the source).

        Args:
            lanes: one :class:`SampledLane` per lane id, all with the same ``ds``.
            infos, successors, left, right, cell: as for the constructor.
        """
        ds = {lane.ds for lane in lanes}
        if len(ds) != 1:
            raise ValueError(f"all lanes must share one sample spacing, got {sorted(ds)}")
        table = cls.__new__(cls)
        table._compile(list(lanes), infos, successors, left, right, ds.pop(), cell)
        return table

    def _compile(self, lanes: list[SampledLane], infos: list[LaneInfo], successors: list[list[int]],
                 left: list[int], right: list[int], ds: float, cell: float) -> None:
        self.ds = float(ds)
        self.infos = infos
        self.n = len(lanes)
        #: the highway-env lane of each lane id
        self.hl_lanes = lanes
        samples = [lane.samples for lane in lanes]
        counts = np.array([len(p) for p in samples])
        self.offset = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
        self.count = counts.astype(np.int64)
        self.points = np.concatenate(samples)
        self.length = np.array([lane.length for lane in lanes])
        self.heading_samples = np.concatenate([lane.heading_samples for lane in lanes])
        self.width = np.array([i.width for i in infos])
        self.speed_limit = np.array([i.speed_limit for i in infos])
        self.junction = np.array([i.junction for i in infos], np.int64)
        self.street = np.array([i.street for i in infos], np.int64)
        self.movement = [i.movement for i in infos]
        self.left = np.array(left, np.int64)
        self.right = np.array(right, np.int64)
        self.successors = [list(s) for s in successors]
        self.n_succ = np.array([len(s) for s in successors], np.int64)
        max_succ = max(1, int(self.n_succ.max()) if self.n else 1)
        self.succ_table = np.full((self.n, max_succ), -1, np.int64)
        for i, s in enumerate(successors):
            self.succ_table[i, : len(s)] = s
        preds: list[list[int]] = [[] for _ in range(self.n)]
        for i, s in enumerate(successors):
            for j in s:
                preds[j].append(i)
        self.predecessors = preds
        self.lane_of_sample = np.repeat(np.arange(self.n), counts)
        self.s_of_sample = np.concatenate([np.arange(c) * ds for c in counts])
        # the last sample's true s is the lane length
        last = self.offset + self.count - 1
        self.s_of_sample[last] = self.length
        self._build_hash(cell)

    # ------------------------------------------------------------------ poses
    def _interp(self, lane: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        lane = np.asarray(lane, np.int64)
        return interpolate_samples(self.points, self.heading_samples, self.offset[lane], self.count[lane],
                                   self.length[lane], self.ds, s)

    def position(self, lane: np.ndarray, s: np.ndarray, lateral: np.ndarray | float = 0.0) -> np.ndarray:
        """World positions (..., 2) [m] at arc length ``s`` [m] and lateral offset [m]
        (positive to the right of the driving direction)."""
        pos, h = self._interp(lane, s)
        return pos + _lateral_unit(h) * np.asarray(lateral, np.float64)[..., None]

    def heading(self, lane: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Lane heading [rad] at arc length ``s`` [m]."""
        return self._interp(lane, s)[1]

    def pose(self, lane: np.ndarray, s: np.ndarray, lateral: np.ndarray | float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """``(position (..., 2), heading (...))`` in one gather."""
        pos, h = self._interp(lane, s)
        return pos + _lateral_unit(h) * np.asarray(lateral, np.float64)[..., None], h

    def polyline(self, lane: int) -> np.ndarray:
        """The resampled centreline (N, 2) [m] of one lane."""
        o = self.offset[lane]
        return self.points[o : o + self.count[lane]]

    # ------------------------------------------------------------ spatial hash
    def _build_hash(self, cell: float) -> None:
        self.cell = float(cell)
        self.origin = self.points.min(axis=0) - cell
        ij = np.floor((self.points - self.origin) / cell).astype(np.int64)
        self.grid_shape = (int(ij[:, 0].max()) + 3, int(ij[:, 1].max()) + 3)
        key = ij[:, 0] * self.grid_shape[1] + ij[:, 1]
        order = np.argsort(key, kind="stable")
        self._hash_samples = order
        sorted_keys = key[order]
        n_cells = self.grid_shape[0] * self.grid_shape[1]
        self._hash_start = np.searchsorted(sorted_keys, np.arange(n_cells), side="left")
        self._hash_end = np.searchsorted(sorted_keys, np.arange(n_cells), side="right")

    def _candidates(self, xy: np.ndarray) -> np.ndarray:
        ij = np.floor((xy - self.origin) / self.cell).astype(np.int64)
        out = []
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                i, j = ij[0] + di, ij[1] + dj
                if 0 <= i < self.grid_shape[0] and 0 <= j < self.grid_shape[1]:
                    k = i * self.grid_shape[1] + j
                    out.append(self._hash_samples[self._hash_start[k] : self._hash_end[k]])
        return np.concatenate(out) if out else np.zeros(0, np.int64)

    def project(
        self,
        xy: np.ndarray,
        heading: float | None = None,
        heading_weight: float = 2.0,
        lanes: np.ndarray | None = None,
    ) -> tuple[int, float, float, float]:
        """Nearest lane to a point.

        Returns ``(lane, s, lateral, distance)`` [-, m, m, m]; lane is -1 if no
        lane sample lies within about one hash cell. With ``heading`` [rad],
        lanes pointing the other way are penalised by ``heading_weight`` m per
        radian of difference, as highway-env's ``distance_with_heading`` does.
        ``lanes`` restricts the search to those lane ids.
        """
        xy = np.asarray(xy, np.float64)
        cand = self._candidates(xy)
        if lanes is not None and cand.size:
            cand = cand[np.isin(self.lane_of_sample[cand], lanes)]
        if cand.size == 0:
            return -1, 0.0, 0.0, float("inf")
        # project onto the segment starting at each candidate sample
        lane_c = self.lane_of_sample[cand]
        last = self.offset[lane_c] + self.count[lane_c] - 1
        i0 = np.where(cand == last, cand - 1, cand)
        p0, p1 = self.points[i0], self.points[i0 + 1]
        d = p1 - p0
        seg_len2 = np.maximum((d * d).sum(1), 1e-12)
        t = np.clip(((xy - p0) * d).sum(1) / seg_len2, 0.0, 1.0)
        foot = p0 + d * t[:, None]
        dist = np.linalg.norm(xy - foot, axis=1)
        score = dist.copy()
        if heading is not None:
            h = np.arctan2(d[:, 1], d[:, 0])
            dh = np.abs((heading - h + np.pi) % (2 * np.pi) - np.pi)
            score = score + heading_weight * dh
        best = int(np.argmin(score))
        lane = int(lane_c[best])
        s = float(self.s_of_sample[i0[best]] + t[best] * np.sqrt(seg_len2[best]))
        dd = d[best]
        normal = np.array([-dd[1], dd[0]]) / np.sqrt(seg_len2[best])
        lateral = float(np.dot(xy - foot[best], normal))
        return lane, s, lateral, float(dist[best])

    def lanes_near(self, xy: np.ndarray, radius: float) -> np.ndarray:
        """Ids of lanes with a sample within ``radius`` [m] of ``xy`` (radius up to a cell)."""
        cand = self._candidates(np.asarray(xy, np.float64))
        if cand.size == 0:
            return np.zeros(0, np.int64)
        d = np.linalg.norm(self.points[cand] - xy, axis=1)
        return np.unique(self.lane_of_sample[cand[d <= radius]])

    def project_per_lane(self, xy: np.ndarray, max_dist: float) -> list[tuple[int, float, float, float]]:
        """For each lane passing within ``max_dist`` [m] of ``xy``: (lane, s, lateral, distance)."""
        xy = np.asarray(xy, np.float64)
        cand = self._candidates(xy)
        if cand.size == 0:
            return []
        lane_c = self.lane_of_sample[cand]
        last = self.offset[lane_c] + self.count[lane_c] - 1
        i0 = np.where(cand == last, cand - 1, cand)
        p0, p1 = self.points[i0], self.points[i0 + 1]
        d = p1 - p0
        seg_len2 = np.maximum((d * d).sum(1), 1e-12)
        t = np.clip(((xy - p0) * d).sum(1) / seg_len2, 0.0, 1.0)
        foot = p0 + d * t[:, None]
        dist = np.linalg.norm(xy - foot, axis=1)
        ok = dist <= max_dist
        if not ok.any():
            return []
        out = []
        for lane in np.unique(lane_c[ok]):
            m = np.flatnonzero(ok & (lane_c == lane))
            k = m[np.argmin(dist[m])]
            s = float(self.s_of_sample[i0[k]] + t[k] * np.sqrt(seg_len2[k]))
            normal = np.array([-d[k, 1], d[k, 0]]) / np.sqrt(seg_len2[k])
            out.append((int(lane), s, float(np.dot(xy - foot[k], normal)), float(dist[k])))
        return out
