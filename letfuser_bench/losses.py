"""LeTFuser's task losses and the two multi-task weightings.

Tasks, in order: seg, wp, steer, throttle, brake, red_light, stop_sign, speed.
Segmentation: BCE (mean) + (1 − Dice, smooth 1e-7) over the 23-class one-hot
map; every other task: L1. ``total = Σ w_i L_i`` with initial w =
[1, 1, 1, 1, 1, 1, 0, 1]; validation uses the unweighted sum.

Weightings:

* ``mgn`` — modified gradient normalisation **as coded** in the reference
  (pagand/e2etransfuser x13/train.py): the w_i are trainable scalars with their
  own SGD; at the first batch of an epoch the initial losses L⁰ are kept; at its
  last batch G_i = ‖∂L_i/∂θ_k‖ of the *unweighted* losses (θ_k: the last CvT MLP
  weight for seg, red light, speed; the neck's 1×1 conv weight for waypoints and
  controls; 0 for stop sign), Ḡ = mean G, r_i = (L_i/L_i⁰)/mean(L/L⁰),
  C_i = (Ḡ·r_i)^1.5 (detached), L_grad = Σ|G_i − C_i|; backward; both optimisers
  step; then w ← w·Σw⁰/Σw. L_grad carries no gradient to w, so w barely moves.
* ``gradnorm`` — GradNorm as meant (Chen et al. 2018): every batch
  G_i = ‖∂(w_i L_i)/∂θ_k‖, C_i = Ḡ·r_i^α (α = 1.5, detached), L_grad = Σ|G_i − C_i|
  differentiated with respect to w only; then the same renormalisation.
* ``none`` — fixed weights.
"""
from __future__ import annotations

from typing import Any

import torch
import torch.nn.functional as F

__all__ = ["TASKS", "INITIAL_WEIGHTS", "task_losses", "TaskWeighting", "shared_parameters", "dice_loss"]

TASKS: tuple[str, ...] = ("seg", "wp", "steer", "throttle", "brake", "red_light", "stop_sign", "speed")
INITIAL_WEIGHTS: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0)
_BACKBONE_TASKS = {"seg", "red_light", "speed"}  # gradients taken at the last CvT MLP weight


def dice_loss(prob: torch.Tensor, target: torch.Tensor, smooth: float = 1e-7) -> torch.Tensor:
    """1 − Dice over the whole batch."""
    inter = (prob * target).sum()
    return 1.0 - (2.0 * inter + smooth) / (prob.sum() + target.sum() + smooth)


def task_losses(out: dict[str, torch.Tensor], batch: dict[str, torch.Tensor], n_classes: int = 23) -> dict[str, torch.Tensor]:
    """The eight task losses (unweighted) of one batch."""
    seg_t = F.one_hot(batch["semantics"].clamp(0, n_classes - 1), n_classes).permute(0, 3, 1, 2).float()
    seg_p = out["segmentation"].clamp(1e-6, 1 - 1e-6)
    return {
        "seg": F.binary_cross_entropy(seg_p, seg_t) + dice_loss(seg_p, seg_t),
        "wp": F.l1_loss(out["waypoints"], batch["waypoints"]),
        "steer": F.l1_loss(out["steer"], batch["steer"]),
        "throttle": F.l1_loss(out["throttle"], batch["throttle"]),
        "brake": F.l1_loss(out["brake"], batch["brake"]),
        "red_light": F.l1_loss(out["red_light"], batch["red_light"]),
        "stop_sign": F.l1_loss(out["stop_sign"], batch["stop_sign"]),
        "speed": F.l1_loss(out["speed"], batch["speed_label"]),
    }


