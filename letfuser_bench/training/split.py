"""The honest split: which recordings train, which validate, and which never reach either.

Three kinds of route set:

* **evaluation** (:data:`EVALUATION_FILES`: ``town05_short.xml``, ``town05_long.xml`` and the
  ``smoke.xml`` CI set): what the benchmark scores. Their routes never reach training or
  validation data. ``collect`` refuses them (and any file with a route whose start–end pair
  matches one of theirs, :data:`SAME_ROUTE_M`) unless ``--for-evaluation-analysis`` says the
  recording is for looking at the evaluation; such folders are marked ``eval`` and the trainer
  never reads them.
* **validation** (:data:`VALIDATION_FILES`: ``town05_val.xml``, drawn apart from the evaluation
  sets in the evaluation town): validation losses and every model choice.
* **training**: every other route set (``train_<town>.xml`` and files of one's own).

Seeds: the evaluation drives town05 with the run seed :data:`EVALUATION_SEED` (0). A recording in
the evaluation town that is not for evaluation analysis uses the run seed
``VALIDATION_SEED + --seed`` (:func:`recording_seed`), so no town05 recording replays an
evaluation route's traffic seed; the training towns keep ``--seed`` as given (another town: the
same integer draws an unrelated scene).

Each folder that ``collect`` writes carries its split and route set in its ``done`` file
(``"split"``, ``"route_set"``). A folder without them (recorded before the split existed, or by
:func:`~letfuser_bench.training.collection.collect_route` called without a split) is read by its
town: a town05 folder then came from ``town05_short.xml`` and counts as ``eval``; any other town
trains. :func:`split_folders` gives the trainer (and ``validate``) its folders; when a data set
holds no validation folder (an old one), validation falls back to the last tenth of the training
routes, never to evaluation routes, and says so.
"""
from __future__ import annotations

import functools
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["EVALUATION_FILES", "VALIDATION_FILES", "EVALUATION_SEED", "VALIDATION_SEED", "EVALUATION_TOWN",
           "SAME_ROUTE_M", "SPLITS", "SplitFolders", "endpoints", "evaluation_endpoints", "evaluation_matches",
           "route_file_split", "recording_seed", "folder_split", "split_folders", "evaluation_reset_seeds",
           "route_file_town", "FALLBACK_EVERY"]

EVALUATION_FILES: tuple[str, ...] = ("town05_short.xml", "town05_long.xml", "smoke.xml")
"""Route sets the benchmark scores (README results, ``compare``, CI): never training or validation data."""
VALIDATION_FILES: tuple[str, ...] = ("town05_val.xml",)
"""Route sets whose recordings are validation data (``route_generation``'s ``town05_val.xml`` spec)."""
EVALUATION_TOWN = "town05"
"""The town the evaluation sets drive (the leaderboard's held-out town in the paper's protocol)."""
EVALUATION_SEED = 0
"""The evaluation's run seed (``python -m letfuser_bench.run``'s default ``--seed``)."""
VALIDATION_SEED = 31
"""Base of the run seed of every recording and closed-loop validation drive in the evaluation town
that is not evaluation analysis (``VALIDATION_SEED + --seed``); any value other than
:data:`EVALUATION_SEED` would do (31: the issue that asked for the split)."""
SAME_ROUTE_M = 5.0
"""Two routes whose starts lie within this distance of each other [m], and whose ends do too, are
the same route (a route file's keypoints are written to the millimetre; 5 m is a car length)."""
SPLITS: tuple[str, ...] = ("train", "val", "eval")
"""The split names a folder's ``done`` file may carry."""
FALLBACK_EVERY = 10
"""With no validation folder, one in this many training routes (the last ones) validates: the
trainer's rule before the split existed."""


def endpoints(route_file: str | Path) -> tuple[list[str], np.ndarray]:
    """Route ids and their (start, end) keypoints, shape (N, 2, 2) [m], of a route file."""
    from letfuser_bench.routes import parse_route_file

    defs = parse_route_file(route_file)
    pts = np.array([[d.keypoints[0][:2], d.keypoints[-1][:2]] for d in defs], np.float64).reshape(-1, 2, 2)
    return [d.id for d in defs], pts


def route_file_town(route_file: str | Path) -> str:
    """The town of a route file's first route (a route file drives one town)."""
    from letfuser_bench.routes import parse_route_file

    return parse_route_file(route_file)[0].town


@functools.lru_cache(maxsize=1)
def _evaluation_endpoints_cached() -> tuple[tuple[str, ...], np.ndarray]:
    from letfuser_bench.route_sets import ROUTES_DIR

    names: list[str] = []
    parts = []
    for f in EVALUATION_FILES:
        if (ROUTES_DIR / f).is_file():
            ids, pts = endpoints(ROUTES_DIR / f)
            names += [f"{f} route {i}" for i in ids]
            parts.append(pts)
    return tuple(names), (np.concatenate(parts) if parts else np.zeros((0, 2, 2)))


