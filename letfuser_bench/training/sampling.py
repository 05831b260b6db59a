"""The draw of each epoch's training frames, by frame kind (moving, waiting, starting)."""
from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["dataset_kinds", "epoch_sampler", "kind_sampling_weights", "kind_shares"]


def kind_sampling_weights(kinds: np.ndarray, wait_weight: float, start_weight: float) -> np.ndarray:
    """Per-frame draw weights: 1 for moving frames, ``wait_weight`` for waiting and
    ``start_weight`` for starting ones (codes of :meth:`LeTFuserDataset.frame_kinds`)."""
    return np.array([1.0, wait_weight, start_weight])[np.asarray(kinds, dtype=np.int64)]


def dataset_kinds(dataset: Any) -> np.ndarray:
    """Frame kinds (:meth:`LeTFuserDataset.frame_kinds`) of a dataset or of a ``Subset`` of
    one (``--max-frames``), in the order the sampler indexes it."""
    from torch.utils.data import Subset

    if isinstance(dataset, Subset):
        return dataset.dataset.frame_kinds()[np.asarray(dataset.indices, dtype=np.int64)]
    return dataset.frame_kinds()


def epoch_sampler(weights: np.ndarray, per_epoch: int, generator: Any) -> Any:
    """The draw of one epoch's training frames, given per-frame draw weights
    (:func:`kind_sampling_weights`): uniform without replacement when every weight is 1 (as
    recorded), else weighted, with replacement."""
    import torch

    weights = np.asarray(weights, dtype=np.float64)
    if np.all(weights == 1.0):
        return torch.utils.data.RandomSampler(range(len(weights)), num_samples=per_epoch, generator=generator)
    return torch.utils.data.WeightedRandomSampler(torch.from_numpy(weights), num_samples=per_epoch,
                                                  replacement=True, generator=generator)


def kind_shares(kinds: np.ndarray, weights: np.ndarray) -> dict[str, float]:
    """The expected share of each frame kind in an epoch's draw."""
    from letfuser_bench.training.dataset import FRAME_KINDS

    total = float(weights.sum())
    return {name: round(float(weights[kinds == code].sum()) / total, 4) for code, name in enumerate(FRAME_KINDS)}
