"""Parameter counts of the "paper" network, per module, as counted from the authors'
code (pagand/e2etransfuser, branch cvpr-w, x13/model.py)."""
from __future__ import annotations

import pytest
import torch

from letfuser_bench.agents.letfuser import build_model, named_config
from letfuser_bench.agents.letfuser.efficientnet import EfficientNetEncoder

PAPER_TABLE = {
    "cvt": 19_611_712,
    "conv1_down": 720,
    "conv3_ss_f": 2_656_512,
    "conv2_ss_f": 1_328_256,
    "conv1_ss_f": 184_704,
    "conv0_ss_f": 34_752,
    "final_ss_f": 10_071,
    "tls_predictor": 385,
    "tls_biasing_bypass": 89_320,
    "speed_head": 37_057,
    "SC_encoder": 1_211_652,
    "fuse_BN": 992,
    "necks_net": 243_208,
    "measurements": 11_968,
    "gru": 165_648,
    "pred_dwp": 930,
    "controller": 90_627,
    "gru_control": 166_344,
    "pred_control": 179_715,
}
CVT_STAGES = (61_696, 1_013_568, 18_536_448)


def count(module: torch.nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())


@pytest.fixture(scope="module")
def paper() -> torch.nn.Module:
    return build_model("paper")


@pytest.mark.parametrize("name", sorted(PAPER_TABLE))
def test_paper_module_count(paper: torch.nn.Module, name: str) -> None:
    assert count(getattr(paper, name)) == PAPER_TABLE[name]


def test_paper_has_no_other_parameters(paper: torch.nn.Module) -> None:
    names = {n for n, m in paper.named_children() if count(m) > 0}
    assert names == set(PAPER_TABLE)
    assert count(paper) == 26_024_573 == sum(PAPER_TABLE.values())


def test_cvt_stage_counts(paper: torch.nn.Module) -> None:
    assert tuple(count(s) for s in paper.cvt.stages) == CVT_STAGES


def test_unused_efficientnet_stages_give_the_papers_total() -> None:
    sc = EfficientNetEncoder(named_config("paper", include_unused_sdc_stages=True).sdc_effnet)
    assert sum(count(sc.features[i]) for i in (6, 7, 8)) == 5_307_292
    assert count(sc) == 1_211_652 + 5_307_292
    full = build_model("paper", include_unused_sdc_stages=True)
    assert count(full) == 31_331_865  # the paper's Table 2 figure


def test_paper_forward_batch1(paper: torch.nn.Module, inputs) -> None:
    with torch.inference_mode():
        out = paper(*inputs(1))
    assert out["segmentation"].shape == (1, 23, 160, 768)
    assert out["waypoints"].shape == (1, 3, 2)
    assert all(torch.isfinite(v).all() for v in out.values())
