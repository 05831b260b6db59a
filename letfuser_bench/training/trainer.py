"""The training loop: setup → epochs (train, validate, keep the best, checkpoint) → the last log entry.

The split is :func:`letfuser_bench.training.split.split_folders`: training uses the folders of
training route sets, validation the folders of validation route sets (``town05_val.xml``; if
there are none, the last 10 % of the training routes), and folders of evaluation routes
(``town05_short``, ``town05_long``, ``smoke``, and unmarked town05 folders of older data sets)
are never read. AdamW,
ReduceLROnPlateau on the validation loss, early stop after ``early_stop`` epochs without
improvement (:class:`~letfuser_bench.training.options.TrainOptions` holds every constant);
the best model by validation loss is kept as ``<out>/best.safetensors`` (with its JSON),
``<out>/last.pt`` holds everything needed to resume (:mod:`letfuser_bench.training.checkpoints`),
``<out>/log.jsonl`` one entry per epoch (task losses, loss weights, the Table 3 metrics and the
run's options), ``<out>/curves.png`` plots them.

Determinism: the network is built and initialised on the CPU from ``torch.manual_seed(seed)``
and then moved; the draws of the data (epoch sampling: the generator reseeded with
``seed · 100003 + epoch``; speed dropout: torch's CPU generator, whose state the checkpoint
keeps) stay on the CPU, so a resumed run continues bit for bit as an uninterrupted one, and a
GPU run starts from the same weights and sees the same samples as a CPU run (its float results
differ: other kernels).
"""
from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from letfuser_bench.envs.world.semantics import N_CLASSES
from letfuser_bench.training.checkpoints import init_from, load_checkpoint, save_checkpoint, stored_options
from letfuser_bench.training.curves import plot_curves
from letfuser_bench.training.metrics import (
    json_numbers,
    red_light_counts,
    red_light_scores,
    segmentation_confusion,
    segmentation_iou,
    task_metrics,
)
from letfuser_bench.training.options import TrainOptions, resume_conflicts
from letfuser_bench.training.sampling import dataset_kinds, epoch_sampler, kind_sampling_weights, kind_shares

__all__ = ["Run", "batch_to", "check_inputs", "evaluate", "resolve_device", "train"]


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


def check_inputs(options: TrainOptions) -> None:
    """The checks on the files and the device an option names; a ValueError naming the flag and the fix."""
    if not Path(options.data).is_dir():
        raise ValueError(f"--data {options.data}: no such folder")
    if options.resume and not Path(options.resume).is_file():
        raise ValueError(f"--resume {options.resume}: no such checkpoint")
    if options.init and not Path(options.init).is_file():
        raise ValueError(f"--init {options.init}: no such weights file (give a .safetensors written by train, "
                         f"e.g. RUN/best.safetensors)")
    resolve_device(options.device)


def _forward(model: Any, batch: dict[str, Any]) -> dict[str, Any]:
    return model(batch["rgb"], batch["depth"], batch["target_point"], batch["speed"], batch["command"])


@dataclass
class Run:
    """The live state of a training run (what :func:`train`'s steps share).

    Attributes:
        options: the run's options.
        device: where the network trains.
        model, opt, sched, mtl: the network, AdamW, ReduceLROnPlateau, the task weighting.
        train_set, val_set: the datasets (``Subset`` where the frame options cut them).
        train_loader, val_loader: their loaders; gen: the epoch sampler's generator.
        per_epoch: training frames per epoch; shares: expected share of each frame kind.
        start_epoch, best, since_best: the epoch to start at (0-based), the best validation
            loss so far, the epochs since it.
        init_changes, init_fresh: with ``init``, the config fields that differ from the file's
            and the tensors left fresh.
    """

    options: TrainOptions
    device: Any
    model: Any
    opt: Any
    sched: Any
    mtl: Any
    train_set: Any
    val_set: Any
    train_loader: Any
    val_loader: Any
    gen: Any
    per_epoch: int
    shares: dict[str, float]
    start_epoch: int = 0
    best: float = math.inf
    since_best: int = 0
    init_changes: tuple[str, ...] = ()
    init_fresh: tuple[str, ...] = ()


