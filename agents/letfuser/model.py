"""The LeTFuser network (Agand et al., CVPR-W 2023) as the reference code builds it.

Perception: CvT on the RGB strip → segmentation decoder with skips → semantic
depth cloud from depth + the predicted classes → EfficientNet SDC encoder;
red-light and speed heads on the RGB features. Control: the fused bottleneck
plus measurements initialise a waypoint GRU (3 steps of 0.5 s) and a one-step
"dynamic" control GRU that corrects an MLP's control prediction.

Module names follow the code (``cvt``, ``conv1_down``, ``conv3_ss_f`` …
``pred_control``) so parameter counts can be checked per module.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .config import IMAGENET_MEAN, IMAGENET_STD, N_COMMANDS, LeTFuserConfig, named_config
from .cvt import CvT
from .efficientnet import EfficientNetEncoder
from .layers import ConvBlock, ConvBNReLU, FinalBlock, kaiming_init, straight_through_clamp
from .sdc import SemanticDepthCloud

OUTPUT_KEYS = (
    "segmentation", "sdc", "waypoints", "steer", "throttle", "brake", "red_light", "stop_sign", "speed",
)
"""Keys of the forward's output dict (plus ``control_raw`` and ``red_light_logit``)."""


def _up(x: torch.Tensor, factor: int = 2) -> torch.Tensor:
    """Bilinear upsampling with ``align_corners=True`` (the code's ``nn.Upsample``)."""
    return F.interpolate(x, scale_factor=factor, mode="bilinear", align_corners=True)


