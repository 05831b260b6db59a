"""Collision shapes and checks: oriented boxes, separating-axis tests, sweep-and-prune.

World geometry (a layer below the actors): the town's static footprints
(:mod:`letfuser_bench.envs.world.scenery`) and the actors' footprints
(:mod:`letfuser_bench.envs.actors`) are both built from it;
:mod:`letfuser_bench.envs.actors.collision` re-exports it.

Every actor and static object has a footprint (an oriented rectangle) and a
class: pedestrian, vehicle (cars, vans, trucks, cyclists) or layout (anything
static). Pair searches sort by x and only test boxes whose x-extents overlap, so
cost grows with the number of actors near each other, not with N².
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from letfuser_bench.envs.world.geometry import box_corners_2d

__all__ = ["CollisionClass", "Footprints", "boxes_overlap", "overlapping_pairs", "separation_vector",
           "StaticFootprints"]


class CollisionClass(IntEnum):
    """What was hit, as the leaderboard classifies collisions."""

    PEDESTRIAN = 0
    VEHICLE = 1
    LAYOUT = 2


@dataclass
class Footprints:
    """Oriented rectangles (struct of arrays): centre (N, 2) [m], length, width [m], yaw [rad],
    class (N,), and an id per box (actor uid or static object id)."""

    center: np.ndarray
    length: np.ndarray
    width: np.ndarray
    yaw: np.ndarray
    cls: np.ndarray
    ids: np.ndarray

    def __len__(self) -> int:
        return int(self.center.shape[0])

    def corners(self) -> np.ndarray:
        return box_corners_2d(self.center, self.length, self.width, self.yaw)

    @staticmethod
    def concat(items: list[Footprints]) -> Footprints:
        items = [f for f in items if len(f)]
        if not items:
            z = np.zeros(0)
            return Footprints(np.zeros((0, 2)), z, z, z, np.zeros(0, np.int8), np.zeros(0, np.int64))
        return Footprints(*(np.concatenate([getattr(f, k) for f in items]) for k in
                            ("center", "length", "width", "yaw", "cls", "ids")))


def _axes(corners: np.ndarray) -> np.ndarray:
    e1 = corners[:, 1] - corners[:, 0]
    e2 = corners[:, 3] - corners[:, 0]
    ax = np.stack([e1, e2], 1)
    return ax / np.maximum(np.linalg.norm(ax, axis=2, keepdims=True), 1e-12)


def boxes_overlap(ca: np.ndarray, cb: np.ndarray) -> np.ndarray:
    """Separating-axis test for pairs of rectangles given by corners (N, 4, 2) → (N,) bool."""
    axes = np.concatenate([_axes(ca), _axes(cb)], 1)  # (N, 4, 2)
    pa = np.einsum("nkd,nad->nka", ca, axes)  # (N, 4 corners, 4 axes)
    pb = np.einsum("nkd,nad->nka", cb, axes)
    sep = (pa.max(1) < pb.min(1)) | (pb.max(1) < pa.min(1))
    return ~sep.any(1)


def separation_vector(ca: np.ndarray, cb: np.ndarray) -> np.ndarray:
    """Minimum translation (2,) [m] that moves rectangle ``ca`` (4, 2) out of ``cb`` (4, 2)."""
    axes = np.concatenate([_axes(ca[None])[0], _axes(cb[None])[0]])
    best, vec = np.inf, np.zeros(2)
    for ax in axes:
        pa, pb = ca @ ax, cb @ ax
        overlap = min(pa.max(), pb.max()) - max(pa.min(), pb.min())
        if overlap <= 0:
            return np.zeros(2)
        if overlap < best:
            best = overlap
            sign = 1.0 if ca.mean(0) @ ax >= cb.mean(0) @ ax else -1.0
            vec = ax * overlap * sign
    return vec


def overlapping_pairs(fp: Footprints, margin: float = 0.0) -> np.ndarray:
    """All index pairs (K, 2), i < j, of overlapping footprints (sweep-and-prune on x)."""
    n = len(fp)
    if n < 2:
        return np.zeros((0, 2), np.int64)
    r = 0.5 * np.hypot(fp.length, fp.width) + margin
    lo = fp.center[:, 0] - r
    order = np.argsort(lo, kind="stable")
    lo_s = lo[order]
    hi_s = (fp.center[:, 0] + r)[order]
    end = np.searchsorted(lo_s, hi_s, side="right")
    counts = np.maximum(end - np.arange(n) - 1, 0)
    if counts.sum() == 0:
        return np.zeros((0, 2), np.int64)
    i = np.repeat(np.arange(n), counts)
    start = np.repeat(np.arange(n) + 1, counts)
    within = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    j = start + within
    a, b = order[i], order[j]
    close = np.hypot(*(fp.center[a] - fp.center[b]).T) <= r[a] + r[b]
    a, b = a[close], b[close]
    if a.size == 0:
        return np.zeros((0, 2), np.int64)
    c = fp.corners()
    hit = boxes_overlap(c[a], c[b])
    pairs = np.stack([np.minimum(a[hit], b[hit]), np.maximum(a[hit], b[hit])], 1)
    return pairs


class StaticFootprints:
    """Static collision footprints of a town in a uniform grid for O(1) local queries.

    Args:
        footprints: all static boxes (class LAYOUT).
        cell: grid cell size [m].
    """

    def __init__(self, footprints: Footprints, cell: float = 25.0) -> None:
        self.fp = footprints
        self.cell = cell
        self._corners = footprints.corners() if len(footprints) else np.zeros((0, 4, 2))
        self._buckets: dict[tuple[int, int], list[int]] = {}
        for k in range(len(footprints)):
            lo = np.floor(self._corners[k].min(0) / cell).astype(int)
            hi = np.floor(self._corners[k].max(0) / cell).astype(int)
            for i in range(lo[0], hi[0] + 1):
                for j in range(lo[1], hi[1] + 1):
                    self._buckets.setdefault((i, j), []).append(k)

    def near(self, xy: np.ndarray) -> np.ndarray:
        """Indices of static boxes in the cell of ``xy`` and its neighbours."""
        i, j = np.floor(np.asarray(xy) / self.cell).astype(int)
        out: list[int] = []
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                out.extend(self._buckets.get((i + di, j + dj), ()))
        return np.unique(np.array(out, np.int64))

    def hits(self, corners: np.ndarray) -> np.ndarray:
        """Indices of static boxes overlapping one rectangle given by corners (4, 2)."""
        cand = self.near(corners.mean(0))
        if cand.size == 0:
            return cand
        ok = boxes_overlap(np.repeat(corners[None], cand.size, 0), self._corners[cand])
        return cand[ok]
