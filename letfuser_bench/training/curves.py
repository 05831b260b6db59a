"""Training curves of a run's ``log.jsonl`` as a PNG (matplotlib, optional)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

__all__ = ["plot_curves"]


def plot_curves(log_path: Path, png: Path) -> None:
    """Training curves (per-task validation losses, weights, metrics) as a PNG."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # plotting is optional
        return
    rows = [json.loads(l) for l in log_path.read_text().splitlines() if l.strip()]
    if not rows:
        return
    ep = [r["epoch"] for r in rows]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4))
    for t in rows[0]["train"]:
        ax[0].plot(ep, [r["val"][t] for r in rows], label=t)
    ax[0].plot(ep, [r["val_total"] for r in rows], "k--", label="total")
    ax[0].set_title("validation losses")
    ax[0].set_yscale("log")
    ax[0].legend(fontsize=7)
    w = np.array([r["weights"] for r in rows])
    for i, t in enumerate(rows[0]["train"]):
        ax[1].plot(ep, w[:, i], label=t)
    ax[1].set_title("task weights")
    keys = list(dict.fromkeys(k for r in rows for k in r["metrics"]))  # a resumed stage may log other metrics
    for k in keys:
        ax[2].plot(ep, [math.nan if r["metrics"].get(k) is None else r["metrics"][k] for r in rows], label=k)
    ax[2].set_title("validation metrics")
    ax[2].legend(fontsize=7)
    for a in ax:
        a.set_xlabel("epoch")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)
