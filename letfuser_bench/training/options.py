"""The options of a collection and of a training run, as frozen dataclasses.

The command lines (:mod:`letfuser_bench.collect`, :mod:`letfuser_bench.train`) only parse
their flags into these; everything below them takes the one object.

:class:`TrainOptions` is stored in the checkpoint (``last.pt``, key ``"options"``, as a dict of
plain values: ``torch.load(weights_only=True)`` reads it) and in every ``log.jsonl`` entry
(key ``"options"``). ``--resume`` compares the stored options with the new ones
(:func:`resume_conflicts`); every field must match except:

* :data:`RESUME_FREE` — how and where the run executes, its length, ``init`` (it only starts a
  run: ``--resume`` excludes it), and the sampling of the training draw that the shipped recipe
  changes between stages (``MODEL_CARD.md``: speed dropout, wait and start weights; the data
  folder grew between stages);
* :data:`STAGE_FREE` — also, with ``--reset-best`` (a new stage whose best loss starts afresh):
  the speed input (the shipped stage 21 drops it).

The network (``config``, ``model_options``), the optimisation (``lr``, ``weighting``,
``batch_size`` and the constants), the seed and the frame selection (``max_frames``,
``epoch_frames``, ``val_frames``) must match: the optimiser state (which holds the learning
rate: a new ``--lr`` would not reach it), the best validation loss and the seeded draws in the
checkpoint hold for those only.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields
from typing import Any

__all__ = ["parse_number", "CollectOptions", "TrainOptions", "RESUME_FREE", "STAGE_FREE", "resume_conflicts",
           "option_name", "CONFIGS", "WEIGHTINGS", "SEG_LOSSES"]

CONFIGS: tuple[str, ...] = ("lite", "paper")
"""Network configs that ``--config`` names (:func:`letfuser_bench.agents.letfuser.build_model`)."""
WEIGHTINGS: tuple[str, ...] = ("mgn", "gradnorm", "none")
"""Multi-task weightings (:class:`letfuser_bench.training.losses.TaskWeighting`)."""
SEG_LOSSES: tuple[str, ...] = ("paper", "balanced")
"""Segmentation losses (:data:`letfuser_bench.training.losses.SEGMENTATION_LOSSES`)."""


def parse_number(flag: str, text: str, kind: type) -> Any:
    """``kind(text)`` (int or float), or a ValueError that names the flag."""
    try:
        return kind(text)
    except ValueError:
        raise ValueError(f"{flag} {text!r}: give {'an integer' if kind is int else 'a number'}") from None


@dataclass(frozen=True)
class CollectOptions:
    """What ``python -m letfuser_bench.collect`` records.

    Attributes:
        route_files: route files to drive (resolved paths).
        scenarios: '1WN' and/or '1WA'.
        out: dataset folder.
        workers: parallel processes (≥ 1).
        seed: run seed (≥ 0; 0 = the clean recordings).
        max_routes: at most this many routes per file and scenario (0 = all).
        noise: share of the drive under seeded steering bursts, 0 ≤ noise < 1.
        backend: ``local`` (``workers`` processes) or ``ray`` (one Ray task per route).
        address: ``ray``: None (a local Ray instance), ``auto`` or a head node's ``HOST:PORT``.
    """

    route_files: tuple[str, ...]
    scenarios: tuple[str, ...]
    out: str
    workers: int = 1
    seed: int = 0
    max_routes: int = 0
    noise: float = 0.0
    backend: str = "local"
    address: str | None = None


@dataclass(frozen=True)
class TrainOptions:
    """Everything a training run depends on (the paper's values as defaults where it has them).

    Attributes:
        config: 'lite' or 'paper' (:data:`CONFIGS`).
        data: folder written by ``letfuser_bench.collect``.
        out: run folder (``best.safetensors``, ``last.pt``, ``log.jsonl``, ``curves.png``).
        epochs: train until this epoch number (a resumed run continues its count).
        weighting: 'mgn' (as coded), 'gradnorm' (as meant) or 'none' (:data:`WEIGHTINGS`).
        seg_loss: 'paper' (BCE + Dice over the batch, as coded) or 'balanced' (BCE + the mean of
            every present class's own Dice loss) (:data:`SEG_LOSSES`).
        resume: a ``last.pt`` to continue, or None.
        reset_best: with ``resume``, start a new stage: clear the best validation loss, the
            early-stopping count and the plateau scheduler's record.
        init: a weights file to start from with a fresh optimiser (fine-tuning), or None.
        model_options: config fields that replace the named config's (as an agent config's
            ``"model_options"``; JSON values).
        speed_input: the network reads the measured speed (False: ``--no-speed-input``).
        batch_size: frames per optimiser step.
        max_frames: train on at most this many frames, drawn once by the seed (0 = all).
        epoch_frames: frames per epoch, drawn afresh each epoch (0 = as many as the set holds).
        val_frames: validate on this many evenly spaced frames (0 = all).
        lr: AdamW learning rate.
        speed_dropout: share of training samples fed a measured speed of 0, in [0, 1).
        wait_weight: draw weight of standing frames where the expert stays put, in (0, 1000].
        start_weight: draw weight of standing frames where the expert moves off, in (0, 1000].
        seed: seed of the initialisation and of every data draw.
        device: 'cpu', 'cuda' or 'cuda:N'.
        workers: data-loader processes.
        threads: torch threads (0 = torch's default).
        quiet: no progress bars or per-epoch lines.
        weight_decay: AdamW weight decay.
        plateau_factor, plateau_patience, min_lr: ReduceLROnPlateau on the validation loss
            (factor, epochs, floor of the learning rate).
        early_stop: stop after this many epochs without a better validation loss.
    """

    config: str
    data: str
    out: str = "runs/letfuser"
    epochs: int = 40
    weighting: str = "mgn"
    seg_loss: str = "paper"
    resume: str | None = None
    reset_best: bool = False
    init: str | None = None
    model_options: dict[str, Any] = field(default_factory=dict)
    speed_input: bool = True
    batch_size: int = 20
    max_frames: int = 0
    epoch_frames: int = 0
    val_frames: int = 0
    lr: float = 1e-4
    speed_dropout: float = 0.0
    wait_weight: float = 1.0
    start_weight: float = 1.0
    seed: int = 0
    device: str = "cpu"
    workers: int = 0
    threads: int = 0
    quiet: bool = False
    weight_decay: float = 1e-3
    plateau_factor: float = 0.5
    plateau_patience: int = 3
    min_lr: float = 1e-6
    early_stop: int = 15

    def __post_init__(self) -> None:
        """Every check that needs no file: a ValueError naming the flag and the fix."""
        if self.config not in CONFIGS:
            raise ValueError(f"--config {self.config!r}: valid configs are {', '.join(CONFIGS)}")
        if self.weighting not in WEIGHTINGS:
            raise ValueError(f"--weighting {self.weighting!r}: valid are {', '.join(WEIGHTINGS)}")
        if self.seg_loss not in SEG_LOSSES:
            raise ValueError(f"--seg-loss {self.seg_loss!r}: valid are {', '.join(SEG_LOSSES)}")
        if self.epochs < 1 or self.batch_size < 1 or min(self.max_frames, self.workers, self.threads,
                                                          self.epoch_frames, self.val_frames) < 0:
            raise ValueError("--epochs and --batch-size must be >= 1; --max-frames, --epoch-frames, --val-frames, "
                             "--workers, --threads >= 0")
        if not 0.0 < self.lr < 1.0:
            raise ValueError(f"--lr {self.lr}: give a learning rate in (0, 1)")
        if not 0.0 <= self.speed_dropout < 1.0:
            raise ValueError(f"--speed-dropout {self.speed_dropout}: give a share in [0, 1)")
        for flag, value in (("--wait-weight", self.wait_weight), ("--start-weight", self.start_weight)):
            if not 0.0 < value <= 1000.0:  # also refuses NaN
                raise ValueError(f"{flag} {value}: give a draw weight in (0, 1000] (1 = as recorded)")
        if not isinstance(self.model_options, dict):
            raise ValueError(f"--model-options {self.model_options!r}: give a JSON object, "
                             f"e.g. '{{\"final_channels\": 8}}'")
        own_flags = {"name": "--config", "speed_input": "--no-speed-input"}
        clash = sorted(set(self.model_options) & set(own_flags))
        if clash:
            raise ValueError(f"--model-options: set {', '.join(clash)} with its own flag "
                             f"({', '.join(own_flags[k] for k in clash)})")
        if self.init and self.resume:
            raise ValueError("--init and --resume exclude each other: --resume continues a run (its last.pt), "
                             "--init starts a new one from a weights file")
        if self.reset_best and not self.resume:
            raise ValueError("--reset-best needs --resume CKPT (the checkpoint to start the new stage from)")
        if not self.speed_input and self.speed_dropout > 0.0:
            raise ValueError("--speed-dropout has no effect with --no-speed-input (the network never sees the speed)")
        # as JSON holds it (lists, not tuples), so a stored copy compares equal
        object.__setattr__(self, "model_options", json.loads(json.dumps(self.model_options)))

    def to_dict(self) -> dict[str, Any]:
        """The options as plain values (for ``last.pt`` and ``log.jsonl``)."""
        return asdict(self)

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names of every field."""
        return tuple(f.name for f in fields(cls))


RESUME_FREE: frozenset[str] = frozenset({
    "epochs", "resume", "reset_best", "init", "out", "data", "device", "workers", "threads", "quiet",
    "speed_dropout", "wait_weight", "start_weight"})
"""Fields that may differ between a checkpoint's options and a run that resumes it."""

STAGE_FREE: frozenset[str] = frozenset({"speed_input"})
"""Fields that may also differ when the resuming run starts a new stage (``--reset-best``)."""


_NO_FLAG = frozenset({"weight_decay", "plateau_factor", "plateau_patience", "min_lr", "early_stop"})
"""Fields that no command-line flag sets (the optimisation constants)."""


def option_name(name: str) -> str:
    """How a message names field ``name``: its flag (``--batch-size``; ``--no-speed-input`` for
    ``speed_input``), or the field itself where no flag sets it."""
    if name in _NO_FLAG:
        return name
    return "--no-speed-input" if name == "speed_input" else "--" + name.replace("_", "-")


def resume_conflicts(stored: dict[str, Any], new: TrainOptions) -> list[str]:
    """Each option in which ``new`` may not differ from the checkpoint's ``stored`` options but does,
    as ``"--flag: stored → new"`` (empty: the run may resume). Fields the stored dict lacks (a
    checkpoint of an older version) are not compared."""
    free = RESUME_FREE | (STAGE_FREE if new.reset_best else frozenset())
    now = new.to_dict()
    return [f"{option_name(name)}: {json.dumps(stored[name])} → {json.dumps(now[name])}"
            for name in TrainOptions.field_names() if name not in free and name in stored and stored[name] != now[name]]
