"""Semantic depth cloud (SDC): a bird's-eye multi-hot class map from the depth
strip and per-pixel classes, vectorised (one scatter per call).

For each camera crop (width ``W``: left 224, front 320, right 224; height
``H`` = 160) with planar depth ``d`` [m] and class ``c`` per pixel ``u``:

    x   = d · (u − cx) / fx                     lateral offset [m], right positive
    col = round((x + wide/2) · (W − 1) / wide)
    row = round((H − 1) − d · (H − 1) / ahead)
    sdc_local[c, row, col] = 1                   points outside are dropped

The local maps are pasted at the top centre of a ``2H × 768`` canvas whose
centre is the ego, the side maps rotated about it (left counter-clockwise by
``θ``, right clockwise; nearest sampling with torchvision ``rotate``'s geometry:
pixel centres, rotation about ``((Wc−1)/2, (Hc−1)/2)``); the result is the top
half, ``(n_classes, H, 768)``.

Because rotation with nearest sampling is a fixed pixel-to-pixel map, it is
folded at construction into a table from local-map pixels to output pixels;
a call is then one index computation and scatter (no loop over pixels in
Python: a numba kernel, or torch ops).
"""
from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

from .config import SDCConfig

try:  # the fast path; the torch implementation below is the reference and the fallback
    from . import _sdc_kernels as _kernels
except ImportError:  # pragma: no cover - numba missing
    _kernels = None


