"""Train the lamp detector (``agents/letfuser/lamp_detector.py``): ``python -m letfuser_bench.train_lamps``.

    python -m letfuser_bench.train_lamps --data DIR --out FILE.safetensors [--negatives N]
        [--pixel-steps S] [--head-epochs E] [--pos-weight P] [--stop-sign-frames] [--workers W] [--seed K]

Not the paper. Two stages on the recordings of ``letfuser_bench.collect``, training on every
town but town05 and reporting on town05's recordings:

1. the pixel part, on random 64×128 crops of the RGB strips (40 % around a lit lamp, 30 %
   around a red cell that is no lamp: red cars, stop signs), against the lit lamps of the semantic strips (``lamps.lamp_labels``)
   at stride 2, with a BCE that weighs a lamp cell ``--pos-weight`` times a background one;
2. the head, on the frozen lamp maps of whole strips, against each frame's ``red_light`` label
   (the ego's own light red or yellow within 15 m of its stop line), with a balanced BCE.

Frames: every training frame with ``red_light`` 1 and ``--negatives`` others drawn at random (half
of them where a light governs the ego's lane); ``--stop-sign-frames`` adds every frame where the
expert brakes for a stop sign (a big red sign close by looks most like a lamp). The file records the town05 figures
(lamp-cell precision and recall per colour, frame precision and recall at 0.5, average
precision) in its metadata, and they are printed.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from letfuser_bench.dataset import route_folders
from letfuser_bench.lamps import LAMP_CLASSES, lamp_labels

__all__ = ["LampFrame", "lamp_frames", "select_frames", "load_frame", "lamp_targets", "train_lamp_detector",
           "evaluate_lamp_detector", "average_precision", "main"]

VAL_TOWN = "town05"
CROP = (64, 128)  # [px] height, width of a pixel-stage crop (even: stride-2 targets align)


@dataclass(frozen=True)
class LampFrame:
    """One recorded frame: its strips and its labels."""

    rgb: str
    semantics: str
    red_light: int
    light_state: int
    town: str
    stop_sign: bool = False  #: the expert brakes for a stop sign (``stop_sign_hazard``)


def lamp_frames(data: str | Path) -> list[LampFrame]:
    """Every frame of the finished routes under ``data``, in folder and frame order."""
    out = []
    for folder in route_folders(data, completed_only=False):
        town = folder.name.split("_")[0]
        for mpath in sorted((folder / "measurements").glob("*.json")):
            m = json.loads(mpath.read_text())
            name = mpath.stem + ".png"
            out.append(LampFrame(str(folder / "rgb" / name), str(folder / "semantics" / name),
                                 int(m.get("red_light", 0)), int(m.get("light_state", 3)), town,
                                 bool(m.get("stop_sign_hazard", False))))
    return out


def select_frames(frames: list[LampFrame], negatives: int, seed: int,
                  stop_signs: bool = False) -> tuple[list[LampFrame], list[LampFrame]]:
    """(training, validation) frames: training has every positive of the training towns,
    ``negatives`` negatives (half where a light governs the lane, ``light_state`` < 3, when there
    are enough) and, with ``stop_signs``, every frame where the expert brakes for a stop sign (a
    big red sign close by is the detector's likeliest false alarm); validation every town05 frame."""
    rng = np.random.default_rng(seed)
    train = [f for f in frames if f.town != VAL_TOWN]
    val = [f for f in frames if f.town == VAL_TOWN]
    pos = [f for f in train if f.red_light]
    signs = [f for f in train if not f.red_light and f.stop_sign] if stop_signs else []
    lit = [f for f in train if not f.red_light and not (stop_signs and f.stop_sign) and f.light_state < 3]
    other = [f for f in train if not f.red_light and not (stop_signs and f.stop_sign) and f.light_state >= 3]
    n_lit = min(len(lit), max(negatives // 2, negatives - len(other)))
    n_other = min(len(other), negatives - n_lit)
    pick = lambda xs, n: [xs[i] for i in sorted(rng.choice(len(xs), size=n, replace=False))] if n else []
    return pos + signs + pick(lit, n_lit) + pick(other, n_other), val


def lamp_targets(semantics: np.ndarray, rgb: np.ndarray) -> np.ndarray:
    """(3, H/2, W/2) uint8: 1 where a stride-2 cell holds a lit red, yellow, green lamp pixel."""
    tags = lamp_labels(semantics, rgb)
    h, w = tags.shape
    out = np.zeros((3, h // 2, w // 2), np.uint8)
    for k, colour in enumerate(("red", "yellow", "green")):
        hit = (tags == LAMP_CLASSES[colour]).reshape(h // 2, 2, w // 2, 2)
        out[k] = hit.any(axis=(1, 3))
    return out


def load_frame(frame: LampFrame) -> tuple[np.ndarray, np.ndarray]:
    """(3, H, W) uint8 RGB and its :func:`lamp_targets`."""
    import cv2

    bgr = cv2.imread(frame.rgb, cv2.IMREAD_COLOR)
    sem = cv2.imread(frame.semantics, cv2.IMREAD_UNCHANGED)
    if bgr is None or sem is None:
        raise ValueError(f"unreadable strip: {frame.rgb if bgr is None else frame.semantics}")
    rgb = np.ascontiguousarray(bgr[:, :, ::-1])
    if sem.ndim == 3:
        sem = sem[:, :, 2]  # CARLA stores the tag in the red channel
    return np.ascontiguousarray(rgb.transpose(2, 0, 1)), lamp_targets(sem, rgb)


def _load_all(frames: list[LampFrame], workers: int, desc: str, quiet: bool) -> tuple[np.ndarray, np.ndarray]:
    from tqdm import tqdm

    if not frames:
        raise ValueError(f"no {desc} frames")
    first_rgb, first_t = load_frame(frames[0])
    rgbs = np.empty((len(frames), *first_rgb.shape), np.uint8)
    targets = np.empty((len(frames), *first_t.shape), np.uint8)
    bar = tqdm(total=len(frames), desc=f"loading {desc}", unit="frame", disable=quiet, file=sys.stderr,
               dynamic_ncols=True)
    if workers > 1:
        with get_context("spawn").Pool(workers) as pool:
            for i, (r, t) in enumerate(pool.imap(load_frame, frames, chunksize=32)):
                rgbs[i], targets[i] = r, t
                bar.update()
    else:
        for i, f in enumerate(frames):
            rgbs[i], targets[i] = load_frame(f)
            bar.update()
    bar.close()
    return rgbs, targets


def red_non_lamp(rgb: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """(H/2, W/2) bool: stride-2 cells that look red (R above twice G and B) but hold no lit
    lamp: red cars, stop signs, brake-light colours, the hard negatives of the pixel stage."""
    r = rgb[0, ::2, ::2].astype(np.int32)
    gb = np.maximum(rgb[1, ::2, ::2], rgb[2, ::2, ::2]).astype(np.int32)
    return (r >= 60) & (r > 2 * gb) & ~targets.any(axis=0)


def _crops(rgbs: np.ndarray, targets: np.ndarray, n: int, rng: np.random.Generator,
           crop: tuple[int, int] = CROP, shares: tuple[float, float] = (0.4, 0.3)) -> tuple[np.ndarray, np.ndarray]:
    """``n`` random ``crop`` (height, width [px], even) crops: RGB and stride-2 targets. A share
    ``shares[0]`` holds a lamp cell where the frame has one, ``shares[1]`` a red cell that is no
    lamp (:func:`red_non_lamp`) where the frame has one, the rest lie anywhere."""
    ch, cw = crop
    _, _, h, w = rgbs.shape
    out_r = np.empty((n, 3, ch, cw), np.uint8)
    out_t = np.empty((n, 3, ch // 2, cw // 2), np.uint8)
    idx = rng.integers(0, len(rgbs), n)
    for j, i in enumerate(idx):
        u = rng.random()
        if u < shares[0]:
            cells = np.argwhere(targets[i].any(axis=0))
        elif u < shares[0] + shares[1]:
            cells = np.argwhere(red_non_lamp(rgbs[i], targets[i]))
        else:
            cells = np.empty((0, 2))
        if len(cells):
            cy, cx = cells[rng.integers(len(cells))] * 2
            y = int(np.clip(cy - rng.integers(4, ch - 4), 0, h - ch)) // 2 * 2
            x = int(np.clip(cx - rng.integers(4, cw - 4), 0, w - cw)) // 2 * 2
        else:
            y = int(rng.integers(0, (h - ch) // 2 + 1)) * 2
            x = int(rng.integers(0, (w - cw) // 2 + 1)) * 2
        out_r[j] = rgbs[i, :, y:y + ch, x:x + cw]
        out_t[j] = targets[i, :, y // 2:(y + ch) // 2, x // 2:(x + cw) // 2]
    return out_r, out_t


def _pooled_maps(model: Any, rgbs: np.ndarray, batch: int = 32) -> Any:
    import torch

    out = []
    with torch.inference_mode():
        for s in range(0, len(rgbs), batch):
            out.append(model.pooled(model.lamp_logits(torch.from_numpy(rgbs[s:s + batch]))))
    return torch.cat(out)


def average_precision(scores: np.ndarray, labels: np.ndarray) -> float:
    """Area under the precision-recall curve (mean precision at each positive's rank)."""
    order = np.argsort(-scores, kind="stable")
    hits = labels[order] > 0
    if not hits.any():
        return float("nan")
    precision = np.cumsum(hits) / np.arange(1, len(hits) + 1)
    return float(precision[hits].mean())


def _pr(pred: np.ndarray, truth: np.ndarray) -> tuple[float, float]:
    tp = float((pred & truth).sum())
    return (tp / max(1.0, float(pred.sum())), tp / max(1.0, float(truth.sum())))


def evaluate_lamp_detector(model: Any, rgbs: np.ndarray, targets: np.ndarray, labels: np.ndarray,
                           batch: int = 32) -> dict[str, float]:
    """Town05 figures: per-colour lamp-cell precision / recall (at 0.5), frame precision /
    recall of the red-light probability at 0.5 and its average precision."""
    import torch

    probs, hits = [], np.zeros((3, 3))  # per colour: tp, predicted, true
    with torch.inference_mode():
        for s in range(0, len(rgbs), batch):
            logits = model.lamp_logits(torch.from_numpy(rgbs[s:s + batch]))
            pred = (logits > 0).numpy()
            truth = targets[s:s + batch] > 0
            for k in range(3):
                hits[k] += ((pred[:, k] & truth[:, k]).sum(), pred[:, k].sum(), truth[:, k].sum())
            probs.append(torch.sigmoid(model.red_light_logit(model.pooled(logits))).numpy())
    p = np.concatenate(probs)
    truth = labels > 0
    metrics: dict[str, float] = {}
    for k, colour in enumerate(("red", "yellow", "green")):
        metrics[f"lamp_{colour}_precision"] = hits[k, 0] / max(1.0, hits[k, 1])
        metrics[f"lamp_{colour}_recall"] = hits[k, 0] / max(1.0, hits[k, 2])
    metrics["red_light_precision"], metrics["red_light_recall"] = _pr(p >= 0.5, truth)
    metrics["red_light_ap"] = average_precision(p, labels)
    metrics["frames"] = float(len(p))
    metrics["positives"] = float(truth.sum())
    return metrics


def train_lamp_detector(train_rgbs: np.ndarray, train_targets: np.ndarray, train_labels: np.ndarray,
                        pixel_steps: int = 3000, head_epochs: int = 60, batch: int = 48, pos_weight: float = 5.0,
                        seed: int = 0, quiet: bool = False, config: Any = None,
                        crop: tuple[int, int] = CROP) -> tuple[Any, list[dict[str, float]]]:
    """Both stages on in-memory arrays: ``train_rgbs`` (N, 3, H, W) uint8, ``train_targets``
    (N, 3, H/2, W/2) from :func:`lamp_targets`, ``train_labels`` (N,) 0/1. Returns the
    detector (a :class:`LampDetectorConfig` ``config``, default the 160×768 one; eval mode)
    and a loss log."""
    import torch
    from torch.nn import functional as F
    from tqdm import tqdm

    from agents.letfuser.lamp_detector import LampDetector

    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    model = LampDetector(config)
    log: list[dict[str, float]] = []
    opt = torch.optim.AdamW(model.pixel.parameters(), lr=2e-3, weight_decay=1e-4)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, pixel_steps)
    pw = torch.full((1, 3, 1, 1), float(pos_weight))
    model.train()
    bar = tqdm(range(pixel_steps), desc="lamp pixels", unit="step", disable=quiet, file=sys.stderr,
               dynamic_ncols=True)
    running = 0.0
    for step in bar:
        r, t = _crops(train_rgbs, train_targets, batch, rng, crop)
        logits = model.lamp_logits(torch.from_numpy(r))
        loss = F.binary_cross_entropy_with_logits(logits, torch.from_numpy(t).float(), pos_weight=pw)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        sched.step()
        running = 0.98 * running + 0.02 * loss.item() if step else loss.item()
        if step % 50 == 0:
            bar.set_postfix(loss=f"{running:.4f}")
        if (step + 1) % 500 == 0 or step + 1 == pixel_steps:
            log.append({"stage": 1.0, "step": float(step + 1), "loss": running})
    model.eval()
    for p in model.pixel.parameters():
        p.requires_grad_(False)
    pooled = _pooled_maps(model, train_rgbs)
    y = torch.from_numpy(train_labels.astype(np.float32))
    n_pos = float(y.sum())
    pos_w = torch.tensor((len(y) - n_pos) / max(1.0, n_pos))
    opt = torch.optim.AdamW(model.head.parameters(), lr=3e-3, weight_decay=1e-3)
    gen = torch.Generator().manual_seed(seed)
    for epoch in tqdm(range(head_epochs), desc="lamp head", unit="epoch", disable=quiet, file=sys.stderr,
                      dynamic_ncols=True):
        model.head.train()
        total = 0.0
        for idx in torch.randperm(len(y), generator=gen).split(256):
            loss = F.binary_cross_entropy_with_logits(model.red_light_logit(pooled[idx]), y[idx], pos_weight=pos_w)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
        log.append({"stage": 2.0, "epoch": float(epoch + 1), "loss": total / len(y)})
    model.eval()
    for p in model.parameters():
        p.requires_grad_(True)
    return model, log


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.train_lamps", description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="folder written by letfuser_bench.collect")
    ap.add_argument("--out", required=True, help="the lamp detector file to write (.safetensors)")
    ap.add_argument("--negatives", default="8000", help="training frames with red_light 0 to draw")
    ap.add_argument("--pixel-steps", default="3000", help="optimiser steps of the pixel stage")
    ap.add_argument("--head-epochs", default="60", help="epochs of the head stage")
    ap.add_argument("--pos-weight", default="5", help="weight of a lamp cell against a background one (pixel stage)")
    ap.add_argument("--stop-sign-frames", action="store_true",
                    help="add every frame where the expert brakes for a stop sign to the training frames")
    ap.add_argument("--workers", default="2", help="processes that decode the strips")
    ap.add_argument("--seed", default="0")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    try:
        values = {}
        for flag, text, lo in (("--negatives", args.negatives, 0), ("--pixel-steps", args.pixel_steps, 1),
                               ("--head-epochs", args.head_epochs, 1), ("--workers", args.workers, 0),
                               ("--seed", args.seed, 0)):
            try:
                values[flag] = int(text)
            except ValueError:
                raise ValueError(f"{flag} {text!r}: give a whole number >= {lo}") from None
            if values[flag] < lo:
                raise ValueError(f"{flag} {text!r}: give a whole number >= {lo}")
        try:
            pos_weight = float(args.pos_weight)
        except ValueError:
            pos_weight = float("nan")
        if not (0.0 < pos_weight <= 1000.0):
            raise ValueError(f"--pos-weight {args.pos_weight!r}: give a weight in (0, 1000]")
        if not Path(args.data).is_dir():
            raise ValueError(f"--data {args.data}: no such folder (record one with python -m letfuser_bench.collect)")
        if not args.out.endswith(".safetensors"):
            raise ValueError(f"--out {args.out}: give a .safetensors file name")
        frames = lamp_frames(args.data)
        train, val = select_frames(frames, values["--negatives"], values["--seed"], args.stop_sign_frames)
        if not any(f.red_light for f in train):
            raise ValueError(f"--data {args.data}: no training frame (towns other than {VAL_TOWN}) has a red light")
        if not val:
            raise ValueError(f"--data {args.data}: no {VAL_TOWN} recordings to report on (collect --towns town05)")
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    import torch

    from agents.letfuser.lamp_detector import save_lamp_detector

    torch.set_num_threads(max(1, torch.get_num_threads()))
    t0 = time.time()
    workers = values["--workers"]
    tr_rgb, tr_t = _load_all(train, workers, "training", args.quiet)
    va_rgb, va_t = _load_all(val, workers, VAL_TOWN, args.quiet)
    t_load = time.time() - t0
    model, log = train_lamp_detector(tr_rgb, tr_t, np.array([f.red_light for f in train]),
                                     values["--pixel-steps"], values["--head-epochs"], pos_weight=pos_weight,
                                     seed=values["--seed"], quiet=args.quiet)
    t_train = time.time() - t0 - t_load
    metrics = evaluate_lamp_detector(model, va_rgb, va_t, np.array([f.red_light for f in val]))
    extra = {"data": str(args.data), "training_frames": len(train), "training_positives": sum(f.red_light for f in train),
             "validation_town": VAL_TOWN, "metrics": metrics, "seconds": {"load": t_load, "train": t_train},
             "args": {"negatives": values["--negatives"], "pixel_steps": values["--pixel-steps"],
                      "head_epochs": values["--head-epochs"], "pos_weight": pos_weight, "seed": values["--seed"],
                      "stop_sign_frames": args.stop_sign_frames},
             "log": log}
    save_lamp_detector(model, args.out, extra)
    print(json.dumps({"out": args.out, **{k: round(v, 4) for k, v in metrics.items()},
                      "load_s": round(t_load), "train_s": round(t_train)}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