def shared_parameters(model: torch.nn.Module) -> tuple[torch.nn.Parameter, torch.nn.Parameter]:
    """(last CvT MLP weight, the neck's 1×1 conv weight): where task gradients are normed."""
    cvt = [p for n, p in model.named_parameters() if n.startswith("cvt.") and "mlp" in n and n.endswith("weight")]
    neck = [p for n, p in model.named_parameters() if n.startswith("necks_net") and p.dim() == 4]
    if not neck:
        neck = [p for n, p in model.named_parameters() if n.startswith("necks_net") and p.dim() >= 2]
    if not cvt:  # no_cvt ablation: the last weight of the RGB encoder
        cvt = [p for n, p in model.named_parameters() if p.dim() >= 2 and ("rgb" in n or "encoder" in n)] or \
              [p for p in model.parameters() if p.dim() >= 2]
    return cvt[-1], neck[0]


class TaskWeighting:
    """Trainable task weights updated by ``mgn`` (as coded), ``gradnorm`` (as meant) or ``none``.

    Args:
        mode: 'mgn', 'gradnorm' or 'none'.
        model: the network (for the shared parameters θ_k).
        lr: learning rate of the weights' SGD (the model's lr, as coded).
        alpha: GradNorm's restoring-force exponent.
    """

    def __init__(self, mode: str, model: torch.nn.Module, lr: float, alpha: float = 1.5) -> None:
        if mode not in ("mgn", "gradnorm", "none"):
            raise ValueError(f"unknown weighting {mode!r}; valid: mgn, gradnorm, none")
        self.mode = mode
        self.alpha = alpha
        self.weights = torch.nn.Parameter(torch.tensor(INITIAL_WEIGHTS))
        self.initial_sum = float(sum(INITIAL_WEIGHTS))
        self.optimizer = torch.optim.SGD([self.weights], lr=lr)
        self.theta = shared_parameters(model)
        self.initial_losses: torch.Tensor | None = None

    def total(self, losses: dict[str, torch.Tensor]) -> torch.Tensor:
        """Σ w_i L_i (the weights as constants for the model's backward)."""
        w = self.weights.detach()
        return sum(w[i] * losses[t] for i, t in enumerate(TASKS))

    def _norms(self, losses: dict[str, torch.Tensor], weighted: bool, create_graph: bool) -> torch.Tensor:
        norms = []
        for i, t in enumerate(TASKS):
            if t == "stop_sign":
                norms.append(torch.zeros(()))
                continue
            theta = self.theta[0] if t in _BACKBONE_TASKS else self.theta[1]
            target = self.weights[i] * losses[t] if weighted else losses[t]
            g = torch.autograd.grad(target, theta, retain_graph=True, create_graph=create_graph, allow_unused=True)[0]
            norms.append(torch.zeros(()) if g is None else g.norm())
        return torch.stack(norms)

    def step(self, losses: dict[str, torch.Tensor], first_batch: bool, last_batch: bool) -> dict[str, Any]:
        """Update the weights after the model's backward of this batch (call before ``optimizer.step``)."""
        l_now = torch.stack([losses[t].detach() for t in TASKS])
        if first_batch or self.initial_losses is None:
            self.initial_losses = l_now.clamp_min(1e-12)
        info: dict[str, Any] = {}
        if self.mode == "none":
            return info
        if self.mode == "mgn" and not last_batch:
            return info
        weighted = self.mode == "gradnorm"
        g = self._norms(losses, weighted=weighted, create_graph=True)
        ratio = l_now / self.initial_losses
        active = torch.tensor([t != "stop_sign" for t in TASKS])
        r = ratio / ratio[active].mean()
        g_bar = g[active].mean()
        if self.mode == "mgn":
            c = ((g_bar * r) ** self.alpha).detach()
        else:
            c = (g_bar * r ** self.alpha).detach()
        l_grad = (g[active] - c[active]).abs().sum()
        self.optimizer.zero_grad()
        if self.mode == "mgn":
            l_grad.backward()  # as coded: reaches the model (second order), not the weights
        else:
            (grad_w,) = torch.autograd.grad(l_grad, self.weights, retain_graph=True)
            self.weights.grad = grad_w
        self.optimizer.step()
        with torch.no_grad():
            self.weights.clamp_(min=0.0)
            self.weights.mul_(self.initial_sum / self.weights.sum().clamp_min(1e-12))
        info["l_grad"] = float(l_grad.detach())
        return info
