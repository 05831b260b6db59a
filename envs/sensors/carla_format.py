"""CARLA camera output formats: encode rendered arrays, decode camera data.

* ``sensor.camera.rgb``: H×W×4 uint8 BGRA.
* ``sensor.camera.depth``: H×W×4 uint8 BGRA carrying planar depth
  ``d_m = 1000 · (R + 256·G + 65536·B) / (256³ − 1)``; 1000 m at the far
  plane and for sky. Quantum 1000 / (2²⁴ − 1) ≈ 0.06 mm. Decoding multiplies
  the 24-bit code (exact in float32) by the float32 constant
  :data:`DEPTH_METRES_PER_CODE`: one float32 product, the same in the agent, the
  dataset and the tests (this module is the one home of the codec).
* ``sensor.camera.semantic_segmentation``: H×W×4 uint8 BGRA with the tag in
  the red channel (index 2), as CARLA's raw output.

Encoders and the (H, W, 4) depth decoder are njit (one pass, no temporaries);
other decoders are vectorised numpy.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from letfuser_bench.envs.world.semantics import colorize

__all__ = [
    "DEPTH_FAR_M",
    "DEPTH_SCALE",
    "DEPTH_METRES_PER_CODE",
    "encode_depth",
    "decode_depth",
    "encode_semantic",
    "decode_semantic",
    "bgra_to_rgb",
    "rgb_to_bgra",
    "semantic_palette_bgra",
]

DEPTH_FAR_M: float = 1000.0
DEPTH_SCALE: int = 256**3 - 1
#: Metres per depth code, float32 (the decoder's one multiplier).
DEPTH_METRES_PER_CODE: np.float32 = np.float32(DEPTH_FAR_M / DEPTH_SCALE)


@njit(cache=True)
def _encode_depth(depth, out32):
    """Planar depth [m] → packed little-endian BGRA words (B = high byte of the 24-bit code, R = low)."""
    h, w = depth.shape
    k = DEPTH_SCALE / DEPTH_FAR_M
    for j in range(h):
        for i in range(w):
            d = depth[j, i]
            if not d > 0.0:  # negative or NaN -> 0
                d = 0.0
            elif d > DEPTH_FAR_M:
                d = DEPTH_FAR_M
            v = np.uint32(d * k + 0.5)
            out32[j, i] = (v >> np.uint32(16)) | (v & np.uint32(0xFF00)) | ((v & np.uint32(0xFF)) << np.uint32(16)) \
                | np.uint32(0xFF000000)


@njit(cache=True)
def _decode_depth(bgra, k, out):
    """BGRA(/BGR) bytes → float32 metres: ``float32(code) · k`` with ``k`` float32."""
    h, w = out.shape
    for j in range(h):
        for i in range(w):
            code = np.int64(bgra[j, i, 2]) + 256 * np.int64(bgra[j, i, 1]) + 65536 * np.int64(bgra[j, i, 0])
            out[j, i] = np.float32(code) * k


@njit(cache=True)
def _encode_semantic(tags, out):
    h, w = tags.shape
    for j in range(h):
        for i in range(w):
            out[j, i, 0] = 0
            out[j, i, 1] = 0
            out[j, i, 2] = tags[j, i]
            out[j, i, 3] = 255


def encode_depth(depth_m: np.ndarray) -> np.ndarray:
    """(H, W) planar depth [m] → (H, W, 4) uint8 BGRA in CARLA's depth encoding.

    Values are clipped to [0, 1000] m (NaN → 0) and rounded to the nearest code.
    """
    depth_m = np.ascontiguousarray(depth_m)
    if depth_m.ndim != 2:
        raise ValueError(f"depth must be (H, W), got shape {depth_m.shape}")
    out = np.empty(depth_m.shape + (4,), np.uint8)
    if depth_m.dtype not in (np.float32, np.float64):
        depth_m = depth_m.astype(np.float64)
    _encode_depth(depth_m, out.view(np.uint32).reshape(depth_m.shape))
    return out


def decode_depth(bgra: np.ndarray) -> np.ndarray:
    """(..., ≥3) uint8 BGRA (or BGR) CARLA depth image → (...) float32 planar depth [m]."""
    bgra = np.asarray(bgra)
    if bgra.dtype != np.uint8 or bgra.shape[-1] < 3:
        raise ValueError(f"expected uint8 BGRA/BGR image, got {bgra.dtype} {bgra.shape}")
    if bgra.ndim == 3:
        out = np.empty(bgra.shape[:2], np.float32)
        _decode_depth(bgra, DEPTH_METRES_PER_CODE, out)
        return out
    code = (bgra[..., 2].astype(np.int64) + 256 * bgra[..., 1].astype(np.int64)
            + 65536 * bgra[..., 0].astype(np.int64))
    out = code.astype(np.float32)
    out *= DEPTH_METRES_PER_CODE
    return out


def encode_semantic(tags: np.ndarray) -> np.ndarray:
    """(H, W) uint8 tags → (H, W, 4) uint8 BGRA with the tag in R (CARLA raw)."""
    tags = np.ascontiguousarray(tags, np.uint8)
    if tags.ndim != 2:
        raise ValueError(f"tags must be (H, W), got shape {tags.shape}")
    out = np.empty(tags.shape + (4,), np.uint8)
    _encode_semantic(tags, out)
    return out


def decode_semantic(bgra: np.ndarray) -> np.ndarray:
    """(..., ≥3) uint8 BGRA CARLA semantic image → (...) uint8 tags (red channel)."""
    bgra = np.asarray(bgra)
    if bgra.dtype != np.uint8 or bgra.shape[-1] < 3:
        raise ValueError(f"expected uint8 BGRA/BGR image, got {bgra.dtype} {bgra.shape}")
    return bgra[..., 2].copy()


def bgra_to_rgb(bgra: np.ndarray) -> np.ndarray:
    """(..., 4) BGRA (or (..., 3) BGR) uint8 → (..., 3) RGB uint8 (a copy)."""
    bgra = np.asarray(bgra)
    return np.ascontiguousarray(bgra[..., 2::-1])


def rgb_to_bgra(rgb: np.ndarray) -> np.ndarray:
    """(..., 3) RGB uint8 → (..., 4) BGRA uint8 with alpha 255."""
    rgb = np.asarray(rgb, np.uint8)
    out = np.empty(rgb.shape[:-1] + (4,), np.uint8)
    out[..., :3] = rgb[..., ::-1]
    out[..., 3] = 255
    return out


def semantic_palette_bgra(tags: np.ndarray) -> np.ndarray:
    """(H, W) tags → (H, W, 4) BGRA picture in the CityScapes-style palette (CARLA's converter)."""
    return rgb_to_bgra(colorize(np.asarray(tags)))
