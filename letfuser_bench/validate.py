"""Validation metrics of a weights file: ``python -m letfuser_bench.validate``.

    python -m letfuser_bench.validate WEIGHTS.safetensors --data DIR [--val-frames 600]
        [--batch-size 20] [--light-loss l1|bce] [--threads N] [--device cpu|cuda|cuda:N]

Scores a network on the validation split that ``train`` uses (the town05 recordings of
``DIR``; ``--val-frames N`` takes N evenly spaced frames, as ``train --val-frames`` does; the
losses are means of per-batch means, so give the run's ``--batch-size`` to match its log) and
prints the validation losses and metrics as JSON: the paper's Table 3 (Acc_TL, MAE_SP,
BCE_SEG, MAE_WP, MAE_ST, MAE_TH, MAE_BR) and the segmentation's IoU (``mIoU_SEG``,
``IoU_road``, ``IoU_vehicle``, ``IoU_pedestrian``, ``IoU_traffic_light``; null for a class
without labelled pixels). A file trained with ``train --lamp-classes`` (its JSON sidecar says
so) is scored on the relabelled lamps with its ``--lamp-weight``, and one trained with
``--seg-balance W`` with that term, as its run validated. With
the shipped file and ``--val-frames 600`` it reproduces the model card's epoch-24 row.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["main", "validate"]


def validate(weights: str, data: str, val_frames: int = 0, light_loss: str = "l1",
             quiet: bool = True, batch_size: int = 20, device: str = "cpu") -> dict[str, Any]:
    """``{"weights", "val_frames", "val", "val_total", "metrics"}`` of ``weights`` on ``data``'s
    validation split (see the module docstring), computed on ``device``. Raises ``ValueError``
    (or the agent's ``WeightsError``) on bad input."""
    from torch.utils.data import DataLoader, Subset
    from tqdm import tqdm

    from agents.letfuser import build_model, load_weights
    from agents.letfuser.weights import read_weights_config, sidecar_path
    from letfuser_bench.dataset import LeTFuserDataset, route_folders
    from letfuser_bench.losses import LIGHT_LOSSES
    from letfuser_bench.train import _json_numbers, evaluate, resolve_device

    if light_loss not in LIGHT_LOSSES:
        raise ValueError(f"--light-loss {light_loss!r}: valid are {', '.join(LIGHT_LOSSES)}")
    folders = route_folders(data, towns={"town05"})
    if not folders:
        raise ValueError(f"--data {data}: no finished town05 routes to validate on; record some with "
                         f"python -m letfuser_bench.collect --towns town05 --out {data}")
    dev = resolve_device(device)
    model = build_model(read_weights_config(weights))
    load_weights(model, weights)
    model.to(dev)
    extra = _training_record(sidecar_path(weights))
    lamp_classes = bool(extra.get("lamp_classes", False))
    lamp_weight = float(extra.get("lamp_weight", 0.25)) if lamp_classes else 0.0
    seg_balance = float(extra.get("seg_balance", 0.0))
    val_set: Any = LeTFuserDataset(folders, lamp_classes=lamp_classes)
    if val_frames and len(val_set) > val_frames:
        val_set = Subset(val_set, np.linspace(0, len(val_set) - 1, val_frames).round().astype(int).tolist())
    loader = DataLoader(val_set, batch_size=batch_size, shuffle=False, pin_memory=dev.type == "cuda")
    batches = tqdm(loader, desc="validate", disable=quiet, file=sys.stderr, dynamic_ncols=True, unit="batch")
    losses, metrics = evaluate(model, batches, light_loss, lamp_weight, seg_balance)
    return {"weights": str(weights), "val_frames": len(val_set), "lamp_classes": lamp_classes,
            "seg_balance": seg_balance, "val": losses,
            "val_total": sum(losses.values()), "metrics": _json_numbers(metrics)}


def _training_record(side: Path) -> dict[str, Any]:
    """The ``extra`` of a weights file's JSON sidecar (``{}`` when it has none)."""
    try:
        extra = json.loads(side.read_text()).get("extra", {})
    except (OSError, ValueError, AttributeError):
        return {}
    return extra if isinstance(extra, dict) else {}


def main(argv: list[str] | None = None) -> int:
    from agents.base import AgentInputError
    from letfuser_bench.train import _number

    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.validate", description=__doc__.splitlines()[0])
    ap.add_argument("weights", help="a LeTFuser .safetensors file (the shipped one, or RUN/best.safetensors)")
    ap.add_argument("--data", required=True, help="folder written by letfuser_bench.collect")
    ap.add_argument("--val-frames", default="0", help="validate on this many evenly spaced frames (0 = all)")
    ap.add_argument("--batch-size", default="20", help="frames per batch (train's default: 20)")
    ap.add_argument("--light-loss", default="l1", help="red-light loss to report: l1 (paper) or bce")
    ap.add_argument("--threads", default="0", help="torch threads (0 = default)")
    ap.add_argument("--device", default="cpu", help="where to run the network: cpu, cuda or cuda:N")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    try:
        val_frames, threads, batch_size = (_number(f, t, int) for f, t in (
            ("--val-frames", args.val_frames), ("--threads", args.threads), ("--batch-size", args.batch_size)))
        if val_frames < 0 or threads < 0 or batch_size < 1:
            raise ValueError("--val-frames and --threads must be >= 0, --batch-size >= 1")
        if not Path(args.data).is_dir():
            raise ValueError(f"--data {args.data}: no such folder")
        if threads:
            import torch

            torch.set_num_threads(threads)
        result = validate(args.weights, args.data, val_frames, args.light_loss, quiet=args.quiet,
                          batch_size=batch_size, device=args.device)
    except (ValueError, AgentInputError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
