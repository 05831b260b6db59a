"""CARLA-side names (``carla``, ``leaderboard``, ``srunner``, ``agents.navigation``) for leaderboard agents."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from letfuser_bench import compat

AGENTS = Path(__file__).resolve().parent / "leaderboard_agents"


def test_the_shims_provide_the_leaderboard_names() -> None:
    compat.install()
    import carla
    from agents.navigation.local_planner import RoadOption
    from leaderboard.autoagents.autonomous_agent import AutonomousAgent, Track
    from srunner.scenariomanager.timer import GameTime

    from letfuser_bench.agents.base import AutonomousAgent as Base
    from letfuser_bench.agents.base import Track as BaseTrack
    from letfuser_bench.agents.base import VehicleControl
    from letfuser_bench.envs.world.commands import RoadOption as Commands

    assert issubclass(AutonomousAgent, Base) and Track is BaseTrack and RoadOption is Commands
    assert isinstance(carla.VehicleControl(throttle=0.5), VehicleControl)
    assert Path(carla.__file__).is_relative_to(compat.SHIMS_DIR)
    GameTime.on_carla_tick(1.25, 25)
    assert (GameTime.get_time(), GameTime.get_frame()) == (1.25, 25)
    GameTime.restart()


def test_carla_geometry_follows_carla_frames() -> None:
    compat.install()
    import carla

    t = carla.Transform(carla.Location(x=10.0, y=5.0, z=0.0), carla.Rotation(yaw=90.0))
    f = t.get_forward_vector()
    assert (round(f.x, 12), round(f.y, 12)) == (0.0, 1.0)  # yaw 90: +y (south)
    r = t.get_right_vector()
    assert (round(r.x, 12), round(r.y, 12)) == (-1.0, 0.0)  # right of south is west
    p = t.transform(carla.Location(x=2.0, y=1.0))
    assert (round(p.x, 9), round(p.y, 9)) == (9.0, 7.0)
    assert carla.Location(3.0, 4.0).distance(carla.Location()) == 5.0
    assert math.isclose((carla.Vector3D(1, 2, 2) * 2).length(), 6.0)


def test_privileged_world_access_is_refused_by_name() -> None:
    compat.install()
    from srunner.scenariomanager.carla_data_provider import CarlaDataProvider, PrivilegedAccessError

    with pytest.raises(PrivilegedAccessError, match="get_world"):
        CarlaDataProvider.get_world()


def _python(code: str, *paths: Path) -> str:
    env_path = ":".join(str(p) for p in paths)
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         env={"PYTHONPATH": env_path, "PATH": "/usr/bin:/bin"}, cwd=str(paths[0]) if paths else None)
    assert res.returncode == 0, res.stderr
    return res.stdout.strip()


def test_a_real_package_wins_over_the_shim(tmp_path: Path) -> None:
    real = tmp_path / "carla"
    real.mkdir()
    (real / "__init__.py").write_text("REAL = True\n")
    out = _python("from letfuser_bench import compat; names = compat.install(); import carla; "
                  "print(sorted(names), getattr(carla, 'REAL', False))", tmp_path)
    assert out == "['agents', 'leaderboard', 'srunner'] True"


def test_this_projects_agents_folder_does_not_hide_carlas_agents_name() -> None:
    """From a checkout's root (on sys.path as ''), ``agents`` is this project's folder; the
    leaderboard's ``agents.navigation`` must still resolve to the shim."""
    root = Path(__file__).resolve().parents[2]
    out = _python("import sys; sys.path.insert(0, '.'); from letfuser_bench import compat; compat.install(); "
                  "from agents.navigation.local_planner import RoadOption; print(RoadOption.LEFT.value)", root)
    assert out == "1"


@pytest.mark.e2e
def test_a_leaderboard_sensor_agent_drives_unchanged(tmp_path: Path) -> None:
    from letfuser_bench.run import main

    out = tmp_path / "sensor.json"
    status = main(["--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0", "--agent",
                   str(AGENTS / "sensor_agent.py"), "--results", str(out), "--quiet"])
    assert status == 0
    rec = json.loads(out.read_text())["_checkpoint"]["records"][0]
    assert "agent_error" not in rec["meta"], rec["meta"]
    assert rec["status"] in ("Completed", "Failed - Agent timed out", "Failed"), rec["status"]
    assert rec["scores"]["score_route"] > 20.0, "it follows the route"
