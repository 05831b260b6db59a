"""A compiled, vectorised view of every lane of a town.

Every lane (street lanes, junction connectors, ramps, curved highway lanes) is
resampled once into a polyline with uniform arc-length spacing ``ds`` [m], so
that pose look-ups for thousands of (lane, s, lateral) queries are a couple of
array gathers, and nearest-lane queries go through a spatial hash of the
samples instead of scanning the network.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["LaneTable", "LaneInfo", "resample_polyline"]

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
        self.ds = float(ds)
        self.infos = infos
        self.n = len(polylines)
        samples = [resample_polyline(p, ds) for p in polylines]
        counts = np.array([len(p) for p in samples])
        self.offset = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
        self.count = counts.astype(np.int64)
        self.points = np.concatenate(samples)
        seg = [np.linalg.norm(np.diff(p, axis=0), axis=1) for p in samples]
        self.length = np.array([s.sum() for s in seg])
        # heading of each sample: direction of the segment it starts (last sample: previous)
        heads = []
        for p in samples:
            d = np.diff(p, axis=0)
            h = np.arctan2(d[:, 1], d[:, 0])
            heads.append(np.concatenate([h, h[-1:]]))
        self.heading_samples = np.concatenate(heads)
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
    def _interp(self, lane: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        lane = np.asarray(lane, np.int64)
        s = np.clip(np.asarray(s, np.float64), 0.0, self.length[lane])
        k = np.minimum((s / self.ds).astype(np.int64), self.count[lane] - 2)
        k = np.maximum(k, 0)
        i0 = self.offset[lane] + k
        s0 = k * self.ds
        seg_len = np.where(k == self.count[lane] - 2, self.length[lane] - s0, self.ds)
        t = np.clip((s - s0) / np.maximum(seg_len, 1e-9), 0.0, 1.0)
        p0 = self.points[i0]
        p1 = self.points[i0 + 1]
        pos = p0 + (p1 - p0) * t[..., None]
        heading = self.heading_samples[i0]
        return pos, heading, t

    def position(self, lane: np.ndarray, s: np.ndarray, lateral: np.ndarray | float = 0.0) -> np.ndarray:
        """World positions (..., 2) [m] at arc length ``s`` [m] and lateral offset [m]
        (positive to the right of the driving direction)."""
        pos, h, _ = self._interp(lane, s)
        lateral = np.asarray(lateral, np.float64)
        return pos + np.stack([-np.sin(h), np.cos(h)], -1) * lateral[..., None]

    def heading(self, lane: np.ndarray, s: np.ndarray) -> np.ndarray:
        """Lane heading [rad] at arc length ``s`` [m]."""
        return self._interp(lane, s)[1]

    def pose(self, lane: np.ndarray, s: np.ndarray, lateral: np.ndarray | float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """``(position (..., 2), heading (...))`` in one gather."""
        pos, h, _ = self._interp(lane, s)
        lateral = np.asarray(lateral, np.float64)
        return pos + np.stack([-np.sin(h), np.cos(h)], -1) * lateral[..., None], h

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
