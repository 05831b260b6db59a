"""Through the CLI on the smoke route set: bad input in-process (``main([...])``), drives end to end
in a process of their own (marked ``e2e``)."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

ENV = dict(os.environ, SDL_VIDEODRIVER="dummy")


def _cli(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "letfuser_bench.run", *args, "--quiet"], capture_output=True,
                          text=True, timeout=timeout, env=ENV)


pytestmark = pytest.mark.e2e


def _records(path: Path) -> list[dict]:
    data = json.loads(path.read_text())
    out = []
    for r in data["_checkpoint"]["records"]:
        r = json.loads(json.dumps(r))
        r["meta"].pop("duration_system", None)
        out.append(r)
    return out


def _strip(data: dict) -> dict:
    data = json.loads(json.dumps(data))
    for r in data["_checkpoint"]["records"]:
        r["meta"].pop("duration_system", None)
    data["_checkpoint"]["global_record"]["meta"].pop("duration_system", None)
    return data


@pytest.fixture(scope="module")
def expert_smoke(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("expert") / "smoke.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--agent", "expert", "--results", str(out))
    assert res.returncode == 0, res.stderr
    assert "Avg" not in res.stderr
    return out


def test_expert_drives_the_smoke_routes(expert_smoke: Path) -> None:
    data = json.loads(expert_smoke.read_text())
    g = data["_checkpoint"]["global_record"]
    assert g["scores"]["score_composed"] >= 90.0
    assert data["entry_status"] == "Finished"
    assert data["_checkpoint"]["progress"] == [3, 3]
    assert len(data["values"]) == len(data["labels"]) == 12


def test_same_command_twice_gives_identical_scores(expert_smoke: Path, tmp_path: Path) -> None:
    again = tmp_path / "again.json"
    assert _cli("--scenario", "1WN", "--routes", "smoke", "--agent", "expert", "--results", str(again)).returncode == 0
    assert _strip(json.loads(again.read_text())) == _strip(json.loads(expert_smoke.read_text()))


def test_two_workers_give_the_same_file(expert_smoke: Path, tmp_path: Path) -> None:
    two = tmp_path / "two.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--agent", "expert", "--workers", "2", "--results", str(two))
    assert res.returncode == 0, res.stderr
    assert _strip(json.loads(two.read_text())) == _strip(json.loads(expert_smoke.read_text()))


def test_a_torch_agent_gets_the_same_threads_whatever_the_workers(tmp_path: Path) -> None:
    """A CPU kernel's float sums depend on its thread count (the shipped network's waypoints move by
    ~2e-6 m between 1 and 2 threads, enough to change how a route ends), so every route runs with
    evaluator.AGENT_TORCH_THREADS, with 1 worker as with 2, on any machine."""
    plugin = tmp_path / "threads_agent.py"
    plugin.write_text(textwrap.dedent('''
        import torch
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        class ThreadsAgent(AutonomousAgent):
            def run_step(self, input_data, timestamp):
                raise RuntimeError(f"torch threads {torch.get_num_threads()}")  # ends the route at once
    '''))
    from letfuser_bench.evaluator import AGENT_TORCH_THREADS

    files = []
    for workers in ("1", "2"):
        out = tmp_path / f"w{workers}.json"
        res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0-1", "--agent",
                   f"{plugin}:ThreadsAgent", "--workers", workers, "--results", str(out), timeout=240)
        assert res.returncode == 0, res.stderr
        files.append(_records(out))
    assert files[0] == files[1]
    assert [r["meta"]["agent_error"] for r in files[0]] == [f"RuntimeError: torch threads {AGENT_TORCH_THREADS}"] * 2


def test_a_routes_subset_drives_each_route_as_the_full_run_does(expert_smoke: Path, tmp_path: Path) -> None:
    """`--routes-subset 2` reruns route 2 of the full run (same traffic, same record), not a route with
    the seed of the subset's first slot: debugging one route of a results file must reproduce it."""
    sub = tmp_path / "sub.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "2", "--agent", "expert",
               "--results", str(sub))
    assert res.returncode == 0, res.stderr
    (alone,) = _records(sub)
    in_full = _records(expert_smoke)[2]
    assert alone.pop("index") == 0 and in_full.pop("index") == 2
    assert alone == in_full


