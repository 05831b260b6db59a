"""Convolutional vision Transformer (CvT, Wu et al. 2021), written in torch.

Layer layout as in ``microsoft/cvt-13`` (HF ``CvtModel``): each stage is a
convolutional token embedding (``Conv2d`` + LayerNorm) and ``depth`` blocks of
``LayerNorm → convolutional-projection attention → residual → LayerNorm → MLP(4×,
GELU) → residual``. q/k/v come from a depth-wise conv (no bias) + BatchNorm
(stride 1 for q, 2 for k and v) followed by a linear map with bias; the
attention scale is ``embed_dim ** -0.5`` as in the original code. Stage 3
carries a learned cls token, which skips the convolutions and joins q/k/v.
The classifier is not built.

Token tensors are ``(B, N, C)``; feature maps are returned as ``(B, C, H, W)``
views in channels-last memory (no copy).
"""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .config import CvTStageConfig
from .layers import DropPath, conv_bn


def _tokens_to_map(tokens: torch.Tensor, h: int, w: int) -> torch.Tensor:
    """``(B, h·w, C)`` → ``(B, C, h, w)`` (a channels-last view)."""
    b, _, c = tokens.shape
    return tokens.transpose(1, 2).reshape(b, c, h, w)


def _map_to_tokens(x: torch.Tensor) -> torch.Tensor:
    """``(B, C, H, W)`` → ``(B, H·W, C)``."""
    return x.flatten(2).transpose(1, 2)


class ConvEmbedding(nn.Module):
    """Convolutional token embedding: ``Conv2d`` then LayerNorm over channels."""

    def __init__(self, c_in: int, cfg: CvTStageConfig) -> None:
        super().__init__()
        self.projection = nn.Conv2d(
            c_in, cfg.embed_dim, kernel_size=cfg.patch_size, stride=cfg.patch_stride, padding=cfg.patch_padding
        )
        self.normalization = nn.LayerNorm(cfg.embed_dim)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, int, int]:
        x = self.projection(x)
        h, w = x.shape[-2:]
        return self.normalization(_map_to_tokens(x)), h, w