def train(options: TrainOptions) -> dict[str, Any]:
    """Train and return the final log entry (empty when the checkpoint has reached ``epochs``)."""
    check_inputs(options)
    ckpt = _checked_checkpoint(options) if options.resume else None
    run = _setup(options, ckpt)
    out_dir = Path(options.out)
    out_dir.mkdir(parents=True, exist_ok=True)  # only once every input has been checked
    entry: dict[str, Any] = {}
    for epoch in range(run.start_epoch, options.epochs):
        t0 = time.perf_counter()
        train_losses = _train_epoch(run, epoch)
        val_losses, metrics = evaluate(run.model, run.val_loader, seg_loss=options.seg_loss)
        val_total = sum(val_losses.values())
        run.sched.step(val_total)
        if val_total < run.best - 1e-9:
            run.best, run.since_best = val_total, 0
            _save_best(run, out_dir, epoch, val_total, metrics)
        else:
            run.since_best += 1
        entry = _log_entry(run, epoch, train_losses, val_losses, val_total, metrics, time.perf_counter() - t0)
        with (out_dir / "log.jsonl").open("a") as f:
            f.write(json.dumps(entry) + "\n")
        save_checkpoint(_state(run, epoch), out_dir)
        plot_curves(out_dir / "log.jsonl", out_dir / "curves.png")
        if not options.quiet:
            print(f"epoch {epoch + 1}: val {val_total:.4f} (best {run.best:.4f}) " +
                  " ".join(f"{k} {v:.4f}" for k, v in metrics.items()), file=sys.stderr)
        if run.since_best >= options.early_stop:
            break
    return entry


def _checked_checkpoint(options: TrainOptions) -> dict[str, Any]:
    """The ``--resume`` checkpoint, or a ValueError naming every option that differs from its own."""
    ckpt = load_checkpoint(options.resume)
    conflicts = resume_conflicts(stored_options(ckpt), options)
    if conflicts:
        raise ValueError(f"--resume {options.resume}: the checkpoint was trained with other options "
                         f"({'; '.join(conflicts)}); give the same to continue it (--reset-best also lets "
                         f"the speed input change, for a new stage)")
    return ckpt


def _build_model(options: TrainOptions) -> Any:
    from letfuser_bench.agents.letfuser import build_model

    try:
        return build_model(options.config, speed_input=options.speed_input, **options.model_options)
    except (TypeError, ValueError, ArithmeticError, IndexError, RuntimeError) as exc:
        raise ValueError(f"--model-options {json.dumps(options.model_options)}: {exc}; give fields of "
                         f"letfuser_bench.agents.letfuser.config.LeTFuserConfig with valid values") from None


def _datasets(options: TrainOptions, rng: np.random.Generator) -> tuple[Any, Any]:
    """(training set, validation set), cut by ``max_frames`` (drawn by ``rng``) and ``val_frames``."""
    from torch.utils.data import Subset

    from letfuser_bench.training.dataset import LeTFuserDataset, evenly_spaced
    from letfuser_bench.training.split import split_folders

    split = split_folders(options.data)
    if not split.train:
        raise ValueError(f"--data {options.data}: no finished training routes found (evaluation routes never "
                         f"train); record some with python -m letfuser_bench.collect --towns train "
                         f"--out {options.data}")
    if split.val_source != "validation routes" and not options.quiet:
        print(f"note: --data {options.data} holds no validation routes: validating on {len(split.val)} held-out "
              f"training route(s); record validation data with python -m letfuser_bench.collect --routes "
              f"town05_val --out {options.data}", file=sys.stderr)
    train_set: Any = LeTFuserDataset(split.train)
    val_set = evenly_spaced(LeTFuserDataset(split.val), options.val_frames)
    if options.max_frames and len(train_set) > options.max_frames:
        train_set = Subset(train_set, sorted(rng.choice(len(train_set), options.max_frames, replace=False).tolist()))
    return train_set, val_set


