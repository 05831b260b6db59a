"""Training checkpoints (``last.pt``) and the start from a weights file (``--init``).

``last.pt`` is a dict of tensors and plain values, written atomically (``last.pt.tmp`` then
renamed) and always device-free (every tensor on the CPU); it is read with
``torch.load(weights_only=True)``, which never unpickles code. Keys: ``model``, ``optimizer``,
``scheduler`` (state dicts), ``task_weights``, ``epoch`` (0-based, the last finished one),
``best`` (best validation loss), ``since_best`` (epochs without improvement), ``rng`` (torch's
CPU generator state; ``cuda_rng`` too on a GPU run) and ``options``
(:meth:`TrainOptions.to_dict`). Checkpoints written before ``options`` existed carry
``speed_input`` and ``model_options`` instead; :func:`stored_options` reads either.
"""
from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

__all__ = ["REQUIRED_KEYS", "init_from", "load_checkpoint", "save_checkpoint", "stored_options", "to_cpu"]

REQUIRED_KEYS: tuple[str, ...] = ("model", "optimizer", "scheduler", "task_weights", "epoch", "best", "since_best")
"""Keys every ``last.pt`` holds."""

_RESIDUAL_OUTPUTS = ("attn.proj.weight", "attn.proj.bias", "mlp.fc2.weight", "mlp.fc2.bias")


def load_checkpoint(path: str) -> dict[str, Any]:
    """A ``last.pt`` written by the trainer (never unpickles code); ValueError naming the file otherwise."""
    import torch

    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # corrupt, truncated, or not a torch file at all
        raise ValueError(f"--resume {path}: not a readable training checkpoint ({type(exc).__name__}); "
                         f"give the last.pt that python -m letfuser_bench.train wrote") from None
    missing = [k for k in REQUIRED_KEYS if not isinstance(ckpt, dict) or k not in ckpt]
    if missing:
        raise ValueError(f"--resume {path}: not a training checkpoint (missing {', '.join(missing)}); "
                         f"give the last.pt that python -m letfuser_bench.train wrote")
    return ckpt


def stored_options(ckpt: dict[str, Any]) -> dict[str, Any]:
    """The options a checkpoint was trained with, as far as it records them (older checkpoints:
    the speed input, default on, and the model options, default none)."""
    if isinstance(ckpt.get("options"), dict):
        return dict(ckpt["options"])
    return {"speed_input": bool(ckpt.get("speed_input", True)), "model_options": dict(ckpt.get("model_options", {}))}


def to_cpu(obj: Any) -> Any:
    """``obj`` (nested dicts, lists, tuples) with every tensor moved to the CPU, so a checkpoint
    written on a GPU loads anywhere."""
    import torch

    if isinstance(obj, torch.Tensor):
        return obj.detach().cpu() if obj.device.type != "cpu" else obj
    if isinstance(obj, dict):
        return {k: to_cpu(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return type(obj)(to_cpu(v) for v in obj)
    return obj


def save_checkpoint(state: dict[str, Any], out_dir: Path) -> Path:
    """Write ``state`` as ``<out_dir>/last.pt`` atomically, device-free; returns the path."""
    import torch

    torch.save(to_cpu(state), out_dir / "last.pt.tmp")
    os.replace(out_dir / "last.pt.tmp", out_dir / "last.pt")
    return out_dir / "last.pt"


def _zero_new_residual_blocks(model: Any, fresh: list[str]) -> None:
    """Zero the output layers of the CvT blocks that ``--init`` left wholly fresh, so each starts
    as the identity; their other tensors keep the random init, and gradients reach them once the
    zeroed layers move (zero-initialised residual branches, Goyal et al. 2017). When the
    ``"cvt_stages"`` options only add blocks (deeper stages), the network then computes exactly
    the file's function at step 0; a changed width leaves more than blocks fresh, and no such
    promise holds."""
    import torch

    fresh_set = set(fresh)
    params = dict(model.named_parameters())
    blocks = {k.rsplit(".attn.", 1)[0] for k in fresh if ".layers." in k and ".attn." in k}
    with torch.no_grad():
        for block in sorted(blocks):
            names = [k for k in params if k.startswith(block + ".")]
            if all(k in fresh_set for k in names):
                for suffix in _RESIDUAL_OUTPUTS:
                    params[f"{block}.{suffix}"].zero_()


def init_from(model: Any, path: str, partial_fields: tuple[str, ...] = ()) -> tuple[list[str], list[str]]:
    """Load a weights file's tensors into ``model``; returns (the config fields in which the
    file's network differs, the names of the model's tensors left at their fresh initialisation).

    The tensors must fit the model exactly unless ``partial_fields`` names the config fields
    that ``--model-options`` replaced: then the file's config may differ in those fields only
    (and in the fields that hold no tensors: ``speed_input``, ``tls_pool``), every tensor whose
    name and shape match is loaded and the rest keep their initialisation."""
    from letfuser_bench.agents.letfuser.config import config_diff
    from letfuser_bench.agents.letfuser.weights import WeightsError, read_weights

    try:
        tensors, file_cfg = read_weights(path)
    except WeightsError as exc:
        raise ValueError(f"--init: {exc}") from None
    changes = config_diff(file_cfg, model.config) if file_cfg is not None else []
    if partial_fields:
        own = model.state_dict()
        fitting = {k: v for k, v in tensors.items() if k in own and tuple(own[k].shape) == tuple(v.shape)}
        allowed = set(partial_fields) | {"speed_input", "tls_pool"}
        foreign = [c for c in changes if re.split(r"[.\[:]", c, maxsplit=1)[0] not in allowed]
        if file_cfg is None or foreign or not fitting:
            why = f"it differs in {foreign[0].split(':')[0]}" if foreign else "no tensor fits"
            raise ValueError(f"--init {path}: {why}, beyond the --model-options fields; give a weights file of the "
                             f"same --config, which --model-options change only in the fields they name")
        model.load_state_dict(fitting, strict=False)
        fresh = sorted(k for k in own if k not in fitting)
        _zero_new_residual_blocks(model, fresh)
        return changes, fresh
    try:
        model.load_state_dict(tensors, strict=True)
    except RuntimeError as exc:
        first = str(exc).strip().splitlines()[1:2] or [str(exc)[:200]]
        raise ValueError(f"--init {path}: its tensors do not fit a {model.config.name!r} network ({first[0].strip()}); "
                         f"give a weights file trained with the same --config and --model-options") from None
    return changes, []
