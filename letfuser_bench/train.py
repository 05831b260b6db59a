"""Train LeTFuser on a recorded set: ``python -m letfuser_bench.train``.

    python -m letfuser_bench.train --config lite|paper --data DIR [--epochs N] [--resume CKPT] [--out DIR]
        [--weighting mgn|gradnorm|none] [--batch-size 20] [--max-frames N] [--epoch-frames N]
        [--speed-dropout P] [--no-speed-input] [--reset-best] [--wait-weight W] [--start-weight S]
        [--light-weight L] [--turn-weight T] [--bend-weight B] [--red-start-weight R] [--target-jitter D]
        [--light-loss l1|bce] [--tls-pool avg|max]
        [--lamp-classes [--lamp-weight W]] [--seg-balance W] [--model-options JSON] [--init WEIGHTS]
        [--device cpu|cuda|cuda:N] [--workers N] [--threads N]

Training uses every town but the evaluation town (town05); validation uses the
town05 recordings (if there are none, the last 10 % of the training routes).
AdamW (lr 1e-4, weight decay 1e-3), ReduceLROnPlateau on the validation loss
(factor 0.5, patience 3, min 1e-6), early stop after 15 epochs without
improvement; the best model by validation loss is kept as
``<out>/best.safetensors`` (with its JSON). ``<out>/last.pt`` holds everything
needed to resume (loaded with ``torch.load(weights_only=True)``).
``<out>/log.jsonl`` has per-epoch task losses, loss weights and the task
metrics of the paper's Table 3; ``<out>/curves.png`` plots them.

``--device cuda`` trains on a GPU (``--config paper`` is a GPU job: about 66 s per step of 20
frames on 2 CPU cores). The network is built and initialised on the CPU and then moved, and the
random draws of the data (epoch sampling, speed dropout, target jitter) stay on the CPU, so a GPU
run starts from the same weights and sees the same samples as a CPU run; its float results differ
(other kernels). Checkpoints and weights files are device-free: a run trained on a GPU resumes,
validates and drives on a CPU.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["main", "train", "resolve_device", "batch_to", "task_metrics", "segmentation_confusion", "segmentation_iou", "IOU_CLASSES", "TrainConfig", "kind_sampling_weights", "draw_weights", "epoch_sampler",
           "dataset_kinds", "dataset_flags"]


class TrainConfig:
    """Optimisation constants (paper / reference code)."""

    lr = 1e-4
    weight_decay = 1e-3
    plateau_factor = 0.5
    plateau_patience = 3
    min_lr = 1e-6
    early_stop = 15
    batch_size = 20


def task_metrics(out: dict, batch: dict) -> dict[str, float]:
    """Sums over a batch of the paper's Table 3 metrics (divide by the count): Acc_TL, MAE_SP,
    BCE_SEG, MAE_WP, MAE_ST, MAE_TH, MAE_BR."""
    from letfuser_bench.losses import segmentation_bce_total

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


IOU_CLASSES: dict[str, int] = {"road": 7, "vehicle": 10, "pedestrian": 4, "traffic_light": 18}
"""Classes whose validation IoU is logged by name (CARLA tags): what the semantic depth cloud
must hold for the planner to see the road, other road users and the lights."""


def segmentation_confusion(scores: Any, labels: Any, n_classes: int = 23) -> np.ndarray:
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


def _forward(model, batch):
    return model(batch["rgb"], batch["depth"], batch["target_point"], batch["speed"], batch["command"])


def resolve_device(text: str) -> Any:
    """The ``torch.device`` that ``--device TEXT`` names, or a ValueError naming the problem and
    the fix: an unknown name, or a device this machine's torch build cannot reach."""
    import torch

    try:
        device = torch.device(text)
    except (RuntimeError, ValueError, TypeError):
        raise ValueError(f"--device {text!r}: give cpu, cuda or cuda:N") from None
    if device.type == "cpu":
        return device
    if device.type != "cuda":
        raise ValueError(f"--device {text!r}: give cpu, cuda or cuda:N")
    if not torch.cuda.is_available():
        raise ValueError(f"--device {text}: this torch build ({torch.__version__}) sees no CUDA device; train "
                         f"with --device cpu, or on a machine with an NVIDIA GPU and a CUDA build of torch")
    count = torch.cuda.device_count()
    if device.index is not None and device.index >= count:
        raise ValueError(f"--device {text}: this machine has {count} CUDA device(s), cuda:0 to cuda:{count - 1}")
    return torch.device("cuda", torch.cuda.current_device() if device.index is None else device.index)


def batch_to(batch: dict[str, Any], device: Any) -> dict[str, Any]:
    """``batch`` with every tensor on ``device`` (the same dict's tensors when they are there already)."""
    import torch

    non_blocking = getattr(device, "type", "cpu") == "cuda"
    return {k: v.to(device, non_blocking=non_blocking) if isinstance(v, torch.Tensor) else v
            for k, v in batch.items()}


def kind_sampling_weights(kinds: np.ndarray, wait_weight: float, start_weight: float) -> np.ndarray:
    """Per-frame draw weights: 1 for moving frames, ``wait_weight`` for waiting and
    ``start_weight`` for starting ones (codes of :meth:`LeTFuserDataset.frame_kinds`)."""
    return np.array([1.0, wait_weight, start_weight])[np.asarray(kinds, dtype=np.int64)]


def draw_weights(kinds: np.ndarray, flags: dict[str, np.ndarray], wait_weight: float = 1.0,
                 start_weight: float = 1.0, light_weight: float = 1.0, turn_weight: float = 1.0,
                 red_start_weight: float = 1.0, bend_weight: float = 1.0) -> np.ndarray:
    """Per-frame draw weights: the kind's weight (:func:`kind_sampling_weights`), times
    ``light_weight`` for frames flagged ``light``, ``turn_weight`` for frames flagged
    ``turn``, ``red_start_weight`` for frames flagged ``red_start`` and ``bend_weight`` for
    frames flagged ``bend`` (:meth:`LeTFuserDataset.frame_flags`); a frame with several flags
    gets each factor."""
    weights = kind_sampling_weights(kinds, wait_weight, start_weight)
    weights = weights * np.where(flags["light"], light_weight, 1.0)
    weights = weights * np.where(flags["turn"], turn_weight, 1.0)
    weights = weights * np.where(flags["red_start"], red_start_weight, 1.0)
    return weights * np.where(flags["bend"], bend_weight, 1.0)


