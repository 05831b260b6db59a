"""LeTFuser forward contract on the small "lite" config: shapes, ranges,
ablations, gradients, input checks."""
from __future__ import annotations

import pytest
import torch

from letfuser_bench.agents.letfuser import build_model, lite_config, named_config
from letfuser_bench.agents.letfuser.config import config_from_dict, config_to_dict
from letfuser_bench.agents.letfuser.model import OUTPUT_KEYS

SHAPES = {
    "segmentation": (2, 23, 160, 768), "sdc": (2, 23, 160, 768), "waypoints": (2, 3, 2),
    "steer": (2,), "throttle": (2,), "brake": (2,), "red_light": (2,), "stop_sign": (2,), "speed": (2,),
    "control_raw": (2, 3), "red_light_logit": (2,),
}


def test_lite_is_small() -> None:
    assert sum(p.numel() for p in build_model("lite").parameters()) <= 3_000_000


def test_output_shapes(lite_outputs: dict[str, torch.Tensor]) -> None:
    assert set(OUTPUT_KEYS) <= set(lite_outputs)
    for key, shape in SHAPES.items():
        assert tuple(lite_outputs[key].shape) == shape, key
        assert torch.isfinite(lite_outputs[key]).all(), key


def test_output_ranges(lite_outputs: dict[str, torch.Tensor]) -> None:
    o = lite_outputs
    for key in ("segmentation", "red_light", "brake"):
        assert o[key].min() >= 0.0 and o[key].max() <= 1.0, key
    assert set(o["sdc"].unique().tolist()) <= {0.0, 1.0}
    assert o["sdc"].sum() > 0
    assert o["steer"].abs().max() <= 1.0
    assert o["throttle"].min() >= 0.0 and o["throttle"].max() <= 0.75
    assert torch.equal(o["stop_sign"], torch.zeros(2))
    assert (o["control_raw"] >= 0).all()  # ReLU + sigmoid as coded
    assert torch.allclose(torch.sigmoid(o["red_light_logit"]), o["red_light"])


def test_sdc_uses_the_predicted_classes(
    lite_model: torch.nn.Module, lite_outputs: dict[str, torch.Tensor], inputs
) -> None:
    _, depth, *_ = inputs(2)
    expected = lite_model.semantic_cloud(depth, lite_outputs["segmentation"].argmax(1))
    assert torch.equal(lite_outputs["sdc"], expected)


def test_batch_independence(lite_model: torch.nn.Module, inputs) -> None:
    batch = inputs(2, seed=3)
    with torch.inference_mode():
        both = lite_model(*batch)
        first = lite_model(*(t[:1] for t in batch))
    for key in ("waypoints", "steer", "speed", "sdc"):
        torch.testing.assert_close(both[key][:1], first[key], rtol=1e-4, atol=1e-4)


def test_unclamped_controls_follow_the_code(lite_model: torch.nn.Module, inputs) -> None:
    cfg = lite_model.config
    model = build_model("lite", clamp_controls=False)
    model.load_state_dict(lite_model.state_dict())
    with torch.inference_mode():
        out = model(*inputs(2))
    c = out["control_raw"]
    torch.testing.assert_close(out["steer"], 2 * c[:, 0] - 1)
    torch.testing.assert_close(out["throttle"], cfg.max_throttle * c[:, 1])
    torch.testing.assert_close(out["brake"], c[:, 2])


def test_gradients_reach_every_parameter(inputs) -> None:
    torch.manual_seed(0)
    model = build_model("lite").train()
    with torch.no_grad():  # the MLP controller ends in a ReLU: make sure it is active for this batch
        model.controller[1].bias.fill_(0.5)
    out = model(*inputs(2, seed=1))
    loss = sum(out[k].float().mean() for k in ("segmentation", "waypoints", "steer", "throttle", "brake",
                                               "red_light", "speed"))
    loss.backward()
    missing = [n for n, p in model.named_parameters() if p.grad is None or not torch.isfinite(p.grad).all()]
    zero = [n for n, p in model.named_parameters() if p.grad is not None and p.grad.abs().sum() == 0]
    assert not missing, missing
    assert not zero, zero


