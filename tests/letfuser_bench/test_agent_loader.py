"""--agent SPEC resolution in every form, bad specs, per-route setup outcomes."""
import importlib.metadata
import textwrap
from pathlib import Path

import pytest

import letfuser_bench.agents.baselines as baselines
from letfuser_bench import agent_loader
from letfuser_bench.agent_loader import (
    AGENT_REGISTRY,
    ENTRY_POINT_GROUP,
    AgentSpecError,
    available_agents,
    instantiate_agent,
    resolve_agent,
)

REPO = Path(__file__).resolve().parents[2]

PLUGIN = '''
from letfuser_bench.agents.base import AutonomousAgent, VehicleControl
from helper_{tag} import THROTTLE  # a sibling module next to this file

def get_entry_point():
    return "OutsideAgent"

class OutsideAgent(AutonomousAgent):
    tag = "{tag}"
    def run_step(self, input_data, timestamp):
        return VehicleControl(throttle=THROTTLE)
'''


def write_plugin(directory: Path, tag: str) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / f"helper_{tag}.py").write_text("THROTTLE = 0.25\n")
    path = directory / "my_agent.py"
    path.write_text(PLUGIN.format(tag=tag))
    return path


@pytest.mark.parametrize("name, cls", [("still", baselines.StillAgent), ("constant", baselines.ConstantAgent),
                                       ("blind", baselines.BlindAgent)])
def test_registered_names(name, cls):
    resolved = resolve_agent(name)
    assert resolved.cls is cls and resolved.source == "registry"
    assert resolved.spec == f"letfuser_bench.agents.baselines:{cls.__name__}"
    assert resolve_agent(resolved.spec).spec == resolved.spec  # canonical spec resolves to itself


def test_registry_contents():
    assert AGENT_REGISTRY["expert"] == "letfuser_bench.agents.expert:ExpertAgent"
    assert AGENT_REGISTRY["letfuser"] == "letfuser_bench.agents.letfuser:LeTFuserAgent"
    assert {"still", "constant", "blind"} <= set(AGENT_REGISTRY)


def test_module_colon_class():
    resolved = resolve_agent("letfuser_bench.agents.baselines:BlindAgent")
    assert resolved.cls is baselines.BlindAgent and resolved.source == "module"


def test_file_outside_the_repository(tmp_path):
    path = write_plugin(tmp_path / "elsewhere", "a")
    assert REPO not in path.parents
    by_entry_point = resolve_agent(str(path))
    assert by_entry_point.cls.__name__ == "OutsideAgent" and by_entry_point.source == "file"
    assert by_entry_point.spec == f"{path.resolve()}:OutsideAgent"
    assert by_entry_point.cls("").run_step({}, 0.0).throttle == 0.25  # sibling import worked
    by_class = resolve_agent(f"{path}:OutsideAgent")
    assert by_class.cls is by_entry_point.cls and by_class.spec == by_entry_point.spec


def test_two_files_with_the_same_name_stay_apart(tmp_path):
    a = resolve_agent(str(write_plugin(tmp_path / "one", "one")))
    b = resolve_agent(str(write_plugin(tmp_path / "two", "two")))
    assert a.cls is not b.cls and (a.cls.tag, b.cls.tag) == ("one", "two")


def test_relative_path_and_example(monkeypatch):
    monkeypatch.chdir(REPO)
    resolved = resolve_agent("examples/my_agent.py")
    assert resolved.cls.__name__ == "MyAgent"
    control = resolved.cls("").run_step({"speed": (0, {"speed": 0.0})}, 0.0)
    assert control.validation_error() is None and control.throttle > 0


def test_installed_plugin_entry_point(monkeypatch):
    ep = importlib.metadata.EntryPoint(name="myplug", value="letfuser_bench.agents.baselines:ConstantAgent",
                                       group=ENTRY_POINT_GROUP)

    def fake_entry_points(**kwargs):
        assert kwargs == {"group": ENTRY_POINT_GROUP}
        return [ep]

    monkeypatch.setattr(importlib.metadata, "entry_points", fake_entry_points)
    resolved = resolve_agent("myplug")
    assert resolved.cls is baselines.ConstantAgent and resolved.source == "plugin"
    assert resolved.spec == "letfuser_bench.agents.baselines:ConstantAgent"
    assert available_agents()["myplug"] == "letfuser_bench.agents.baselines:ConstantAgent"
    # a plug-in cannot shadow a built-in name
    shadow = importlib.metadata.EntryPoint(name="still", value="letfuser_bench.agents.baselines:ConstantAgent",
                                           group=ENTRY_POINT_GROUP)
    monkeypatch.setattr(importlib.metadata, "entry_points", lambda **kw: [shadow])
    assert resolve_agent("still").cls is baselines.StillAgent


def test_broken_plugin(monkeypatch):
    ep = importlib.metadata.EntryPoint(name="broken", value="no_such_pkg_xyz.mod:Agent", group=ENTRY_POINT_GROUP)
    monkeypatch.setattr(importlib.metadata, "entry_points", lambda **kw: [ep])
    with pytest.raises(AgentSpecError, match=r"plug-in 'broken' .*failed to load"):
        resolve_agent("broken")


