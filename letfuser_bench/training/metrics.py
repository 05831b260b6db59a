"""Validation metrics: the paper's Table 3 task metrics and the segmentation's IoU."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from letfuser_bench.envs.world.semantics import N_CLASSES, Tag

__all__ = ["IOU_CLASSES", "json_numbers", "segmentation_confusion", "segmentation_iou", "task_metrics",
           "red_light_counts", "red_light_scores"]

IOU_CLASSES: dict[str, int] = {"road": int(Tag.ROAD), "vehicle": int(Tag.VEHICLE), "pedestrian": int(Tag.PEDESTRIAN),
                               "traffic_light": int(Tag.TRAFFIC_LIGHT)}
"""Classes whose validation IoU is logged by name (CARLA tags): what the semantic depth cloud
must hold for the planner to see the road, other road users and the lights."""


def task_metrics(out: dict, batch: dict) -> dict[str, float]:
    """Sums over a batch of the paper's Table 3 metrics (divide by the count ``n``): Acc_TL,
    MAE_SP [m/s], BCE_SEG, MAE_WP [m], MAE_ST, MAE_TH, MAE_BR."""
    from letfuser_bench.training.losses import segmentation_bce_total

    n = batch["speed"].shape[0]
    seg = out["segmentation"]
    bce_sum = segmentation_bce_total(seg, batch["semantics"]) / seg[0].numel()  # Σ over frames of each one's mean
    return {
        "Acc_TL": float(((out["red_light"] > 0.5).float() == (batch["red_light"] > 0.5).float()).sum()),
        "MAE_SP": float((out["speed"] - batch["speed_label"]).abs().sum()),
        "BCE_SEG": bce_sum,
        "MAE_WP": float((out["waypoints"] - batch["waypoints"]).abs().mean(dim=(1, 2)).sum()),
        "MAE_ST": float((out["steer"] - batch["steer"]).abs().sum()),
        "MAE_TH": float((out["throttle"] - batch["throttle"]).abs().sum()),
        "MAE_BR": float((out["brake"] - batch["brake"]).abs().sum()),
        "n": float(n),
    }


def red_light_counts(out: dict, batch: dict) -> np.ndarray:
    """(true positives, false negatives, false positives) of the light head over a batch: a frame
    is a red-light frame when its label is 1, and predicted one when the probability exceeds 0.5."""
    pred = (out["red_light"] > 0.5).cpu().numpy()
    true = (batch["red_light"] > 0.5).cpu().numpy()
    return np.array([(pred & true).sum(), (~pred & true).sum(), (pred & ~true).sum()], np.int64)


def red_light_scores(counts: np.ndarray) -> dict[str, float]:
    """``recall_TL`` (share of red-light frames the head calls red) and ``precision_TL`` (share of
    its red calls that are red-light frames) from :func:`red_light_counts` sums (NaN where undefined)."""
    tp, fn, fp = (int(x) for x in counts)
    return {"recall_TL": tp / (tp + fn) if tp + fn else math.nan,
            "precision_TL": tp / (tp + fp) if tp + fp else math.nan}


def segmentation_confusion(scores: Any, labels: Any, n_classes: int = N_CLASSES) -> np.ndarray:
    """(n_classes, n_classes) pixel counts, row = label, column = the scores' argmax."""
    import torch

    pred = scores.argmax(dim=1)
    lab = labels.clamp(0, n_classes - 1)
    return torch.bincount((lab * n_classes + pred).flatten(), minlength=n_classes * n_classes).reshape(
        n_classes, n_classes).cpu().numpy()


def segmentation_iou(confusion: np.ndarray) -> dict[str, float]:
    """``mIoU_SEG`` (mean IoU over the classes that have labelled pixels) and ``IoU_<name>`` for
    :data:`IOU_CLASSES` (NaN where a class has no labelled pixel), from a confusion matrix."""
    tp = np.diag(confusion).astype(np.float64)
    labelled, predicted = confusion.sum(axis=1), confusion.sum(axis=0)
    union = labelled + predicted - tp
    iou = np.divide(tp, union, out=np.zeros_like(tp), where=union > 0)
    present = labelled > 0
    out = {"mIoU_SEG": float(iou[present].mean()) if present.any() else math.nan}
    for name, c in IOU_CLASSES.items():
        out[f"IoU_{name}"] = float(iou[c]) if present[c] else math.nan
    return out


def json_numbers(metrics: dict[str, float]) -> dict[str, float | None]:
    """``metrics`` with NaN (a class without labelled pixels) as None, so the JSON stays strict."""
    return {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in metrics.items()}
