"""Training step speed of LeTFuser: the hand-written segmentation loss beside the autograd ones.

One step = forward, the task losses (L1s and segmentation), backward, AdamW step, on a batch of
synthetic frames (the model's input shapes, random semantic labels). Three
segmentation-loss implementations of the same value are timed in interleaved
rounds, so machine noise hits them alike:

* ``fast``: :class:`letfuser_bench.losses._SegmentationLoss` (what ``train`` uses);
* ``autograd``: the twice-differentiable path of the same maths (``mgn``'s last batch);
* ``one_hot``: the textbook BCE + Dice over an explicit one-hot map.

    python benchmarks/train_step_speed.py [--config lite] [--batch 20] [--rounds 3] [--threads 2]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import torch
import torch.nn.functional as F

from agents.letfuser import build_model
from agents.letfuser.config import IMAGE_HEIGHT, IMAGE_WIDTH, N_CLASSES
from letfuser_bench.losses import segmentation_loss


def one_hot_segmentation_loss(prob: torch.Tensor, labels: torch.Tensor, smooth: float = 1e-7) -> torch.Tensor:
    """BCE + (1 − Dice) with the one-hot map built explicitly (the reference formulation)."""
    target = F.one_hot(labels.clamp(0, prob.shape[1] - 1), prob.shape[1]).permute(0, 3, 1, 2).to(prob.dtype)
    p = prob.clamp(1e-6, 1 - 1e-6)
    bce = F.binary_cross_entropy(p, target)
    dice = 1.0 - (2.0 * (p * target).sum() + smooth) / (p.sum() + target.sum() + smooth)
    return bce + dice


def synthetic_batch(batch: int, seed: int = 0) -> dict[str, torch.Tensor]:
    """A batch with the dataset's keys and shapes (values random, labels plausible)."""
    g = torch.Generator().manual_seed(seed)
    return {
        "rgb": torch.rand(batch, 3, IMAGE_HEIGHT, IMAGE_WIDTH, generator=g) * 255,
        "depth": torch.rand(batch, 1, IMAGE_HEIGHT, IMAGE_WIDTH, generator=g) * 50,
        "semantics": torch.randint(0, N_CLASSES, (batch, IMAGE_HEIGHT, IMAGE_WIDTH), generator=g),
        "target_point": torch.randn(batch, 2, generator=g) * 10,
        "command": torch.randint(0, 6, (batch,), generator=g),
        "speed": torch.rand(batch, 1, generator=g) * 5,
        "waypoints": torch.randn(batch, 3, 2, generator=g),
        "steer": torch.rand(batch, generator=g) - 0.5,
        "throttle": torch.rand(batch, generator=g) * 0.75,
        "brake": (torch.rand(batch, generator=g) > 0.8).float(),
        "red_light": (torch.rand(batch, generator=g) > 0.9).float(),
        "stop_sign": torch.zeros(batch),
        "speed_label": torch.rand(batch, generator=g) * 5,
    }


def step_seconds(model: torch.nn.Module, opt: torch.optim.Optimizer, batch: dict[str, torch.Tensor],
                 seg: Callable[[torch.Tensor, torch.Tensor], torch.Tensor]) -> float:
    """Wall time [s] of one optimisation step with the given segmentation loss."""
    t = time.perf_counter()
    out = model(batch["rgb"], batch["depth"], batch["target_point"], batch["speed"], batch["command"])
    total = seg(out["segmentation"], batch["semantics"]) + F.l1_loss(out["waypoints"], batch["waypoints"])
    for key, label in (("steer", "steer"), ("throttle", "throttle"), ("brake", "brake"),
                       ("red_light", "red_light"), ("speed", "speed_label")):
        total = total + F.l1_loss(out[key], batch[label])
    opt.zero_grad(set_to_none=True)
    total.backward()
    opt.step()
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="lite", choices=("lite", "paper"))
    ap.add_argument("--batch", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    model = build_model(args.config)
    model.train()
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4, weight_decay=1e-3)
    batch = synthetic_batch(args.batch)
    variants: dict[str, Callable[[torch.Tensor, torch.Tensor], torch.Tensor]] = {
        "fast": segmentation_loss,
        "autograd": lambda p, y: segmentation_loss(p, y, twice_differentiable=True),
        "one_hot": one_hot_segmentation_loss,
    }
    for seg in variants.values():  # warm-up (allocator, kernels) of each variant
        step_seconds(model, opt, batch, seg)
    times: dict[str, list[float]] = {k: [] for k in variants}
    for r in range(args.rounds):
        for name, seg in variants.items():
            times[name].append(step_seconds(model, opt, batch, seg))
        print(f"round {r + 1}/{args.rounds}: " + ", ".join(f"{k} {v[-1]:.2f} s" for k, v in times.items()), flush=True)
    fast = statistics.median(times["fast"])
    print(f"\n{args.config}, batch {args.batch}, {args.threads} threads, median of {args.rounds} rounds")
    print("| loss | s / step | frames / s | × fast |\n|---|---|---|---|")
    for name, v in times.items():
        m = statistics.median(v)
        print(f"| {name} | {m:.2f} | {args.batch / m:.1f} | {m / fast:.2f} |")


if __name__ == "__main__":
    main()