class LeTFuser(nn.Module):
    """LeTFuser. Build with :func:`build_model`.

    ``forward(rgb, depth, target_point, speed, command)``:

    - ``rgb`` ``(B, 3, 160, 768)`` float, 0–255 values, RGB order;
    - ``depth`` ``(B, 1, 160, 768)`` planar depth [m];
    - ``target_point`` ``(B, 2)`` [m], local frame: x right, y = −forward;
    - ``speed`` ``(B, 1)`` [m/s] (replaced by 0 when ``config.speed_input`` is False);
    - ``command`` ``(B,)`` int64 in 0..5 (``RoadOption.value − 1``).

    Returns a dict: ``segmentation`` ``(B, 23, 160, 768)`` sigmoid scores;
    ``sdc`` ``(B, 23, 160, 768)`` 0/1; ``waypoints`` ``(B, 3, 2)`` [m] (same
    frame as the target point, 0.5 s apart); ``steer`` [−1, 1], ``throttle``
    [0, max_throttle], ``brake`` [0, 1], ``red_light`` [0, 1] (probability;
    ``red_light_logit`` is its pre-sigmoid score),
    ``stop_sign`` (zeros, as coded), ``speed`` [m/s], each ``(B,)``; and
    ``control_raw`` ``(B, 3)``, the unbounded control vector in [0, ∞) as the
    code computes it (``steer = 2c₀ − 1``, ``throttle = 0.75·c₁``, ``brake = c₂``).
    Without the control branch steer/throttle/brake/control_raw are zeros.
    """

    def __init__(self, cfg: LeTFuserConfig) -> None:
        super().__init__()
        cfg.validate()
        self.config = cfg
        d1, d2, d3 = cfg.rgb_dims
        dec = cfg.decoder
        hidden = cfg.hidden_dim
        # ---- perception
        if cfg.rgb_encoder == "cvt":
            self.cvt = CvT(cfg.cvt_stages)
        else:
            assert cfg.rgb_effnet is not None
            self.rgb_encoder = EfficientNetEncoder(cfg.rgb_effnet)
        k = cfg.down_kernel
        self.conv1_down = ConvBNReLU(
            3, cfg.down_channels, stride=cfg.down_stride, kernel=k,
            padding=(k - 1) // 2 if k % 2 else (k - cfg.down_stride) // 2,
        )
        self.conv1_down.apply(kaiming_init)
        self.conv3_ss_f = ConvBlock(d3, dec[0])
        self.conv2_ss_f = ConvBlock(dec[0] + d2, dec[1])
        self.conv1_ss_f = ConvBlock(dec[1] + d1, dec[2])
        self.conv0_ss_f = ConvBlock(dec[2] + cfg.down_channels, dec[3])
        self.final_ss_f = FinalBlock(dec[3], cfg.final_width, cfg.n_classes)
        tls_pool = nn.AdaptiveMaxPool2d(1) if cfg.tls_pool == "max" else nn.AdaptiveAvgPool2d(1)
        self.tls_predictor = nn.Sequential(tls_pool, nn.Flatten(), nn.Linear(d3, 1), nn.Sigmoid())
        self.tls_biasing_bypass = nn.Sequential(
            nn.AdaptiveAvgPool2d(1), nn.Flatten(), nn.Linear(d3, hidden), nn.Sigmoid()
        )
        self.speed_head = nn.Sequential(
            nn.Linear(d3, cfg.speed_hidden), nn.ReLU(inplace=True), nn.Linear(cfg.speed_hidden, 1)
        )
        self.semantic_cloud = SemanticDepthCloud(cfg.sdc, cfg.n_classes, cfg.image_height, cfg.image_width)
        self.SC_encoder = EfficientNetEncoder(cfg.sdc_effnet)
        # ---- fusion and control
        fused = d3 + cfg.sdc_dim
        self.fuse_BN = nn.BatchNorm2d(fused)
        self.necks_net = nn.Sequential(
            nn.Conv2d(fused, cfg.neck_channels, kernel_size=1),
            nn.AdaptiveAvgPool2d(1),
            nn.Flatten(),
            nn.Linear(cfg.neck_channels, cfg.neck_out),
        )
        self.measurements = nn.Sequential(
            nn.Linear(2 + 1 + N_COMMANDS, cfg.measurement_hidden),
            nn.ReLU(inplace=True),
            nn.Linear(cfg.measurement_hidden, cfg.measurement_out),
            nn.ReLU(inplace=True),
        )
        self.gru = nn.GRUCell(input_size=2 + 2, hidden_size=hidden)
        self.pred_dwp = nn.Linear(2 * hidden, 2)
        if cfg.control_branch:
            self.controller = nn.Sequential(
                nn.Linear(hidden, cfg.control_hidden), nn.Linear(cfg.control_hidden, 3), nn.ReLU()
            )
            self.gru_control = nn.GRUCell(input_size=3 + 2, hidden_size=hidden)
            self.pred_control = nn.Sequential(
                nn.Linear(2 * hidden, cfg.control_hidden), nn.Linear(cfg.control_hidden, 3), nn.Sigmoid()
            )
        for m in (self.necks_net, self.measurements, self.tls_predictor, self.tls_biasing_bypass, self.speed_head):
            m.apply(kaiming_init)
        mean = torch.tensor(IMAGENET_MEAN, dtype=torch.float32).view(1, 3, 1, 1)
        std = torch.tensor(IMAGENET_STD, dtype=torch.float32).view(1, 3, 1, 1)
        scale = 1.0 if cfg.normalize_0_255 else 1.0 / 255.0
        # x_norm = rgb * gain + offset  ==  (rgb * scale - mean) / std
        self.register_buffer("rgb_gain", scale / std, persistent=False)
        self.register_buffer("rgb_offset", -mean / std, persistent=False)

    @property
    def has_control_branch(self) -> bool:
        """Whether the MLP control branch exists (False for the ``no_control_branch`` ablation)."""
        return self.config.control_branch

    # ------------------------------------------------------------------ parts

    def normalize(self, rgb: torch.Tensor) -> torch.Tensor:
        """ImageNet normalisation of a 0–255 RGB tensor (as configured), channels-last."""
        x = torch.addcmul(self.rgb_offset, rgb.float(), self.rgb_gain)
        return x.contiguous(memory_format=torch.channels_last)

    def encode_rgb(self, x: torch.Tensor) -> tuple[list[torch.Tensor], torch.Tensor]:
        """Three RGB feature levels and a global (B, C3) token for the speed head."""
        if self.config.rgb_encoder == "cvt":
            feats, cls = self.cvt(x)
            return feats, cls[:, 0]
        outs = self.rgb_encoder(x)
        feats = [outs[i] for i in self.config.rgb_effnet_levels]
        return feats, feats[2].mean(dim=(2, 3))

    def decode_segmentation(self, feats: list[torch.Tensor], down: torch.Tensor) -> torch.Tensor:
        """Skip-connected decoder → (B, n_classes, H, W) sigmoid scores."""
        f1, f2, f3 = feats
        ss = self.conv3_ss_f(f3)
        ss = self.conv2_ss_f(torch.cat([_up(ss), f2], dim=1))
        ss = self.conv1_ss_f(torch.cat([_up(ss), f1], dim=1))
        ss = self.conv0_ss_f(torch.cat([_up(ss), down], dim=1))
        logits = self.final_ss_f(_up(ss, self.config.down_stride))
        if logits.requires_grad:
            # out of place: the logits are a view of the 1×1 conv's GEMM output, and an in-place
            # op on a view makes autograd copy the whole map back (CopySlices) in the backward,
            # 0.7 s of a 2.8 s ``lite`` training step on 2 CPU cores; the values are the same
            return torch.sigmoid(logits)
        return logits.sigmoid_()

    @staticmethod
    def _check_inputs(
        cfg: LeTFuserConfig, rgb: torch.Tensor, depth: torch.Tensor, tp: torch.Tensor, speed: torch.Tensor,
        command: torch.Tensor,
    ) -> None:
        b = rgb.shape[0]
        h, w = cfg.image_height, cfg.image_width
        expected = {
            "rgb": (rgb, (b, 3, h, w)), "depth": (depth, (b, 1, h, w)), "target_point": (tp, (b, 2)),
            "speed": (speed, (b, 1)), "command": (command, (b,)),
        }
        for name, (t, shape) in expected.items():
            if tuple(t.shape) != shape:
                raise ValueError(f"{name} must have shape {shape}, got {tuple(t.shape)}")
        if command.dtype.is_floating_point or command.dtype == torch.bool:
            raise ValueError("command must be an integer tensor (RoadOption.value - 1)")
        if command.numel() and (int(command.min()) < 0 or int(command.max()) >= N_COMMANDS):
            raise ValueError(f"command values must lie in 0..{N_COMMANDS - 1}")

    # ------------------------------------------------------------------ forward

    def forward(
        self,
        rgb: torch.Tensor,
        depth: torch.Tensor,
        target_point: torch.Tensor,
        speed: torch.Tensor,
        command: torch.Tensor,
    ) -> dict[str, torch.Tensor]:
        cfg = self.config
        self._check_inputs(cfg, rgb, depth, target_point, speed, command)
        b = rgb.shape[0]
        tp = target_point.float()
        x = self.normalize(rgb)
        feats, token = self.encode_rgb(x)
        segmentation = self.decode_segmentation(feats, self.conv1_down(x))
        # semantic depth cloud from the predicted classes (no gradient through argmax)
        sdc = self.semantic_cloud.from_scores(depth, segmentation)
        sc = self.SC_encoder(sdc)[-1]
        f3 = feats[2]
        red_light_logit = self.tls_predictor[:-1](f3)[:, 0]  # before the sigmoid: for a loss on the logit
        red_light = torch.sigmoid(red_light_logit)
        tls_bias = self.tls_biasing_bypass(f3)
        speed_pred = self.speed_head(token)[:, 0]
        one_hot = F.one_hot(command.long(), N_COMMANDS).to(tp.dtype)
        speed_in = speed.float() if cfg.speed_input else torch.zeros_like(speed, dtype=tp.dtype)
        meas = self.measurements(torch.cat([tp, speed_in, one_hot], dim=1))
        hx = torch.cat([self.necks_net(self.fuse_BN(torch.cat([f3, sc], dim=1))), meas], dim=1)
        # waypoint branch
        xy = tp.new_zeros(b, 2)
        h = hx
        wps = []
        for _ in range(cfg.pred_len):
            h = self.gru(torch.cat([xy, tp], dim=1), h)
            xy = xy + self.pred_dwp(torch.cat([h, tls_bias], dim=1))
            wps.append(xy)
        out: dict[str, torch.Tensor] = {
            "segmentation": segmentation,
            "sdc": sdc,
            "waypoints": torch.stack(wps, dim=1),
            "red_light": red_light,
            "red_light_logit": red_light_logit,
            "stop_sign": torch.zeros_like(red_light),
            "speed": speed_pred,
        }
        # control branch: MLP prediction + one-step dynamic correction from hx
        if cfg.control_branch:
            control_pred = self.controller(h + tls_bias)
            h_c = self.gru_control(torch.cat([control_pred, tp], dim=1), hx)
            control = control_pred + self.pred_control(torch.cat([h_c, tls_bias], dim=1))
            steer, throttle, brake = control[:, 0] * 2.0 - 1.0, control[:, 1] * cfg.max_throttle, control[:, 2]
            if cfg.clamp_controls:
                steer = straight_through_clamp(steer, -1.0, 1.0)
                throttle = straight_through_clamp(throttle, 0.0, cfg.max_throttle)
                brake = straight_through_clamp(brake, 0.0, 1.0)
        else:
            control = tp.new_zeros(b, 3)
            steer, throttle, brake = (tp.new_zeros(b) for _ in range(3))
        out.update(steer=steer, throttle=throttle, brake=brake, control_raw=control)
        return out


def build_model(name: str | LeTFuserConfig = "paper", **options: object) -> LeTFuser:
    """Build a LeTFuser network from a named config ("paper", "lite") or a config object.

    Options (see :func:`letfuser_bench.agents.letfuser.config.named_config`): ``no_cvt``,
    ``no_side_sdc``, ``no_control_branch``, ``include_unused_sdc_stages``,
    ``sdc`` (an :class:`SDCConfig` or dict), or any config field. The model is
    returned in eval mode with random initial weights.
    """
    if isinstance(name, LeTFuserConfig):
        if options:
            raise ValueError("options are only accepted with a named config")
        return LeTFuser(name).eval()
    return LeTFuser(named_config(name, **options)).eval()  # type: ignore[arg-type]