def test_training_forward_scores_equal_inference_without_copying_the_map_back(inputs) -> None:
    """With gradients on, the decoder's sigmoid is taken out of place (an in-place op on the view
    of its last GEMM made autograd copy the full map back in the backward: CopySlices, a quarter
    of a training step); the scores are the inference path's, bit for bit."""
    torch.manual_seed(0)
    model = build_model("lite").eval()  # eval: the same batch-norm statistics on both paths
    x = inputs(2, seed=3)
    with torch.inference_mode():
        scores = model(*x)["segmentation"]
    out = model(*x)["segmentation"]
    assert out.requires_grad and type(out.grad_fn).__name__ == "SigmoidBackward0"
    assert torch.equal(out.detach(), scores)


@pytest.mark.parametrize("flag", ["no_cvt", "no_side_sdc", "no_control_branch"])
def test_ablations_run(flag: str, inputs) -> None:
    torch.manual_seed(0)
    model = build_model("lite", **{flag: True})
    with torch.inference_mode():
        out = model(*inputs(1))
    assert out["segmentation"].shape == (1, 23, 160, 768)
    assert out["waypoints"].shape == (1, 3, 2)
    if flag == "no_cvt":
        assert not hasattr(model, "cvt") and hasattr(model, "rgb_encoder")
    if flag == "no_control_branch":
        assert not model.has_control_branch and not hasattr(model, "controller")
        assert torch.equal(out["steer"], torch.zeros(1))
    if flag == "no_side_sdc":
        sdc = out["sdc"][0].amax(0)
        assert sdc[:, :200].sum() == 0 and sdc[:, -200:].sum() == 0  # only the front wedge


def test_paper_no_cvt_uses_efficientnet_b3_features() -> None:
    cfg = named_config("paper", no_cvt=True)
    assert cfg.rgb_dims == (32, 48, 136) and cfg.rgb_reduction == 4


def test_config_json_round_trip() -> None:
    for cfg in (lite_config(), named_config("paper", no_cvt=True, no_side_sdc=True)):
        assert config_from_dict(config_to_dict(cfg)) == cfg


def test_rejects_bad_inputs(lite_model: torch.nn.Module, inputs) -> None:
    rgb, depth, tp, speed, cmd = inputs(1)
    with pytest.raises(ValueError, match="rgb must have shape"):
        lite_model(rgb[:, :, :80], depth, tp, speed, cmd)
    with pytest.raises(ValueError, match="speed must have shape"):
        lite_model(rgb, depth, tp, speed[:, 0], cmd)
    with pytest.raises(ValueError, match="command values"):
        lite_model(rgb, depth, tp, speed, torch.tensor([6]))
    with pytest.raises(ValueError, match="integer"):
        lite_model(rgb, depth, tp, speed, cmd.float())


def test_unknown_config_name() -> None:
    with pytest.raises(ValueError, match="unknown model config"):
        build_model("huge")


def test_normalisation_options() -> None:
    rgb = torch.full((1, 3, 160, 768), 255.0)
    fixed = build_model("lite").normalize(rgb)
    coded = build_model("lite", normalize_0_255=True).normalize(rgb)
    torch.testing.assert_close(fixed[0, :, 0, 0], torch.tensor([(1 - 0.485) / 0.229, (1 - 0.456) / 0.224,
                                                                (1 - 0.406) / 0.225]))
    torch.testing.assert_close(coded[0, :, 0, 0], torch.tensor([(255 - 0.485) / 0.229, (255 - 0.456) / 0.224,
                                                                (255 - 0.406) / 0.225]))


