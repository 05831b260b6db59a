"""Shared small scenes for the sensor tests."""
from __future__ import annotations

import pytest

from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene
from letfuser_bench.envs.sensors.testing_scene import add_ground_grid, make_test_town
from letfuser_bench.envs.world.geometry import MeshBuilder


@pytest.fixture(scope="session")
def ground_scene() -> PreparedScene:
    """Tessellated road ground, 1 km square around the origin, z = 0."""
    mb = MeshBuilder()
    add_ground_grid(mb)
    return PreparedScene(mb.build())


@pytest.fixture(scope="session")
def cam320(ground_scene) -> CameraRenderer:
    """The LeTFuser camera model (320x160, fov 60) over the ground scene."""
    return CameraRenderer(ground_scene, 320, 160, 60.0)


@pytest.fixture(scope="session")
def town():
    """The synthetic busy town (seed 0)."""
    return make_test_town(0)


@pytest.fixture(scope="session")
def town_scene(town) -> PreparedScene:
    return PreparedScene(town.mesh)