def dataset_flags(dataset: Any) -> dict[str, np.ndarray]:
    """:meth:`LeTFuserDataset.frame_flags` of a dataset or of a ``Subset`` of one, in the
    order the sampler indexes it."""
    from torch.utils.data import Subset

    if isinstance(dataset, Subset):
        rows = np.asarray(dataset.indices, dtype=np.int64)
        return {k: v[rows] for k, v in dataset.dataset.frame_flags().items()}
    return dataset.frame_flags()


def dataset_kinds(dataset: Any) -> np.ndarray:
    """Frame kinds (:meth:`LeTFuserDataset.frame_kinds`) of a dataset or of a ``Subset`` of
    one (``--max-frames``), in the order the sampler indexes it."""
    from torch.utils.data import Subset

    if isinstance(dataset, Subset):
        return dataset.dataset.frame_kinds()[np.asarray(dataset.indices, dtype=np.int64)]
    return dataset.frame_kinds()


def epoch_sampler(weights: np.ndarray, per_epoch: int, generator: Any) -> Any:
    """The draw of one epoch's training frames, given per-frame draw weights
    (:func:`draw_weights`): uniform without replacement when every weight is 1 (as
    recorded), else weighted, with replacement."""
    import torch

    weights = np.asarray(weights, dtype=np.float64)
    if np.all(weights == 1.0):
        return torch.utils.data.RandomSampler(range(len(weights)), num_samples=per_epoch, generator=generator)
    return torch.utils.data.WeightedRandomSampler(torch.from_numpy(weights), num_samples=per_epoch,
                                                  replacement=True, generator=generator)


def _kind_shares(kinds: np.ndarray, weights: np.ndarray) -> dict[str, float]:
    """The expected share of each frame kind in an epoch's draw."""
    from letfuser_bench.dataset import FRAME_KINDS

    total = float(weights.sum())
    return {name: round(float(weights[kinds == code].sum()) / total, 4) for code, name in enumerate(FRAME_KINDS)}


STRAIGHT_LATERAL = 0.25
"""A sample's labels keep straight when every label waypoint lies within this much [m] of the
line straight ahead (at the expert's ~4 m/s about a 5° heading change over the 1.5 s horizon);
:func:`jitter_target_points` acts on those."""


def jitter_target_points(target: Any, waypoints: Any, max_angle: float, generator: Any = None) -> Any:
    """Target points ``(B, 2)`` [m] (code frame) with those of the samples whose label
    ``waypoints`` ``(B, K, 2)`` [m] keep straight (:data:`STRAIGHT_LATERAL`) turned about the ego by
    a uniform random angle in ``[−max_angle, max_angle]`` [rad]; the distance is kept.

    The route point (one per 50 m) often lies across a bend or beyond a turn not yet begun
    while the expert keeps its lane; a network that reads the lane from the point's bearing
    steers for the point (route 3 of town05 short: into the lamp post at the corner). With the
    bearing made noise wherever the expert goes straight, the images must say when the road
    turns; where the expert turns, the point keeps its bearing, so it still says which way.
    (The command cannot pick the samples: in these recordings 99 % of the turning frames carry
    LANEFOLLOW, the junction's route point being passed at the junction's entry.)
    """
    import torch

    straight = waypoints[:, :, 0].abs().amax(dim=1) < STRAIGHT_LATERAL
    angle = (torch.rand(target.shape[0], generator=generator) * 2.0 - 1.0) * max_angle
    angle = torch.where(straight, angle, torch.zeros_like(angle))
    c, s = torch.cos(angle).to(target.dtype), torch.sin(angle).to(target.dtype)
    x, y = target[:, 0], target[:, 1]
    return torch.stack([c * x - s * y, s * x + c * y], dim=1)


def _flag_shares(flags: dict[str, np.ndarray], weights: np.ndarray) -> dict[str, float]:
    """The expected share of frames with each flag in an epoch's draw."""
    total = float(weights.sum())
    return {name: round(float(weights[mask].sum()) / total, 4) for name, mask in flags.items()}


def _load_checkpoint(path: str) -> dict[str, Any]:
    """A ``last.pt`` written by :func:`train` (never unpickles code); ValueError naming the file otherwise."""
    import torch

    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # corrupt, truncated, or not a torch file at all
        raise ValueError(f"--resume {path}: not a readable training checkpoint ({type(exc).__name__}); "
                         f"give the last.pt that python -m letfuser_bench.train wrote") from None
    missing = [k for k in ("model", "optimizer", "scheduler", "task_weights", "epoch", "best", "since_best")
               if not isinstance(ckpt, dict) or k not in ckpt]
    if missing:
        raise ValueError(f"--resume {path}: not a training checkpoint (missing {', '.join(missing)}); "
                         f"give the last.pt that python -m letfuser_bench.train wrote")
    return ckpt


_RESIDUAL_OUTPUTS = ("attn.proj.weight", "attn.proj.bias", "mlp.fc2.weight", "mlp.fc2.bias")


def _zero_new_residual_blocks(model: Any, fresh: list[str]) -> None:
    """Zero the output layers of the CvT blocks that ``--init`` left wholly fresh, so each starts
    as the identity; their other tensors keep the random init, and gradients reach them once the
    zeroed layers move (zero-initialised residual branches, Goyal et al. 2017). When the
    ``"cvt_stages"`` options only add blocks (deeper stages), the network then computes exactly
    the file's function at step 0; a changed width leaves more than blocks fresh, and no such
    promise holds."""
    import torch

    fresh_set = set(fresh)
    params = dict(model.named_parameters())
    blocks = {k.rsplit(".attn.", 1)[0] for k in fresh if ".layers." in k and ".attn." in k}
    with torch.no_grad():
        for block in sorted(blocks):
            names = [k for k in params if k.startswith(block + ".")]
            if all(k in fresh_set for k in names):
                for suffix in _RESIDUAL_OUTPUTS:
                    params[f"{block}.{suffix}"].zero_()


