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

try:
    from letfuser_bench.training import _seg_loss_kernels as _kernels
except ImportError:  # pragma: no cover - numba missing
    _kernels = None

SEGMENTATION_LOSSES: tuple[str, ...] = ("paper", "balanced")
"""``paper``: BCE (mean) + (1 − Dice over the whole batch), as coded in the reference; every pixel
counts alike in the Dice, so road, building and sky outweigh a car or a person and a decoder that
never predicts the small classes loses little. ``balanced``: the same BCE + the mean over the
classes present in the batch of each class's own (1 − Dice) (a documented departure)."""

SEGMENTATION_BACKENDS: tuple[str, ...] = ("auto", "numba", "torch")
"""How the first-order segmentation loss is computed: ``numba`` (two fused passes over the scores),
``torch`` (the torch ops of the same maths) or ``auto`` (numba for float32 CPU scores, else torch)."""

__all__ = ["TASKS", "INITIAL_WEIGHTS", "SEGMENTATION_LOSSES", "SEGMENTATION_BACKENDS", "segmentation_loss",
           "balanced_segmentation_loss", "task_losses", "TaskWeighting",
           "shared_parameters", "dice_loss", "segmentation_bce", "segmentation_bce_total"]

TASKS: tuple[str, ...] = ("seg", "wp", "steer", "throttle", "brake", "red_light", "stop_sign", "speed")
INITIAL_WEIGHTS: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0)
_BACKBONE_TASKS = {"seg", "red_light", "speed"}  # gradients taken at the last CvT MLP weight


def dice_loss(prob: torch.Tensor, target: torch.Tensor, smooth: float = 1e-7) -> torch.Tensor:
    """1 − Dice over the whole batch."""
    inter = (prob * target).sum()
    return 1.0 - (2.0 * inter + smooth) / (prob.sum() + target.sum() + smooth)


def segmentation_bce(prob: torch.Tensor, labels: torch.Tensor, eps: float = 1e-6) -> tuple[torch.Tensor, torch.Tensor]:
    """BCE of sigmoid scores against the one-hot map of ``labels``, without building the one-hot map.

    Equal to ``F.binary_cross_entropy(prob.clamp(eps, 1 - eps), one_hot(labels))`` summed per
    sample, but it reads the (B, C, H, W) scores in a few passes instead of ten (the full-resolution
    map dominates the training step otherwise). Returns (per-sample BCE sums (B,), the clamped
    scores of the true class (B, 1, H, W)).
    """
    p = prob.clamp(eps, 1.0 - eps)
    lab = labels.clamp(0, prob.shape[1] - 1).unsqueeze(1)
    log_not = torch.log1p(-p)
    p_true = p.gather(1, lab)
    per_sample = -(log_not.sum(dim=(1, 2, 3)) + (torch.log(p_true) - log_not.gather(1, lab)).sum(dim=(1, 2, 3)))
    return per_sample, p_true


