"""Model configurations of LeTFuser: the published network ("paper"), a small
CPU variant ("lite") and the paper's ablations as flags.

Every size in the network is named here, so that a config fully determines the
parameter tensors; :func:`config_to_dict` / :func:`config_from_dict` give the
JSON form that travels beside a weights file.

Reference: the authors' code, ``pagand/e2etransfuser``, branch ``cvpr-w``,
``x13/model.py`` and ``x13/config.py``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, is_dataclass, replace
from typing import Any, Literal

from letfuser_bench.envs.sensors.letfuser_rig import DEFAULT_RIG
from letfuser_bench.envs.world.commands import N_COMMANDS
from letfuser_bench.envs.world.semantics import N_CLASSES

# N_CLASSES: semantic classes (CARLA 0.9.10 tags), the depth of the segmentation and SDC maps.
# N_COMMANDS: navigation commands one-hot encoded (``RoadOption.value - 1``).
# Both are shared types of the environment and have their one home there.

IMAGE_HEIGHT: int = DEFAULT_RIG.height
"""Height of the camera strip [px] (the rig's, :data:`letfuser_bench.envs.sensors.letfuser_rig.DEFAULT_RIG`)."""

IMAGE_WIDTH: int = DEFAULT_RIG.strip_width
"""Width of the camera strip [px]: left 224 | front 320 | right 224."""

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


# --------------------------------------------------------------------------- encoders

B0_STAGES: tuple[tuple[int, int, int, int, int, int], ...] = (
    (1, 3, 1, 32, 16, 1),
    (6, 3, 2, 16, 24, 2),
    (6, 5, 2, 24, 40, 2),
    (6, 3, 2, 40, 80, 3),
    (6, 5, 1, 80, 112, 3),
    (6, 5, 2, 112, 192, 4),
    (6, 3, 1, 192, 320, 1),
)
"""EfficientNet-B0 stages as torchvision lists them: (expand ratio, kernel, stride, in, out, layers)."""

B0_STEM = 32
"""EfficientNet-B0 stem channels."""


@dataclass(frozen=True)
class CvTStageConfig:
    """One CvT stage: a convolutional token embedding and ``depth`` transformer blocks.

    The embedding is ``Conv2d(k=patch_size, s=patch_stride, p=patch_padding)``
    followed by LayerNorm; q/k/v come from depth-wise ``proj_kernel`` convs +
    BatchNorm with strides ``q_stride`` / ``kv_stride``, then linear maps.
    """

    embed_dim: int
    depth: int
    num_heads: int
    patch_size: int
    patch_stride: int
    patch_padding: int
    mlp_ratio: float = 4.0
    qkv_bias: bool = True
    cls_token: bool = False
    drop_path_rate: float = 0.0
    proj_kernel: int = 3
    q_stride: int = 1
    kv_stride: int = 2


@dataclass(frozen=True)
class EfficientNetConfig:
    """An EfficientNet (torchvision layout) built from the B0 table scaled by
    ``width_mult`` / ``depth_mult``.

    ``features[0]`` is the stem (``Conv k3 s2`` from ``in_channels``),
    ``features[1..7]`` the seven MBConv stages, ``features[8]`` the 1×1 head conv.
    Only ``features[0..used_stages]`` run; the rest are built only when
    ``include_unused`` is true (the published code builds but never runs them).
    ``stage_strides`` overrides the B0 strides (first entry: the stem).
    """

    in_channels: int
    stem_kernel: int = 3
    stem_padding: int | None = None
    """Stem padding; None → (kernel − 1) // 2."""

    width_mult: float = 1.0
    depth_mult: float = 1.1
    used_stages: int = 5
    include_unused: bool = False
    stochastic_depth_prob: float = 0.2
    stage_strides: tuple[int, ...] | None = None
    channel_override: tuple[int, ...] | None = None
    """Explicit channels ``(stem, stage1..stage7, head)``; replaces the scaled B0 widths."""

    layers_override: tuple[int, ...] | None = None
    """Explicit layer counts of stages 1..7; replaces the depth-scaled B0 counts."""

    expand_override: tuple[int, ...] | None = None
    """Explicit MBConv expansion ratios of stages 1..7 (B0: 1, 6, 6, 6, 6, 6, 6)."""

    def channels(self) -> tuple[int, ...]:
        """Channels ``(stem, stage1..stage7, head)`` after width scaling."""
        if self.channel_override is not None:
            return tuple(self.channel_override)
        base = (B0_STEM,) + tuple(s[4] for s in B0_STAGES)
        scaled = [make_divisible(c * self.width_mult) for c in base]
        return tuple(scaled) + (4 * scaled[-1],)  # torchvision: head = 4 × last stage

    def layers(self) -> tuple[int, ...]:
        """MBConv blocks per stage after depth scaling (``ceil(n · depth_mult)``)."""
        if self.layers_override is not None:
            return tuple(self.layers_override)
        return tuple(int(math.ceil(s[5] * self.depth_mult)) for s in B0_STAGES)

    def expansions(self) -> tuple[int, ...]:
        """MBConv expansion ratio per stage."""
        if self.expand_override is not None:
            return tuple(self.expand_override)
        return tuple(s[0] for s in B0_STAGES)

    def strides(self) -> tuple[int, ...]:
        """Strides ``(stem, stage1..stage7)``."""
        if self.stage_strides is not None:
            return tuple(self.stage_strides)
        return (2,) + tuple(s[2] for s in B0_STAGES)

    def reduction(self, stage: int) -> int:
        """Total stride of the output of ``features[stage]``."""
        r = 1
        for s in self.strides()[: stage + 1]:
            r *= s
        return r


def make_divisible(v: float, divisor: int = 8) -> int:
    """Round a channel count to a multiple of ``divisor`` as torchvision/TF do."""
    new_v = max(divisor, int(v + divisor / 2) // divisor * divisor)
    if new_v < 0.9 * v:
        new_v += divisor
    return int(new_v)


# --------------------------------------------------------------------------- SDC


@dataclass(frozen=True)
class SDCConfig:
    """Geometry of the semantic depth cloud (bird's-eye view from depth + classes).

    Each camera crop gives a local map of ``IMAGE_HEIGHT`` rows × crop-width
    columns covering ``(ahead, wide)`` metres; the side maps are pasted at the
    top centre of a 2·H × 768 canvas and rotated about its centre (the ego) by
    ``±side_rotation_deg`` (positive = left, counter-clockwise); the SDC is the
    top half.

    ``fx = None`` uses the true focal length ``camera_width / (2 tan(fov/2))``
    (≈277.1 px for 320 px / 60°); the published code hard-codes 160.
    ``principal_point = "camera"`` puts the optical centre where the camera has
    it (column 160 of the uncropped 320-px image, i.e. 64 in the left crop, 160
    in the right crop); ``"crop_centre"`` uses ``W/2`` of each crop as the code does.
    ``two_step_rotation`` reproduces the code's sequence (canvas rotated by
    ``+2θ`` after the left map, then ``−θ`` after the right one, nearest
    sampling each time) instead of one rotation per side map.
    """

    fx: float | None = None
    principal_point: Literal["camera", "crop_centre"] = "camera"
    front_coverage: tuple[float, float] = (40.0, 80.0)
    side_coverage: tuple[float, float] = (30.0, 75.0)
    side_rotation_deg: float = 65.0
    two_step_rotation: bool = False
    side_maps: bool = True
    camera_width: int = DEFAULT_RIG.width
    camera_fov_deg: float = DEFAULT_RIG.fov
    side_crop_width: int = DEFAULT_RIG.side_keep

    @property
    def focal_length(self) -> float:
        """Horizontal focal length used for back-projection [px]."""
        if self.fx is not None:
            return float(self.fx)
        return self.camera_width / (2.0 * math.tan(math.radians(self.camera_fov_deg) / 2.0))

    @classmethod
    def as_coded(cls, **overrides: Any) -> SDCConfig:
        """The published code's SDC: fx = 160, crop-centre principal point, two-step rotation."""
        base = dict(fx=160.0, principal_point="crop_centre", two_step_rotation=True)
        base.update(overrides)
        return cls(**base)


# --------------------------------------------------------------------------- the model


@dataclass(frozen=True)
class LeTFuserConfig:
    """All sizes of one LeTFuser network.

    The RGB encoder yields three feature levels (strides ``r``, 2r, 4r with
    ``r = rgb_reduction``) with ``rgb_dims`` channels plus a global token for the
    speed head; the SDC encoder must reach the same 4r grid as level 3.
    """

    name: str
    rgb_encoder: Literal["cvt", "efficientnet"] = "cvt"
    cvt_stages: tuple[CvTStageConfig, ...] = ()
    rgb_effnet: EfficientNetConfig | None = None
    rgb_effnet_levels: tuple[int, int, int] = (2, 3, 5)
    """Which ``features[i]`` of the RGB EfficientNet feed the decoder (no-CvT ablation)."""

    sdc_effnet: EfficientNetConfig = field(default_factory=lambda: EfficientNetConfig(in_channels=N_CLASSES))
    sdc: SDCConfig = field(default_factory=SDCConfig)
    down_channels: int = 24
    """``conv1_down`` output channels (full-resolution skip, stride ``down_stride``)."""

    down_stride: int = 2
    down_kernel: int = 3
    """``conv1_down`` kernel; an even kernel equal to the stride tiles the image (no padding)."""
    decoder_channels: tuple[int, int, int, int] | None = None
    """Outputs of conv3/conv2/conv1/conv0_ss_f; ``None`` → (d3, d2, d1, 32) from the encoder."""

    final_channels: int | None = None
    neck_channels: int = 384
    neck_out: int = 136
    measurement_hidden: int = 112
    measurement_out: int = 96
    speed_hidden: int = 96
    control_hidden: int = 384
    pred_len: int = 3
    max_throttle: float = 0.75
    control_branch: bool = True
    clamp_controls: bool = True
    """Bound steer/throttle/brake to their ranges with a straight-through clamp
    (the value is clamped, the gradient passes as if it were not)."""

    speed_input: bool = True
    """False feeds 0 in place of the measured speed to the measurement encoder, in
    training and driving alike (not the paper's network, which reads the speed). With
    the speed as an input, imitation learns to replay it ("standing → keep standing",
    the inertia of Codevilla et al., ICCV 2019); without it, the waypoints' spacing has
    to come from the scene. The speed head still predicts the speed from the image."""

    tls_pool: str = "avg"
    """How the red-light head pools the stage-3 tokens: ``"avg"`` (the paper's code) or
    ``"max"`` (not the paper's). A red lamp covers about one of the 10×48 tokens, so an
    average dilutes it about 480-fold; a max keeps the strongest token of each channel.
    Parameter-free: both fit the same tensors."""

    normalize_0_255: bool = False
    """True reproduces the code's bug: ImageNet mean/std applied to 0–255 values.
    False (default) divides by 255 first."""

    n_classes: int = N_CLASSES
    image_height: int = IMAGE_HEIGHT
    image_width: int = IMAGE_WIDTH

    # ---- derived sizes
    @property
    def rgb_dims(self) -> tuple[int, int, int]:
        """Channels of the three RGB feature levels."""
        if self.rgb_encoder == "cvt":
            return tuple(s.embed_dim for s in self.cvt_stages)  # type: ignore[return-value]
        assert self.rgb_effnet is not None
        ch = self.rgb_effnet.channels()
        return tuple(ch[i] for i in self.rgb_effnet_levels)  # type: ignore[return-value]

    @property
    def rgb_reduction(self) -> int:
        """Stride of RGB level 1 (levels 2 and 3 are 2× and 4× it)."""
        if self.rgb_encoder == "cvt":
            return self.cvt_stages[0].patch_stride
        assert self.rgb_effnet is not None
        return self.rgb_effnet.reduction(self.rgb_effnet_levels[0])

    @property
    def decoder(self) -> tuple[int, int, int, int]:
        """Outputs of conv3_ss_f, conv2_ss_f, conv1_ss_f, conv0_ss_f."""
        if self.decoder_channels is not None:
            return self.decoder_channels
        d1, d2, d3 = self.rgb_dims
        return (d3, d2, d1, 32)

    @property
    def final_width(self) -> int:
        """Channels of the full-resolution ConvBNReLU in ``final_ss_f``."""
        return self.final_channels if self.final_channels is not None else self.decoder[3]

    @property
    def sdc_dim(self) -> int:
        """Channels of the SDC features fused with RGB level 3."""
        return self.sdc_effnet.channels()[self.sdc_effnet.used_stages]

    @property
    def hidden_dim(self) -> int:
        """GRU hidden size: neck output + measurement features (232 in the paper)."""
        return self.neck_out + self.measurement_out

    def validate(self) -> None:
        """Raise ``ValueError`` if the sizes cannot fit together."""
        if self.tls_pool not in ("avg", "max"):
            raise ValueError(f"tls_pool {self.tls_pool!r}: valid are 'avg' (the paper), 'max'")
        if self.decoder_channels is not None and not (
                len(self.decoder_channels) == 4 and all(isinstance(c, int) and c >= 1 for c in self.decoder_channels)):
            raise ValueError(f"decoder_channels {list(self.decoder_channels)!r}: give 4 positive integers, "
                             f"e.g. [64, 32, 16, 16]")
        for key in ("final_channels", "down_channels", "down_stride", "down_kernel"):
            value = getattr(self, key)
            if value is not None and not (isinstance(value, int) and value >= 1):
                raise ValueError(f"{key} {value!r}: give a positive integer")
        if self.rgb_encoder == "cvt":
            if len(self.cvt_stages) != 3:
                raise ValueError("CvT needs exactly 3 stages")
            if not self.cvt_stages[2].cls_token:
                raise ValueError("CvT stage 3 must carry the cls token (speed head input)")
            for s in self.cvt_stages[1:]:
                if s.patch_stride != 2:
                    raise ValueError("CvT stages 2 and 3 must halve the resolution")
        elif self.rgb_effnet is None:
            raise ValueError("rgb_encoder='efficientnet' needs rgb_effnet")
        r = self.rgb_reduction
        if r % self.down_stride or r < self.down_stride:
            raise ValueError(f"RGB level-1 stride {r} must be a multiple of down_stride {self.down_stride}")
        sdc_red = self.sdc_effnet.reduction(self.sdc_effnet.used_stages)
        if sdc_red != 4 * r:
            raise ValueError(f"SDC encoder stride {sdc_red} must equal the RGB bottleneck stride {4 * r}")
        if self.image_height % (4 * r) or self.image_width % (4 * r):
            raise ValueError(f"image {self.image_height}x{self.image_width} not divisible by {4 * r}")


# --------------------------------------------------------------------------- named configs


def _cvt13() -> tuple[CvTStageConfig, ...]:
    """CvT-13 (Wu et al. 2021 / HF ``microsoft/cvt-13``)."""
    return (
        CvTStageConfig(embed_dim=64, depth=1, num_heads=1, patch_size=7, patch_stride=4, patch_padding=2),
        CvTStageConfig(embed_dim=192, depth=2, num_heads=3, patch_size=3, patch_stride=2, patch_padding=1),
        CvTStageConfig(
            embed_dim=384, depth=10, num_heads=6, patch_size=3, patch_stride=2, patch_padding=1,
            cls_token=True, drop_path_rate=0.1,
        ),
    )


def paper_config() -> LeTFuserConfig:
    """The published network (code config ``min_cvt`` v2): 26,024,573 parameters used."""
    return LeTFuserConfig(name="paper", cvt_stages=_cvt13())


def lite_config() -> LeTFuserConfig:
    """The same architecture scaled down for CPU training and CI (0.61 M parameters).

    Sized for a batch-1 forward well under 20 ms on 2 CPU threads, where the
    fixed cost of the full-resolution maps (23×160×768 segmentation and SDC)
    and the per-operator overhead dominate. Level-1 stride 8 (instead of 4);
    stage 1 is its convolutional token embedding only (no transformer block),
    stages 2 and 3 have one block each; the SDC encoder reaches stride 32 from
    a stride-8 patchifying stem (8×8 kernel: every SDC cell is seen) through
    five single-block MBConv stages without expansion. Stage 3 and the heads
    are comparatively wide because at 5×24 tokens width costs little time.
    """
    cvt = (
        CvTStageConfig(embed_dim=16, depth=0, num_heads=1, patch_size=8, patch_stride=8, patch_padding=0),
        CvTStageConfig(embed_dim=48, depth=1, num_heads=2, patch_size=3, patch_stride=2, patch_padding=1),
        CvTStageConfig(
            embed_dim=128, depth=1, num_heads=4, patch_size=3, patch_stride=2, patch_padding=1,
            cls_token=True, drop_path_rate=0.1,
        ),
    )
    sdc = EfficientNetConfig(
        in_channels=N_CLASSES,
        stem_kernel=8,
        stem_padding=0,
        used_stages=5,
        stage_strides=(8, 1, 2, 2, 1, 1, 2, 1),
        channel_override=(8, 8, 16, 24, 32, 48, 96, 160, 640),
        layers_override=(1, 1, 1, 1, 1, 1, 1),
        expand_override=(1, 1, 1, 1, 1, 1, 1),
    )
    return LeTFuserConfig(
        name="lite",
        cvt_stages=cvt,
        sdc_effnet=sdc,
        down_channels=8,
        down_stride=4,
        down_kernel=4,
        decoder_channels=(64, 32, 8, 4),
        final_channels=4,
        neck_channels=128,
        neck_out=64,
        measurement_hidden=48,
        measurement_out=32,
        speed_hidden=32,
        control_hidden=96,
    )


_NAMED = {"paper": paper_config, "lite": lite_config}

ABLATIONS = ("no_cvt", "no_side_sdc", "no_control_branch")


def named_config(
    name: str,
    *,
    no_cvt: bool = False,
    no_side_sdc: bool = False,
    no_control_branch: bool = False,
    include_unused_sdc_stages: bool = False,
    sdc: SDCConfig | dict[str, Any] | None = None,
    **overrides: Any,
) -> LeTFuserConfig:
    """A named config with the paper's ablations and other options applied.

    ``no_cvt`` swaps CvT for an EfficientNet RGB encoder (B3 trunk for "paper",
    as the code's ``effnet`` kind); ``no_side_sdc`` drops the side SDC maps;
    ``no_control_branch`` removes the MLP control branch (PID only);
    ``include_unused_sdc_stages`` also builds EfficientNet ``features[6..8]``
    (31,331,865 parameters for "paper"); ``sdc`` replaces the SDC geometry (an
    :class:`SDCConfig` or a dict of its fields, e.g. from JSON); ``cvt_stages``
    given as one dict per stage (``[{}, {"depth": 2}, {"depth": 3}]``) replaces
    fields of each :class:`CvTStageConfig`. Remaining keyword arguments replace
    fields of :class:`LeTFuserConfig`.
    """
    if name not in _NAMED:
        raise ValueError(f"unknown model config {name!r}; choose one of {sorted(_NAMED)}")
    cfg = _NAMED[name]()
    flags = dict(no_cvt=no_cvt, no_side_sdc=no_side_sdc, no_control_branch=no_control_branch,
                 include_unused_sdc_stages=include_unused_sdc_stages)
    flags.update({k: v for k, v in overrides.items() if isinstance(getattr(cfg, k, None), bool)})
    if isinstance(sdc, dict):
        flags.update({f"sdc.{k}": v for k, v in sdc.items() if isinstance(getattr(cfg.sdc, k, None), bool)})
    for key, value in flags.items():
        if not isinstance(value, bool):  # JSON "false" is a non-empty string, i.e. true
            raise ValueError(f"{key} must be true or false, not {value!r}")
    if isinstance(sdc, dict):
        sdc = _build(SDCConfig, {k: tuple(v) if isinstance(v, list) else v for k, v in sdc.items()})
    if sdc is not None:
        cfg = replace(cfg, sdc=sdc)
    if no_cvt:
        if name == "paper":
            rgb = EfficientNetConfig(in_channels=3, width_mult=1.2, depth_mult=1.4, used_stages=5)
            cfg = replace(cfg, rgb_encoder="efficientnet", rgb_effnet=rgb, cvt_stages=())
        else:
            rgb = EfficientNetConfig(
                in_channels=3, stem_kernel=4, stem_padding=0, used_stages=5, stage_strides=(4, 1, 2, 2, 2, 1, 2, 1),
                channel_override=(16, 8, 16, 48, 128, 128, 160, 160, 640),
                layers_override=(1, 1, 1, 1, 1, 1, 1),
                expand_override=(1, 3, 3, 3, 3, 3, 3),
            )
            cfg = replace(cfg, rgb_encoder="efficientnet", rgb_effnet=rgb, cvt_stages=(), rgb_effnet_levels=(2, 3, 5))
    if no_side_sdc:
        cfg = replace(cfg, sdc=replace(cfg.sdc, side_maps=False))
    if no_control_branch:
        cfg = replace(cfg, control_branch=False)
    if include_unused_sdc_stages:
        cfg = replace(cfg, sdc_effnet=replace(cfg.sdc_effnet, include_unused=True))
    if "cvt_stages" in overrides:
        overrides = dict(overrides)
        cfg = replace(cfg, cvt_stages=_stage_overrides(cfg.cvt_stages, overrides.pop("cvt_stages")))
    if overrides:
        settable = {f.name for f in fields(cfg)} - {"name"}
        unknown = sorted(set(overrides) - settable)
        if unknown:
            raise ValueError(f"unknown LeTFuserConfig field(s) {unknown}; valid: {', '.join(sorted(settable))}")
        nested = sorted(k for k, v in overrides.items() if isinstance(v, dict) or is_dataclass(getattr(cfg, k))
                        or (isinstance(getattr(cfg, k), tuple) and any(is_dataclass(x) for x in getattr(cfg, k))))
        if nested:
            raise ValueError(f"{', '.join(nested)}: nested configs cannot be replaced by options "
                             f"(only sdc, as a dict of SDCConfig fields); use a config object")
        # JSON gives lists; the config holds tuples (hashable, and equal to a named config's)
        cfg = replace(cfg, **{k: tuple(v) if isinstance(v, list) else v for k, v in overrides.items()})
    cfg.validate()
    return cfg


def _stage_overrides(stages: tuple[CvTStageConfig, ...], options: Any) -> tuple[CvTStageConfig, ...]:
    """The CvT stages with per-stage field overrides applied.

    ``options`` is one dict per stage (JSON: ``[{}, {"depth": 2}, {"depth": 3}]``), each
    replacing fields of that stage; ``{}`` keeps a stage as it is.
    """
    if not stages:
        raise ValueError("cvt_stages: this config has no CvT encoder (no_cvt) to change")
    if not (isinstance(options, (list, tuple)) and len(options) == len(stages)
            and all(isinstance(o, dict) for o in options)):
        raise ValueError(f"cvt_stages {options!r}: give a list of {len(stages)} objects of stage fields, "
                         f'e.g. [{{}}, {{"depth": 2}}, {{"depth": 3}}]')
    valid = {f.name for f in fields(CvTStageConfig)}
    out = []
    for i, (stage, o) in enumerate(zip(stages, options), start=1):
        unknown = sorted(set(o) - valid)
        if unknown:
            raise ValueError(f"cvt_stages[{i - 1}]: unknown field(s) {unknown}; valid: {', '.join(sorted(valid))}")
        for key, value in o.items():
            kind = type(getattr(stage, key))
            ok = isinstance(value, bool) if kind is bool else (
                isinstance(value, (int, float)) and not isinstance(value, bool) if kind is float else
                isinstance(value, int) and not isinstance(value, bool))
            if not ok:
                wanted = {bool: "true or false", float: "a number"}.get(kind, "an integer")
                raise ValueError(f"cvt_stages[{i - 1}].{key} {value!r}: give {wanted}")
        new = replace(stage, **{k: float(v) if isinstance(getattr(stage, k), float) else v for k, v in o.items()})
        for key in ("embed_dim", "num_heads", "patch_size", "patch_stride", "proj_kernel", "q_stride", "kv_stride"):
            if getattr(new, key) < 1:
                raise ValueError(f"cvt_stages[{i - 1}].{key} {getattr(new, key)}: give a positive integer")
        if new.depth < 0 or new.patch_padding < 0 or not 0.0 <= new.drop_path_rate < 1.0:
            raise ValueError(f"cvt_stages[{i - 1}]: depth and patch_padding must be >= 0, drop_path_rate in [0, 1)")
        if new.depth and new.embed_dim % new.num_heads:
            raise ValueError(f"cvt_stages[{i - 1}]: embed_dim {new.embed_dim} must be a multiple of num_heads "
                             f"{new.num_heads}")
        out.append(new)
    return tuple(out)


# --------------------------------------------------------------------------- (de)serialisation


def config_to_dict(cfg: LeTFuserConfig) -> dict[str, Any]:
    """A JSON-ready dict of the config (tuples become lists)."""

    def conv(v: Any) -> Any:
        if is_dataclass(v):
            return {f.name: conv(getattr(v, f.name)) for f in fields(v)}
        if isinstance(v, (tuple, list)):
            return [conv(x) for x in v]
        return v

    return conv(cfg)


def _build(cls: type, data: dict[str, Any]) -> Any:
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"unknown {cls.__name__} field(s) {unknown}")
    return cls(**data)


def config_from_dict(data: dict[str, Any]) -> LeTFuserConfig:
    """Inverse of :func:`config_to_dict`; raises ``ValueError`` on unknown fields."""
    d = dict(data)
    if "cvt_stages" in d:
        d["cvt_stages"] = tuple(_build(CvTStageConfig, s) for s in d["cvt_stages"])
    for key in ("rgb_effnet", "sdc_effnet"):
        if d.get(key) is not None:
            e = dict(d[key])
            for t in ("stage_strides", "channel_override", "layers_override", "expand_override"):
                if e.get(t) is not None:
                    e[t] = tuple(e[t])
            d[key] = _build(EfficientNetConfig, e)
    if "sdc" in d:
        s = dict(d["sdc"])
        for t in ("front_coverage", "side_coverage"):
            if t in s:
                s[t] = tuple(s[t])
        d["sdc"] = _build(SDCConfig, s)
    for t in ("decoder_channels", "rgb_effnet_levels"):
        if d.get(t) is not None:
            d[t] = tuple(d[t])
    cfg = _build(LeTFuserConfig, d)
    cfg.validate()
    return cfg


def config_diff(a: LeTFuserConfig, b: LeTFuserConfig) -> list[str]:
    """Human-readable differences ``"path: a != b"`` between two configs."""
    out: list[str] = []

    def walk(x: Any, y: Any, path: str) -> None:
        if isinstance(x, dict) and isinstance(y, dict):
            for k in sorted(set(x) | set(y)):
                walk(x.get(k), y.get(k), f"{path}.{k}" if path else k)
        elif isinstance(x, (list, tuple)) and isinstance(y, (list, tuple)) and len(x) == len(y) \
                and any(isinstance(v, dict) for v in x):
            for i, (u, v) in enumerate(zip(x, y)):
                walk(u, v, f"{path}[{i}]")
        elif x != y:
            out.append(f"{path}: {x!r} != {y!r}")

    walk(config_to_dict(a), config_to_dict(b), "")
    return out


__all__ = [
    "ABLATIONS",
    "CvTStageConfig",
    "EfficientNetConfig",
    "IMAGENET_MEAN",
    "IMAGENET_STD",
    "LeTFuserConfig",
    "N_CLASSES",
    "N_COMMANDS",
    "SDCConfig",
    "config_diff",
    "config_from_dict",
    "config_to_dict",
    "lite_config",
    "make_divisible",
    "named_config",
    "paper_config",
]
