"""The class-balanced segmentation loss (``--seg-loss balanced``): its value and hand-written
gradient against autograd, and that a missed small class costs what a missed large one does."""
from __future__ import annotations

import pytest
import torch

from letfuser_bench.training.losses import balanced_segmentation_loss, segmentation_loss, task_losses


def _scene(seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    labels = torch.randint(0, 4, (2, 12, 20), generator=g)
    labels[0, 2:4, 5:7] = 14  # a small class: 4 pixels of 480
    scores = torch.sigmoid(torch.randn(2, 23, 12, 20, generator=g))
    return scores, labels


@pytest.mark.parametrize("backend", ["torch", "numba"])
def test_fast_balanced_loss_equals_the_autograd_formula(backend: str) -> None:
    scores, labels = _scene()
    fast_in = scores.clone().requires_grad_()
    slow_in = scores.clone().requires_grad_()
    fast = balanced_segmentation_loss(fast_in, labels, backend=backend)
    slow = balanced_segmentation_loss(slow_in, labels, twice_differentiable=True)
    fast.backward()
    slow.backward()
    assert float(fast.detach()) == pytest.approx(float(slow.detach()), rel=1e-6)
    assert torch.allclose(fast_in.grad, slow_in.grad, rtol=1e-4, atol=1e-9)
    # by hand: BCE mean + the mean over the 5 present classes of 1 - Dice_c
    p = scores.clamp(1e-6, 1 - 1e-6)
    one_hot = torch.nn.functional.one_hot(labels, 23).permute(0, 3, 1, 2).float()
    bce = torch.nn.functional.binary_cross_entropy(p, one_hot)
    present = [0, 1, 2, 3, 14]
    dice = [1 - (2 * (p[:, c] * one_hot[:, c]).sum() + 1e-7) / (p[:, c].sum() + one_hot[:, c].sum() + 1e-7)
            for c in present]
    assert float(fast.detach()) == pytest.approx(float(bce + sum(dice) / len(dice)), rel=1e-5)


def test_a_missed_small_class_costs_a_share_of_the_balanced_loss_not_of_the_paper_one() -> None:
    _, labels = _scene()
    perfect = torch.nn.functional.one_hot(labels, 23).permute(0, 3, 1, 2).float().clamp(1e-4, 1 - 1e-4)
    blind = perfect.clone()
    small = labels == 14
    blind[:, 14][small] = 1e-4  # the small class is never predicted: its pixels read as class 0
    blind[:, 0][small] = 1 - 1e-4
    paper_cost = float(segmentation_loss(blind, labels) - segmentation_loss(perfect, labels))
    balanced_cost = float(balanced_segmentation_loss(blind, labels) - balanced_segmentation_loss(perfect, labels))
    assert paper_cost < 0.02
    assert balanced_cost > 0.9 / 5  # one of five present classes lost its whole Dice


def test_task_losses_pick_the_segmentation_loss_by_name() -> None:
    scores, labels = _scene()
    out = {"segmentation": scores}
    batch = {"semantics": labels}
    for key in ("waypoints", "steer", "throttle", "brake", "red_light", "stop_sign", "speed"):
        out[key] = torch.zeros(2)
        batch[key] = torch.zeros(2)
    batch["speed_label"] = torch.zeros(2)
    assert float(task_losses(out, batch, seg_loss="balanced")["seg"]) == pytest.approx(
        float(balanced_segmentation_loss(scores, labels)))
    assert float(task_losses(out, batch)["seg"]) == pytest.approx(float(segmentation_loss(scores, labels)))
    with pytest.raises(ValueError, match="paper, balanced"):
        task_losses(out, batch, seg_loss="focal")


def test_train_cli_names_an_unknown_segmentation_loss(tmp_path) -> None:
    from letfuser_bench.train import main

    assert main(["--config", "lite", "--data", str(tmp_path), "--seg-loss", "focal", "--out",
                 str(tmp_path / "run")]) == 2
    assert not (tmp_path / "run").exists()


def test_red_light_recall_and_precision_count_frames() -> None:
    import math

    import numpy as np

    from letfuser_bench.training.metrics import red_light_counts, red_light_scores

    out = {"red_light": torch.tensor([0.9, 0.2, 0.7, 0.1, 0.6])}
    batch = {"red_light": torch.tensor([1.0, 1.0, 0.0, 0.0, 1.0])}
    counts = red_light_counts(out, batch)
    assert counts.tolist() == [2, 1, 1]
    assert red_light_scores(counts) == {"recall_TL": 2 / 3, "precision_TL": 2 / 3}
    none = red_light_scores(np.zeros(3, np.int64))
    assert math.isnan(none["recall_TL"]) and math.isnan(none["precision_TL"])