def _init_from(model: Any, path: str, partial_fields: tuple[str, ...] = ()) -> tuple[list[str], list[str]]:
    """Load a weights file's tensors into ``model``; returns (the config fields in which the
    file's network differs, the names of the model's tensors left at their fresh initialisation).

    The tensors must fit the model exactly unless ``partial_fields`` names the config fields
    that ``--model-options`` replaced: then the file's config may differ in those fields only,
    every tensor whose name and shape match is loaded and the rest keep their initialisation."""
    from agents.letfuser.config import config_diff
    from agents.letfuser.weights import WeightsError, read_weights

    try:
        tensors, file_cfg = read_weights(path)
    except WeightsError as exc:
        raise ValueError(f"--init: {exc}") from None
    changes = config_diff(file_cfg, model.config) if file_cfg is not None else []
    if partial_fields:
        own = model.state_dict()
        fitting = {k: v for k, v in tensors.items() if k in own and tuple(own[k].shape) == tuple(v.shape)}
        allowed = set(partial_fields) | {"speed_input", "tls_pool"}
        foreign = [c for c in changes if re.split(r"[.\[:]", c, maxsplit=1)[0] not in allowed]
        if file_cfg is None or foreign or not fitting:
            why = f"it differs in {foreign[0].split(':')[0]}" if foreign else "no tensor fits"
            raise ValueError(f"--init {path}: {why}, beyond the --model-options fields; give a weights file of the "
                             f"same --config, which --model-options change only in the fields they name")
        model.load_state_dict(fitting, strict=False)
        fresh = sorted(k for k in own if k not in fitting)
        _zero_new_residual_blocks(model, fresh)
        return changes, fresh
    try:
        model.load_state_dict(tensors, strict=True)
    except RuntimeError as exc:
        first = str(exc).strip().splitlines()[1:2] or [str(exc)[:200]]
        raise ValueError(f"--init {path}: its tensors do not fit a {model.config.name!r} network ({first[0].strip()}); "
                         f"give a weights file trained with the same --config and --model-options") from None
    return changes, []