def evaluation_endpoints() -> tuple[tuple[str, ...], np.ndarray]:
    """Names (``"town05_short.xml route 3"``) and (start, end) points (N, 2, 2) [m] of every route
    of the shipped evaluation sets."""
    return _evaluation_endpoints_cached()


def evaluation_matches(points: np.ndarray, town: str) -> list[tuple[int, str]]:
    """(row, evaluation route name) for each (start, end) pair of ``points`` (N, 2, 2) [m] in
    ``town`` whose start and end both lie within :data:`SAME_ROUTE_M` of an evaluation route's."""
    if town != EVALUATION_TOWN or len(points) == 0:
        return []
    names, ev = evaluation_endpoints()
    if len(ev) == 0:
        return []
    d_start = np.linalg.norm(points[:, None, 0] - ev[None, :, 0], axis=2)
    d_end = np.linalg.norm(points[:, None, 1] - ev[None, :, 1], axis=2)
    same = (d_start < SAME_ROUTE_M) & (d_end < SAME_ROUTE_M)
    return [(int(i), names[int(j)]) for i, j in zip(*np.nonzero(same))]


def route_file_split(route_file: str | Path) -> tuple[str, str]:
    """(split, why) of a route file: ``eval`` for an evaluation set or a file holding one of its
    routes, ``val`` for a validation set, else ``train``."""
    name = Path(route_file).name
    if name in EVALUATION_FILES:
        return "eval", f"{name} is an evaluation route set"
    ids, pts = endpoints(route_file)
    matches = evaluation_matches(pts, route_file_town(route_file))
    if matches:
        row, other = matches[0]
        return "eval", f"route {ids[row]} of {name} is {other} (start and end within {SAME_ROUTE_M:g} m)"
    if name in VALIDATION_FILES:
        return "val", f"{name} is a validation route set"
    return "train", f"{name} is a training route set"


def recording_seed(seed: int, town: str, split: str) -> int:
    """The run seed a recording of ``split`` in ``town`` uses for the given ``--seed`` (see the
    module docstring): ``VALIDATION_SEED + seed`` in the evaluation town unless the recording is
    evaluation analysis, else ``seed``."""
    if town == EVALUATION_TOWN and split != "eval":
        return VALIDATION_SEED + int(seed)
    return int(seed)


def evaluation_reset_seeds(routes: int = 64, repetitions: int = 10) -> set[int]:
    """The env reset seeds an evaluation with the default run seed draws for the first ``routes``
    route positions and ``repetitions`` repetitions (:func:`letfuser_bench.evaluator.route_seed`)."""
    from letfuser_bench.evaluator import route_seed

    return {route_seed(EVALUATION_SEED, i, r) for i in range(routes) for r in range(repetitions)}


def folder_split(folder: Path) -> str:
    """The split of a finished route folder: its ``done`` file's ``"split"``, or for an unmarked
    folder ``eval`` in the evaluation town and ``train`` elsewhere (see the module docstring).

    Raises:
        ValueError: the ``done`` file names an unknown split.
    """
    done = json.loads((folder / "done").read_text())
    split = done.get("split")
    if split is None:
        return "eval" if folder.name.split("_")[0] == EVALUATION_TOWN else "train"
    if split not in SPLITS:
        raise ValueError(f"{folder / 'done'}: unknown split {split!r} (valid: {', '.join(SPLITS)}); "
                         f"record the route again with python -m letfuser_bench.collect")
    if done.get("route_set") in EVALUATION_FILES:
        return "eval"  # whatever a hand-edited file says
    return split


@dataclass
class SplitFolders:
    """The finished route folders of a data set by split.

    Attributes:
        train, val, eval: folders of each split (``eval`` ones are never read for training).
        val_source: ``"validation routes"`` or, with no validation folder,
            ``"held-out training routes"`` (the last one in :data:`FALLBACK_EVERY` of them).
    """

    train: list[Path] = field(default_factory=list)
    val: list[Path] = field(default_factory=list)
    eval: list[Path] = field(default_factory=list)
    val_source: str = "validation routes"


def split_folders(root: str | Path) -> SplitFolders:
    """The completed route folders under ``root`` (:func:`~letfuser_bench.training.dataset.route_folders`)
    by :func:`folder_split`; with no validation folder, the last one in :data:`FALLBACK_EVERY` (at
    least one) of the training folders validate (``val_source`` says so; with a single training folder it both
    trains and validates)."""
    from letfuser_bench.training.dataset import route_folders

    out = SplitFolders()
    for d in route_folders(root):
        getattr(out, folder_split(d)).append(d)
    if not out.val and out.train:
        k = max(1, len(out.train) // FALLBACK_EVERY)
        out.val, out.train = out.train[-k:], out.train[:-k] or out.train
        out.val_source = "held-out training routes"
    return out
