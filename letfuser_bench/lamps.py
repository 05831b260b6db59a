"""Lit-lamp classes: a training target that names the colour of a lit traffic-light lamp.

Not in the paper. CARLA's semantic camera tags a whole signal head, lamps and housing,
as ``TRAFFIC_LIGHT`` (18), so LeTFuser's segmentation target says where a light is but not
what it shows, and the shipped network brakes for lights by their place in the image, not
by their colour (``agents/letfuser/README.md``). With ``train --lamp-classes`` the
traffic-light pixels of a *lit* lamp are relabelled by the lamp's colour in the RGB strip:

* red → :data:`LAMP_CLASSES` ``["red"]`` (14), yellow → 15, green → 16.

Those three CARLA tags (``GROUND``, ``BRIDGE``, ``RAILTRACK``) never occur in this
benchmark's towns, so the network keeps its 23 output classes and the semantic depth cloud,
built from the predicted classes, gains a bird's-eye channel per lamp colour that the
waypoint and control branches read. :func:`lamp_loss` adds a per-colour term that a lamp's
few pixels (a lamp is 0.26 m across: 2–5 px at 10–25 m) need: the segmentation loss's BCE
and Dice over all 23 classes barely see them, and a Dice of its own does not revive a
channel that scores 1e-4 everywhere (the sigmoid's slope leaves it no gradient; measured:
one epoch with Dice alone left the shipped network's red-lamp scores on red lamps at 0.006).

A lamp is lit when its colour is far more saturated than an unlit lamp's can be. The
renderer shades a lamp like any surface (ambient plus sun, times the route's tint), lit at
(255, 40, 30), (255, 200, 0) or (40, 255, 80) and unlit at (60, 15, 15), (60, 50, 10) or
(15, 50, 20); brightness alone cannot tell them apart across lightings (a lit lamp in the
shade is as bright as an unlit one in the sun), but the channel ratios that shading keeps
can: red R / max(G, B) is 6.4 lit and 4 unlit, green G / R 6.4 against 3.3, yellow
G / (B + 1) above 20 against under 5. Measured on 292 k traffic-light pixels of the
collected set, the ratios fall in two groups with nothing between 4.5 and 5 (red),
4 and 4.5 (green) and 5 and 10 (yellow).
"""
from __future__ import annotations

import numpy as np
import torch

__all__ = ["LAMP_CLASSES", "TRAFFIC_LIGHT", "BRIGHT_MIN", "lamp_labels", "lamp_loss", "lamp_dice_scores"]

TRAFFIC_LIGHT = 18
"""CARLA's semantic tag of a traffic light (head, lamps and housing)."""
LAMP_CLASSES: dict[str, int] = {"red": 14, "yellow": 15, "green": 16}
"""Class index of each lit-lamp colour (CARLA tags unused in these towns)."""
BRIGHT_MIN = 40
"""A lit lamp's brightest channel (0–255) reaches this under any lighting (about 70 at the
least); below it the channel ratios are too coarse to trust."""


def lamp_labels(semantics: np.ndarray, rgb: np.ndarray) -> np.ndarray:
    """``semantics`` (H, W) tags with the lit-lamp pixels relabelled by colour.

    Args:
        semantics: (H, W) integer CARLA tags.
        rgb: (H, W, 3) uint8 RGB of the same camera strip.

    Returns:
        A new array of the same dtype; pixels that are not ``TRAFFIC_LIGHT``, or are unlit
        or of no lamp colour (the housing, a fogged lamp), keep their tag.
    """
    if semantics.shape != rgb.shape[:2]:
        raise ValueError(f"semantics {semantics.shape} and rgb {rgb.shape[:2]} differ in size")
    out = semantics.copy()
    light = semantics == TRAFFIC_LIGHT
    if not light.any():
        return out
    px = rgb[light].astype(np.int32)
    r, g, b = px[:, 0], px[:, 1], px[:, 2]
    bright = px.max(axis=1) >= BRIGHT_MIN
    red = bright & (r >= 5 * np.maximum(g, b))
    green = bright & (2 * g >= 9 * r) & (10 * g >= 13 * b)
    yellow = bright & ~red & (g >= 8 * (b + 1)) & (2 * g >= r) & (5 * g <= 6 * r)
    tags = out[light]
    tags[red] = LAMP_CLASSES["red"]
    tags[yellow] = LAMP_CLASSES["yellow"]
    tags[green] = LAMP_CLASSES["green"]
    out[light] = tags
    return out


def lamp_dice_scores(prob: torch.Tensor, labels: torch.Tensor, smooth: float = 1.0) -> torch.Tensor:
    """Per-colour Dice over the batch, (3,) in (red, yellow, green) order.

    ``prob`` (B, 23, H, W) sigmoid scores, ``labels`` (B, H, W) class ids. A colour absent
    from the batch scores ``smooth / (Σp + smooth)``: 1 when nothing is predicted either.
    """
    ids = list(LAMP_CLASSES.values())
    p = prob[:, ids]
    target = (labels.unsqueeze(1) == torch.tensor(ids, device=labels.device).view(1, -1, 1, 1)).to(p.dtype)
    inter = (p * target).sum(dim=(0, 2, 3))
    return (2.0 * inter + smooth) / (p.sum(dim=(0, 2, 3)) + target.sum(dim=(0, 2, 3)) + smooth)


def lamp_loss(prob: torch.Tensor, labels: torch.Tensor, smooth: float = 1.0) -> torch.Tensor:
    """Mean over the three colours of a class-balanced BCE plus (1 − Dice).

    The balanced BCE of colour c is the mean of −log p over the pixels labelled c plus the
    mean of −log(1 − p) over the others (the first term is 0 when the batch holds none), so
    the few lamp pixels weigh as much as the rest of the strip; its gradient on the logit,
    ``p − 1`` at a lamp pixel, does not vanish where the sigmoid saturates (down to a logit
    of about −69, where the log's clamp at 1e-30 stops it; negatives above 1 − 1e-7 are
    clamped likewise). The Dice
    (:func:`lamp_dice_scores`) then trims what the balance lets spill over.

    ``prob`` (B, 23, H, W) sigmoid scores, ``labels`` (B, H, W) class ids.
    """
    ids = list(LAMP_CLASSES.values())
    p = prob[:, ids]
    target = labels.unsqueeze(1) == torch.tensor(ids, device=labels.device).view(1, -1, 1, 1)
    n_pos = target.sum(dim=(0, 2, 3))
    n_neg = target[:, :1].numel() - n_pos
    log_p = torch.log(p.clamp_min(1e-30))
    log_not = torch.log1p(-p.clamp_max(1.0 - 1e-7))
    pos = -(log_p * target).sum(dim=(0, 2, 3)) / n_pos.clamp_min(1)
    neg = -(log_not * ~target).sum(dim=(0, 2, 3)) / n_neg.clamp_min(1)
    return (pos + neg + 1.0 - lamp_dice_scores(prob, labels, smooth)).mean()