class ConvProjection(nn.Module):
    """Depth-wise ``k×k`` conv (no bias) + BatchNorm, flattened to tokens."""

    def __init__(self, dim: int, kernel: int, stride: int) -> None:
        super().__init__()
        self.conv = nn.Conv2d(dim, dim, kernel_size=kernel, stride=stride, padding=kernel // 2, bias=False, groups=dim)
        self.bn = nn.BatchNorm2d(dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return _map_to_tokens(conv_bn(x, self.conv, self.bn))


class ConvAttention(nn.Module):
    """Multi-head attention with convolutional q/k/v projections."""

    def __init__(self, cfg: CvTStageConfig) -> None:
        super().__init__()
        dim = cfg.embed_dim
        if dim % cfg.num_heads:
            raise ValueError(f"embed_dim {dim} not divisible by num_heads {cfg.num_heads}")
        self.num_heads = cfg.num_heads
        self.with_cls_token = cfg.cls_token
        self.scale = dim**-0.5  # as in CvT / HF: the full embed dim, not the head dim
        self.conv_proj_q = ConvProjection(dim, cfg.proj_kernel, cfg.q_stride)
        self.conv_proj_k = ConvProjection(dim, cfg.proj_kernel, cfg.kv_stride)
        self.conv_proj_v = ConvProjection(dim, cfg.proj_kernel, cfg.kv_stride)
        self.proj_q = nn.Linear(dim, dim, bias=cfg.qkv_bias)
        self.proj_k = nn.Linear(dim, dim, bias=cfg.qkv_bias)
        self.proj_v = nn.Linear(dim, dim, bias=cfg.qkv_bias)
        self.proj = nn.Linear(dim, dim)

    def forward(self, tokens: torch.Tensor, h: int, w: int) -> torch.Tensor:
        if self.with_cls_token:
            cls, tokens = tokens[:, :1], tokens[:, 1:]
        x = _tokens_to_map(tokens, h, w)
        q, k, v = self.conv_proj_q(x), self.conv_proj_k(x), self.conv_proj_v(x)
        if self.with_cls_token:
            q, k, v = (torch.cat([cls, t], dim=1) for t in (q, k, v))
        b, n_q, c = q.shape
        heads = self.num_heads

        def split(t: torch.Tensor) -> torch.Tensor:
            return t.view(b, t.shape[1], heads, c // heads).transpose(1, 2)

        out = F.scaled_dot_product_attention(
            split(self.proj_q(q)), split(self.proj_k(k)), split(self.proj_v(v)), scale=self.scale
        )
        return self.proj(out.transpose(1, 2).reshape(b, n_q, c))


class Mlp(nn.Module):
    """``Linear(C → r·C) → GELU → Linear(r·C → C)``."""

    def __init__(self, dim: int, ratio: float) -> None:
        super().__init__()
        hidden = int(dim * ratio)
        self.fc1 = nn.Linear(dim, hidden)
        self.act = nn.GELU()
        self.fc2 = nn.Linear(hidden, dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.fc2(self.act(self.fc1(x)))


class CvTBlock(nn.Module):
    """Pre-norm transformer block with convolutional projections."""

    def __init__(self, cfg: CvTStageConfig, drop_path: float) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(cfg.embed_dim)
        self.attn = ConvAttention(cfg)
        self.norm2 = nn.LayerNorm(cfg.embed_dim)
        self.mlp = Mlp(cfg.embed_dim, cfg.mlp_ratio)
        self.drop_path = DropPath(drop_path)

    def forward(self, x: torch.Tensor, h: int, w: int) -> torch.Tensor:
        x = x + self.drop_path(self.attn(self.norm1(x), h, w))
        return x + self.drop_path(self.mlp(self.norm2(x)))


class CvTStage(nn.Module):
    """Token embedding, optional cls token, ``depth`` blocks.

    Returns the feature map ``(B, C, H, W)`` and the cls token ``(B, 1, C)`` (or None).
    """

    def __init__(self, c_in: int, cfg: CvTStageConfig) -> None:
        super().__init__()
        self.embedding = ConvEmbedding(c_in, cfg)
        self.cls_token = nn.Parameter(torch.zeros(1, 1, cfg.embed_dim)) if cfg.cls_token else None
        rates = torch.linspace(0.0, cfg.drop_path_rate, cfg.depth).tolist() if cfg.depth else []
        self.layers = nn.ModuleList(CvTBlock(cfg, r) for r in rates)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        tokens, h, w = self.embedding(x)
        if self.cls_token is not None:
            tokens = torch.cat([self.cls_token.expand(tokens.shape[0], -1, -1), tokens], dim=1)
        for layer in self.layers:
            tokens = layer(tokens, h, w)
        cls = None
        if self.cls_token is not None:
            cls, tokens = tokens[:, :1], tokens[:, 1:]
        return _tokens_to_map(tokens, h, w), cls


class CvT(nn.Module):
    """A three-stage CvT without classifier.

    ``forward(x)`` with ``x`` ``(B, 3, H, W)`` (normalised) returns the three
    stage outputs (strides s, 2s, 4s with ``s`` the stage-1 patch stride) and
    the stage-3 cls token ``(B, 1, C3)``.
    """

    def __init__(self, stages: tuple[CvTStageConfig, ...], in_channels: int = 3) -> None:
        super().__init__()
        c_in = in_channels
        mods = []
        for cfg in stages:
            mods.append(CvTStage(c_in, cfg))
            c_in = cfg.embed_dim
        self.stages = nn.ModuleList(mods)
        self.apply(self._init)
        for stage in self.stages:
            if stage.cls_token is not None:
                nn.init.trunc_normal_(stage.cls_token, std=0.02)

    @staticmethod
    def _init(m: nn.Module) -> None:
        if isinstance(m, (nn.Linear, nn.Conv2d)):
            nn.init.trunc_normal_(m.weight, std=0.02)
            if m.bias is not None:
                nn.init.zeros_(m.bias)
        elif isinstance(m, (nn.LayerNorm, nn.BatchNorm2d)):
            nn.init.ones_(m.weight)
            nn.init.zeros_(m.bias)

    def forward(self, x: torch.Tensor) -> tuple[list[torch.Tensor], torch.Tensor]:
        feats: list[torch.Tensor] = []
        cls: torch.Tensor | None = None
        for stage in self.stages:
            x, c = stage(x)
            feats.append(x)
            if c is not None:
                cls = c
        if cls is None:
            raise RuntimeError("the last CvT stage must carry a cls token")
        return feats, cls
