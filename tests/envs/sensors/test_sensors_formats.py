"""CARLA camera formats and the LeTFuser strip."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.sensors.carla_format import (
    bgra_to_rgb,
    decode_depth,
    decode_semantic,
    encode_depth,
    encode_semantic,
    rgb_to_bgra,
    semantic_palette_bgra,
)
from letfuser_bench.envs.sensors.letfuser_rig import build_strip, depth_strip, rgb_strip, semantic_strip, strip_crop


def test_depth_round_trip_within_a_millimetre():
    rng = np.random.default_rng(0)
    d = np.concatenate([rng.uniform(0.0, 1000.0, 100_000), [0.0, 1e-4, 0.5, 999.9999, 1000.0]])
    d = d.reshape(-1, 5).astype(np.float32)
    back = decode_depth(encode_depth(d))
    assert back.dtype == np.float32 and back.shape == d.shape
    assert np.abs(back.astype(np.float64) - d).max() < 1e-3


def test_depth_encoding_matches_the_carla_formula():
    img = encode_depth(np.array([[1000.0, 0.0, 12.345]], np.float32))
    assert img.shape == (1, 3, 4) and img.dtype == np.uint8
    assert np.all(img[..., 3] == 255)
    b, g, r = (img[0, :, k].astype(np.int64) for k in range(3))
    d = 1000.0 * (r + 256 * g + 65536 * b) / (256**3 - 1)
    np.testing.assert_allclose(d, [1000.0, 0.0, 12.345], atol=1e-4)
    assert tuple(img[0, 0, :3]) == (255, 255, 255)  # far plane / sky


def test_depth_encoding_clips_out_of_range():
    back = decode_depth(encode_depth(np.array([[-5.0, np.nan, 5000.0]])))
    np.testing.assert_allclose(back, [[0.0, 0.0, 1000.0]])


def test_semantic_tag_in_the_red_channel():
    tags = np.arange(23, dtype=np.uint8).reshape(1, 23)
    img = encode_semantic(tags)
    assert np.all(img[..., 2] == tags) and np.all(img[..., 0] == 0) and np.all(img[..., 3] == 255)
    np.testing.assert_array_equal(decode_semantic(img), tags)
    pal = semantic_palette_bgra(tags)
    assert tuple(pal[0, 7, :3]) == (128, 64, 128)[::-1]  # road, BGR


def test_bgra_rgb_helpers():
    rgb = np.array([[[10, 20, 30]]], np.uint8)
    bgra = rgb_to_bgra(rgb)
    assert tuple(bgra[0, 0]) == (30, 20, 10, 255)
    np.testing.assert_array_equal(bgra_to_rgb(bgra), rgb)


def test_decoders_reject_wrong_inputs():
    with pytest.raises(ValueError):
        decode_depth(np.zeros((4, 4), np.float32))
    with pytest.raises(ValueError):
        encode_depth(np.zeros((4, 4, 4), np.float32))


def _cams(kind: str):
    rng = np.random.default_rng(1)
    if kind == "bgra":
        return [rng.integers(0, 256, (160, 320, 4), dtype=np.uint8) for _ in range(3)]
    if kind == "depth":
        return [rng.uniform(0, 1000, (160, 320)).astype(np.float32) for _ in range(3)]
    return [rng.integers(0, 23, (160, 320), dtype=np.uint8) for _ in range(3)]


def test_rgb_strip_crops_as_the_paper():
    left, front, right = _cams("bgra")
    s = rgb_strip(left, front, right)
    assert s.shape == (160, 768, 3) and s.dtype == np.uint8
    assert strip_crop() == 96
    np.testing.assert_array_equal(s[:, :224], left[:, 96:, 2::-1])
    np.testing.assert_array_equal(s[:, 224:544], front[:, :, 2::-1])
    np.testing.assert_array_equal(s[:, 544:], right[:, :224, 2::-1])
    # raw RGB arrays are taken as they are
    raw = [c[:, :, 2::-1].copy() for c in (left, front, right)]
    np.testing.assert_array_equal(rgb_strip(*raw), s)


def test_depth_strip_from_encoded_or_metres():
    metres = _cams("depth")
    s = depth_strip(*metres)
    assert s.shape == (160, 768) and s.dtype == np.float32
    np.testing.assert_array_equal(s[:, :224], metres[0][:, 96:])
    np.testing.assert_array_equal(s[:, 544:], metres[2][:, :224])
    enc = depth_strip(*(encode_depth(m) for m in metres))
    assert np.abs(enc - s).max() < 1e-3


def test_semantic_strip_from_bgra_or_tags():
    tags = _cams("tags")
    s = semantic_strip(*tags)
    assert s.shape == (160, 768) and s.dtype == np.uint8
    np.testing.assert_array_equal(semantic_strip(*(encode_semantic(t) for t in tags)), s)
    np.testing.assert_array_equal(build_strip("semantic", *tags), s)
    with pytest.raises(ValueError):
        build_strip("lidar", *tags)
