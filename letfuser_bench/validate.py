"""Validation metrics of a weights file: ``python -m letfuser_bench.validate``.

    python -m letfuser_bench.validate WEIGHTS.safetensors --data DIR [--val-frames 600]
        [--batch-size 20] [--threads N] [--device cpu|cuda|cuda:N]

Scores a network on the validation split that ``train`` uses
(:func:`letfuser_bench.training.split.split_folders`: the recordings of validation route sets in
``DIR``, never those of evaluation routes; ``--val-frames N`` takes N evenly spaced frames, as
``train --val-frames`` does; the losses are means of per-batch means, so give the run's
``--batch-size`` to match its log) and prints the validation losses and metrics as JSON: the
paper's Table 3 (Acc_TL, MAE_SP, BCE_SEG, MAE_WP, MAE_ST, MAE_TH, MAE_BR) and the segmentation's IoU (``mIoU_SEG``,
``IoU_road``, ``IoU_vehicle``, ``IoU_pedestrian``, ``IoU_traffic_light``; null for a class
without labelled pixels) and the light head's ``recall_TL`` and ``precision_TL``; the
segmentation loss is the one the weights were trained with (``seg_loss`` in their sidecar).
The model card's rows were scored on town05 recordings of evaluation routes, which this split
no longer reads. The work is :func:`letfuser_bench.training.trainer.evaluate`.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

__all__ = ["main", "validate"]

_RETIRED_TRIALS = ("lamp_classes", "seg_balance")
"""Training-record keys of trials that are no longer in the trainer: their losses cannot be reproduced."""


def validate(weights: str, data: str, val_frames: int = 0, quiet: bool = True, batch_size: int = 20,
             device: str = "cpu") -> dict[str, Any]:
    """``{"weights", "val_frames", "val", "val_total", "metrics"}`` of ``weights`` on ``data``'s
    validation split (see the module docstring), computed on ``device``. Raises ``ValueError``
    (or the agent's ``WeightsError``) on bad input."""
    from torch.utils.data import DataLoader
    from tqdm import tqdm

    from letfuser_bench.agents.letfuser import build_model, load_weights
    from letfuser_bench.agents.letfuser.weights import read_weights_config, sidecar_path
    from letfuser_bench.training.dataset import LeTFuserDataset, evenly_spaced
    from letfuser_bench.training.metrics import json_numbers
    from letfuser_bench.training.split import split_folders
    from letfuser_bench.training.trainer import evaluate, resolve_device

    folders = split_folders(data).val  # the trainer's validation split
    if not folders:
        raise ValueError(f"--data {data}: no finished validation or training routes to validate on; record some "
                         f"with python -m letfuser_bench.collect --routes town05_val --out {data}")
    extra = _training_record(sidecar_path(weights))
    retired = [k for k in _RETIRED_TRIALS if extra.get(k)]
    if retired:
        raise ValueError(f"{weights}: trained with the retired trial option {retired[0]} (its JSON sidecar says "
                         f"so), whose loss this version no longer computes; validate a file trained without it")
    dev = resolve_device(device)
    model = build_model(read_weights_config(weights))
    load_weights(model, weights)
    model.to(dev)
    val_set: Any = evenly_spaced(LeTFuserDataset(folders), val_frames)
    loader = DataLoader(val_set, batch_size=batch_size, shuffle=False, pin_memory=dev.type == "cuda")
    batches = tqdm(loader, desc="validate", disable=quiet, file=sys.stderr, dynamic_ncols=True, unit="batch")
    seg_loss = extra.get("seg_loss", "paper")  # the loss the run trained with, so that the log is reproduced
    losses, metrics = evaluate(model, batches, seg_loss=seg_loss if isinstance(seg_loss, str) else "paper")
    return {"weights": str(weights), "val_frames": len(val_set), "val": losses,
            "val_total": sum(losses.values()), "metrics": json_numbers(metrics)}


def _training_record(side: Path) -> dict[str, Any]:
    """The ``extra`` of a weights file's JSON sidecar (``{}`` when it has none)."""
    try:
        extra = json.loads(side.read_text()).get("extra", {})
    except (OSError, ValueError, AttributeError):
        return {}
    return extra if isinstance(extra, dict) else {}


def main(argv: list[str] | None = None) -> int:
    from letfuser_bench.agents.base import AgentInputError
    from letfuser_bench.training.options import parse_number

    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.validate", description=__doc__.splitlines()[0])
    ap.add_argument("weights", help="a LeTFuser .safetensors file (the shipped one, or RUN/best.safetensors)")
    ap.add_argument("--data", required=True, help="folder written by letfuser_bench.collect")
    ap.add_argument("--val-frames", default="0", help="validate on this many evenly spaced frames (0 = all)")
    ap.add_argument("--batch-size", default="20", help="frames per batch (train's default: 20)")
    ap.add_argument("--threads", default="0", help="torch threads (0 = default)")
    ap.add_argument("--device", default="cpu", help="where to run the network: cpu, cuda or cuda:N")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    try:
        val_frames, threads, batch_size = (parse_number(f, t, int) for f, t in (
            ("--val-frames", args.val_frames), ("--threads", args.threads), ("--batch-size", args.batch_size)))
        if val_frames < 0 or threads < 0 or batch_size < 1:
            raise ValueError("--val-frames and --threads must be >= 0, --batch-size >= 1")
        if not Path(args.data).is_dir():
            raise ValueError(f"--data {args.data}: no such folder")
        if threads:
            import torch

            torch.set_num_threads(threads)
        result = validate(args.weights, args.data, val_frames, quiet=args.quiet, batch_size=batch_size,
                          device=args.device)
    except (ValueError, AgentInputError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
