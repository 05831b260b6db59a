"""Numba kernels of the segmentation loss (BCE + Dice against one-hot labels): one pass over
the (B, C, H, W) scores for the forward sums and one for the gradient, where the torch ops of
:class:`letfuser_bench.training.losses._SegmentationLoss` take ten. At 20 × 23 × 160 × 768 scores per
``lite`` training batch that loss was about 45 % of a training step on 2 CPU cores.

The kernels release the GIL and work on disjoint row ranges (a row = one class map of one
frame), run from a few Python threads (no thread pool of numba's own beside torch's, and
nothing to break in forked data-loader workers). Each row's sums are taken in one fixed order
in float64 and the rows are added in a fixed order, so the results do not depend on the
number of threads. Importing this module needs numba.
"""
from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

__all__ = ["row_sums", "row_gradients", "segmentation_sums", "segmentation_class_sums", "segmentation_gradient"]


@njit(cache=True, nogil=True, inline="always")
def _clamp(x, lo, hi):  # pragma: no cover - compiled
    """``x`` held to [lo, hi] (a NaN passes through, as torch's clamp lets it)."""
    return lo if x < lo else (hi if x > hi else x)


@njit(cache=True, nogil=True, error_model="numpy")
def row_sums(scores, labels, n_classes, eps, out, r0, r1):  # pragma: no cover - compiled
    """For rows ``r0 ≤ r < r1`` of ``scores`` (B·C, N) float32, row r = class ``r % C`` of frame
    ``r // C``, with ``labels`` (B, N) clamped to [0, C − 1] and every score clamped to
    [eps, 1 − eps] (x): ``out[0, r]`` = Σ log(x) over the class's pixels + Σ log(1 − x) over the
    others, ``out[1, r]`` = Σ x, ``out[2, r]`` = Σ x over the class's pixels (float64)."""
    lo = np.float32(eps)
    hi = np.float32(1.0 - eps)
    top = n_classes - 1
    for r in range(r0, r1):
        b, c = divmod(r, n_classes)
        row, lab = scores[r], labels[b]
        s_log = 0.0
        s_all = 0.0
        s_true = 0.0
        for i in range(row.shape[0]):
            x = _clamp(row[i], lo, hi)
            k = _clamp(lab[i], 0, top)
            xd = np.float64(x)
            if k == c:
                s_log += math.log(xd)
                s_true += xd
            else:
                s_log += math.log(1.0 - xd)
            s_all += xd
        out[0, r] = s_log
        out[1, r] = s_all
        out[2, r] = s_true


@njit(cache=True, nogil=True, error_model="numpy")
def row_gradients(scores, labels, n_classes, eps, inv_n, common, true_extra, scale, grad,
                  r0, r1):  # pragma: no cover - compiled
    """∂(BCE mean + 1 − Dice)/∂score × ``scale`` for rows ``r0 ≤ r < r1`` (layout as
    :func:`row_sums`), in float32: ``inv_n / (1 − x) + common[c]`` off the class,
    ``−inv_n / x + common[c] + true_extra[c]`` on it (``common``, ``true_extra``: (C,) float64,
    the Dice terms of class c), 0 where the clamp holds the score
    (|score − 0.5| > 0.5 − eps; NaN where the score is NaN, as on the torch path)."""
    lo = np.float32(eps)
    hi = np.float32(1.0 - eps)
    half = np.float32(0.5)
    edge = np.float32(0.5 - eps)
    one = np.float32(1.0)
    zero = np.float32(0.0)
    f_inv = np.float32(inv_n)
    f_scale = np.float32(scale)
    top = n_classes - 1
    for r in range(r0, r1):
        b, c = divmod(r, n_classes)
        row, lab, out = scores[r], labels[b], grad[r]
        f_off = np.float32(common[c])
        f_on = np.float32(common[c] + true_extra[c])
        for i in range(row.shape[0]):
            x = row[i]
            inside = not (abs(x - half) > edge)  # as the torch path's mask: a NaN score keeps its NaN
            xc = _clamp(x, lo, hi)
            on = _clamp(lab[i], 0, top) == c
            d = xc if on else one - xc
            s = -f_inv if on else f_inv
            v = (s / d + (f_on if on else f_off)) * f_scale
            out[i] = v if inside else zero


def _split(rows: int, threads: int) -> list[tuple[int, int]]:
    n = max(1, min(threads, rows))
    edges = [rows * k // n for k in range(n + 1)]
    return [(edges[k], edges[k + 1]) for k in range(n)]


def _run(kernel, rows: int, threads: int, *args) -> None:
    parts = _split(rows, threads)
    if len(parts) == 1:
        kernel(*args, *parts[0])
        return
    with ThreadPoolExecutor(len(parts)) as pool:
        for f in [pool.submit(kernel, *args, r0, r1) for r0, r1 in parts]:
            f.result()


def _row_table(scores: np.ndarray, labels: np.ndarray, eps: float, threads: int) -> np.ndarray:
    b, c = scores.shape[:2]
    flat, lab = scores.reshape(b * c, -1), labels.reshape(b, -1)
    out = np.zeros((3, b * c), np.float64)
    _run(row_sums, b * c, threads, flat, lab, c, eps, out)
    return out


def segmentation_sums(scores: np.ndarray, labels: np.ndarray, eps: float, threads: int) -> tuple[float, float, float]:
    """(Σ log-likelihood terms of the BCE, Σ clamped scores, Σ clamped scores of the true class)
    of ``scores`` (B, C, H, W) float32 against ``labels`` (B, H, W) int64, summed in float64."""
    out = _row_table(scores, labels, eps, threads)
    return float(out[0].sum()), float(out[1].sum()), float(out[2].sum())


def segmentation_class_sums(scores: np.ndarray, labels: np.ndarray, eps: float,
                            threads: int) -> tuple[float, np.ndarray, np.ndarray]:
    """(Σ log-likelihood terms of the BCE, per class Σ clamped scores (C,), per class Σ clamped
    scores over the class's pixels (C,)), summed in float64 (frames added in order)."""
    b, c = scores.shape[:2]
    out = _row_table(scores, labels, eps, threads)
    per_class = out[1:].reshape(2, b, c).sum(axis=1)
    return float(out[0].sum()), per_class[0], per_class[1]


def segmentation_gradient(scores: np.ndarray, labels: np.ndarray, eps: float, inv_n: float,
                          common: float | np.ndarray, true_extra: float | np.ndarray, scale: float, threads: int,
                          grad: np.ndarray) -> None:
    """Write :func:`row_gradients` of every row into ``grad`` (the scores' shape, float32);
    ``common`` and ``true_extra`` are one value for every class or one per class (C,)."""
    b, c = scores.shape[:2]
    common_c = np.ascontiguousarray(np.broadcast_to(np.asarray(common, np.float64), (c,)))
    extra_c = np.ascontiguousarray(np.broadcast_to(np.asarray(true_extra, np.float64), (c,)))
    _run(row_gradients, b * c, threads, scores.reshape(b * c, -1), labels.reshape(b, -1), c, eps, inv_n, common_c,
         extra_c, scale, grad.reshape(b * c, -1))