def train(config: str, data: str, out: str, epochs: int, weighting: str = "mgn", resume: str | None = None,
          batch_size: int = TrainConfig.batch_size, max_frames: int = 0, workers: int = 0, seed: int = 0,
          quiet: bool = False, epoch_frames: int = 0, val_frames: int = 0, lr: float = TrainConfig.lr,
          speed_dropout: float = 0.0, wait_weight: float = 1.0, start_weight: float = 1.0,
          speed_input: bool = True, reset_best: bool = False, light_weight: float = 1.0,
          turn_weight: float = 1.0, light_loss: str = "l1", init: str | None = None,
          tls_pool: str = "avg", red_start_weight: float = 1.0, lamp_classes: bool = False,
          lamp_weight: float = 0.25, seg_balance: float = 0.0,
          model_options: dict[str, Any] | None = None, bend_weight: float = 1.0,
          target_jitter: float = 0.0, device: str = "cpu") -> dict[str, Any]:
    """Train and return the final log entry.

    ``device`` (``"cpu"``, ``"cuda"``, ``"cuda:N"``) is where the network trains and validates; see
    the module docstring.

    ``epoch_frames`` > 0 makes an epoch a fresh random draw of that many training frames
    (without replacement), so validation, the plateau scheduler, early stopping and
    checkpoints come at that interval; the draw of epoch e is seeded by (seed, e), so a
    resumed run sees the same frames as an uninterrupted one. ``val_frames`` > 0 validates on
    that many evenly spaced validation frames (the same ones every epoch).

    ``speed_dropout`` > 0 feeds a measured speed of 0 for that share of training samples
    (the speed label stays true). With the speed as an input, imitation learns that a
    standing car keeps standing (the "inertia" of Codevilla et al., ICCV 2019); hiding it
    now and then makes the network tell from the images whether the way is clear.
    Validation always sees the true speed.

    ``speed_input`` False builds the network without the measured speed as an input
    (:attr:`LeTFuserConfig.speed_input`); the weights file records it, and an agent must
    then set ``"model_options": {"speed_input": false}``.

    ``reset_best`` (with ``resume``) starts a new stage of training from a checkpoint: the
    best validation loss so far, the early-stopping count and the plateau scheduler's record
    are cleared (the model, optimiser state, learning rate and epoch count are kept), so a
    stage whose objective differs (e.g. without the speed input) keeps its own best epoch.

    ``wait_weight`` and ``start_weight`` (both 1 in the paper) re-weight the draw of
    training frames by kind (:meth:`LeTFuserDataset.frame_kinds`): in the expert's data about
    30 % of the frames stand still, and only one in twelve of those is the moment the
    expert moves off, so a network that copies "standing → stay" is almost always right in
    the loss and stuck for good on the road. With either weight ≠ 1 an epoch is a weighted
    draw with replacement (of ``epoch_frames`` frames, or as many as the set holds), seeded
    as above; the log records the expected share of each kind.

    ``light_weight`` and ``turn_weight`` (both 1 in the paper) multiply the draw weight of
    the frames :meth:`LeTFuserDataset.frame_flags` marks: the expert stopping for a red
    light (about 13 % of the frames, nearly all standing; without the speed input the
    network must see the light to keep standing) and the expert turning by 15° or more
    within the label horizon (about 4 %; the network under-steers in bends). The log
    records the expected share of each flag in the draw. One trial (2 and 4 for four
    epochs from the shipped checkpoint) drove worse closed loop; see the README.

    ``red_start_weight`` (1 in the paper; 0 allowed) multiplies the draw weight of the
    starting frames that still show a red or yellow light (flag ``red_start``): a red light
    turns green within the label horizon, so the labels move off while the image shows
    red. In the expert's training data they are four in five (161 of 196) of the move-offs
    at a light with no car ahead, so they teach "red → go" where the lamp is the only cue.
    One trial (0, four epochs from the shipped file) drove worse closed loop; see the README.

    ``bend_weight`` (1 in the paper) multiplies the draw weight of the moving frames whose
    target point lies 15° or more off the heading while the expert keeps straight (flag
    ``bend``): the route point (one per 50 m, as the leaderboard gives them) lies beyond a
    bend or a turn not yet begun. The shipped network steers toward such a point at once
    (route 3 of town05 short: it leaves its lane 17 m before a bend and hits the lamp post at
    the corner), so these frames teach it to keep to the lane until the road turns. One trial
    (5, three epochs from the shipped file) drove no better closed loop; see the README.

    ``target_jitter`` > 0 [deg] (not the paper) turns the target point of every training sample
    whose labels keep straight about the ego by a uniform random angle of at most that much
    (:func:`jitter_target_points`); validation sees the recorded points.
    One trial (30, three epochs from the shipped file) lowered the validation loss and the
    lateral error on bend frames but under-steered at turns and drove far worse closed
    loop; see the README.

    ``light_loss`` "bce" trains the red-light head with BCE on its logit instead of the
    paper's L1 on its probability (:func:`letfuser_bench.losses.red_light_loss`), in
    training and validation alike.

    ``init`` starts from the network of a weights file (``best.safetensors``, or the shipped
    one) with a fresh optimiser, task weights and epoch count: a fine-tuning run from a file
    that has no ``last.pt``. Its tensors must fit the network being trained; config fields
    that hold no tensors may differ (``speed_input``, ``tls_pool``), and the log lists them
    (``init_changes``).

    ``tls_pool`` "max" pools the red-light head's stage-3 tokens by their maximum instead of
    the paper's average (:attr:`LeTFuserConfig.tls_pool`); the weights file records it.

    ``lamp_classes`` (not the paper) relabels the lit lamps' traffic-light pixels by colour in
    the segmentation target (:mod:`letfuser_bench.lamps`: red 14, yellow 15, green 16) and
    adds ``lamp_weight`` times their per-colour loss (:func:`letfuser_bench.lamps.lamp_loss`,
    about 5 per unit weight on the shipped network, 0.1–0.5 once learnt) to the segmentation
    task, in training and validation alike,
    so the network must tell a red lamp from a green one; the semantic depth cloud, built
    from the predicted classes, then carries each colour to the planner. The validation
    metrics gain ``Dice_lamp_red``, ``Dice_lamp_yellow`` and ``Dice_lamp_green``.

    ``seg_balance`` > 0 (not the paper; 0 is the code) adds that multiple of a class-balanced
    BCE (:func:`letfuser_bench.losses.balanced_segmentation_bce`) to the segmentation task, in
    training and validation alike: under the code's BCE + Dice, a mean over every pixel and
    class, the shipped network learnt only the five large background classes (IoU of vehicles,
    pedestrians and traffic lights 0), so its semantic depth cloud holds no other road user.

    ``model_options`` replace fields of the named config (as an agent config's
    ``"model_options"``, e.g. ``{"decoder_channels": [64, 32, 16, 8], "final_channels": 8}``); the
    weights file records the whole config. With ``init``, the tensors whose shapes the options
    change start fresh and the log lists them (``init_fresh``).
    """
    import torch
    from torch.utils.data import DataLoader, Subset
    from tqdm import tqdm

    from agents.letfuser import build_model, save_weights
    from letfuser_bench.dataset import LeTFuserDataset, route_folders
    from letfuser_bench.losses import LIGHT_LOSSES, TASKS, TaskWeighting, task_losses

    if light_loss not in LIGHT_LOSSES:
        raise ValueError(f"--light-loss {light_loss!r}: valid are {', '.join(LIGHT_LOSSES)}")
    if tls_pool not in ("avg", "max"):
        raise ValueError(f"--tls-pool {tls_pool!r}: valid are avg, max")
    if init and resume:
        raise ValueError("--init and --resume exclude each other: --resume continues a run (its last.pt), "
                         "--init starts a new one from a weights file")
    if reset_best and not resume:
        raise ValueError("--reset-best needs --resume CKPT (the checkpoint to start the new stage from)")
    if speed_input is False and speed_dropout > 0.0:
        raise ValueError("--speed-dropout has no effect with --no-speed-input (the network never sees the speed)")
    model_options = json.loads(json.dumps(model_options or {}))  # as JSON holds it (lists), like last.pt's
    own_flags = {"name": "--config", "speed_input": "--no-speed-input", "tls_pool": "--tls-pool"}
    clash = sorted(set(model_options) & set(own_flags))
    if clash:
        raise ValueError(f"--model-options: set {', '.join(clash)} with its own flag "
                         f"({', '.join(own_flags[k] for k in clash)})")
    ckpt = _load_checkpoint(resume) if resume else None
    if ckpt is not None:
        trained_with = bool(ckpt.get("speed_input", True))  # checkpoints before the flag all read the speed
        if trained_with != speed_input and not reset_best:
            raise ValueError(
                f"--resume {resume}: the checkpoint was trained {'with' if trained_with else 'without'} the speed "
                f"input; {'drop' if trained_with else 'add'} --no-speed-input to continue it, or add "
                f"--reset-best to start a new stage {'without' if not speed_input else 'with'} it")
        trained_lamps = bool(ckpt.get("lamp_classes", False))  # checkpoints before the flag have none
        if trained_lamps != lamp_classes and not reset_best:
            raise ValueError(f"--resume {resume}: the checkpoint was trained {'with' if trained_lamps else 'without'} "
                             f"--lamp-classes; {'add' if trained_lamps else 'drop'} it to continue the run, or add "
                             f"--reset-best to start a new stage")
        trained_weight = float(ckpt.get("lamp_weight", 0.0))
        if lamp_classes and trained_lamps and trained_weight != lamp_weight and not reset_best:
            raise ValueError(f"--resume {resume}: the checkpoint was trained with --lamp-weight {trained_weight:g} "
                             f"(its best validation loss is on that scale); give --lamp-weight {trained_weight:g}, or "
                             f"add --reset-best to start a new stage")
        trained_balance = float(ckpt.get("seg_balance", 0.0))  # checkpoints before the flag had none
        if trained_balance != seg_balance and not reset_best:
            raise ValueError(f"--resume {resume}: the checkpoint was trained with --seg-balance {trained_balance:g} "
                             f"(its best validation loss is on that scale); give --seg-balance {trained_balance:g}, "
                             f"or add --reset-best to start a new stage")
        trained_options = dict(ckpt.get("model_options", {}))
        if trained_options != dict(model_options or {}):
            raise ValueError(f"--resume {resume}: the checkpoint's network was built with --model-options "
                             f"'{json.dumps(trained_options)}'; give the same to continue it")
        trained_pool = str(ckpt.get("tls_pool", "avg"))  # checkpoints before the field all pool by avg
        if trained_pool != tls_pool:
            raise ValueError(f"--resume {resume}: the checkpoint's red-light head pools by {trained_pool}; "
                             f"give --tls-pool {trained_pool} to continue it")
    dev = resolve_device(device)
    torch.manual_seed(seed)
    try:
        model = build_model(config, speed_input=speed_input, tls_pool=tls_pool, **model_options)
    except (TypeError, ValueError, ArithmeticError, IndexError, RuntimeError) as exc:
        raise ValueError(f"--model-options {json.dumps(model_options)}: {exc}; give fields of "
                         f"agents.letfuser.config.LeTFuserConfig with valid values") from None
    init_changes, init_fresh = _init_from(model, init, tuple(model_options)) if init else ([], [])
    model.to(dev)
    rng = np.random.default_rng(seed)
    out_dir = Path(out)
    train_folders = route_folders(data, exclude={"town05"})
    val_folders = route_folders(data, towns={"town05"})
    if not train_folders:
        raise ValueError(f"--data {data}: no finished training routes (towns other than town05) found; "
                         f"record some with python -m letfuser_bench.collect --towns train --out {data}")
    if not val_folders:
        k = max(1, len(train_folders) // 10)
        val_folders, train_folders = train_folders[-k:], train_folders[:-k] or train_folders
    train_set = LeTFuserDataset(train_folders, lamp_classes=lamp_classes)
    val_set = LeTFuserDataset(val_folders, lamp_classes=lamp_classes)
    if not lamp_classes:
        lamp_weight = 0.0
    if val_frames and len(val_set) > val_frames:
        val_set = Subset(val_set, np.linspace(0, len(val_set) - 1, val_frames).round().astype(int).tolist())
    if max_frames and len(train_set) > max_frames:
        train_set = Subset(train_set, sorted(rng.choice(len(train_set), max_frames, replace=False).tolist()))
    gen = torch.Generator()
    per_epoch = min(epoch_frames, len(train_set)) if epoch_frames else len(train_set)
    kinds, flags = dataset_kinds(train_set), dataset_flags(train_set)
    weights = draw_weights(kinds, flags, wait_weight, start_weight, light_weight, turn_weight, red_start_weight,
                           bend_weight)
    sampler = epoch_sampler(weights, per_epoch, gen)
    kind_shares, flag_shares = _kind_shares(kinds, weights), _flag_shares(flags, weights)
    pin = dev.type == "cuda"
    train_loader = DataLoader(train_set, batch_size=batch_size, sampler=sampler, num_workers=workers,
                              drop_last=per_epoch > batch_size, pin_memory=pin)
    val_loader = DataLoader(val_set, batch_size=batch_size, shuffle=False, num_workers=workers, pin_memory=pin)
    opt = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=TrainConfig.weight_decay)
    sched = torch.optim.lr_scheduler.ReduceLROnPlateau(opt, mode="min", factor=TrainConfig.plateau_factor,
                                                       patience=TrainConfig.plateau_patience, min_lr=TrainConfig.min_lr)
    mtl = TaskWeighting(weighting, model, lr=lr)
    start_epoch, best, since_best = 0, math.inf, 0
    if ckpt is not None:
        model.load_state_dict(ckpt["model"])
        opt.load_state_dict(ckpt["optimizer"])
        sched.load_state_dict(ckpt["scheduler"])
        with torch.no_grad():
            mtl.weights.copy_(ckpt["task_weights"])
        start_epoch, best, since_best = int(ckpt["epoch"]) + 1, float(ckpt["best"]), int(ckpt["since_best"])
        if reset_best:
            best, since_best = math.inf, 0
            sched.best, sched.num_bad_epochs, sched.cooldown_counter = sched.mode_worse, 0, 0
        if "rng" in ckpt:  # dropout and drop-path draws continue as if never interrupted
            torch.set_rng_state(ckpt["rng"])
        if dev.type == "cuda" and "cuda_rng" in ckpt:
            torch.cuda.set_rng_state(ckpt["cuda_rng"], dev)
    out_dir.mkdir(parents=True, exist_ok=True)  # only once every input has been checked
    log_path = out_dir / "log.jsonl"
    entry: dict[str, Any] = {}
    for epoch in range(start_epoch, epochs):
        t0 = time.perf_counter()
        gen.manual_seed(seed * 100003 + epoch)
        model.train()
        sums = {t: 0.0 for t in TASKS}
        n_batches = len(train_loader)
        bar = tqdm(train_loader, desc=f"epoch {epoch + 1}/{epochs}", disable=quiet, file=sys.stderr, dynamic_ncols=True)
        for b, batch in enumerate(bar):
            if speed_dropout > 0.0:
                hide = torch.rand(batch["speed"].shape[0]) < speed_dropout
                batch["speed"] = batch["speed"].masked_fill(hide[:, None], 0.0)
            if target_jitter > 0.0:
                batch["target_point"] = jitter_target_points(batch["target_point"], batch["waypoints"],
                                                             math.radians(target_jitter))
            batch = batch_to(batch, dev)
            out_ = _forward(model, batch)
            losses = task_losses(out_, batch, twice_differentiable=weighting == "mgn" and b == n_batches - 1,
                                 light_loss=light_loss, lamp_weight=lamp_weight, seg_balance=seg_balance)
            total = mtl.total(losses)
            opt.zero_grad()
            total.backward(retain_graph=weighting != "none")
            mtl.step(losses, first_batch=b == 0, last_batch=b == n_batches - 1)
            opt.step()
            for t in TASKS:
                sums[t] += float(losses[t].detach())
            bar.set_postfix_str(f"loss {float(total.detach()):.3f}")
        train_losses = {t: v / max(n_batches, 1) for t, v in sums.items()}
        val_losses, metrics = evaluate(model, val_loader, light_loss, lamp_weight, seg_balance)
        val_total = sum(val_losses.values())
        sched.step(val_total)
        improved = val_total < best - 1e-9
        if improved:
            best, since_best = val_total, 0
            save_weights(model, out_dir / "best.safetensors", extra={"epoch": epoch + 1, "val_loss": val_total,
                                                                     "metrics": _json_numbers(metrics), "weighting": weighting,
                                                                     "lamp_classes": lamp_classes,
                                                                     "lamp_weight": lamp_weight,
                                                                     "seg_balance": seg_balance})
        else:
            since_best += 1
        entry = {"epoch": epoch + 1, "train": train_losses, "val": val_losses, "val_total": val_total,
                 "weights": [float(w) for w in mtl.weights.detach()], "lr": opt.param_groups[0]["lr"],
                 "metrics": _json_numbers(metrics), "seconds": time.perf_counter() - t0, "best": best,
                 "train_frames": len(train_set), "epoch_frames": per_epoch, "val_frames": len(val_set),
                 "lr_initial": lr, "speed_dropout": speed_dropout, "weighting": weighting,
                 "wait_weight": wait_weight, "start_weight": start_weight, "kind_shares": kind_shares,
                 "light_weight": light_weight, "turn_weight": turn_weight, "red_start_weight": red_start_weight,
                 "bend_weight": bend_weight, "flag_shares": flag_shares, "target_jitter": target_jitter,
                 "speed_input": speed_input, "light_loss": light_loss, "init": init, "init_changes": init_changes,
                 "tls_pool": tls_pool, "lamp_classes": lamp_classes, "lamp_weight": lamp_weight,
                 "seg_balance": seg_balance, "model_options": model_options, "init_fresh": init_fresh,
                 "device": str(dev)}
        with log_path.open("a") as f:
            f.write(json.dumps(entry) + "\n")
        state = {"model": model.state_dict(), "optimizer": opt.state_dict(), "scheduler": sched.state_dict(),
                 "task_weights": mtl.weights.detach().clone(), "epoch": epoch, "best": best,
                 "since_best": since_best, "rng": torch.get_rng_state(), "speed_input": speed_input,
                 "tls_pool": tls_pool, "lamp_classes": lamp_classes, "lamp_weight": lamp_weight,
                 "seg_balance": seg_balance, "model_options": model_options}
        if dev.type == "cuda":
            state["cuda_rng"] = torch.cuda.get_rng_state(dev)
        torch.save(_to_cpu(state), out_dir / "last.pt.tmp")
        os.replace(out_dir / "last.pt.tmp", out_dir / "last.pt")
        plot_curves(log_path, out_dir / "curves.png")
        if not quiet:
            print(f"epoch {epoch + 1}: val {val_total:.4f} (best {best:.4f}) " +
                  " ".join(f"{k} {v:.4f}" for k, v in metrics.items()), file=sys.stderr)
        if since_best >= TrainConfig.early_stop:
            break
    return entry


