"""Small building blocks shared by the LeTFuser modules."""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


def _fold(conv: nn.Conv2d, bn: nn.BatchNorm2d) -> tuple[torch.Tensor, torch.Tensor]:
    """Weight and bias of the conv with the (eval-mode) BatchNorm folded in."""
    assert bn.running_var is not None and bn.running_mean is not None
    scale = bn.weight * torch.rsqrt(bn.running_var + bn.eps)
    bias = bn.bias - bn.running_mean * scale
    if conv.bias is not None:
        bias = bias + conv.bias * scale
    return conv.weight * scale.view(-1, 1, 1, 1), bias


def _state_key(*tensors: torch.Tensor | None) -> tuple[int, ...]:
    """Changes whenever one of the tensors is replaced or modified in place."""
    key: list[int] = []
    for t in tensors:
        if t is not None:
            key += [t.data_ptr(), t._version]
    return tuple(key)


def conv_bn(x: torch.Tensor, conv: nn.Conv2d, bn: nn.BatchNorm2d) -> torch.Tensor:
    """``bn(conv(x))``. In eval mode the BatchNorm is folded into the conv (same
    result, one pass over the output instead of two); without autograd the
    folded weights are cached on the BatchNorm module until a parameter or
    statistic changes (optimizer step, ``load_state_dict``, …)."""
    if bn.training or not bn.track_running_stats or bn.running_var is None:
        return bn(conv(x))
    if torch.is_grad_enabled():
        weight, bias = _fold(conv, bn)
    else:
        key = _state_key(conv.weight, conv.bias, bn.weight, bn.bias, bn.running_mean, bn.running_var)
        cached = bn.__dict__.get("_letfuser_folded")
        if cached is None or cached[0] != key or cached[1].device != x.device:
            with torch.no_grad():
                cached = (key, *_fold(conv, bn))
            bn.__dict__["_letfuser_folded"] = cached
        weight, bias = cached[1], cached[2]
    return F.conv2d(x, weight, bias, conv.stride, conv.padding, conv.dilation, conv.groups)


def kaiming_init(module: nn.Module) -> None:
    """He-normal init (ReLU gain) of conv and linear weights, as the reference code does."""
    if isinstance(module, (nn.Conv2d, nn.Linear)):
        nn.init.kaiming_normal_(module.weight, nonlinearity="relu")
        if module.bias is not None:
            nn.init.zeros_(module.bias)


class ConvBNReLU(nn.Module):
    """``Conv2d(k, s, p) → BatchNorm2d → ReLU`` (the code's ``ConvBNRelu``)."""

    def __init__(self, c_in: int, c_out: int, stride: int = 1, kernel: int = 3, padding: int = 1) -> None:
        super().__init__()
        self.conv = nn.Conv2d(c_in, c_out, kernel_size=kernel, stride=stride, padding=padding)
        self.bn = nn.BatchNorm2d(c_out)
        self.relu = nn.ReLU(inplace=True)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.relu(conv_bn(x, self.conv, self.bn))


class ConvBlock(nn.Module):
    """Two 3×3 ConvBNReLU (``c_in → c_out → c_out``), the decoder block of the code."""

    def __init__(self, c_in: int, c_out: int) -> None:
        super().__init__()
        self.conv_block0 = ConvBNReLU(c_in, c_out)
        self.conv_block1 = ConvBNReLU(c_out, c_out)
        self.apply(kaiming_init)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv_block1(self.conv_block0(x))


class FinalBlock(nn.Module):
    """``ConvBNReLU(c_in → c_mid) → Conv1×1(c_mid → n_classes)``; returns logits
    (the caller applies the sigmoid). The paper uses ``c_in = c_mid = 32``."""

    def __init__(self, c_in: int, c_mid: int, n_classes: int) -> None:
        super().__init__()
        self.conv_block0 = ConvBNReLU(c_in, c_mid)
        self.conv_block1 = nn.Conv2d(c_mid, n_classes, kernel_size=1)
        self.apply(kaiming_init)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.conv_block0(x)
        # The 1×1 conv as one GEMM per sample: it yields a contiguous NCHW map whatever
        # the input's memory layout (the SDC's argmax runs plane by plane), and on CPU
        # it is faster than a thin full-resolution conv. bmm rather than matmul: matmul
        # on a weight that requires grad takes a much slower path.
        b, c, h, w = y.shape
        conv = self.conv_block1
        out = torch.bmm(conv.weight.view(1, -1, c).expand(b, -1, -1), y.flatten(2))
        if conv.bias is not None:
            out = out.add_(conv.bias.view(1, -1, 1))
        return out.view(b, -1, h, w)


class DropPath(nn.Module):
    """Stochastic depth per sample ("row" mode): in training, zero a sample's
    residual branch with probability ``p`` and scale the rest by ``1/(1-p)``."""

    def __init__(self, p: float = 0.0) -> None:
        super().__init__()
        self.p = float(p)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not self.training or self.p == 0.0:
            return x
        keep = 1.0 - self.p
        shape = (x.shape[0],) + (1,) * (x.dim() - 1)
        mask = x.new_empty(shape).bernoulli_(keep)
        return x * mask / keep

    def extra_repr(self) -> str:
        return f"p={self.p}"


def straight_through_clamp(x: torch.Tensor, lo: float, hi: float) -> torch.Tensor:
    """``clamp(x, lo, hi)`` in value, identity in gradient."""
    return x + (x.clamp(lo, hi) - x).detach()