@pytest.mark.parametrize("spec, pattern", [
    ("", r"empty agent spec"),
    ("expret", r"unknown agent 'expret'; known names: .*blind.*still"),
    ("no_such_pkg_xyz.mod:Agent", r"no module named 'no_such_pkg_xyz'"),
    ("letfuser_bench.agents.baselines:Nope", r"letfuser_bench.agents.baselines has no class 'Nope'"),
    ("letfuser_bench.agents.baselines:gps_to_world", r"is not a class"),
    ("letfuser_bench.agents.baselines:1bad", r"'1bad' is not a class name"),
    ("letfuser_bench.agents.baselines", r"defines no get_entry_point\(\)"),
    ("/definitely/not/here.py", r"no file /definitely/not/here.py"),
    ("some/dir/agent.txt", r"is not a .py file"),
    ("bad-name!", r"neither a module name nor a .py path"),
])
def test_bad_specs_give_one_clear_line(spec, pattern):
    with pytest.raises(AgentSpecError, match=pattern) as err:
        resolve_agent(spec)
    assert "\n" not in str(err.value)


def test_bad_files(tmp_path):
    broken = tmp_path / "broken.py"
    broken.write_text("def oops(:\n")
    with pytest.raises(AgentSpecError, match=r"importing .*broken.py failed: SyntaxError"):
        resolve_agent(str(broken))
    no_entry = tmp_path / "no_entry.py"
    no_entry.write_text("X = 1\n")
    with pytest.raises(AgentSpecError, match=r"defines no get_entry_point\(\); name the class as"):
        resolve_agent(str(no_entry))
    wrong = tmp_path / "wrong.py"
    wrong.write_text("def get_entry_point():\n    return 'Missing'\n")
    with pytest.raises(AgentSpecError, match=r"has no class 'Missing'"):
        resolve_agent(str(wrong))
    not_agent = tmp_path / "not_agent.py"
    not_agent.write_text("class Thing:\n    pass\n")
    with pytest.raises(AgentSpecError, match=r"is not an agent"):
        resolve_agent(f"{not_agent}:Thing")


def test_registered_agent_that_cannot_import(monkeypatch):
    monkeypatch.setitem(agent_loader.AGENT_REGISTRY, "ghost", "no_such_pkg_xyz.ghost:GhostAgent")
    with pytest.raises(AgentSpecError,
                       match=r"registered agent 'ghost' \(no_such_pkg_xyz.ghost:GhostAgent\) cannot be imported"):
        resolve_agent("ghost")


def test_duck_typed_agent_is_accepted(tmp_path):
    duck = tmp_path / "duck.py"
    duck.write_text(textwrap.dedent("""
        class Duck:
            def __init__(self, path): pass
            def setup(self, path): pass
            def sensors(self): return []
            def run_step(self, input_data, timestamp): return None
            def destroy(self): pass
            def set_global_plan(self, a, b): pass
    """))
    assert resolve_agent(f"{duck}:Duck").cls.__name__ == "Duck"


class FailingSetup(baselines.StillAgent):
    def setup(self, path_to_conf_file):
        raise RuntimeError("weights not found: " + path_to_conf_file)


class TooManyCameras(baselines.StillAgent):
    destroyed = False

    def sensors(self):
        return [{"type": "sensor.camera.rgb", "id": f"c{i}", "x": 0, "y": 0, "z": 2, "roll": 0, "pitch": 0,
                 "yaw": 0, "width": 64, "height": 64, "fov": 90} for i in range(5)]

    def destroy(self):
        type(self).destroyed = True


class SensorsRaise(baselines.StillAgent):
    def sensors(self):
        raise KeyError("camera")


def test_instantiate_agent_outcomes():
    ok = instantiate_agent(baselines.BlindAgent, "", sensor_track="lb1")
    assert (ok.ok and isinstance(ok.agent, baselines.BlindAgent)
            and [s["id"] for s in ok.sensors] == ["gps", "imu", "speed"])
    assert instantiate_agent(baselines.StillAgent).ok

    failed = instantiate_agent(FailingSetup, "/x/weights.safetensors")
    assert not failed.ok and failed.agent is None
    assert failed.status == "Failed - Agent couldn't be set up"
    assert failed.error == "RuntimeError: weights not found: /x/weights.safetensors" and "Traceback" in failed.traceback

    invalid = instantiate_agent(TooManyCameras, "", sensor_track="lb1")
    assert invalid.status == "Failed - Agent's sensors were invalid" and "too many cameras" in invalid.error
    assert TooManyCameras.destroyed
    assert instantiate_agent(TooManyCameras, "", sensor_track="letfuser").ok

    raised = instantiate_agent(SensorsRaise, "", sensor_track="lb1")
    assert raised.status == "Failed - Agent couldn't be set up" and raised.error.startswith("KeyError")
