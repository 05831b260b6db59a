"""examples/trace_letfuser.py: the LeTFuser agent with a tick-by-tick trace."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from letfuser_bench.agent_loader import resolve_agent
from letfuser_bench.agents.base import AgentInputError, Location, RoadOption, Transform
from letfuser_bench.agents.letfuser import LeTFuserAgent
from letfuser_bench.agents.letfuser.synthetic import synthetic_input_data, world_to_gnss

NORTH = 0.0  # compass [rad]
TRACE_AGENT = str(Path(__file__).resolve().parents[3] / "examples" / "trace_letfuser.py")


def _agent(cls: type, tmp_path: Path) -> LeTFuserAgent:
    cfg = tmp_path / "agent.json"
    cfg.write_text(json.dumps({"model": "lite", "weights": None, "allow_random_init": True}))
    agent = cls(str(cfg))
    points = [(0.0, 0.0, RoadOption.LANEFOLLOW), (0.0, -40.0, RoadOption.VOID)]
    gps = [({"lat": lat, "lon": lon, "z": 0.0}, cmd) for (lat, lon), (_, _, cmd) in
           zip((world_to_gnss(x, y) for x, y, _ in points), points)]
    agent.set_global_plan(gps, [(Transform(Location(x, y, 0.0)), cmd) for x, y, cmd in points])
    return agent


def test_trace_rows_follow_the_ticks_and_the_drive_is_unchanged(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("LETFUSER_TRACE_DIR", str(tmp_path / "trace"))
    monkeypatch.setenv("LETFUSER_TRACE_EVERY", "2")
    cls = resolve_agent(TRACE_AGENT).cls
    traced, plain = _agent(cls, tmp_path), _agent(LeTFuserAgent, tmp_path)
    poses = [(0.0, 0.0, 1.0), (0.0, -0.5, 1.5), (0.3, -1.2, 2.0)]
    for k, (x, y, v) in enumerate(poses):
        data = synthetic_input_data(x, y, NORTH, speed=v)
        a, b = traced.run_step(data, 0.05 * (k + 1)), plain.run_step(data, 0.05 * (k + 1))
        assert (a.steer, a.throttle, a.brake) == (b.steer, b.throttle, b.brake)
    (run,) = (tmp_path / "trace").iterdir()
    rows = [json.loads(line) for line in (run / "trace.jsonl").read_text().splitlines()]
    assert [r["t"] for r in rows] == [0.05, 0.1, 0.15]
    for row, (x, y, v) in zip(rows, poses):
        assert row["x"] == pytest.approx(x, abs=0.01) and row["y"] == pytest.approx(y, abs=0.01)
        assert row["speed"] == pytest.approx(v) and row["yaw"] == pytest.approx(-np.pi / 2, abs=1e-3)
        assert len(row["waypoints"]) == 3 and row["command"] == int(RoadOption.VOID)  # the last point's
    assert rows[-1]["throttle"] == a.throttle and rows[-1]["steer"] == a.steer
    # the target point 40 m ahead, in the model's frame (y = −forward), from the last pose
    assert rows[-1]["target_point"] == pytest.approx([-0.3, -38.8], abs=0.02)
    assert sorted(p.name for p in run.glob("*.png")) == ["rgb_00000.png", "rgb_00002.png"]


def test_trace_needs_its_folder(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.delenv("LETFUSER_TRACE_DIR", raising=False)
    cls = resolve_agent(TRACE_AGENT).cls
    with pytest.raises(AgentInputError, match="LETFUSER_TRACE_DIR"):
        _agent(cls, tmp_path)
    monkeypatch.setenv("LETFUSER_TRACE_DIR", str(tmp_path))
    monkeypatch.setenv("LETFUSER_TRACE_EVERY", "half")
    with pytest.raises(AgentInputError, match="LETFUSER_TRACE_EVERY"):
        _agent(cls, tmp_path)