class _SegmentationLoss(torch.autograd.Function):
    """BCE (mean) + (1 − Dice) of clamped scores against one-hot labels, with a hand-written
    backward: at 23 × 160 × 768 scores per frame, autograd's chain of clamp, log1p, gather and
    sum backward passes is most of a ``lite`` training step on a CPU. ``use_numba`` takes both
    passes in :mod:`letfuser_bench.training._seg_loss_kernels` (float64 sums; the torch ops' float32 sums
    agree to about 1e-6 of the value)."""

    @staticmethod
    def forward(ctx, prob: torch.Tensor, labels: torch.Tensor, eps: float, smooth: float,
                use_numba: bool = False) -> torch.Tensor:
        n = prob.numel()
        ctx.eps, ctx.smooth, ctx.use_numba = eps, smooth, use_numba
        if use_numba:
            p_np, lab_np = prob.detach().contiguous().numpy(), labels.contiguous().numpy()
            log_sum, p_sum, inter = _kernels.segmentation_sums(p_np, lab_np, eps, torch.get_num_threads())
            denom = p_sum + float(labels.numel()) + smooth
            ctx.save_for_backward(prob, labels)
            ctx.inter, ctx.denom = inter, denom
            return prob.new_tensor(-log_sum / n + 1.0 - (2.0 * inter + smooth) / denom)
        per_sample, p_true = segmentation_bce(prob, labels, eps)
        p_sum = prob.clamp(eps, 1.0 - eps).sum()
        denom = p_sum + float(labels.numel()) + smooth
        inter = p_true.sum()
        ctx.save_for_backward(prob, labels, p_true, inter, denom)
        return per_sample.sum() / n + 1.0 - (2.0 * inter + smooth) / denom

    @staticmethod
    def backward(ctx, grad_out: torch.Tensor):
        eps, n = ctx.eps, ctx.saved_tensors[0].numel()
        if ctx.use_numba:
            prob, labels = ctx.saved_tensors
            common = (2.0 * ctx.inter + ctx.smooth) / ctx.denom**2
            grad = torch.empty_like(prob, memory_format=torch.contiguous_format)
            # an incoming gradient that carries a graph (GradNorm's ∂(w·L)/∂θ with create_graph) must
            # stay in it, so that the task weight w gets its gradient: scale by it as a tensor then
            tracked = grad_out.requires_grad
            _kernels.segmentation_gradient(prob.detach().contiguous().numpy(), labels.contiguous().numpy(), eps,
                                           1.0 / n, common, -2.0 / ctx.denom, 1.0 if tracked else float(grad_out),
                                           torch.get_num_threads(), grad.numpy())
            return grad * grad_out if tracked else grad, None, None, None, None
        prob, labels, p_true, inter, denom = ctx.saved_tensors
        lab = labels.clamp(0, prob.shape[1] - 1).unsqueeze(1)
        common = (2.0 * inter + ctx.smooth) / denom**2  # ∂(1 − Dice)/∂p for every score
        # every score: ∂BCE/∂p = 1 / (N (1 − p)); the true class: −1 / (N p), and Dice adds −2 / denom
        grad = torch.rsub(prob.clamp(eps, 1.0 - eps), 1.0).reciprocal_().mul_(1.0 / n).add_(common)
        grad.scatter_(1, lab, p_true.reciprocal().mul_(-1.0 / n).add_(common - 2.0 / denom))
        grad.masked_fill_((prob - 0.5).abs_() > 0.5 - eps, 0.0)  # clamp: no gradient outside [eps, 1 − eps]
        return grad.mul_(grad_out), None, None, None, None


def _check_backend(backend: str) -> None:
    if backend not in SEGMENTATION_BACKENDS:
        raise ValueError(f"segmentation backend must be one of {', '.join(SEGMENTATION_BACKENDS)}, not {backend!r}")


def _numba_applies(prob: torch.Tensor, labels: torch.Tensor, backend: str) -> bool:
    """Whether the numba kernels compute the loss of these tensors (``backend`` already checked)."""
    fits = (_kernels is not None and prob.numel() > 0 and prob.device.type == "cpu" and labels.device.type == "cpu"
            and prob.dtype == torch.float32 and labels.dtype == torch.int64 and prob.dim() == 4
            and tuple(labels.shape) == (prob.shape[0], *prob.shape[2:]))
    if backend == "numba" and not fits:
        raise ValueError("the numba segmentation loss needs non-empty float32 CPU scores (B, C, H, W), int64 CPU "
                         "labels (B, H, W) and numba installed; use backend 'auto' or 'torch'")
    return fits and backend != "torch"


def segmentation_loss(prob: torch.Tensor, labels: torch.Tensor, smooth: float = 1e-7,
                      twice_differentiable: bool = False, backend: str = "auto") -> torch.Tensor:
    """BCE (mean over every score) + (1 − Dice over the batch) against the one-hot labels,
    scores clamped to [1e-6, 1 − 1e-6].

    The fast path's backward is first-order only; ``twice_differentiable`` builds the same
    value from autograd operations (for a second-order step such as ``mgn``'s). ``backend``
    (:data:`SEGMENTATION_BACKENDS`) picks how the fast path computes.
    """
    _check_backend(backend)
    if not twice_differentiable:
        use_numba = _numba_applies(prob, labels, backend)
        return _SegmentationLoss.apply(prob, labels, 1e-6, smooth, use_numba)
    per_sample, p_true = segmentation_bce(prob, labels)
    dice = 1.0 - (2.0 * p_true.sum() + smooth) / (prob.clamp(1e-6, 1 - 1e-6).sum() + float(labels.numel()) + smooth)
    return per_sample.sum() / prob.numel() + dice