def _to_cpu(obj: Any) -> Any:
    """``obj`` (nested dicts, lists, tuples) with every tensor moved to the CPU, so a checkpoint
    written on a GPU loads anywhere."""
    import torch

    if isinstance(obj, torch.Tensor):
        return obj.detach().cpu() if obj.device.type != "cpu" else obj
    if isinstance(obj, dict):
        return {k: _to_cpu(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return type(obj)(_to_cpu(v) for v in obj)
    return obj


def evaluate(model, loader, light_loss: str = "l1", lamp_weight: float = 0.0,
             seg_balance: float = 0.0) -> tuple[dict[str, float], dict[str, float]]:
    """Mean task losses (the red light's by ``light_loss``, the lamp loss's by ``lamp_weight``,
    the segmentation's with ``seg_balance`` times the class-balanced BCE)
    and the Table 3 metrics on a loader, plus the segmentation's IoU over the whole loader
    (:func:`segmentation_iou`: ``mIoU_SEG``, ``IoU_vehicle`` …; BCE_SEG alone hides a decoder
    that never predicts the small classes); with ``lamp_weight`` > 0 also the lit-lamp Dice
    per colour (``Dice_lamp_red`` …). The batches go to the model's device."""
    import torch

    from letfuser_bench.lamps import LAMP_CLASSES
    from letfuser_bench.losses import TASKS, task_losses

    model.eval()
    device = next(model.parameters()).device
    sums = {t: 0.0 for t in TASKS}
    lamp_sums = np.zeros((2, len(LAMP_CLASSES)))  # Σ p·t, Σ p + Σ t per colour
    confusion = np.zeros((23, 23), np.int64)
    msum: dict[str, float] = {}
    n_batches = 0
    with torch.inference_mode():
        for batch in loader:
            batch = batch_to(batch, device)
            o = _forward(model, batch)
            for t, v in task_losses(o, batch, light_loss=light_loss, lamp_weight=lamp_weight,
                                    seg_balance=seg_balance).items():
                sums[t] += float(v)
            if lamp_weight > 0.0:
                lamp_sums = lamp_sums + _lamp_overlap(o["segmentation"], batch["semantics"], LAMP_CLASSES)
            confusion += segmentation_confusion(o["segmentation"], batch["semantics"], o["segmentation"].shape[1])
            for k, v in task_metrics(o, batch).items():
                msum[k] = msum.get(k, 0.0) + v
            n_batches += 1
    n = max(msum.get("n", 0.0), 1.0)
    metrics = {k: v / n for k, v in msum.items() if k != "n"}
    metrics.update(segmentation_iou(confusion))
    if lamp_weight > 0.0:
        for j, colour in enumerate(LAMP_CLASSES):
            metrics[f"Dice_lamp_{colour}"] = float((2.0 * lamp_sums[0, j] + 1.0) / (lamp_sums[1, j] + 1.0))
    return {t: v / max(n_batches, 1) for t, v in sums.items()}, metrics


def _json_numbers(metrics: dict[str, float]) -> dict[str, float | None]:
    """``metrics`` with NaN (a class without labelled pixels) as None, so the JSON stays strict."""
    return {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in metrics.items()}


def _lamp_overlap(prob: Any, labels: Any, classes: dict[str, int]) -> np.ndarray:
    """(2, colours): Σ p·t and Σ p + Σ t of each lamp class's scores against its labels."""
    out = np.zeros((2, len(classes)))
    for j, c in enumerate(classes.values()):
        p, t = prob[:, c], (labels == c).to(prob.dtype)
        out[0, j], out[1, j] = float((p * t).sum()), float(p.sum() + t.sum())
    return out


def plot_curves(log_path: Path, png: Path) -> None:
    """Training curves (per-task validation losses, weights, metrics) as a PNG."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # plotting is optional
        return
    rows = [json.loads(l) for l in log_path.read_text().splitlines() if l.strip()]
    if not rows:
        return
    ep = [r["epoch"] for r in rows]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4))
    for t in rows[0]["train"]:
        ax[0].plot(ep, [r["val"][t] for r in rows], label=t)
    ax[0].plot(ep, [r["val_total"] for r in rows], "k--", label="total")
    ax[0].set_title("validation losses")
    ax[0].set_yscale("log")
    ax[0].legend(fontsize=7)
    w = np.array([r["weights"] for r in rows])
    for i, t in enumerate(rows[0]["train"]):
        ax[1].plot(ep, w[:, i], label=t)
    ax[1].set_title("task weights")
    keys = list(dict.fromkeys(k for r in rows for k in r["metrics"]))  # a resumed stage may log other metrics
    for k in keys:
        ax[2].plot(ep, [math.nan if r["metrics"].get(k) is None else r["metrics"][k] for r in rows], label=k)
    ax[2].set_title("validation metrics")
    ax[2].legend(fontsize=7)
    for a in ax:
        a.set_xlabel("epoch")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def _number(flag: str, text: str, kind: type) -> Any:
    """``kind(text)``, or a ValueError that names the flag."""
    try:
        return kind(text)
    except ValueError:
        raise ValueError(f"{flag} {text!r}: give {'an integer' if kind is int else 'a number'}") from None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.train", description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="lite", help="lite or paper")
    ap.add_argument("--data", required=True, help="folder written by letfuser_bench.collect")
    ap.add_argument("--epochs", default="40")
    ap.add_argument("--resume", default=None, help="a last.pt checkpoint")
    ap.add_argument("--out", default="runs/letfuser")
    ap.add_argument("--weighting", default="mgn", help="mgn (as coded), gradnorm (as meant) or none")
    ap.add_argument("--batch-size", default=str(TrainConfig.batch_size))
    ap.add_argument("--max-frames", default="0", help="train on at most this many frames (0 = all)")
    ap.add_argument("--epoch-frames", default="0",
                    help="frames per epoch, drawn at random each epoch (0 = as many as the set holds: one pass "
                         "unless a --*-weight flag makes the draw weighted)")
    ap.add_argument("--val-frames", default="0", help="validate on this many evenly spaced frames (0 = all)")
    ap.add_argument("--lr", default=str(TrainConfig.lr), help="AdamW learning rate (paper: 1e-4)")
    ap.add_argument("--speed-dropout", default="0", help="share of training samples fed speed 0 (paper: 0)")
    ap.add_argument("--no-speed-input", action="store_true",
                    help="the network does not see the measured speed (the shipped weights; paper: it does)")
    ap.add_argument("--reset-best", action="store_true",
                    help="with --resume: start a new stage (clear the best validation loss and the plateau count)")
    ap.add_argument("--wait-weight", default="1",
                    help="draw weight in (0, 1000] of standing frames where the expert stays put (paper: 1)")
    ap.add_argument("--start-weight", default="1",
                    help="draw weight in (0, 1000] of standing frames where the expert moves off (paper: 1)")
    ap.add_argument("--light-weight", default="1",
                    help="draw-weight factor in (0, 1000] of frames where the expert stops for a red light (paper: 1)")
    ap.add_argument("--turn-weight", default="1",
                    help="draw-weight factor in (0, 1000] of frames where the expert turns by 15 deg or more "
                         "within the label horizon (paper: 1)")
    ap.add_argument("--bend-weight", default="1",
                    help="draw-weight factor in (0, 1000] of moving frames whose target point lies 15 deg or more "
                         "off the heading while the expert keeps straight (a route point beyond a bend; paper: 1)")
    ap.add_argument("--target-jitter", default="0",
                    help="turn the target point of training samples whose labels keep straight by a random angle of at "
                         "most this many degrees in [0, 90], so the images say when to steer (paper: 0)")
    ap.add_argument("--red-start-weight", default="1",
                    help="draw-weight factor in [0, 1000] of standing frames that show a red or yellow light "
                         "while their labels move off (the light turns green after the frame; paper: 1)")
    ap.add_argument("--light-loss", default="l1",
                    help="loss of the red-light head: l1 on its probability (paper) or bce on its logit")
    ap.add_argument("--tls-pool", default="avg",
                    help="red-light head pooling of the stage-3 tokens: avg (paper) or max")
    ap.add_argument("--lamp-classes", action="store_true",
                    help="relabel lit traffic-light lamps by colour in the segmentation target and add a "
                         "per-colour balanced BCE + Dice to the loss (not the paper)")
    ap.add_argument("--lamp-weight", default=None,
                    help="with --lamp-classes: weight in (0, 100] of the lit-lamp loss within the segmentation task "
                         "(default 0.25)")
    ap.add_argument("--seg-balance", default="0",
                    help="weight in [0, 100] of a class-balanced BCE added to the segmentation loss, so the small "
                         "classes (vehicles, pedestrians, lights) weigh as much as the road (paper: 0)")
    ap.add_argument("--model-options", default="{}",
                    help='JSON object of config fields to replace, as in an agent config\'s "model_options" '
                         '(e.g. \'{"decoder_channels": [64, 32, 16, 8], "final_channels": 8}\'; the speed input '
                         'and the red-light pooling have their own flags)')
    ap.add_argument("--init", default=None,
                    help="start from this weights file (.safetensors) with a fresh optimiser (fine-tuning)")
    ap.add_argument("--device", default="cpu", help="where to train: cpu, cuda or cuda:N (paper: a GPU)")
    ap.add_argument("--workers", default="0", help="data-loader processes")
    ap.add_argument("--threads", default="0", help="torch threads (0 = default)")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    try:
        if args.config not in ("lite", "paper"):
            raise ValueError(f"--config {args.config!r}: valid configs are lite, paper")
        if args.weighting not in ("mgn", "gradnorm", "none"):
            raise ValueError(f"--weighting {args.weighting!r}: valid are mgn, gradnorm, none")
        epochs, bs, max_frames, workers, threads, epoch_frames, val_frames = (
            _number(flag, text, int) for flag, text in (
                ("--epochs", args.epochs), ("--batch-size", args.batch_size), ("--max-frames", args.max_frames),
                ("--workers", args.workers), ("--threads", args.threads), ("--epoch-frames", args.epoch_frames),
                ("--val-frames", args.val_frames)))
        lr, speed_dropout = _number("--lr", args.lr, float), _number("--speed-dropout", args.speed_dropout, float)
        if not (0.0 <= speed_dropout < 1.0):
            raise ValueError(f"--speed-dropout {args.speed_dropout}: give a share in [0, 1)")
        target_jitter = _number("--target-jitter", args.target_jitter, float)
        if not (math.isfinite(target_jitter) and 0.0 <= target_jitter <= 90.0):
            raise ValueError(f"--target-jitter {args.target_jitter}: give an angle in [0, 90] degrees (0 = as recorded)")
        kind_weights = {}
        for flag, text in (("--wait-weight", args.wait_weight), ("--start-weight", args.start_weight),
                           ("--light-weight", args.light_weight), ("--turn-weight", args.turn_weight),
                           ("--red-start-weight", args.red_start_weight), ("--bend-weight", args.bend_weight)):
            try:
                value = float(text)
            except ValueError:
                value = math.nan
            zero_ok = flag == "--red-start-weight"  # a small subset: leaving it out leaves frames to draw
            if not (math.isfinite(value) and (0.0 <= value if zero_ok else 0.0 < value) and value <= 1000.0):
                span = "[0, 1000]" if zero_ok else "(0, 1000]"
                raise ValueError(f"{flag} {text}: give a draw weight in {span} (1 = as recorded)")
            kind_weights[flag] = value
        if args.lamp_weight is not None and not args.lamp_classes:
            raise ValueError("--lamp-weight needs --lamp-classes (the lamp loss reads the lamp labels)")
        lamp_weight = _number("--lamp-weight", args.lamp_weight or "0.25", float)
        if not (math.isfinite(lamp_weight) and 0.0 < lamp_weight <= 100.0):
            raise ValueError(f"--lamp-weight {args.lamp_weight}: give a weight in (0, 100]")
        try:
            model_options = json.loads(args.model_options)
        except ValueError:
            model_options = None
        if not isinstance(model_options, dict):
            raise ValueError(f"--model-options {args.model_options!r}: give a JSON object, e.g. "
                             f"'{{\"final_channels\": 8}}'")
        seg_balance = _number("--seg-balance", args.seg_balance, float)
        if not (math.isfinite(seg_balance) and 0.0 <= seg_balance <= 100.0):
            raise ValueError(f"--seg-balance {args.seg_balance}: give a weight in [0, 100] (0 = the paper's loss)")
        if epochs < 1 or bs < 1 or min(max_frames, workers, threads, epoch_frames, val_frames) < 0:
            raise ValueError("--epochs and --batch-size must be >= 1; --max-frames, --epoch-frames, --val-frames, "
                             "--workers, --threads >= 0")
        if not (0.0 < lr < 1.0):
            raise ValueError(f"--lr {args.lr}: give a learning rate in (0, 1)")
        if not Path(args.data).is_dir():
            raise ValueError(f"--data {args.data}: no such folder")
        if args.resume and not Path(args.resume).is_file():
            raise ValueError(f"--resume {args.resume}: no such checkpoint")
        resolve_device(args.device)
        if args.init and not Path(args.init).is_file():
            raise ValueError(f"--init {args.init}: no such weights file (give a .safetensors written by train, "
                             f"e.g. RUN/best.safetensors)")
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    import torch

    if threads:
        torch.set_num_threads(threads)
    try:
        entry = train(args.config, args.data, args.out, epochs, args.weighting, args.resume, bs, max_frames, workers,
                      quiet=args.quiet, epoch_frames=epoch_frames, val_frames=val_frames, lr=lr,
                      speed_dropout=speed_dropout, wait_weight=kind_weights["--wait-weight"],
                      start_weight=kind_weights["--start-weight"], speed_input=not args.no_speed_input,
                      reset_best=args.reset_best, light_weight=kind_weights["--light-weight"],
                      turn_weight=kind_weights["--turn-weight"], light_loss=args.light_loss, init=args.init,
                      red_start_weight=kind_weights["--red-start-weight"],
                      tls_pool=args.tls_pool, lamp_classes=args.lamp_classes,
                      lamp_weight=lamp_weight, seg_balance=seg_balance, model_options=model_options,
                      bend_weight=kind_weights["--bend-weight"], target_jitter=target_jitter,
                      device=args.device)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps({k: entry.get(k) for k in ("epoch", "val_total", "best", "metrics")}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
