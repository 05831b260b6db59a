"""``run --shared-model``: one inference server runs the networks of all route workers.

``exact`` must give the outputs, hence the records, of an unshared run bit for bit; ``batched``
runs waiting requests as one batch; the server's faults reach the agent as errors.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from letfuser_bench.backends.inference import SERVER_ENV, InferenceError, InferenceServer, RemoteModel

ROUTE_XML = ('<routes><route id="0" town="Town05">'
             '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
             '<waypoint x="221.750" y="428.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
             '</route></routes>')


def _inputs(seed: int) -> tuple[torch.Tensor, ...]:
    """Network inputs laid out as :meth:`LeTFuserAgent.model_inputs` lays them out: the RGB strip
    a channels-last view of an HWC image (a contiguous copy rounds otherwise in the convolutions)."""
    g = torch.Generator().manual_seed(seed)
    hwc = torch.randint(0, 255, (160, 768, 3), dtype=torch.uint8, generator=g)
    return (hwc.permute(2, 0, 1).unsqueeze(0),
            torch.rand(1, 1, 160, 768, generator=g) * 50, torch.randn(1, 2, generator=g) * 10,
            torch.rand(1, 1, generator=g) * 5, torch.randint(0, 4, (1,), generator=g))


NETS = """
import torch

def broken():
    raise RuntimeError("no such network")

class Named(torch.nn.Module):
    def __init__(self):
        super().__init__()
        torch.manual_seed(0)
        self.inner = torch.nn.Linear(4, 3)

    def forward(self, x):
        return {"y": self.inner(x)}
"""


@pytest.fixture
def nets(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """A module of test networks that the server process imports too (through PYTHONPATH)."""
    import importlib
    import sys

    (tmp_path / "shared_model_nets.py").write_text(NETS)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    sys.modules.pop("shared_model_nets", None)
    return importlib.import_module("shared_model_nets")


def test_exact_server_outputs_equal_the_agents_own_network() -> None:
    from letfuser_bench.agents.letfuser.agent import RUN_STEP_OUTPUTS, LeTFuserAgent

    torch.set_num_threads(1)
    local = LeTFuserAgent()
    local.setup("")
    with InferenceServer("exact"):
        shared = LeTFuserAgent()
        shared.setup("")
        assert isinstance(shared.model, RemoteModel)
        for seed in range(3):
            x = _inputs(seed)
            with torch.inference_mode():
                want = local.model(*x)
            got = shared.model(*x)
            assert set(got) == set(RUN_STEP_OUTPUTS)
            for key in RUN_STEP_OUTPUTS:
                assert torch.equal(got[key], want[key]), key
    assert SERVER_ENV not in __import__("os").environ  # unset again on exit


def test_a_failing_factory_and_an_unknown_network_are_errors_not_hangs(nets) -> None:
    with InferenceServer("batched"):
        with pytest.raises(InferenceError, match="no such network"):
            RemoteModel("broken", nets.broken, keep=("y",))
        remote = RemoteModel.__new__(RemoteModel)
        remote.key, remote.keep = "never-loaded", ("y",)
        with pytest.raises(InferenceError, match="never loaded"):
            remote(torch.zeros(1, 4))
        assert RemoteModel("named", nets.Named, keep=("y",))(torch.zeros(1, 4))["y"].shape == (1, 3)  # still serving


def test_batched_server_answers_each_request_with_its_own_rows(nets) -> None:
    with InferenceServer("batched"):
        remote = RemoteModel("named", nets.Named, keep=("y",))
        xs = [torch.full((1, 4), float(i)) for i in range(3)]
        ys = [remote(x)["y"] for x in xs]
    net = nets.Named()
    for x, y in zip(xs, ys):
        with torch.inference_mode():
            assert torch.allclose(y, net(x)["y"], atol=1e-6)


def test_shared_model_on_ray_is_one_line_and_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("ray")
    from letfuser_bench.run import main

    status = main(["--scenario", "1WN", "--routes", "smoke", "--backend", "ray", "--shared-model", "exact",
                   "--results", str(tmp_path / "x.json")])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1 and "--shared-model exact" in err[0] and "--backend local" in err[0]
    assert not (tmp_path / "x.json").exists()


@pytest.mark.e2e
@pytest.mark.parametrize("mode", ["exact", "batched"])
def test_shared_network_runs_give_the_unshared_file(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     mode: str) -> None:
    """Two routes with LeTFuser: --workers 2 --shared-model MODE against --workers 1. ``exact`` is
    bit for bit; ``batched`` may differ in the last bits, so only its route set is compared."""
    from letfuser_bench.backends.compare import same_results
    from letfuser_bench.run import main

    route = tmp_path / "two.xml"
    route.write_text(ROUTE_XML.replace("</routes>", ROUTE_XML[len("<routes>"):].replace('id="0"', 'id="1"')))
    common = ["--scenario", "1WN", "--routes", str(route), "--quiet"]
    assert main([*common, "--workers", "1", "--results", str(tmp_path / "own.json")]) == 0
    assert main([*common, "--workers", "2", "--shared-model", mode, "--results", str(tmp_path / "shared.json")]) == 0
    own, shared = (json.loads((tmp_path / f).read_text()) for f in ("own.json", "shared.json"))
    if mode == "exact":
        assert same_results(shared, own) == []
    else:
        ids = [[r["route_id"] for r in d["_checkpoint"]["records"]] for d in (own, shared)]
        assert ids[0] == ids[1] and len(ids[0]) == 2
        assert np.isfinite([r["scores"]["score_composed"] for r in shared["_checkpoint"]["records"]]).all()


def test_the_wire_keeps_values_shape_and_memory_layout() -> None:
    from letfuser_bench.backends.inference import _pack, _unpack

    hwc = torch.arange(2 * 4 * 5 * 3, dtype=torch.float32).view(2, 4, 5, 3)
    tensors = {"contiguous": hwc.clone(), "channels_last": hwc.permute(0, 3, 1, 2),
               "a slice": hwc[:, ::2], "scalar rows": torch.tensor([[1.5], [2.5]])}
    for name, t in tensors.items():
        for rows in ([t[:1]], [t[:1], t[1:]]):  # one request, and a batch of two
            got = _unpack([_pack(r) for r in rows])
            want = torch.cat(rows)
            assert torch.equal(got, want), name
            if want.is_contiguous(memory_format=torch.channels_last) and not want.is_contiguous():
                assert got.stride() == want.stride(), name
