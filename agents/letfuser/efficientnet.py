"""EfficientNet (Tan & Le 2019) in torchvision's layout, written in torch.

``features[0]`` is the stem ``Conv k3 (no bias) → BN → SiLU``, ``features[1..7]``
the MBConv stages, ``features[8]`` the 1×1 head conv. An MBConv block is
``[1×1 expand → BN → SiLU] → k×k depth-wise → BN → SiLU → squeeze-excitation
(SiLU, sigmoid gate; squeeze = in/4) → 1×1 project → BN``, with a residual and
per-sample stochastic depth when shape is kept. With ``width 1.0, depth 1.1``
this is EfficientNet-B1 (``torchvision.models.efficientnet_b1``).
"""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .config import B0_STAGES, EfficientNetConfig
from .layers import DropPath, conv_bn, kaiming_init


class ConvNormAct(nn.Module):
    """``Conv2d (no bias) → BatchNorm2d → [SiLU]`` (torchvision ``Conv2dNormActivation``)."""

    def __init__(
        self, c_in: int, c_out: int, kernel: int, stride: int = 1, groups: int = 1, act: bool = True,
        padding: int | None = None,
    ) -> None:
        super().__init__()
        pad = (kernel - 1) // 2 if padding is None else padding
        self.conv = nn.Conv2d(c_in, c_out, kernel, stride=stride, padding=pad, groups=groups, bias=False)
        self.bn = nn.BatchNorm2d(c_out)
        self.act = act

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = conv_bn(x, self.conv, self.bn)
        return F.silu(y, inplace=True) if self.act else y




class SqueezeExcitation(nn.Module):
    """``x · σ(fc2(SiLU(fc1(avgpool(x)))))`` with 1×1 convs (bias)."""

    def __init__(self, channels: int, squeeze: int) -> None:
        super().__init__()
        self.avgpool = nn.AdaptiveAvgPool2d(1)
        self.fc1 = nn.Conv2d(channels, squeeze, 1)
        self.fc2 = nn.Conv2d(squeeze, channels, 1)
        self.activation = nn.SiLU(inplace=True)
        self.scale_activation = nn.Sigmoid()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        s = self.scale_activation(self.fc2(self.activation(self.fc1(self.avgpool(x)))))
        return x * s


class MBConv(nn.Module):
    """Mobile inverted bottleneck with squeeze-excitation."""

    def __init__(self, c_in: int, c_out: int, expand_ratio: int, kernel: int, stride: int, sd_prob: float) -> None:
        super().__init__()
        self.use_res_connect = stride == 1 and c_in == c_out
        expanded = c_in * expand_ratio
        layers: list[nn.Module] = []
        if expanded != c_in:
            layers.append(ConvNormAct(c_in, expanded, 1))
        layers.append(ConvNormAct(expanded, expanded, kernel, stride=stride, groups=expanded))
        layers.append(SqueezeExcitation(expanded, max(1, c_in // 4)))
        layers.append(ConvNormAct(expanded, c_out, 1, act=False))
        self.block = nn.Sequential(*layers)
        self.stochastic_depth = DropPath(sd_prob)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.block(x)
        if self.use_res_connect:
            y = self.stochastic_depth(y) + x
        return y


class EfficientNetEncoder(nn.Module):
    """EfficientNet feature trunk; ``features`` indices as torchvision's.

    ``forward(x)`` returns the outputs of ``features[0..used_stages]`` (a list,
    index i = output of ``features[i]``). ``features[used_stages+1..8]`` exist
    only with ``include_unused`` (never run).
    """

    def __init__(self, cfg: EfficientNetConfig) -> None:
        super().__init__()
        ch = cfg.channels()
        layers = cfg.layers()
        strides = cfg.strides()
        expansions = cfg.expansions()
        total_blocks = sum(layers)
        n_built = 8 if cfg.include_unused else cfg.used_stages
        feats: list[nn.Module] = [
            ConvNormAct(cfg.in_channels, ch[0], cfg.stem_kernel, stride=strides[0], padding=cfg.stem_padding)
        ]
        block_id = 0
        for i, (_expand, kernel, _stride, _cin, _cout, _n) in enumerate(B0_STAGES):
            expand = expansions[i]
            stage: list[nn.Module] = []
            for j in range(layers[i]):
                c_in = ch[i] if j == 0 else ch[i + 1]
                sd = cfg.stochastic_depth_prob * block_id / total_blocks
                stage.append(MBConv(c_in, ch[i + 1], expand, kernel, strides[i + 1] if j == 0 else 1, sd))
                block_id += 1
            if i + 1 <= n_built:
                feats.append(nn.Sequential(*stage))
        if n_built == 8:
            feats.append(ConvNormAct(ch[7], ch[8], 1))
        self.features = nn.ModuleList(feats)
        self.used_stages = cfg.used_stages
        self.apply(kaiming_init)

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        outs: list[torch.Tensor] = []
        for i in range(self.used_stages + 1):
            x = self.features[i](x)
            outs.append(x)
        return outs
