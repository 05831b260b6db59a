"""Training step speed of LeTFuser: the hand-written segmentation loss beside the autograd ones.

One step = forward, the task losses (L1s and segmentation), backward, AdamW step, on a batch of
synthetic frames (the model's input shapes, random semantic labels). Four
segmentation-loss implementations of the same value are timed in interleaved
rounds, so machine noise hits them alike:

* ``numba``: :class:`letfuser_bench.training.losses._SegmentationLoss` with its numba kernels (what
  ``train`` uses on a CPU);
* ``torch``: the same class on torch ops (what ``train`` used before, and uses on a GPU);
* ``autograd``: the twice-differentiable path of the same maths (``mgn``'s last batch);
* ``one_hot``: the textbook BCE + Dice over an explicit one-hot map;
* ``balanced``: ``--seg-loss balanced`` (per-class Dice) on the numba kernels;
* ``before``: the step as it was before the numba kernels: ``torch`` with the decoder's sigmoid
  taken in place on a view of its last GEMM, which made autograd copy the full-resolution map
  back in the backward (``CopySlices``).

    python benchmarks/train_step_speed.py [--config lite] [--batch 20] [--rounds 3] [--threads 2]
        [--device cpu|cuda|cuda:N]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import types

import torch
import torch.nn.functional as F

from letfuser_bench.agents.letfuser import build_model
from letfuser_bench.agents.letfuser.config import IMAGE_HEIGHT, IMAGE_WIDTH, N_CLASSES
from letfuser_bench.agents.letfuser.model import LeTFuser, _up
from letfuser_bench.training import losses
from letfuser_bench.training.losses import balanced_segmentation_loss, segmentation_loss
from letfuser_bench.training.trainer import batch_to, resolve_device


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


def in_place_decode(self: LeTFuser, feats: list[torch.Tensor], down: torch.Tensor) -> torch.Tensor:
    """``LeTFuser.decode_segmentation`` as it was: the sigmoid in place on a view (same values)."""
    f1, f2, f3 = feats
    ss = self.conv3_ss_f(f3)
    ss = self.conv2_ss_f(torch.cat([_up(ss), f2], dim=1))
    ss = self.conv1_ss_f(torch.cat([_up(ss), f1], dim=1))
    ss = self.conv0_ss_f(torch.cat([_up(ss), down], dim=1))
    return self.final_ss_f(_up(ss, self.config.down_stride)).sigmoid_()


def step_seconds(model: torch.nn.Module, opt: torch.optim.Optimizer, batch: dict[str, torch.Tensor],
                 seg: Callable[[torch.Tensor, torch.Tensor], torch.Tensor]) -> float:
    """Wall time [s] of one optimisation step with the given segmentation loss (on a GPU, up to
    the end of its queued kernels)."""
    device = batch["rgb"].device
    sync = (lambda: torch.cuda.synchronize(device)) if device.type == "cuda" else (lambda: None)
    sync()
    t = time.perf_counter()
    out = model(batch["rgb"], batch["depth"], batch["target_point"], batch["speed"], batch["command"])
    total = seg(out["segmentation"], batch["semantics"]) + F.l1_loss(out["waypoints"], batch["waypoints"])
    for key, label in (("steer", "steer"), ("throttle", "throttle"), ("brake", "brake"),
                       ("red_light", "red_light"), ("speed", "speed_label")):
        total = total + F.l1_loss(out[key], batch[label])
    opt.zero_grad(set_to_none=True)
    total.backward()
    opt.step()
    sync()
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="lite", choices=("lite", "paper"))
    ap.add_argument("--batch", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--device", default="cpu", help="cpu, cuda or cuda:N")
    args = ap.parse_args()
    try:
        device = resolve_device(args.device)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    model = build_model(args.config).to(device)
    model.train()
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4, weight_decay=1e-3)
    batch = batch_to(synthetic_batch(args.batch), device)
    torch_loss = lambda p, y: segmentation_loss(p, y, backend="torch")  # noqa: E731
    variants: dict[str, tuple[Callable[[torch.Tensor, torch.Tensor], torch.Tensor], bool]] = {
        "numba": (lambda p, y: segmentation_loss(p, y, backend="numba"), False),
        "balanced": (lambda p, y: balanced_segmentation_loss(p, y, backend="numba"), False),
        "torch": (torch_loss, False),
        "autograd": (lambda p, y: segmentation_loss(p, y, twice_differentiable=True), False),
        "one_hot": (one_hot_segmentation_loss, False),
        "before": (torch_loss, True),
    }
    if device.type != "cpu" or losses._kernels is None:  # the numba kernels read CPU memory (and need numba)
        del variants["numba"], variants["balanced"]

    def timed(seg: Callable[[torch.Tensor, torch.Tensor], torch.Tensor], in_place: bool) -> float:
        if in_place:
            model.decode_segmentation = types.MethodType(in_place_decode, model)  # type: ignore[method-assign]
        try:
            return step_seconds(model, opt, batch, seg)
        finally:
            model.__dict__.pop("decode_segmentation", None)

    for seg, in_place in variants.values():  # warm-up (allocator, kernels) of each variant
        timed(seg, in_place)
    times: dict[str, list[float]] = {k: [] for k in variants}
    for r in range(args.rounds):
        for name, (seg, in_place) in variants.items():
            times[name].append(timed(seg, in_place))
        print(f"round {r + 1}/{args.rounds}: " + ", ".join(f"{k} {v[-1]:.2f} s" for k, v in times.items()), flush=True)
    fast = statistics.median(times[next(iter(times))])
    print(f"\n{args.config}, batch {args.batch}, {device}, {args.threads} threads, median of {args.rounds} rounds")
    print(f"| loss | s / step | frames / s | × {next(iter(times))} |\n|---|---|---|---|")
    for name, v in times.items():
        m = statistics.median(v)
        print(f"| {name} | {m:.2f} | {args.batch / m:.1f} | {m / fast:.2f} |")


if __name__ == "__main__":
    main()
