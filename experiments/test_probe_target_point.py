"""experiments/probe_target_point.py (a trial tool, not installed; run with
``python -m pytest experiments -p no:cacheprovider``)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from letfuser_bench.agent_loader import resolve_agent
from letfuser_bench.agents.base import AgentInputError, Location, RoadOption, Transform
from letfuser_bench.agents.letfuser import LeTFuserAgent
from letfuser_bench.agents.letfuser.synthetic import synthetic_input_data, world_to_gnss

NORTH = 0.0  # compass [rad]


def _agent(cls: type, tmp_path: Path) -> LeTFuserAgent:
    cfg = tmp_path / "agent.json"
    cfg.write_text(json.dumps({"model": "lite", "weights": None, "allow_random_init": True}))
    agent = cls(str(cfg))
    points = [(0.0, 0.0, RoadOption.LANEFOLLOW), (0.0, -40.0, RoadOption.VOID)]
    gps = [({"lat": lat, "lon": lon, "z": 0.0}, cmd) for (lat, lon), (_, _, cmd) in
           zip((world_to_gnss(x, y) for x, y, _ in points), points)]
    agent.set_global_plan(gps, [(Transform(Location(x, y, 0.0)), cmd) for x, y, cmd in points])
    return agent


PROBE_AGENT = str(Path(__file__).resolve().parent / "probe_target_point.py")


def test_target_point_probe_logs_moved_targets_without_changing_the_drive(tmp_path: Path, monkeypatch) -> None:
    """experiments/probe_target_point.py: every 5th tick in the window, the network's answer to the
    target point as fed, moved straight ahead and mirrored; the controls equal the plain agent's."""
    out = tmp_path / "probe.jsonl"
    monkeypatch.setenv("PROBE_OUT", str(out))
    monkeypatch.setenv("PROBE_FROM", "0.2")
    cls = resolve_agent(PROBE_AGENT).cls
    probed, plain = _agent(cls, tmp_path), _agent(LeTFuserAgent, tmp_path)
    for k in range(11):  # ticks 0..10 at t = 0.05 (k + 1)
        data = synthetic_input_data(0.3, -0.1 * k, NORTH, speed=1.0)
        a, b = probed.run_step(data, 0.05 * (k + 1)), plain.run_step(data, 0.05 * (k + 1))
        assert (a.steer, a.throttle, a.brake) == (b.steer, b.throttle, b.brake)
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["t"] for r in rows] == [0.3, 0.55]  # ticks 5 and 10; tick 0 lies before PROBE_FROM
    right, minus_ahead = rows[0]["target_point"]
    assert right == pytest.approx(-0.3, abs=0.02) and minus_ahead < -35.0
    for r in rows:
        assert {"straight", "mirrored"} <= set(r) and len(r["straight"]["waypoints"]) == 3
    monkeypatch.setenv("PROBE_TO", "soon")
    with pytest.raises(AgentInputError, match="PROBE_TO"):
        _agent(cls, tmp_path)
    monkeypatch.delenv("PROBE_OUT")
    with pytest.raises(AgentInputError, match="PROBE_OUT"):
        _agent(cls, tmp_path)