def rotation_source_index(height: int, width: int, angle_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Nearest-neighbour source pixel of every output pixel when an image is
    rotated by ``angle_deg`` counter-clockwise about its centre.

    Same geometry as ``torchvision.transforms.functional.rotate`` (nearest,
    zero fill). Returns ``(rows, cols)`` int arrays of shape ``(height, width)``;
    out-of-image sources are ``-1``.
    """
    a = math.radians(angle_deg)
    cy, cx = (height - 1) / 2.0, (width - 1) / 2.0
    yo, xo = np.meshgrid(np.arange(height) - cy, np.arange(width) - cx, indexing="ij")
    xi = math.cos(a) * xo - math.sin(a) * yo + cx
    yi = math.sin(a) * xo + math.cos(a) * yo + cy
    ci = np.rint(xi).astype(np.int64)
    ri = np.rint(yi).astype(np.int64)
    bad = (ci < 0) | (ci >= width) | (ri < 0) | (ri >= height)
    ci[bad] = -1
    ri[bad] = -1
    return ri, ci


def channel_argmax(x: torch.Tensor) -> torch.Tensor:
    """``x.argmax(1)`` for ``(B, C, H, W)``, first maximum on ties, as int64.

    A loop over the C channel planes (not over pixels): on CPU this is several
    times faster than the strided reduction ``torch.argmax(dim=1)``.
    """
    x = x.detach()
    best = x[:, 0].clone()
    idx = torch.zeros_like(best)
    gt = torch.empty_like(best)
    for c in range(1, x.shape[1]):
        plane = x[:, c]
        torch.gt(plane, best, out=gt)
        torch.maximum(best, plane, out=best)
        idx.addcmul_(gt, c - idx)  # idx = c where plane > best
    return idx.long()


class SemanticDepthCloud(nn.Module):
    """Builds the SDC ``(B, n_classes, H, 768)`` from depth and classes.

    ``forward(depth, labels)``: ``depth`` ``(B, 1, H, 768)`` or ``(B, H, 768)``
    planar depth [m]; ``labels`` ``(B, H, 768)`` int class ids in
    ``[0, n_classes)``. ``from_scores(depth, scores)`` takes the class as the
    argmax of ``scores`` ``(B, n_classes, H, 768)`` (first maximum on ties).
    Output values are 0 or 1 (float32), in channels-last memory; no gradient.
    ``backend``: "numba" (fused one-pass kernel), "torch" (reference ops, any
    device) or "auto" (numba when available and the tensors are on the CPU).
    """

    def __init__(
        self, cfg: SDCConfig, n_classes: int, height: int = 160, width: int = 768, backend: str = "auto"
    ) -> None:
        super().__init__()
        if backend not in ("auto", "numba", "torch"):
            raise ValueError(f"backend must be 'auto', 'numba' or 'torch', not {backend!r}")
        if backend == "numba" and _kernels is None:
            raise ImportError("the numba SDC backend needs numba")
        self.backend = backend
        self.cfg = cfg
        self.n_classes = n_classes
        self.height = height
        self.width = width
        side = cfg.side_crop_width
        front = cfg.camera_width
        if 2 * side + front != width:
            raise ValueError(f"strip width {width} != 2·{side} + {front}")
        fx = cfg.focal_length
        theta = cfg.side_rotation_deg
        # (name, strip start, crop width, crop offset in the camera image, coverage, rotations)
        if cfg.two_step_rotation:
            left_rot, right_rot = [2 * theta, -theta], [-theta]
        else:
            left_rot, right_rot = [theta], [-theta]
        cameras = [("front", side, front, 0, cfg.front_coverage, [])]
        if cfg.side_maps:
            cameras += [
                ("left", 0, side, cfg.camera_width - side, cfg.side_coverage, left_rot),
                ("right", side + front, side, 0, cfg.side_coverage, right_rot),
            ]
        lateral = np.zeros(width, np.float32)  # (u - cx) / fx per strip column
        half_wide = np.zeros(width, np.float32)
        col_scale = np.zeros(width, np.float32)
        row_scale = np.zeros(width, np.float32)
        crop_w = np.zeros(width, np.int64)  # 0 → column not used
        base = np.zeros(width, np.int64)
        tables: list[np.ndarray] = []
        n_local = 0
        for _name, start, w, crop_off, (ahead, wide), rotations in cameras:
            u = np.arange(w, dtype=np.float64)
            cx = cfg.camera_width / 2.0 - crop_off if cfg.principal_point == "camera" else w / 2.0
            sl = slice(start, start + w)
            lateral[sl] = (u - cx) / fx
            half_wide[sl] = wide / 2.0
            col_scale[sl] = (w - 1) / wide
            row_scale[sl] = (height - 1) / ahead
            crop_w[sl] = w
            base[sl] = n_local
            tables.append(self._local_to_output(w, rotations))
            n_local += height * w
        k = max(t.shape[1] for t in tables)
        n_out = height * width
        table = np.full((n_local + 1, k), n_out, np.int64)  # last row: invalid points
        row0 = 0
        for t in tables:
            table[row0 : row0 + t.shape[0], : t.shape[1]] = t
            row0 += t.shape[0]
        self.register_buffer("lateral", torch.from_numpy(lateral), persistent=False)
        self.register_buffer("half_wide", torch.from_numpy(half_wide), persistent=False)
        self.register_buffer("col_scale", torch.from_numpy(col_scale), persistent=False)
        self.register_buffer("row_scale", torch.from_numpy(row_scale), persistent=False)
        self.register_buffer("col_max", torch.from_numpy(crop_w.astype(np.float32) - 1), persistent=False)
        self.register_buffer("crop_w", torch.from_numpy(crop_w.astype(np.int32)), persistent=False)
        self.register_buffer("base", torch.from_numpy(base.astype(np.int32)), persistent=False)
        # one contiguous int32 column per output slot (a local pixel feeds up to K output pixels)
        self.register_buffer("table", torch.from_numpy(np.ascontiguousarray(table.T.astype(np.int32))),
                             persistent=False)
        self.invalid_row = n_local

    def _local_to_output(self, w: int, rotations: list[float]) -> np.ndarray:
        """Table ``(H·w, K)``: output pixels (flat in ``H × 768``) fed by each
        local-map pixel after pasting and the rotations; padded with ``H·768``."""
        h, wc = self.height, self.width
        hc = 2 * h
        n_out = h * wc
        # output pixels are the top half of the canvas
        r, c = np.meshgrid(np.arange(h), np.arange(wc), indexing="ij")
        r, c = r.ravel(), c.ravel()
        ok = np.ones(r.shape, bool)
        for angle in reversed(rotations):  # gather through the last rotation first
            src_r, src_c = rotation_source_index(hc, wc, angle)
            rs, cs = np.clip(r, 0, hc - 1), np.clip(c, 0, wc - 1)
            r = np.where(ok, src_r[rs, cs], -1)
            c = np.where(ok, src_c[rs, cs], -1)
            ok &= r >= 0
        off = (wc - w) // 2
        lc = c - off
        ok &= (r >= 0) & (r < h) & (lc >= 0) & (lc < w)
        local = np.where(ok, r * w + lc, -1)
        out_idx = np.arange(n_out)[ok]
        local = local[ok]
        order = np.argsort(local, kind="stable")
        local, out_idx = local[order], out_idx[order]
        counts = np.bincount(local, minlength=h * w)
        k = max(1, int(counts.max()) if counts.size else 1)
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
        slot = np.arange(local.size) - starts[local]
        table = np.full((h * w, k), n_out, np.int64)
        table[local, slot] = out_idx
        return table

    def _use_numba(self, *tensors: torch.Tensor) -> bool:
        if self.backend == "torch" or _kernels is None:
            return False
        return all(t.device.type == "cpu" for t in tensors)

    def _kernel_args(self) -> tuple[np.ndarray, ...]:
        return tuple(t.numpy() for t in (
            self.lateral, self.half_wide, self.col_scale, self.row_scale, self.col_max, self.crop_w, self.base,
            self.table,
        ))

    def _check(self, depth: torch.Tensor, other: torch.Tensor, what: str) -> torch.Tensor:
        if depth.dim() == 4:
            depth = depth[:, 0]
        if tuple(depth.shape[1:]) != (self.height, self.width) or tuple(other.shape[-2:]) != (self.height, self.width):
            raise ValueError(f"SDC expects depth and {what} of spatial shape ({self.height}, {self.width})")
        return depth

    def _empty(self, b: int, device: torch.device) -> torch.Tensor:
        return torch.zeros(b, self.height * self.width, self.n_classes, dtype=torch.float32, device=device)

    def _as_nchw(self, out: torch.Tensor) -> torch.Tensor:
        """``(B, H·W, C)`` storage → ``(B, C, H, W)`` view (channels-last memory)."""
        return out.view(out.shape[0], self.height, self.width, self.n_classes).permute(0, 3, 1, 2)

    @torch.no_grad()
    def forward(self, depth: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
        """SDC from depth ``(B, [1,] H, W)`` [m] and class labels ``(B, H, W)`` (ints)."""
        depth = self._check(depth, labels, "labels")
        if labels.shape != depth.shape:
            raise ValueError("labels must have shape (B, H, W) like the depth")
        if self._use_numba(depth, labels):
            out = self._empty(depth.shape[0], depth.device)
            _kernels.sdc_from_labels(
                depth.detach().float().contiguous().numpy(), labels.detach().long().contiguous().numpy(),
                *self._kernel_args(), out.numpy(),
            )
            return self._as_nchw(out)
        return self._forward_torch(depth, labels)

    @torch.no_grad()
    def from_scores(self, depth: torch.Tensor, scores: torch.Tensor) -> torch.Tensor:
        """SDC from depth and per-class scores ``(B, C, H, W)``; the class is the argmax."""
        depth = self._check(depth, scores, "scores")
        if self._use_numba(depth, scores):
            out = self._empty(depth.shape[0], depth.device)
            _kernels.sdc_from_scores(
                depth.detach().float().contiguous().numpy(), scores.detach().float().contiguous().numpy(),
                *self._kernel_args(), out.numpy(),
            )
            return self._as_nchw(out)
        return self._forward_torch(depth, channel_argmax(scores))

    def _forward_torch(self, depth: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
        """Reference implementation with torch ops (any device)."""
        b = depth.shape[0]
        d = depth.float()
        col = torch.round((d * self.lateral + self.half_wide) * self.col_scale)
        row = torch.round((self.height - 1) - d * self.row_scale)
        valid = (col >= 0) & (col <= self.col_max) & (row >= 0) & (row <= self.height - 1)  # NaN → False
        col = col.nan_to_num_(0.0, 0.0, 0.0).clamp_(0, self.width).int()
        row = row.nan_to_num_(0.0, 0.0, 0.0).clamp_(0, self.height).int()
        local = self.base + row * self.crop_w + col
        local = ((local - self.invalid_row) * valid + self.invalid_row).view(-1)  # invalid → all-dropped row
        # channels-last scatter target (B, P + 1, C): slot P of each sample is the drop bin
        n_out = self.height * self.width
        c = self.n_classes
        plane = (torch.arange(b, dtype=torch.int32, device=d.device).view(b, 1, 1) * ((n_out + 1) * c)
                 + labels.int()).view(-1)
        out = torch.zeros(b * (n_out + 1) * c, dtype=torch.float32, device=d.device)
        for column in self.table:
            target = column.index_select(0, local)
            out.index_fill_(0, (target * c + plane).long(), 1.0)
        out = out.view(b, n_out + 1, c)[:, :n_out]
        return out.reshape(b, self.height, self.width, c).permute(0, 3, 1, 2)