class _BalancedSegmentationLoss(torch.autograd.Function):
    """BCE (mean) + the mean over the classes present in the labels of (1 − Dice of the class),
    with a hand-written backward (as :class:`_SegmentationLoss`): for class c with clamped-score
    sum P_c, pixel count N_c and true-pixel score sum I_c, D_c = P_c + N_c + s and
    ∂(1 − (2 I_c + s) / D_c)/∂x = (2 I_c + s) / D_c² − 2·[label = c] / D_c, divided by the number
    K of present classes."""

    @staticmethod
    def forward(ctx, prob: torch.Tensor, labels: torch.Tensor, eps: float, smooth: float,
                use_numba: bool = False) -> torch.Tensor:
        n, n_classes = prob.numel(), prob.shape[1]
        lab = labels.clamp(0, n_classes - 1)
        counts = torch.bincount(lab.reshape(-1), minlength=n_classes).to(torch.float64)
        ctx.eps, ctx.use_numba = eps, use_numba
        if use_numba:
            log_sum, p_sum_np, inter_np = _kernels.segmentation_class_sums(
                prob.detach().contiguous().numpy(), labels.contiguous().numpy(), eps, torch.get_num_threads())
            p_sum, inter = torch.from_numpy(p_sum_np), torch.from_numpy(inter_np)
            bce = -log_sum / n
            ctx.save_for_backward(prob, labels)
        else:
            per_sample, p_true = segmentation_bce(prob, labels, eps)
            p_sum = prob.clamp(eps, 1.0 - eps).sum(dim=(0, 2, 3)).to(torch.float64)
            inter = torch.zeros(n_classes, dtype=torch.float64).index_add_(
                0, lab.reshape(-1), p_true.reshape(-1).to(torch.float64))
            bce = float(per_sample.sum()) / n
            ctx.save_for_backward(prob, labels, p_true)
        present = counts > 0
        k = max(int(present.sum()), 1)
        denom = p_sum + counts + smooth
        dice = 1.0 - (2.0 * inter + smooth) / denom
        zero = torch.zeros_like(denom)
        ctx.common = torch.where(present, (2.0 * inter + smooth) / denom**2 / k, zero)
        ctx.true_extra = torch.where(present, -2.0 / denom / k, zero)
        return prob.new_tensor(bce + float(dice[present].sum()) / k)

    @staticmethod
    def backward(ctx, grad_out: torch.Tensor):
        eps = ctx.eps
        prob = ctx.saved_tensors[0]
        n = prob.numel()
        if ctx.use_numba:
            labels = ctx.saved_tensors[1]
            grad = torch.empty_like(prob, memory_format=torch.contiguous_format)
            tracked = grad_out.requires_grad
            _kernels.segmentation_gradient(prob.detach().contiguous().numpy(), labels.contiguous().numpy(), eps,
                                           1.0 / n, ctx.common.numpy(), ctx.true_extra.numpy(),
                                           1.0 if tracked else float(grad_out), torch.get_num_threads(), grad.numpy())
            return grad * grad_out if tracked else grad, None, None, None, None
        _, labels, p_true = ctx.saved_tensors
        lab = labels.clamp(0, prob.shape[1] - 1).unsqueeze(1)
        common = ctx.common.to(prob.dtype).view(1, -1, 1, 1)
        on_true = ctx.common.to(prob.dtype)[lab] + ctx.true_extra.to(prob.dtype)[lab]
        grad = torch.rsub(prob.clamp(eps, 1.0 - eps), 1.0).reciprocal_().mul_(1.0 / n).add_(common)
        grad.scatter_(1, lab, p_true.reciprocal().mul_(-1.0 / n).add_(on_true))
        grad.masked_fill_((prob - 0.5).abs_() > 0.5 - eps, 0.0)
        return grad.mul_(grad_out), None, None, None, None