def test_killed_then_resumed_equals_uninterrupted(expert_smoke: Path, tmp_path: Path) -> None:
    path = tmp_path / "resume.json"
    cmd = [sys.executable, "-m", "letfuser_bench.run", "--scenario", "1WN", "--routes", "smoke", "--agent", "expert",
           "--results", str(path), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    deadline = time.time() + 300
    while time.time() < deadline:
        if path.exists():
            try:
                if json.loads(path.read_text())["_checkpoint"]["records"]:
                    break
            except (json.JSONDecodeError, KeyError):
                pytest.fail("the results file was caught half written")
        time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    partial = json.loads(path.read_text())
    assert 1 <= len(partial["_checkpoint"]["records"]) <= 3
    # no --resume: refuse to overwrite
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--agent", "expert", "--results", str(path))
    assert res.returncode == 2 and "--resume" in res.stderr
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--agent", "expert", "--results", str(path), "--resume")
    assert res.returncode == 0, res.stderr
    assert _records(path) == _records(expert_smoke)
    # a results file of another run is refused, not overwritten
    res = _cli("--scenario", "1WA", "--routes", "smoke", "--agent", "expert", "--results", str(path), "--resume")
    assert res.returncode == 2 and "scenario" in res.stderr
    assert _records(path) == _records(expert_smoke)


def test_crashing_plugin_outside_the_repository(tmp_path: Path) -> None:
    plugin = tmp_path / "elsewhere" / "crashy.py"
    plugin.parent.mkdir()
    plugin.write_text(textwrap.dedent('''
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        def get_entry_point():
            return "Crashy"

        class Crashy(AutonomousAgent):
            def setup(self, path_to_conf_file):
                self.steps = 0

            def sensors(self):
                return [{"type": "sensor.speedometer", "id": "speed"}]

            def run_step(self, input_data, timestamp):
                self.steps += 1
                if self.steps == 10:
                    raise RuntimeError("boom on step ten")
                return VehicleControl(throttle=0.5)
    '''))
    out = tmp_path / "crash.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0-1", "--agent", str(plugin),
               "--results", str(out))
    assert res.returncode == 0, res.stderr
    data = json.loads(out.read_text())
    recs = data["_checkpoint"]["records"]
    assert len(recs) == 2, "the next route still runs"
    for r in recs:
        assert r["status"] == "Failed - Agent crashed"
        assert "boom on step ten" in r["meta"]["agent_error"]
    assert data["entry_status"] == "Finished with agent errors"


def test_resume_refuses_a_file_made_with_other_weights_or_config(tmp_path: Path) -> None:
    """The run identity holds a digest of the agent config's bytes and of the agent's own
    fingerprint (here: the bytes of the file its config names), so a results file is never
    continued with another network; the refused file stays as it was."""
    plugin = tmp_path / "weighted.py"
    plugin.write_text(textwrap.dedent('''
        import json
        from pathlib import Path
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        class Weighted(AutonomousAgent):
            def setup(self, path_to_conf_file):
                config = Path(path_to_conf_file)
                self.weights = config.parent / json.loads(config.read_text())["weights"]

            def sensors(self):
                return [{"type": "sensor.speedometer", "id": "speed"}]

            def run_step(self, input_data, timestamp):
                return VehicleControl(brake=1.0)

            def fingerprint(self):
                return self.weights.read_text()
    '''))
    config, weights = tmp_path / "agent.json", tmp_path / "w.txt"
    config.write_text(json.dumps({"weights": "w.txt"}))
    weights.write_text("network A")
    out = tmp_path / "run.json"
    args = ("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0", "--agent", f"{plugin}:Weighted",
            "--agent-config", str(config), "--results", str(out))
    assert _cli(*args).returncode == 0
    stored = json.loads(out.read_text())["_letfuser_bench"]["identity"]["agent_fingerprint"]
    assert len(stored) == 64
    before = out.read_bytes()
    weights.write_text("network B")
    res = _cli(*args, "--resume")
    assert res.returncode == 2 and "agent_fingerprint: the agent's config or weights differ" in res.stderr
    assert out.read_bytes() == before
    weights.write_text("network A")
    config.write_text(json.dumps({"weights": "w.txt"}, indent=2))  # same meaning, other bytes: refused too
    assert _cli(*args, "--resume").returncode == 2 and out.read_bytes() == before
    config.write_text(json.dumps({"weights": "w.txt"}))
    res = _cli(*args, "--resume")
    assert res.returncode == 0, res.stderr
    assert json.loads(out.read_text())["_checkpoint"]["records"] == json.loads(before)["_checkpoint"]["records"]


