"""Shared fixtures for the LeTFuser tests (CPU, small and fast)."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
import torch

_ROOT = Path(__file__).resolve().parents[3]
if str(_ROOT) not in sys.path:  # allow plain `pytest` from anywhere
    sys.path.insert(0, str(_ROOT))

from letfuser_bench.agents.letfuser import build_model  # noqa: E402


def make_inputs(batch: int = 1, seed: int = 0) -> tuple[torch.Tensor, ...]:
    """Random model inputs: rgb 0–255, depth [m], target point [m], speed [m/s], command."""
    g = torch.Generator().manual_seed(seed)
    rgb = torch.rand(batch, 3, 160, 768, generator=g) * 255.0
    depth = torch.rand(batch, 1, 160, 768, generator=g) * 60.0
    target = torch.randn(batch, 2, generator=g) * 10.0
    speed = torch.rand(batch, 1, generator=g) * 5.0
    command = torch.randint(0, 6, (batch,), generator=g)
    return rgb, depth, target, speed, command


@pytest.fixture(scope="session")
def inputs():
    """Factory ``inputs(batch=1, seed=0)`` of random model inputs."""
    return make_inputs


@pytest.fixture(scope="session")
def lite_model() -> torch.nn.Module:
    torch.manual_seed(0)
    return build_model("lite")


@pytest.fixture(scope="session")
def lite_outputs(lite_model: torch.nn.Module) -> dict[str, torch.Tensor]:
    with torch.inference_mode():
        return lite_model(*make_inputs(2))