def balanced_segmentation_loss(prob: torch.Tensor, labels: torch.Tensor, smooth: float = 1e-7,
                               twice_differentiable: bool = False, backend: str = "auto") -> torch.Tensor:
    """BCE (mean over every score) + the mean over the classes present in ``labels`` of
    (1 − Dice of that class over the batch), scores clamped to [1e-6, 1 − 1e-6]
    (:data:`SEGMENTATION_LOSSES` ``balanced``). Arguments as :func:`segmentation_loss`."""
    _check_backend(backend)
    if not twice_differentiable:
        return _BalancedSegmentationLoss.apply(prob, labels, 1e-6, smooth, _numba_applies(prob, labels, backend))
    n_classes = prob.shape[1]
    lab = labels.clamp(0, n_classes - 1).reshape(-1)
    per_sample, p_true = segmentation_bce(prob, labels)
    counts = torch.bincount(lab, minlength=n_classes).to(prob.dtype)
    p_sum = prob.clamp(1e-6, 1 - 1e-6).sum(dim=(0, 2, 3))
    inter = torch.zeros(n_classes, dtype=prob.dtype, device=prob.device).index_add(0, lab, p_true.reshape(-1))
    present = counts > 0
    dice = 1.0 - (2.0 * inter + smooth) / (p_sum + counts + smooth)
    return per_sample.sum() / prob.numel() + dice[present].sum() / max(int(present.sum()), 1)


def segmentation_bce_total(prob: torch.Tensor, labels: torch.Tensor, eps: float = 1e-6) -> float:
    """Σ over every score of the BCE against the one-hot labels (scores clamped to [eps, 1 − eps]):
    one numba pass for float32 CPU scores, :func:`segmentation_bce` otherwise (validation's BCE_SEG)."""
    if _numba_applies(prob, labels, "auto"):
        log_sum = _kernels.segmentation_sums(prob.detach().contiguous().numpy(), labels.contiguous().numpy(), eps,
                                             torch.get_num_threads())[0]
        return -log_sum
    return float(segmentation_bce(prob, labels, eps)[0].sum())


def task_losses(out: dict[str, torch.Tensor], batch: dict[str, torch.Tensor],
                twice_differentiable: bool = False, seg_loss: str = "paper") -> dict[str, torch.Tensor]:
    """The eight task losses (unweighted) of one batch: for ``seg`` :func:`segmentation_loss`
    (``seg_loss`` ``paper``) or :func:`balanced_segmentation_loss` (``balanced``), L1 for the
    others (the red light's on its probability)."""
    if seg_loss not in SEGMENTATION_LOSSES:
        raise ValueError(f"segmentation loss must be one of {', '.join(SEGMENTATION_LOSSES)}, not {seg_loss!r}")
    seg_fn = segmentation_loss if seg_loss == "paper" else balanced_segmentation_loss
    return {
        "seg": seg_fn(out["segmentation"], batch["semantics"], twice_differentiable=twice_differentiable),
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
        self.theta = shared_parameters(model)
        self.device = self.theta[0].device  # the weights live beside the network (CPU or GPU)
        self.weights = torch.nn.Parameter(torch.tensor(INITIAL_WEIGHTS, device=self.device))
        self.initial_sum = float(sum(INITIAL_WEIGHTS))
        self.optimizer = torch.optim.SGD([self.weights], lr=lr)
        self.initial_losses: torch.Tensor | None = None

    def total(self, losses: dict[str, torch.Tensor]) -> torch.Tensor:
        """Σ w_i L_i (the weights as constants for the model's backward)."""
        w = self.weights.detach()
        return sum(w[i] * losses[t] for i, t in enumerate(TASKS))

    def _norms(self, losses: dict[str, torch.Tensor], weighted: bool, create_graph: bool) -> torch.Tensor:
        norms = []
        for i, t in enumerate(TASKS):
            if t == "stop_sign":
                norms.append(torch.zeros((), device=self.device))
                continue
            theta = self.theta[0] if t in _BACKBONE_TASKS else self.theta[1]
            target = self.weights[i] * losses[t] if weighted else losses[t]
            g = torch.autograd.grad(target, theta, retain_graph=True, create_graph=create_graph, allow_unused=True)[0]
            norms.append(torch.zeros((), device=self.device) if g is None else g.norm())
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
        active = torch.tensor([t != "stop_sign" for t in TASKS], device=self.device)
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