def test_nan_control_is_recorded_as_an_agent_error(tmp_path: Path) -> None:
    plugin = tmp_path / "nan_agent.py"
    plugin.write_text(textwrap.dedent('''
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        class NaNAgent(AutonomousAgent):
            def run_step(self, input_data, timestamp):
                return VehicleControl(steer=float("nan"))
    '''))
    out = tmp_path / "nan.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0", "--agent", f"{plugin}:NaNAgent",
               "--results", str(out))
    assert res.returncode == 0, res.stderr
    rec = json.loads(out.read_text())["_checkpoint"]["records"][0]
    assert rec["status"] == "Failed - Agent crashed" and "steer" in rec["meta"]["agent_error"]


def test_still_agent_times_out_with_zero_completion(tmp_path: Path) -> None:
    out = tmp_path / "still.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0", "--agent", "still",
               "--results", str(out))
    assert res.returncode == 0, res.stderr
    rec = json.loads(out.read_text())["_checkpoint"]["records"][0]
    assert rec["status"] == "Failed - Agent timed out"
    assert rec["scores"]["score_route"] == 0.0 and rec["scores"]["score_composed"] == 0.0


def test_slow_run_step_hits_the_agent_timeout(tmp_path: Path) -> None:
    plugin = tmp_path / "slow.py"
    plugin.write_text(textwrap.dedent('''
        import time
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        class Slow(AutonomousAgent):
            def setup(self, path_to_conf_file):
                self.n = 0

            def run_step(self, input_data, timestamp):
                self.n += 1
                if self.n == 5:
                    time.sleep(3.0)
                return VehicleControl(throttle=0.3)
    '''))
    out = tmp_path / "slow.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0-1", "--agent", f"{plugin}:Slow",
               "--agent-timeout", "0.5", "--results", str(out))
    assert res.returncode == 0, res.stderr
    recs = json.loads(out.read_text())["_checkpoint"]["records"]
    assert len(recs) == 2
    assert recs[0]["status"] == "Failed - Agent crashed" and "timeout" in recs[0]["meta"]["agent_error"]


def test_record_writes_one_video_per_route(tmp_path: Path) -> None:
    out = tmp_path / "rec.json"
    videos = tmp_path / "videos"
    res = _cli("--scenario", "1WA", "--routes", "smoke", "--routes-subset", "0", "--agent", "expert",
               "--record", str(videos), "--results", str(out))
    assert res.returncode == 0, res.stderr
    files = list(videos.glob("*.mp4"))
    assert len(files) == 1 and files[0].stat().st_size > 10_000
    assert not list(videos.glob("*.part.*"))
    import cv2

    cap = cv2.VideoCapture(str(files[0]))
    ok, frame = cap.read()
    assert ok and frame.shape[1] >= 1000
    assert cap.get(cv2.CAP_PROP_FRAME_COUNT) > 100
    # what browsers, GitHub and Jupyter play: H.264 in yuv420p
    import imageio_ffmpeg

    probe = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-i", str(files[0])],
                           capture_output=True, text=True).stderr
    assert "Video: h264" in probe and "yuv420p" in probe, probe


def test_default_agent_is_the_shipped_letfuser_and_drives_a_smoke_route(tmp_path: Path) -> None:
    # the first 20 m of smoke route 0 (straight, before its junction; timeout 21 s): the CI smoke
    # episodes drive the shipped agent over the whole smoke set, this test needs it to drive at all
    route = tmp_path / "smoke_start.xml"
    route.write_text('<routes><route id="0" town="Town05">'
                     '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
                     '<waypoint x="221.750" y="428.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
                     '</route></routes>')
    out = tmp_path / "default.json"
    res = _cli("--scenario", "1WN", "--routes", str(route), "--results", str(out))
    assert res.returncode == 0, res.stderr
    data = json.loads(out.read_text())
    assert data["entry_status"] in ("Finished", "Finished with agent errors")  # a timeout counts as the latter
    assert data["_letfuser_bench"]["identity"]["agent"] == "letfuser_bench.agents.letfuser:LeTFuserAgent"
    from letfuser_bench.agents.letfuser import LeTFuserAgent
    from letfuser_bench.run import agent_fingerprint

    # no --agent-config: the identity still pins the shipped weights, through the agent's fingerprint
    expected = agent_fingerprint("", LeTFuserAgent("").fingerprint())
    assert data["_letfuser_bench"]["identity"]["agent_fingerprint"] == expected
    rec = data["_checkpoint"]["records"][0]
    assert rec["status"] not in ("Failed - Agent couldn't be set up", "Failed - Agent crashed",
                                 "Failed - Simulation crashed"), rec
    assert rec["scores"]["score_route"] > 0.0, "the trained agent moves along the route"


