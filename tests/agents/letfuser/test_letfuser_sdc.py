"""Semantic depth cloud geometry on constructed depth images."""
from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from letfuser_bench.agents.letfuser import SDCConfig
from letfuser_bench.agents.letfuser.sdc import SemanticDepthCloud, channel_argmax, rotation_source_index

H, W = 160, 768
LEFT, FRONT, RIGHT = slice(0, 224), slice(224, 544), slice(544, 768)
EGO = ((2 * H - 1) / 2.0, (W - 1) / 2.0)  # rotation centre (row, col) in the canvas


def scene(region: slice, depth_m: float, cls: int) -> tuple[torch.Tensor, torch.Tensor]:
    """A wall at ``depth_m`` (planar depth) seen by one camera; sky (1000 m) elsewhere."""
    depth = torch.full((1, 1, H, W), 1000.0)
    depth[..., region] = depth_m
    labels = torch.full((1, H, W), 13)
    labels[..., region] = cls
    return depth, labels


def lit(sdc: torch.Tensor, cls: int) -> torch.Tensor:
    """(row, col) of the set cells of class ``cls``."""
    return sdc[0, cls].nonzero()


def bearings(cells: torch.Tensor) -> torch.Tensor:
    """Bearing of each cell from the ego [deg], negative = left of straight ahead."""
    cells = cells.double()
    return torch.rad2deg(torch.atan2(cells[:, 1] - EGO[1], EGO[0] - cells[:, 0]))


@pytest.fixture(scope="module", params=["numba", "torch"])
def backend(request: pytest.FixtureRequest) -> str:
    return request.param


def test_wall_10m_ahead_lands_in_the_10m_row(backend: str) -> None:
    sdc_fn = SemanticDepthCloud(SDCConfig(), 23, backend=backend)
    out = sdc_fn(*scene(FRONT, 10.0, 7))
    cells = lit(out, 7)
    expected_row = round((H - 1) - 10.0 * (H - 1) / 40.0)  # 40 m ahead over 160 rows → row 119
    assert set(cells[:, 0].tolist()) == {expected_row}
    # lateral extent: ±10·tan(30°) m at 80 m / 319 px, centred on the strip
    half_width_px = 10.0 * math.tan(math.radians(30)) * 319 / 80
    cols = cells[:, 1].double()
    assert abs(cols.mean().item() - 383.5) < 1.5
    assert abs((cols.max() - cols.min()).item() / 2 - half_width_px) < 2.0
    assert out.sum() == len(cells)  # nothing else is set (the sky is out of range)


def test_side_cameras_land_beside_the_front_wedge(backend: str) -> None:
    sdc_fn = SemanticDepthCloud(SDCConfig(), 23, backend=backend)
    front = bearings(lit(sdc_fn(*scene(FRONT, 10.0, 7)), 7))
    left = bearings(lit(sdc_fn(*scene(LEFT, 10.0, 1)), 1))
    right = bearings(lit(sdc_fn(*scene(RIGHT, 10.0, 2)), 2))
    assert len(left) and len(right)
    assert left.max() < front.min() < 0 < front.max() < right.min()
    # the side maps' optical axes sit at ±65°
    assert -75 < left.median() < -45 and 45 < right.median() < 75


def test_side_rotation_is_a_parameter() -> None:
    cells = lit(SemanticDepthCloud(SDCConfig(side_rotation_deg=90.0), 23)(*scene(LEFT, 10.0, 1)), 1)
    assert -100 < bearings(cells).median() < -80


def test_coverage_is_a_parameter() -> None:
    out = SemanticDepthCloud(SDCConfig(front_coverage=(20.0, 80.0)), 23)(*scene(FRONT, 10.0, 7))
    assert set(lit(out, 7)[:, 0].tolist()) == {round(159 - 10.0 * 159 / 20.0)}


def test_code_intrinsics_widen_the_wedge() -> None:
    """fx = 160 (the code) spreads a 320-px image over ±45° instead of ±30°."""
    true = lit(SemanticDepthCloud(SDCConfig(), 23)(*scene(FRONT, 10.0, 7)), 7)[:, 1]
    coded = lit(SemanticDepthCloud(SDCConfig.as_coded(), 23)(*scene(FRONT, 10.0, 7)), 7)[:, 1]
    ratio = (coded.max() - coded.min()).item() / (true.max() - true.min()).item()
    assert ratio == pytest.approx(SDCConfig().focal_length / 160.0, rel=0.05)


def test_no_side_maps() -> None:
    sdc_fn = SemanticDepthCloud(SDCConfig(side_maps=False), 23)
    assert sdc_fn(*scene(LEFT, 10.0, 1)).sum() == 0


def test_multi_hot_and_out_of_range_points() -> None:
    depth = torch.full((1, 1, H, W), 10.0)
    depth[..., 0, :] = float("nan")
    depth[..., 1, :] = float("inf")
    depth[..., 2, :] = -5.0
    depth[..., 3, :] = 45.0  # beyond the 40 m coverage
    labels = torch.zeros((1, H, W), dtype=torch.long)
    labels[..., 100:, FRONT] = 4  # two classes at the same depth → both set in the same cells
    out = SemanticDepthCloud(SDCConfig(side_maps=False), 23)(depth, labels)
    assert set(out.unique().tolist()) == {0.0, 1.0}
    both = (out[0, 0] > 0) & (out[0, 4] > 0)
    assert both.any()


@pytest.mark.parametrize("cfg", [SDCConfig(), SDCConfig.as_coded(), SDCConfig(side_maps=False)])
def test_numba_and_torch_agree(cfg: SDCConfig) -> None:
    g = torch.Generator().manual_seed(0)
    depth = torch.rand(2, 1, H, W, generator=g) * 60
    scores = torch.rand(2, 23, H, W, generator=g)
    a = SemanticDepthCloud(cfg, 23, backend="numba")
    b = SemanticDepthCloud(cfg, 23, backend="torch")
    ref = b(depth, scores.argmax(1))
    assert torch.equal(a.from_scores(depth, scores), ref)
    assert torch.equal(b.from_scores(depth, scores), ref)
    assert torch.equal(a(depth, scores.argmax(1)), ref)


def test_channel_argmax_matches_torch_with_ties() -> None:
    x = torch.randint(0, 3, (2, 23, 4, 5)).float()  # many ties: the first maximum wins
    assert torch.equal(channel_argmax(x), x.argmax(1))


def test_rotation_source_index_geometry() -> None:
    r, c = rotation_source_index(5, 5, 0.0)
    assert (r == np.arange(5)[:, None]).all() and (c == np.arange(5)[None, :]).all()
    # 90° counter-clockwise: the output's top row comes from the input's right column
    r, c = rotation_source_index(5, 5, 90.0)
    assert (c[0] == 4).all() and (r[0] == np.arange(5)).all()