def _setup(options: TrainOptions, ckpt: dict[str, Any] | None) -> Run:
    """Model (seeded, on the CPU, then moved), data, loaders, optimiser, scheduler and task
    weighting, restored from ``ckpt`` when resuming."""
    import torch
    from torch.utils.data import DataLoader

    from letfuser_bench.training.losses import TaskWeighting

    if options.threads:
        torch.set_num_threads(options.threads)
    dev = resolve_device(options.device)
    torch.manual_seed(options.seed)
    model = _build_model(options)
    changes, fresh = init_from(model, options.init, tuple(options.model_options)) if options.init else ([], [])
    model.to(dev)
    train_set, val_set = _datasets(options, np.random.default_rng(options.seed))
    gen = torch.Generator()
    per_epoch = min(options.epoch_frames, len(train_set)) if options.epoch_frames else len(train_set)
    kinds = dataset_kinds(train_set)
    weights = kind_sampling_weights(kinds, options.wait_weight, options.start_weight)
    pin = dev.type == "cuda"
    train_loader = DataLoader(train_set, batch_size=options.batch_size, sampler=epoch_sampler(weights, per_epoch, gen),
                              num_workers=options.workers, drop_last=per_epoch > options.batch_size, pin_memory=pin)
    val_loader = DataLoader(val_set, batch_size=options.batch_size, shuffle=False, num_workers=options.workers,
                            pin_memory=pin)
    opt = torch.optim.AdamW(model.parameters(), lr=options.lr, weight_decay=options.weight_decay)
    sched = torch.optim.lr_scheduler.ReduceLROnPlateau(opt, mode="min", factor=options.plateau_factor,
                                                       patience=options.plateau_patience, min_lr=options.min_lr)
    run = Run(options, dev, model, opt, sched, TaskWeighting(options.weighting, model, lr=options.lr), train_set,
              val_set, train_loader, val_loader, gen, per_epoch, kind_shares(kinds, weights),
              init_changes=tuple(changes), init_fresh=tuple(fresh))
    if ckpt is not None:
        _restore(run, ckpt)
    return run


def _restore(run: Run, ckpt: dict[str, Any]) -> None:
    """Continue from a checkpoint: model, optimiser, scheduler, task weights, counters, RNG state
    (with ``reset_best``: a new stage, the best loss and the plateau record cleared)."""
    import torch

    run.model.load_state_dict(ckpt["model"])
    run.opt.load_state_dict(ckpt["optimizer"])
    run.sched.load_state_dict(ckpt["scheduler"])
    with torch.no_grad():
        run.mtl.weights.copy_(ckpt["task_weights"])
    run.start_epoch, run.best, run.since_best = int(ckpt["epoch"]) + 1, float(ckpt["best"]), int(ckpt["since_best"])
    if run.options.reset_best:
        run.best, run.since_best = math.inf, 0
        run.sched.best, run.sched.num_bad_epochs, run.sched.cooldown_counter = run.sched.mode_worse, 0, 0
    if "rng" in ckpt:  # dropout and drop-path draws continue as if never interrupted
        torch.set_rng_state(ckpt["rng"])
    if run.device.type == "cuda" and "cuda_rng" in ckpt:
        torch.cuda.set_rng_state(ckpt["cuda_rng"], run.device)


def _train_epoch(run: Run, epoch: int) -> dict[str, float]:
    """One epoch over the seeded draw of training frames; returns the mean task losses."""
    import torch
    from tqdm import tqdm

    from letfuser_bench.training.losses import TASKS, task_losses

    o = run.options
    run.gen.manual_seed(o.seed * 100003 + epoch)
    run.model.train()
    sums = {t: 0.0 for t in TASKS}
    n_batches = len(run.train_loader)
    bar = tqdm(run.train_loader, desc=f"epoch {epoch + 1}/{o.epochs}", disable=o.quiet, file=sys.stderr,
               dynamic_ncols=True)
    for b, batch in enumerate(bar):
        if o.speed_dropout > 0.0:  # the speed label stays true; validation always sees the speed
            hide = torch.rand(batch["speed"].shape[0]) < o.speed_dropout
            batch["speed"] = batch["speed"].masked_fill(hide[:, None], 0.0)
        batch = batch_to(batch, run.device)
        losses = task_losses(_forward(run.model, batch), batch,
                             twice_differentiable=o.weighting == "mgn" and b == n_batches - 1, seg_loss=o.seg_loss)
        total = run.mtl.total(losses)
        run.opt.zero_grad()
        total.backward(retain_graph=o.weighting != "none")
        run.mtl.step(losses, first_batch=b == 0, last_batch=b == n_batches - 1)
        run.opt.step()
        for t in TASKS:
            sums[t] += float(losses[t].detach())
        bar.set_postfix_str(f"loss {float(total.detach()):.3f}")
    return {t: v / max(n_batches, 1) for t, v in sums.items()}


