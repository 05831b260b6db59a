"""Collision shapes: separating-axis tests and sweep-and-prune against brute force."""
from __future__ import annotations

import numpy as np

from letfuser_bench.envs.actors.collision import (
    CollisionClass,
    Footprints,
    boxes_overlap,
    overlapping_pairs,
    separation_vector,
)
from letfuser_bench.envs.world.geometry import box_corners_2d


def _fp(n: int, rng: np.random.Generator) -> Footprints:
    return Footprints(rng.uniform(0, 60, (n, 2)), rng.uniform(0.5, 8, n), rng.uniform(0.5, 2.5, n),
                      rng.uniform(-np.pi, np.pi, n), np.full(n, CollisionClass.VEHICLE, np.int8), np.arange(n))


def test_sweep_and_prune_equals_brute_force() -> None:
    rng = np.random.default_rng(0)
    fp = _fp(150, rng)
    c = fp.corners()
    i, j = np.triu_indices(len(fp), 1)
    brute = {(int(a), int(b)) for a, b, hit in zip(i, j, boxes_overlap(c[i], c[j])) if hit}
    fast = {tuple(map(int, p)) for p in overlapping_pairs(fp)}
    assert brute and fast == brute


def test_rotated_boxes_and_separation() -> None:
    a = box_corners_2d(np.array([[0.0, 0.0]]), np.array([4.0]), np.array([2.0]), np.array([0.0]))
    b = box_corners_2d(np.array([[3.5, 0.0]]), np.array([4.0]), np.array([2.0]), np.array([np.pi / 4]))
    far = box_corners_2d(np.array([[6.0, 0.0]]), np.array([4.0]), np.array([2.0]), np.array([np.pi / 4]))
    assert boxes_overlap(a, b)[0] and not boxes_overlap(a, far)[0]
    push = separation_vector(a[0], b[0])
    assert push[0] < 0  # pushed away from b
    assert not boxes_overlap(a + push * 1.01, b)[0]
