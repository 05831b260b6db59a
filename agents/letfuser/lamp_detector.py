"""A small full-resolution lamp detector: is the light ahead red? (opt-in, not the paper)

The shipped LeTFuser brakes for a traffic light by its place in the image, not by its
colour (``agents/letfuser/README.md``): a lit lamp is 2–5 px across at 10–25 m, and the
``lite`` CvT's stride-16 stage-3 tokens that feed the paper's red-light head do not carry
its colour to a town the network has not seen (a linear probe on them finds no red light in
town06). This module reads the RGB strip at full resolution instead, in two parts:

* ``pixel``: five convolutions (receptive field 19 px: a lamp and what lies around it, so
  that a red car or a stop sign is no lamp) that score each stride-2 cell of the
  160×768 strip for a lit red, yellow and green lamp (trained on ``lamps.lamp_labels``, the
  lit lamps of the semantic camera's traffic-light pixels);
* ``head``: a two-layer perceptron over those three maps max-pooled to a 5×24 grid (32 px
  cells), which gives the probability that the ego's own light is red or yellow within 15 m
  of its stop line (the ``red_light`` label of the recordings). It reads only the lamp
  maps, so what it learns is which lamps, where in the image, govern the ego: not the scene.

The agent's ``"lamp_stop"`` setting brakes while that probability is high
(``agents/letfuser/agent.py``); ``python -m letfuser_bench.train_lamps`` trains a file.
"""
from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import save_file
from torch import nn
from torch.nn import functional as F

from .weights import WeightsError

__all__ = ["LampDetectorConfig", "LampDetector", "save_lamp_detector", "load_lamp_detector", "LAMP_FORMAT"]

LAMP_FORMAT = "letfuser-bench-lamp-detector"
LAMP_FORMAT_VERSION = 1


@dataclass(frozen=True)
class LampDetectorConfig:
    """Sizes of the lamp detector (the strip it reads is 160×768)."""

    width: int = 12  #: channels of the full-resolution convolutions
    hidden: int = 16  #: channels of the stride-2 convolution and units of the head's hidden layer
    pool: int = 16  #: max-pool window over the stride-2 maps [cells]: 16 → a 5×24 grid of 32 px cells
    strip_height: int = 160  #: [px]
    strip_width: int = 768  #: [px]

    def grid(self) -> tuple[int, int]:
        """(rows, columns) of the pooled grid the head reads."""
        return self.strip_height // 2 // self.pool, self.strip_width // 2 // self.pool


class LampDetector(nn.Module):
    """Lit-lamp maps at stride 2 and the probability that the ego's light is red."""

    def __init__(self, config: LampDetectorConfig | None = None) -> None:
        super().__init__()
        self.config = config or LampDetectorConfig()
        c = self.config
        self.pixel = nn.Sequential(
            nn.Conv2d(3, c.width, 3, padding=1), nn.ReLU(inplace=True),
            nn.Conv2d(c.width, c.width, 3, padding=1), nn.ReLU(inplace=True),
            nn.Conv2d(c.width, c.hidden, 3, stride=2, padding=1), nn.ReLU(inplace=True),
            nn.Conv2d(c.hidden, c.hidden, 3, padding=1), nn.ReLU(inplace=True),
            nn.Conv2d(c.hidden, c.hidden, 3, padding=2, dilation=2), nn.ReLU(inplace=True),
            nn.Conv2d(c.hidden, 3, 1),
        )
        rows, cols = c.grid()
        self.head = nn.Sequential(nn.Flatten(), nn.Linear(3 * rows * cols, c.hidden), nn.ReLU(inplace=True),
                                  nn.Linear(c.hidden, 1))

    @staticmethod
    def normalise(rgb: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) uint8 or 0–255 float → float in [0, 1]."""
        return rgb.float() / 255.0

    def lamp_logits(self, rgb: torch.Tensor) -> torch.Tensor:
        """(B, 3, H, W) RGB 0–255 → (B, 3, H/2, W/2) logits of a lit red, yellow, green lamp."""
        return self.pixel(self.normalise(rgb))

    def pooled(self, lamp_logits: torch.Tensor) -> torch.Tensor:
        """The head's input: the lamp probabilities max-pooled to the grid, (B, 3, rows, cols)."""
        return F.max_pool2d(torch.sigmoid(lamp_logits), self.config.pool)

    def red_light_logit(self, pooled: torch.Tensor) -> torch.Tensor:
        """(B, 3, rows, cols) pooled maps → (B,) logit of "own light red or yellow within 15 m"."""
        return self.head(pooled).squeeze(1)

    def forward(self, rgb: torch.Tensor) -> dict[str, torch.Tensor]:
        """(B, 3, 160, 768) RGB 0–255 → ``lamp_logits`` and ``red_light`` (probability, (B,))."""
        logits = self.lamp_logits(rgb)
        return {"lamp_logits": logits, "red_light": torch.sigmoid(self.red_light_logit(self.pooled(logits)))}


def save_lamp_detector(model: LampDetector, path: str | os.PathLike[str], extra: dict[str, Any] | None = None) -> Path:
    """Write the detector (safetensors, config and ``extra`` in its metadata), atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().contiguous().cpu() for k, v in model.state_dict().items()}
    meta = {"format": LAMP_FORMAT, "format_version": str(LAMP_FORMAT_VERSION),
            "config": json.dumps(asdict(model.config), sort_keys=True),
            "extra": json.dumps(extra or {}, sort_keys=True)}
    tmp = path.with_name(path.name + ".tmp")
    save_file(state, str(tmp), metadata=meta)
    os.replace(tmp, path)
    return path


def load_lamp_detector(path: str | os.PathLike[str]) -> tuple[LampDetector, dict[str, Any]]:
    """The detector stored in ``path`` (in eval mode) and its ``extra`` metadata.

    Raises :class:`WeightsError` naming the file if it is missing, not safetensors, not a
    lamp detector, or its tensors do not fit its config.
    """
    p = Path(path)
    hint = "Train one with: python -m letfuser_bench.train_lamps --data DATA --out FILE.safetensors"
    if not p.is_file():
        raise WeightsError(p, "not found" if not p.exists() else "is not a file", hint=hint)
    try:
        with safe_open(str(p), framework="pt", device="cpu") as f:
            meta = f.metadata() or {}
            tensors = {k: f.get_tensor(k) for k in f.keys()}
    except (SafetensorError, OSError, ValueError, RuntimeError) as exc:
        raise WeightsError(p, f"not a valid safetensors file ({exc})", hint=hint) from None
    if meta.get("format") != LAMP_FORMAT:
        raise WeightsError(p, f"is not a lamp-detector file (format {meta.get('format')!r})", hint=hint)
    try:
        config = LampDetectorConfig(**json.loads(meta["config"]))
        extra = json.loads(meta.get("extra", "{}"))
    except (KeyError, TypeError, ValueError) as exc:
        raise WeightsError(p, f"its config is unreadable ({exc})", hint=hint) from None
    model = LampDetector(config)
    try:
        model.load_state_dict(tensors, strict=True)
    except RuntimeError as exc:
        raise WeightsError(p, f"its tensors do not fit its config ({str(exc).splitlines()[0]})", hint=hint) from None
    return model.eval(), extra