def _save_best(run: Run, out_dir: Path, epoch: int, val_total: float, metrics: dict[str, float]) -> None:
    from letfuser_bench.agents.letfuser import save_weights

    save_weights(run.model, out_dir / "best.safetensors", extra={
        "epoch": epoch + 1, "val_loss": val_total, "metrics": json_numbers(metrics),
        "weighting": run.options.weighting, "seg_loss": run.options.seg_loss})


def _log_entry(run: Run, epoch: int, train_losses: dict[str, float], val_losses: dict[str, float],
               val_total: float, metrics: dict[str, float], seconds: float) -> dict[str, Any]:
    """One ``log.jsonl`` line: the epoch's figures, the data it drew and the run's options."""
    return {"epoch": epoch + 1, "train": train_losses, "val": val_losses, "val_total": val_total,
            "weights": [float(w) for w in run.mtl.weights.detach()], "lr": run.opt.param_groups[0]["lr"],
            "metrics": json_numbers(metrics), "seconds": seconds, "best": run.best,
            "train_frames": len(run.train_set), "epoch_frames": run.per_epoch, "val_frames": len(run.val_set),
            "kind_shares": run.shares, "init_changes": list(run.init_changes), "init_fresh": list(run.init_fresh),
            "device": str(run.device), "options": run.options.to_dict()}


def _state(run: Run, epoch: int) -> dict[str, Any]:
    """What ``last.pt`` holds after ``epoch`` (:mod:`letfuser_bench.training.checkpoints`)."""
    import torch

    state = {"model": run.model.state_dict(), "optimizer": run.opt.state_dict(), "scheduler": run.sched.state_dict(),
             "task_weights": run.mtl.weights.detach().clone(), "epoch": epoch, "best": run.best,
             "since_best": run.since_best, "rng": torch.get_rng_state(), "options": run.options.to_dict()}
    if run.device.type == "cuda":
        state["cuda_rng"] = torch.cuda.get_rng_state(run.device)
    return state


def evaluate(model: Any, loader: Any, seg_loss: str = "paper") -> tuple[dict[str, float], dict[str, float]]:
    """Mean task losses (the segmentation's by ``seg_loss``, as the run trains) and the Table 3
    metrics on a loader, plus the light head's recall and precision (``recall_TL``,
    ``precision_TL``) and the segmentation's IoU over the
    whole loader (:func:`~letfuser_bench.training.metrics.segmentation_iou`: ``mIoU_SEG``,
    ``IoU_vehicle`` …; BCE_SEG alone hides a decoder that never predicts the small classes).
    The batches go to the model's device."""
    import torch

    from letfuser_bench.training.losses import TASKS, task_losses

    model.eval()
    device = next(model.parameters()).device
    sums = {t: 0.0 for t in TASKS}
    confusion = np.zeros((N_CLASSES, N_CLASSES), np.int64)
    lights = np.zeros(3, np.int64)
    msum: dict[str, float] = {}
    n_batches = 0
    with torch.inference_mode():
        for batch in loader:
            batch = batch_to(batch, device)
            o = _forward(model, batch)
            for t, v in task_losses(o, batch, seg_loss=seg_loss).items():
                sums[t] += float(v)
            confusion += segmentation_confusion(o["segmentation"], batch["semantics"], o["segmentation"].shape[1])
            lights += red_light_counts(o, batch)
            for k, v in task_metrics(o, batch).items():
                msum[k] = msum.get(k, 0.0) + v
            n_batches += 1
    n = max(msum.get("n", 0.0), 1.0)
    metrics = {k: v / n for k, v in msum.items() if k != "n"}
    metrics.update(segmentation_iou(confusion))
    metrics.update(red_light_scores(lights))
    return {t: v / max(n_batches, 1) for t, v in sums.items()}, metrics