def test_without_the_speed_input_the_plan_ignores_the_measured_speed(inputs) -> None:
    rgb, depth, tp, _, cmd = inputs(1)
    standing, fast = torch.zeros(1, 1), torch.full((1, 1), 8.0)
    torch.manual_seed(0)
    with_speed = build_model("lite")
    torch.manual_seed(0)
    without = build_model("lite", speed_input=False)
    assert not without.config.speed_input and config_from_dict(config_to_dict(without.config)) == without.config
    with torch.inference_mode():
        a, b = (with_speed(rgb, depth, tp, s, cmd) for s in (standing, fast))
        c, d = (without(rgb, depth, tp, s, cmd) for s in (standing, fast))
    assert not torch.allclose(a["waypoints"], b["waypoints"])  # the paper's network reads the speed
    for key in ("waypoints", "throttle", "brake", "steer"):
        assert torch.equal(c[key], d[key])
        torch.testing.assert_close(c[key], a[key])  # same weights, fed 0: as the full network at standstill


@pytest.mark.parametrize("option", ["speed_input", "no_side_sdc", "normalize_0_255"])
def test_a_switch_given_as_a_string_is_refused(option: str) -> None:
    with pytest.raises(ValueError, match=f"{option} must be true or false, not 'false'"):
        named_config("lite", **{option: "false"})
    with pytest.raises(ValueError, match="sdc.side_maps must be true or false"):
        named_config("lite", sdc={"side_maps": "false"})


def test_cvt_stage_options_deepen_stages_and_survive_the_weights_round_trip() -> None:
    """``"cvt_stages"`` options (one object per stage) replace the fields they name, stage by stage."""
    base = lite_config()
    cfg = named_config("lite", cvt_stages=[{}, {"depth": 2}, {"depth": 3, "drop_path_rate": 0}])
    assert [s.depth for s in cfg.cvt_stages] == [0, 2, 3]
    assert cfg.cvt_stages[2].drop_path_rate == 0.0 and isinstance(cfg.cvt_stages[2].drop_path_rate, float)
    assert cfg.cvt_stages[0] == base.cvt_stages[0]
    assert [s.embed_dim for s in cfg.cvt_stages] == [s.embed_dim for s in base.cvt_stages]
    model = build_model(cfg)
    assert [len(stage.layers) for stage in model.cvt.stages] == [0, 2, 3]
    assert config_from_dict(config_to_dict(cfg)) == cfg


@pytest.mark.parametrize("stages, problem", [
    ([{}, {"depth": 2}], "give a list of 3 objects"),
    ({"depth": 2}, "give a list of 3 objects"),
    ([{}, 2, {}], "give a list of 3 objects"),
    ([{}, {"layers": 2}, {}], r"cvt_stages\[1\]: unknown field\(s\) \['layers'\]"),
    ([{}, {"depth": "2"}, {}], r"cvt_stages\[1\].depth '2': give an integer"),
    ([{}, {"depth": True}, {}], r"cvt_stages\[1\].depth True: give an integer"),
    ([{}, {}, {"qkv_bias": 1}], r"cvt_stages\[2\].qkv_bias 1: give true or false"),
    ([{}, {"depth": -1}, {}], "depth and patch_padding must be >= 0"),
    ([{}, {}, {"drop_path_rate": 1.0}], r"drop_path_rate in \[0, 1\)"),
    ([{}, {"embed_dim": 0}, {}], r"cvt_stages\[1\].embed_dim 0: give a positive integer"),
    ([{}, {"embed_dim": 47}, {}], "embed_dim 47 must be a multiple of num_heads 2"),
    ([{}, {}, {"mlp_ratio": "4"}], r"cvt_stages\[2\].mlp_ratio '4': give a number"),
])
def test_bad_cvt_stage_options_are_named(stages, problem: str) -> None:
    with pytest.raises(ValueError, match=problem):
        named_config("lite", cvt_stages=stages)


def test_cvt_stage_options_need_a_cvt_encoder() -> None:
    with pytest.raises(ValueError, match="no CvT encoder"):
        named_config("lite", no_cvt=True, cvt_stages=[{}, {}, {}])
