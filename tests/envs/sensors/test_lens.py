"""The rgb lens of the lb1 track: lens-circle vignetting, UE4 chromatic aberration, rgb only."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.sensors.carla_format import encode_depth, encode_semantic
from letfuser_bench.envs.sensors.kinematics import EgoKinematics
from letfuser_bench.envs.sensors.lens import LensEffect, LensSettings, chromatic_scales
from letfuser_bench.envs.sensors.suite import SensorSuite
from letfuser_bench.sensor_limits import apply_sensor_overrides

LB1_LENS = LensSettings(3.0, 3.0, 0.5, 0.0)


def grey(h: int, w: int, value: int = 200) -> np.ndarray:
    img = np.full((h, w, 4), value, np.uint8)
    img[..., 3] = 255
    return img


def test_vignetting_darkens_the_corners_as_the_formula_says():
    h, w = 160, 320
    out = LensEffect(w, h, LensSettings(3.0, 3.0, 0.0, 0.0)).apply(grey(h, w))
    x = np.arange(w) + 0.5 - w / 2
    y = np.arange(h) + 0.5 - h / 2
    rho = np.hypot(x[None, :], y[:, None]) / np.hypot(w / 2, h / 2)
    expected = np.floor(200.0 * (1.0 - 0.3 * rho ** 3) + 0.5)
    for c in range(3):
        np.testing.assert_allclose(out[..., c], expected, atol=1.0)
    assert out[0, 0, 0] == pytest.approx(200 * 0.7, abs=1.5)  # a corner keeps 70 %
    assert out[h // 2, 0, 0] == pytest.approx(200 * (1 - 0.3 * 0.894 ** 3), abs=1.5)  # left edge 78.5 %
    assert out[h // 2, w // 2, 0] == 200 and out[0, w // 2, 0] >= 194  # centre untouched, top edge 97 %
    assert np.all(out[..., 3] == 255)
    # falloff pushes the darkening out: at falloff 6 the same edge point is brighter
    sharper = LensEffect(w, h, LensSettings(3.0, 6.0, 0.0, 0.0)).apply(grey(h, w))
    assert sharper[h // 2, 0, 0] > out[h // 2, 0, 0] and sharper[0, 0, 0] == out[0, 0, 0]
    # CARLA's default multiplier 0: no effect at all
    img = grey(h, w)
    assert np.array_equal(LensEffect(w, h, LensSettings()).apply(img), img)


def test_chromatic_aberration_samples_red_and_green_nearer_the_centre():
    sr, sg = chromatic_scales(0.5, 0.0)
    assert sr == pytest.approx(0.005 * 0.007 * (611.3 - 464.3)) and sg == pytest.approx(0.005 * 0.007 * (549.1 - 464.3))
    h, w = 16, 320
    ramp = np.zeros((h, w, 4), np.uint8)
    ramp[..., 0] = ramp[..., 1] = ramp[..., 2] = (np.arange(w) * 255 // (w - 1))[None, :]
    ramp[..., 3] = 255
    out = LensEffect(w, h, LensSettings(0.0, 3.0, 0.5, 0.0)).apply(ramp)
    np.testing.assert_array_equal(out[..., 0], ramp[..., 0])  # blue stays
    i = np.arange(w)
    p = (i + 0.5) / w * 2 - 1
    for ch, scale in ((2, sr), (1, sg)):
        src = np.clip(((p * (1 - scale)) + 1) * 0.5 * w - 0.5, 0, w - 1)
        expected = np.interp(src, i, ramp[0, :, ch].astype(np.float64))
        np.testing.assert_allclose(out[0, :, ch], expected, atol=0.51)
    # at the right border red comes from ~0.8 px further in: the ramp reads lower there
    assert int(out[0, -1, 2]) < int(ramp[0, -1, 2])
    # with the offset at 1 nothing moves
    assert np.array_equal(LensEffect(w, h, LensSettings(0.0, 3.0, 0.5, 1.0)).apply(ramp), ramp)


def test_lb1_lens_touches_rgb_only(town, town_scene):
    base = {"x": 1.3, "y": 0.0, "z": 2.3, "roll": 0.0, "pitch": 0.0, "yaw": 0.0, "width": 320, "height": 160,
            "fov": 60}
    dicts = [{**base, "type": "sensor.camera.rgb", "id": "rgb"},
             {**base, "type": "sensor.camera.depth", "id": "depth"},
             {**base, "type": "sensor.camera.semantic_segmentation", "id": "sem"}]
    lb1 = SensorSuite([apply_sensor_overrides(d, "lb1") for d in dicts], town_scene)
    assert lb1.specs[0].lens_circle_multiplier == 3.0 and lb1.specs[0].chromatic_aberration_intensity == 0.5
    assert lb1.specs[1].extra == () and lb1.specs[2].extra == ()  # depth / semantics get no lens attributes
    ego = EgoKinematics(town.ego.x, town.ego.y, 0.0, town.ego.yaw)
    data, frames = lb1.read_with_frames(ego, town.boxes, 3)
    raw = frames["rgb"]
    np.testing.assert_array_equal(data["depth"][1], encode_depth(raw.depth))
    np.testing.assert_array_equal(data["sem"][1], encode_semantic(raw.semantic))
    expected = LensEffect(320, 160, LB1_LENS).apply(raw.bgra)
    np.testing.assert_array_equal(data["rgb"][1], expected)
    corners = np.r_[data["rgb"][1][:8, :8, :3].ravel(), data["rgb"][1][-8:, -8:, :3].ravel()].astype(float)
    raw_corners = np.r_[raw.bgra[:8, :8, :3].ravel(), raw.bgra[-8:, -8:, :3].ravel()].astype(float)
    assert corners.sum() < 0.75 * raw_corners.sum()  # corners lose about 30 %
    # the raw frame is left as rendered; another track gives it unchanged
    other = SensorSuite([apply_sensor_overrides(d, "letfuser") for d in dicts], town_scene)
    np.testing.assert_array_equal(other.read(ego, town.boxes, 3)["rgb"][1], raw.bgra)


def test_lens_rejects_a_wrong_image():
    with pytest.raises(ValueError, match=r"\(16, 32, 4\) uint8"):
        LensEffect(32, 16, LB1_LENS).apply(np.zeros((16, 32, 3), np.uint8))
