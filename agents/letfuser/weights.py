"""Saving and loading LeTFuser weights: safetensors (no pickle) plus a small JSON.

``save_weights(model, "w.safetensors")`` writes the tensors (parameters and
BatchNorm statistics) to ``w.safetensors`` with the config embedded in its
metadata, and ``w.json`` beside it with the config and the input
normalisation, for people and tools. :func:`load_weights` refuses a missing,
corrupt or mismatched file with :class:`WeightsError`, whose message names the
file and what is wrong (a CLI prints it and exits with status 2).
"""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import save_file

from letfuser_bench.agents.base import AgentInputError

from .config import IMAGENET_MEAN, IMAGENET_STD, LeTFuserConfig, config_diff, config_from_dict, config_to_dict

FORMAT = "letfuser-weights"
FORMAT_VERSION = 1


class WeightsError(AgentInputError):
    """A weights file is missing, unreadable, or made for another model config."""

    def __init__(self, path: str | os.PathLike[str], problem: str, hint: str | None = None) -> None:
        self.path = str(path)
        self.problem = problem
        super().__init__(f"weights file '{self.path}': {problem}. {hint or TRAINING_HINT}")


def training_hint(model: str = "lite") -> str:
    """How to make a weights file for the named model config (the end of a WeightsError)."""
    where = " (a GPU job: add --device cuda)" if model == "paper" else ""
    return (f"To make one: python -m letfuser_bench.collect --out DATA, then python -m letfuser_bench.train "
            f"--config {model} --data DATA --out RUN{where}, and set \"weights\" in the agent config to "
            f"RUN/best.safetensors (docs/training.md gives the exact commands of the shipped file)")


TRAINING_HINT = training_hint()
"""The hint for the shipped ``lite`` network."""


def sidecar_path(path: str | os.PathLike[str]) -> Path:
    """The JSON that accompanies a weights file (``x.safetensors`` → ``x.json``)."""
    return Path(path).with_suffix(".json")


def _normalisation(cfg: LeTFuserConfig) -> dict[str, Any]:
    return {
        "mean": list(IMAGENET_MEAN),
        "std": list(IMAGENET_STD),
        "input_range": "0-255",
        "divide_by_255": not cfg.normalize_0_255,
        "formula": "(rgb - mean) / std" if cfg.normalize_0_255 else "(rgb / 255 - mean) / std",
    }


def save_weights(model: torch.nn.Module, path: str | os.PathLike[str], extra: dict[str, Any] | None = None) -> Path:
    """Write ``model``'s state to ``path`` (safetensors) and the JSON beside it.

    ``extra`` (JSON-serialisable) is stored in the JSON under ``"extra"`` (for
    training metadata). Returns the weights path. Writes atomically (temporary
    file + rename).
    """
    cfg: LeTFuserConfig = model.config  # type: ignore[assignment]
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().contiguous().cpu() for k, v in model.state_dict().items()}
    cfg_json = json.dumps(config_to_dict(cfg), sort_keys=True)
    meta = {"format": FORMAT, "format_version": str(FORMAT_VERSION), "config": cfg_json}
    tmp = path.with_name(path.name + ".tmp")
    save_file(state, str(tmp), metadata=meta)
    os.replace(tmp, path)
    info = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "weights": path.name,
        "config": config_to_dict(cfg),
        "normalisation": _normalisation(cfg),
        "parameters": int(sum(p.numel() for p in model.parameters())),
        "extra": extra or {},
    }
    side = sidecar_path(path)
    tmp_side = side.with_name(side.name + ".tmp")
    tmp_side.write_text(json.dumps(info, indent=2, sort_keys=True) + "\n")
    os.replace(tmp_side, side)
    return path


def read_weights(path: str | os.PathLike[str]) -> tuple[dict[str, torch.Tensor], LeTFuserConfig | None]:
    """The tensors and the embedded config (None if absent) of a weights file.

    Raises :class:`WeightsError` if the file is missing or not a valid
    safetensors file.
    """
    p = Path(path)
    if not p.is_file():
        raise WeightsError(p, "not found" if not p.exists() else "is not a file")
    try:
        with safe_open(str(p), framework="pt", device="cpu") as f:
            meta = f.metadata() or {}
            tensors = {k: f.get_tensor(k) for k in f.keys()}
    except (SafetensorError, OSError, ValueError, RuntimeError) as exc:
        raise WeightsError(p, f"not a valid safetensors file ({exc})") from None
    cfg = None
    raw: Any = meta.get("config")
    source = "embedded config"
    if raw is None and sidecar_path(p).is_file():  # e.g. tensors written by another tool
        source = f"config in {sidecar_path(p).name}"
        try:
            raw = json.dumps(json.loads(sidecar_path(p).read_text())["config"])
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise WeightsError(p, f"{source} is unreadable ({exc})") from None
    if raw is not None:
        try:
            cfg = config_from_dict(json.loads(raw))
        except (ValueError, TypeError, KeyError) as exc:
            raise WeightsError(p, f"{source} is unreadable ({exc})") from None
    return tensors, cfg


def read_weights_config(path: str | os.PathLike[str]) -> LeTFuserConfig:
    """The model config a weights file was made for (from its metadata)."""
    _, cfg = read_weights(path)
    if cfg is None:
        raise WeightsError(path, "carries no model config")
    return cfg


def load_weights(model: torch.nn.Module, path: str | os.PathLike[str]) -> torch.nn.Module:
    """Load ``path`` into ``model`` after checking it was made for the same config.

    Raises :class:`WeightsError` naming the file and the mismatch: a different
    config (the differing fields), or missing, unexpected or mis-shaped tensors.
    """
    tensors, file_cfg = read_weights(path)
    cfg: LeTFuserConfig = model.config  # type: ignore[assignment]
    if file_cfg is not None:
        diff = config_diff(file_cfg, cfg)
        if diff:
            shown = "; ".join(diff[:6]) + (f"; … ({len(diff)} differences)" if len(diff) > 6 else "")
            if file_cfg.name == cfg.name:
                raise WeightsError(path, f"made for another variant of model config {cfg.name!r} (file != this "
                                         f"model): {shown}",
                                   hint="If the file is the one you want, build the model with the file's options "
                                        "(agent config: \"model_options\", e.g. {\"speed_input\": false}; "
                                        "read_weights_config(path) gives them all)")
            raise WeightsError(
                path, f"made for model config {file_cfg.name!r}, not this {cfg.name!r} model: {shown}"
            )
    expected = model.state_dict()
    missing = sorted(set(expected) - set(tensors))
    unexpected = sorted(set(tensors) - set(expected))
    bad_shape = [
        f"{k} {tuple(tensors[k].shape)} != {tuple(v.shape)}"
        for k, v in expected.items()
        if k in tensors and tuple(tensors[k].shape) != tuple(v.shape)
    ]
    problems = []
    if missing:
        problems.append(f"{len(missing)} missing tensors (e.g. {', '.join(missing[:3])})")
    if unexpected:
        problems.append(f"{len(unexpected)} unexpected tensors (e.g. {', '.join(unexpected[:3])})")
    if bad_shape:
        problems.append(f"{len(bad_shape)} tensors of another shape (e.g. {'; '.join(bad_shape[:3])})")
    if problems:
        raise WeightsError(path, f"does not fit model config {cfg.name!r}: " + "; ".join(problems))
    model.load_state_dict(tensors, strict=True)
    return model
