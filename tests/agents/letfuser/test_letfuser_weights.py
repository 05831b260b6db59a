"""Weights round trip through safetensors + JSON, and clear refusals."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch
from safetensors.torch import save_file

from letfuser_bench.agents.letfuser import WeightsError, build_model, load_weights, read_weights_config, save_weights
from letfuser_bench.agents.letfuser.weights import sidecar_path


@pytest.fixture(scope="module")
def model() -> torch.nn.Module:
    torch.manual_seed(7)
    m = build_model("lite")
    with torch.no_grad():  # non-trivial BatchNorm statistics, so the round trip covers buffers
        m.fuse_BN.running_mean.uniform_(-1, 1)
        m.fuse_BN.running_var.uniform_(0.5, 2)
    return m


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory, model: torch.nn.Module) -> Path:
    return save_weights(model, tmp_path_factory.mktemp("w") / "lite.safetensors", extra={"epoch": 3})


def test_round_trip_gives_identical_outputs(saved: Path, model: torch.nn.Module, inputs) -> None:
    torch.manual_seed(123)  # a different random init
    other = build_model("lite")
    load_weights(other, saved)
    batch = inputs(1, seed=5)
    with torch.inference_mode():
        a, b = model(*batch), other(*batch)
    for key in a:
        assert torch.equal(a[key], b[key]), key


def test_sidecar_json(saved: Path) -> None:
    info = json.loads(sidecar_path(saved).read_text())
    assert info["config"]["name"] == "lite"
    assert info["normalisation"]["mean"] == [0.485, 0.456, 0.406]
    assert info["normalisation"]["divide_by_255"] is True
    assert info["extra"] == {"epoch": 3}
    assert read_weights_config(saved).name == "lite"


def test_other_config_is_refused(saved: Path) -> None:
    with pytest.raises(WeightsError) as err:
        load_weights(build_model("lite", no_side_sdc=True), saved)
    msg = str(err.value)
    assert str(saved) in msg and "sdc.side_maps" in msg
    with pytest.raises(WeightsError, match="'lite'"):
        load_weights(build_model("paper"), saved)


def test_missing_file(tmp_path: Path, model: torch.nn.Module) -> None:
    path = tmp_path / "nope.safetensors"
    with pytest.raises(WeightsError, match="not found") as err:
        load_weights(model, path)
    assert err.value.path == str(path)


@pytest.mark.parametrize("content", [b"", b"garbage" * 10])
def test_corrupt_file(tmp_path: Path, model: torch.nn.Module, content: bytes) -> None:
    path = tmp_path / "bad.safetensors"
    path.write_bytes(content)
    with pytest.raises(WeightsError, match="not a valid safetensors"):
        load_weights(model, path)


def test_pickle_is_never_loaded(tmp_path: Path, model: torch.nn.Module) -> None:
    path = tmp_path / "model.pth"
    torch.save(model.state_dict(), path)
    with pytest.raises(WeightsError, match="not a valid safetensors"):
        load_weights(model, path)


def test_tensors_without_config_are_checked(tmp_path: Path, model: torch.nn.Module) -> None:
    path = tmp_path / "bare.safetensors"
    state = {k: v.contiguous() for k, v in model.state_dict().items()}
    state["cvt.stages.0.embedding.projection.weight"] = torch.zeros(1)
    del state["gru.weight_ih"]
    state["extra.tensor"] = torch.zeros(2)
    save_file(state, str(path))
    with pytest.raises(WeightsError) as err:
        load_weights(model, path)
    msg = str(err.value)
    assert "missing" in msg and "unexpected" in msg and "another shape" in msg


def test_sidecar_config_is_used_when_metadata_lacks_it(tmp_path: Path, saved: Path) -> None:
    bare = tmp_path / "bare.safetensors"
    tensors = {k: v.contiguous() for k, v in build_model("lite").state_dict().items()}
    save_file(tensors, str(bare))  # no metadata
    sidecar_path(bare).write_text(sidecar_path(saved).read_text().replace('"side_maps": true', '"side_maps": false'))
    with pytest.raises(WeightsError, match="side_maps"):
        load_weights(build_model("lite"), bare)
