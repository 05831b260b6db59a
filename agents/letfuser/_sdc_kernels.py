"""Numba kernels for the semantic depth cloud: one pass over the pixels that
takes the per-pixel class (argmax over the scores, or given labels) and sets
the SDC cells. Single-threaded on purpose: no second thread pool beside
torch's, and safe in forked workers.

They compute exactly what :class:`letfuser_bench.agents.letfuser.sdc.SemanticDepthCloud`'s
torch path computes (float32 arithmetic, round-half-to-even, first maximum on
ties); tests check the two agree. Importing this module needs numba.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _scatter_row(
    depth_row, cls_row, b, h_max, lateral, half_wide, col_scale, row_scale, col_max, crop_w, base, table, out
):  # pragma: no cover - compiled
    """Set ``out[b, target, cls] = 1`` for every valid pixel of one image row (``h_max`` = H − 1)."""
    n_out = out.shape[1]
    k_slots = table.shape[0]
    for u in range(depth_row.shape[0]):
        d = depth_row[u]
        col = np.rint((d * lateral[u] + half_wide[u]) * col_scale[u])
        row = np.rint(h_max - d * row_scale[u])
        if not (col >= 0 and col <= col_max[u] and row >= 0 and row <= h_max):
            continue  # also NaN / inf
        local = base[u] + np.int64(row) * crop_w[u] + np.int64(col)
        c = cls_row[u]
        for k in range(k_slots):
            t = table[k, local]
            if t < n_out:
                out[b, t, c] = 1.0


@njit(cache=True, nogil=True)
def sdc_from_labels(
    depth, labels, lateral, half_wide, col_scale, row_scale, col_max, crop_w, base, table, out
):  # pragma: no cover - compiled
    """``depth`` (B, H, W) float32, ``labels`` (B, H, W) int64 → ``out`` (B, H·W, C) float32 (zeroed)."""
    n_b, n_h, _ = depth.shape
    for bh in range(n_b * n_h):
        b = bh // n_h
        r = bh - b * n_h
        _scatter_row(depth[b, r], labels[b, r], b, np.float32(n_h - 1), lateral, half_wide, col_scale, row_scale,
                     col_max, crop_w, base, table, out)


@njit(cache=True, nogil=True)
def sdc_from_scores(
    depth, scores, lateral, half_wide, col_scale, row_scale, col_max, crop_w, base, table, out
):  # pragma: no cover - compiled
    """As :func:`sdc_from_labels` with the class = argmax over ``scores`` (B, C, H, W)
    (first maximum on ties). The running maximum goes plane by plane along image
    rows, which vectorises; NCHW-contiguous scores are the fast case."""
    n_b, n_c, n_h, n_w = scores.shape
    best = np.empty(n_w, np.float32)
    cls = np.zeros(n_w, np.int64)
    for bh in range(n_b * n_h):
        b = bh // n_h
        r = bh - b * n_h
        best[:] = scores[b, 0, r]
        cls[:] = 0
        for c in range(1, n_c):
            plane = scores[b, c, r]
            for u in range(n_w):
                if plane[u] > best[u]:
                    best[u] = plane[u]
                    cls[u] = c
        _scatter_row(depth[b, r], cls, b, np.float32(n_h - 1), lateral, half_wide, col_scale, row_scale, col_max,
                     crop_w, base, table, out)