def test_torch_agent_with_threads_in_two_workers_does_not_hang(tmp_path: Path) -> None:
    """The up-front agent check must not leave torch's OpenMP pool in the parent: forked
    workers that then run multi-threaded torch work would hang forever."""
    plugin = tmp_path / "torch_agent.py"
    plugin.write_text(textwrap.dedent('''
        import torch
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        class TorchAgent(AutonomousAgent):
            def setup(self, path_to_conf_file):
                torch.set_num_threads(2)
                a = torch.randn(600, 600)
                self.norm = float((a @ a).norm())  # a parallel op, in the parent's check too

            def run_step(self, input_data, timestamp):
                return VehicleControl(throttle=0.5 if timestamp < 4.0 else 0.0, brake=0.0 if timestamp < 4.0 else 1.0)
    '''))
    out = tmp_path / "t.json"
    res = _cli("--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0-1", "--agent", f"{plugin}:TorchAgent",
               "--workers", "2", "--results", str(out), timeout=240)
    assert res.returncode == 0, res.stderr
    statuses = [r["status"] for r in json.loads(out.read_text())["_checkpoint"]["records"]]
    assert len(statuses) == 2 and "Failed - Agent couldn't be set up" not in statuses


def test_shards_merge_into_the_file_of_the_whole_run(expert_smoke: Path, tmp_path: Path) -> None:
    """`--shard K/N` on separate machines, then `merge`: the file a single run writes."""
    parts = []
    for k in (0, 1):
        part = tmp_path / f"shard{k}.json"
        res = _cli("--scenario", "1WN", "--routes", "smoke", "--agent", "expert", "--shard", f"{k}/2",
                   "--results", str(part))
        assert res.returncode == 0, res.stderr
        parts.append(part)
    assert [r["route_id"] for r in _records(parts[0])] == ["RouteScenario_0", "RouteScenario_2"]
    joined = tmp_path / "joined.json"
    res = subprocess.run([sys.executable, "-m", "letfuser_bench.merge", *map(str, parts), "-o", str(joined)],
                         capture_output=True, text=True, env=ENV, timeout=120)
    assert res.returncode == 0, res.stderr
    assert _strip(json.loads(joined.read_text())) == _strip(json.loads(expert_smoke.read_text()))


def test_an_agent_that_changes_folder_moves_no_output(tmp_path: Path) -> None:
    """Every output path is resolved before the agent is loaded: an agent that `chdir`s
    leaves the results file and the videos where the command line named them."""
    plugin = tmp_path / "wanderer.py"
    plugin.write_text(textwrap.dedent('''
        import os
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        class Wanderer(AutonomousAgent):
            def setup(self, path_to_conf_file):
                os.makedirs("/tmp/letfuser_wanderer", exist_ok=True)
                os.chdir("/tmp/letfuser_wanderer")

            def run_step(self, input_data, timestamp):
                return VehicleControl(brake=1.0)
    '''))
    route = tmp_path / "short.xml"
    route.write_text('<routes><route id="0" town="Town05">'
                     '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
                     '<waypoint x="221.750" y="438.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
                     '</route></routes>')
    res = subprocess.run([sys.executable, "-m", "letfuser_bench.run", "--scenario", "1WN", "--routes", str(route),
                          "--agent", f"{plugin}:Wanderer", "--results", "out/run.json", "--record", "videos",
                          "--quiet"], capture_output=True, text=True, timeout=300, env=ENV, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert len(_records(tmp_path / "out" / "run.json")) == 1
    assert len(list((tmp_path / "videos").glob("*.mp4"))) == 1
    assert str(tmp_path / "out" / "run.json") in res.stdout
