"""Ground height: gentle hills as data the renderer and the ego can read."""
from __future__ import annotations

import numpy as np
import pytest

from letfuser_bench.envs.world.terrain import MAX_GRADE, Ground, Hill
from letfuser_bench.envs.world.town import EVAL_TOWN, TRAIN_TOWNS, make_town
from letfuser_bench.envs.world.town_specs import TOWN_SPECS


def test_the_evaluation_town_is_flat() -> None:
    ground = make_town(EVAL_TOWN).ground
    assert ground.flat
    pts = make_town(EVAL_TOWN).lanes.points
    assert not ground.height(pts).any() and not ground.gradient(pts).any()


@pytest.mark.parametrize("name", [n for n in TRAIN_TOWNS if TOWN_SPECS[n].hills])
def test_hilly_towns_rise_gently_along_their_lanes(name: str) -> None:
    town = make_town(name)
    L = town.lanes
    z = town.ground.height(L.points)
    assert z.max() - z.min() > 3.0  # hills one can see
    slope = town.ground.grade_along(L.points, L.heading_samples)
    assert np.abs(slope).max() <= MAX_GRADE + 1e-9
    assert np.abs(slope).max() > 0.02


def test_gradient_is_the_derivative_of_the_height() -> None:
    ground = Ground((Hill((0.0, 0.0), 100.0, 5.0), Hill((80.0, 30.0), 60.0, -2.0)))
    rng = np.random.default_rng(0)
    xy = rng.uniform(-120.0, 150.0, (200, 2))
    eps = 1e-4
    fd = np.stack([(ground.height(xy + [eps, 0]) - ground.height(xy - [eps, 0])) / (2 * eps),
                   (ground.height(xy + [0, eps]) - ground.height(xy - [0, eps])) / (2 * eps)], -1)
    np.testing.assert_allclose(ground.gradient(xy), fd, atol=1e-6)
    assert ground.height(np.array([0.0, 0.0])) == pytest.approx(5.0 + 0.0)
    assert ground.height(np.array([500.0, 500.0])) == 0.0
    # the steepest grade is where the bump is half-way down
    assert np.linalg.norm(ground.gradient(np.array([-50.0, 0.0]))) == pytest.approx(Hill((0, 0), 100, 5).max_grade)


def test_a_steep_hill_is_refused_with_the_width_it_needs() -> None:
    with pytest.raises(ValueError, match="widen it to at least 98 m"):
        Ground((Hill((0.0, 0.0), 50.0, 5.0),))
    with pytest.raises(ValueError, match="radius"):
        Ground((Hill((0.0, 0.0), 0.0, 1.0),))
