"""CARLA 0.9.10 semantic tags (23 classes) and the palette used for pictures."""
from __future__ import annotations

from enum import IntEnum

import numpy as np


class Tag(IntEnum):
    """CARLA 0.9.10 semantic segmentation tags (red channel of the camera)."""

    UNLABELED = 0
    BUILDING = 1
    FENCE = 2
    OTHER = 3
    PEDESTRIAN = 4
    POLE = 5
    ROADLINE = 6
    ROAD = 7
    SIDEWALK = 8
    VEGETATION = 9
    VEHICLE = 10
    WALL = 11
    TRAFFIC_SIGN = 12
    SKY = 13
    GROUND = 14
    BRIDGE = 15
    RAILTRACK = 16
    GUARD_RAIL = 17
    TRAFFIC_LIGHT = 18
    STATIC = 19
    DYNAMIC = 20
    WATER = 21
    TERRAIN = 22


N_CLASSES: int = len(Tag)
"""Number of semantic tags (23), the depth of the segmentation maps."""

#: (23, 3) uint8 RGB palette, indexed by tag.
PALETTE: np.ndarray = np.array(
    [
        (0, 0, 0), (70, 70, 70), (100, 40, 40), (55, 90, 80), (220, 20, 60),
        (153, 153, 153), (157, 234, 50), (128, 64, 128), (244, 35, 232), (107, 142, 35),
        (0, 0, 142), (102, 102, 156), (220, 220, 0), (70, 130, 180), (81, 0, 81),
        (150, 100, 100), (230, 150, 140), (180, 165, 180), (250, 170, 30), (110, 190, 160),
        (170, 120, 50), (45, 60, 150), (145, 170, 100),
    ],
    dtype=np.uint8,
)


def colorize(tags: np.ndarray) -> np.ndarray:
    """Map an (H, W) array of tags to an (H, W, 3) RGB picture."""
    return PALETTE[np.clip(tags, 0, N_CLASSES - 1)]
