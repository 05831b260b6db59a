"""The training set recorded by :mod:`letfuser_bench.collect`, as LeTFuser's inputs and labels.

Each item (one saved frame with its three successors in the same route):

* ``rgb`` float32 (3, 160, 768), 0–255; ``depth`` float32 (1, 160, 768) [m];
* ``semantics`` int64 (160, 768) CARLA tags (the loss one-hot encodes them, 23 classes);
* ``target_point`` float32 (2,): the next global-plan point in the ego frame of
  the LeTFuser code (x right, y = −forward) [m]; ``command`` int64 (``RoadOption − 1``);
  ``speed`` float32 (1,) [m/s];
* labels: ``waypoints`` float32 (3, 2), the ego positions of the next 3 saved
  frames (0.5 s apart) in the same frame as the target point [m]; ``steer``,
  ``throttle``, ``brake`` (expert controls), ``red_light`` (0/1), ``stop_sign`` (0),
  ``speed_label`` [m/s].

:meth:`LeTFuserDataset.frame_kinds` sorts the frames into moving, waiting (standing,
and the expert stays put over the label horizon) and starting (standing, and the
expert moves off within it), so training can re-weight them (``train --wait-weight``,
``--start-weight``).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import cv2
import numpy as np
import torch
from torch.utils.data import Dataset

from letfuser_bench.envs.sensors import decode_depth

__all__ = ["FRAME_KINDS", "LeTFuserDataset", "evenly_spaced", "route_folders", "to_code_frame", "STILL_SPEED",
           "START_DISTANCE"]

STILL_SPEED = 0.1
"""A frame counts as standing below this speed [m/s] (the leaderboard's blocked threshold)."""
START_DISTANCE = 0.5
"""A standing frame counts as starting when the expert is this far [m] from it at the last label frame."""
FRAME_KINDS = ("moving", "waiting", "starting")
"""Names of the codes :meth:`LeTFuserDataset.frame_kinds` returns (0, 1, 2)."""


def to_code_frame(dx: float, dy: float, theta: float) -> tuple[float, float]:
    """A world offset [m] → the LeTFuser code's ego frame (x right, y = −forward) [m]."""
    fwd = dx * math.cos(theta) + dy * math.sin(theta)
    right = -dx * math.sin(theta) + dy * math.cos(theta)
    return right, -fwd


def route_folders(root: str | Path, towns: set[str] | None = None, exclude: set[str] | None = None,
                  completed_only: bool = True) -> list[Path]:
    """Finished route folders under ``root`` (a ``done`` marker), filtered by town.

    With ``completed_only`` a route the expert did not complete (blocked, timed out) is left
    out: its last minutes are the expert standing in a deadlock, not driving worth imitating.
    """
    out = []
    for d in sorted(Path(root).iterdir()):
        if not (d / "done").exists():
            continue
        if completed_only and json.loads((d / "done").read_text()).get("status") != "completed":
            continue
        town = d.name.split("_")[0]
        if towns is not None and town not in towns:
            continue
        if exclude is not None and town in exclude:
            continue
        out.append(d)
    return out


class LeTFuserDataset(Dataset):
    """Frames of the given route folders, less those marked ``perturbed`` (recorded
    with ``collect --noise``: a steering burst overlaps their labels).

    Args:
        folders: route folders (see :func:`route_folders`).
        horizon: saved frames of look-ahead needed for the waypoint labels.
    """

    def __init__(self, folders: list[Path], horizon: int = 3) -> None:
        self.items: list[tuple[Path, int, list[dict]]] = []
        self.horizon = horizon
        for d in folders:
            files = sorted((d / "measurements").glob("*.json"))
            meas = [json.loads(f.read_text()) for f in files]
            for k in range(len(meas) - horizon):
                if not meas[k].get("perturbed", False):  # a noise burst overlaps its labels
                    self.items.append((d, k, meas))
        if not self.items:
            raise ValueError("no usable frames: the data folders hold no finished routes with at least "
                             f"{horizon + 1} frames outside noise bursts; record some with "
                             "python -m letfuser_bench.collect")

    def __len__(self) -> int:
        return len(self.items)

    def frame_kinds(self) -> np.ndarray:
        """Per item, 0 moving, 1 waiting, 2 starting (see :data:`FRAME_KINDS`), from the
        measurements alone (no image is read).

        Standing means a speed below :data:`STILL_SPEED`; a standing frame is starting when
        the ego position ``horizon`` saved frames later lies :data:`START_DISTANCE` or more
        away, i.e. when its waypoint labels show the expert moving off.
        """
        kinds = np.zeros(len(self.items), dtype=np.int64)
        for i, (_, k, meas) in enumerate(self.items):
            if meas[k]["speed"] < STILL_SPEED:
                kinds[i] = 2 if self._moves_off(meas, k) else 1
        return kinds

    def _moves_off(self, meas: list[dict], k: int) -> bool:
        """The ego at the last label frame lies :data:`START_DISTANCE` [m] or more from frame ``k``."""
        m, last = meas[k], meas[k + self.horizon]
        return math.hypot(last["x"] - m["x"], last["y"] - m["y"]) >= START_DISTANCE

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        d, k, meas = self.items[i]
        name = f"{k:04d}.png"
        rgb = cv2.imread(str(d / "rgb" / name), cv2.IMREAD_COLOR)[:, :, ::-1]
        dpng = cv2.imread(str(d / "depth" / name), cv2.IMREAD_COLOR)
        depth = decode_depth(np.concatenate([dpng, np.full(dpng.shape[:2] + (1,), 255, np.uint8)], axis=2))
        sem = cv2.imread(str(d / "semantics" / name), cv2.IMREAD_UNCHANGED)
        m = meas[k]
        th = m["theta"]
        tp = to_code_frame(m["x_command"] - m["x"], m["y_command"] - m["y"], th)
        wps = [to_code_frame(meas[k + j]["x"] - m["x"], meas[k + j]["y"] - m["y"], th)
               for j in range(1, self.horizon + 1)]
        command = int(m["command"])
        command = 4 if command < 1 else command
        return {
            "rgb": torch.from_numpy(np.ascontiguousarray(rgb).transpose(2, 0, 1).astype(np.float32)),
            "depth": torch.from_numpy(depth.astype(np.float32))[None],
            "semantics": torch.from_numpy(sem.astype(np.int64)),
            "target_point": torch.tensor(tp, dtype=torch.float32),
            "command": torch.tensor(command - 1, dtype=torch.long),
            "speed": torch.tensor([m["speed"]], dtype=torch.float32),
            "waypoints": torch.tensor(wps, dtype=torch.float32),
            "steer": torch.tensor(m["steer"], dtype=torch.float32),
            "throttle": torch.tensor(m["throttle"], dtype=torch.float32),
            "brake": torch.tensor(m["brake"], dtype=torch.float32),
            "red_light": torch.tensor(float(m.get("red_light", 0)), dtype=torch.float32),
            "stop_sign": torch.tensor(0.0),
            "speed_label": torch.tensor(m["speed"], dtype=torch.float32),
        }


def evenly_spaced(dataset: Dataset, frames: int) -> Dataset:
    """``frames`` evenly spaced items of ``dataset`` (the same ones every call), or the whole set
    when ``frames`` is 0 or not smaller: the validation cut of ``train --val-frames`` and
    ``validate --val-frames``."""
    from torch.utils.data import Subset

    if not frames or len(dataset) <= frames:
        return dataset
    return Subset(dataset, np.linspace(0, len(dataset) - 1, frames).round().astype(int).tolist())
