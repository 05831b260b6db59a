"""Column windows: a render of some pixel columns only (the LeTFuser strip's crop).

The columns drawn must carry the bits of the whole image (rgb, depth, tags) in every
look, with anti-aliasing and rain; the others read as sky.
"""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.sensors.letfuser_rig import CAMERA_POSITIONS, LETFUSER_RIG_WITH_SEMANTICS, strip_columns
from letfuser_bench.envs.sensors.raster import FAR_PLANE, SKY_TAG
from letfuser_bench.envs.sensors.renderer import CameraRenderer
from letfuser_bench.envs.sensors.suite import SensorSuite
from letfuser_bench.envs.sensors.testing_scene import EgoPose
from letfuser_bench.envs.sensors.transforms import Mount
from letfuser_bench.envs.sensors.weather import weather_lighting

W, H, FOV = 320, 160, 60.0
RIG = [Mount(1.3, 0.0, 2.3, 0.0, 0.0, yaw) for yaw in (-60.0, 0.0, 60.0)]
#: the strip's windows, an odd one (not on an 8-px tile edge) and one column
WINDOWS = [(96, 320), (0, 224), (37, 181), (5, 6)]


@pytest.mark.parametrize("look,antialias,weather", [("detailed", False, "ClearNoon"),
                                                   ("detailed", True, "HardRainNoon"),
                                                   ("flat", False, "WetCloudySunset")])
def test_window_has_the_bits_of_the_whole_image(town, town_scene, look, antialias, weather):
    r = CameraRenderer(town_scene, W, H, FOV, appearance=look, antialias=antialias)
    lt = weather_lighting(weather)
    rng = np.random.default_rng(3)
    for _ in range(2):
        ego = EgoPose(float(rng.uniform(0, 500)), float(rng.uniform(0, 500)), 0.0, float(rng.uniform(-3, 3)))
        whole = r.render_mounts(ego, RIG, town.boxes, lt)
        for win in WINDOWS:
            cols = [win, None, win]
            part = r.render_mounts(ego, RIG, town.boxes, lt, cols)
            for k, c in enumerate(cols):
                lo, hi = c or (0, W)
                np.testing.assert_array_equal(part.bgra[k, :, lo:hi], whole.bgra[k, :, lo:hi])
                np.testing.assert_array_equal(part.depth[k, :, lo:hi], whole.depth[k, :, lo:hi])
                np.testing.assert_array_equal(part.semantic[k, :, lo:hi], whole.semantic[k, :, lo:hi])
            # outside: nothing drawn (the window widens to even columns, and by one more column
            # on each side for the antialias filter)
            pad = 1 if antialias else 0
            outside = np.ones(W, bool)
            outside[max(0, (win[0] - pad) & ~1):(win[1] + pad + 1) & ~1] = False
            assert np.all(part.semantic[0][:, outside] == SKY_TAG)
            assert np.all(part.depth[0][:, outside] == FAR_PLANE)


def test_bad_windows_are_refused(town_scene):
    r = CameraRenderer(town_scene, W, H, FOV)
    ego = EgoPose(100.0, 100.0, 0.0, 0.0)
    for cols in ([(0, 321), None, None], [(10, 10), None, None], [(-1, 5), None, None], [(0, 5)]):
        with pytest.raises(ValueError, match="columns"):
            r.render_mounts(ego, RIG, None, None, cols)


def test_suite_draws_the_strip_columns_of_each_pass(town, town_scene):
    suite = SensorSuite(LETFUSER_RIG_WITH_SEMANTICS, town_scene)
    ego = EgoPose(120.0, 80.0, 0.0, 0.4)
    whole = suite.render_cameras(ego, town.boxes)
    cols = strip_columns()
    part = suite.render_cameras(ego, town.boxes, None, cols)
    for side in CAMERA_POSITIONS:
        lo, hi = cols[f"rgb_{side}"]
        for kind in ("rgb", "depth", "semantics"):
            a, b = whole[f"{kind}_{side}"], part[f"{kind}_{side}"]
            np.testing.assert_array_equal(a.bgra[:, lo:hi], b.bgra[:, lo:hi])
            np.testing.assert_array_equal(a.depth[:, lo:hi], b.depth[:, lo:hi])
            np.testing.assert_array_equal(a.semantic[:, lo:hi], b.semantic[:, lo:hi])
    assert cols["rgb_left"] == (96, 320) and cols["depth_front"] == (0, 320) and cols["semantics_right"] == (0, 224)
    # a pass shared with an id that is not listed draws all its columns
    full = suite.render_cameras(ego, town.boxes, None, {"rgb_left": (96, 320)})
    np.testing.assert_array_equal(full["rgb_left"].bgra, whole["rgb_left"].bgra)
