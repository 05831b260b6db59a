"""``--backend ray`` on a real (one-node, loopback) Ray cluster: the same file as ``--workers 1``,
and a lost Ray worker's route run again, then recorded as a crashed simulation.

The head runs in a subprocess of its own (``ray.init(address="local", num_cpus=2)`` on
127.0.0.1), which ``ray.shutdown()``s it when the test module ends; the runs join it with
``--address 127.0.0.1:PORT``, as on a cluster.
"""
from __future__ import annotations

import json
import signal
import socket
import subprocess
import sys
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

pytestmark = pytest.mark.e2e  # a Ray head and whole drives: python -m pytest -m e2e

ray = pytest.importorskip("ray", reason="the Ray tests need the extra: pip install -e '.[ray]'")

ROUTE_XML = ('<routes><route id="0" town="Town05">'
             '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
             '<waypoint x="221.750" y="428.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
             '</route></routes>')

def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture(scope="module")
def head(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """The address (127.0.0.1:PORT) of a 2-CPU Ray head on the loopback address, started for this
    module with ``ray start --head --block`` and stopped (its PID, SIGTERM) at the end."""
    port = _free_port()
    log = tmp_path_factory.mktemp("ray") / "head.log"
    with log.open("w") as sink:
        proc = subprocess.Popen(
            [str(Path(sys.executable).with_name("ray")), "start", "--head", "--block", "--node-ip-address",
             "127.0.0.1", "--port", str(port), "--num-cpus", "2", "--include-dashboard", "false",
             "--disable-usage-stats"], stdout=sink, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 90
        while "Ray runtime started" not in log.read_text():
            assert proc.poll() is None and time.monotonic() < deadline, f"no Ray head:\n{log.read_text()}"
            time.sleep(0.2)
        yield f"127.0.0.1:{port}"
    finally:
        proc.send_signal(signal.SIGTERM)  # ray start --block stops its node's processes
        try:
            proc.wait(60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _main(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str]:
    from letfuser_bench.run import main

    capsys.readouterr()
    status = main([*args, "--quiet", "--overwrite"])
    return status, capsys.readouterr().err


def test_ray_backend_writes_the_file_a_one_worker_run_writes(head: str, tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    from letfuser_bench.backends.compare import same_results

    common = ("--scenario", "1WA", "--routes", "smoke", "--agent", "expert")
    status, err = _main(capsys, *common, "--backend", "ray", "--address", head, "--results", str(tmp_path / "ray.json"))
    assert status == 0, err
    status, err = _main(capsys, *common, "--workers", "1", "--results", str(tmp_path / "local.json"))
    assert status == 0, err
    on_ray, local = (json.loads((tmp_path / f).read_text()) for f in ("ray.json", "local.json"))
    assert len(local["_checkpoint"]["records"]) == 3
    assert same_results(on_ray, local) == []


def test_ray_tasks_stream_live_progress_to_the_driver(head: str, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    """While a route runs its task streams (index, RC, simulated time) to the driver's
    progress board (no actor in between), simulated time growing."""
    from letfuser_bench.backends.progress import ProgressBoard

    seen: list[tuple[int, float, float]] = []
    original = ProgressBoard.progress

    def spy(self: ProgressBoard, index: int, rc: float, sim_s: float) -> None:
        seen.append((index, rc, sim_s))
        original(self, index, rc, sim_s)

    monkeypatch.setattr(ProgressBoard, "progress", spy)
    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    status, err = _main(capsys, "--scenario", "1WN", "--routes", str(route), "--agent", "constant", "--backend", "ray",
                        "--address", head, "--results", str(tmp_path / "out.json"))
    assert status == 0, err
    sims = [s for _, _, s in seen]
    assert seen and {i for i, _, _ in seen} == {0} and sims == sorted(sims) and sims[-1] > 0
    record = json.loads((tmp_path / "out.json").read_text())["_checkpoint"]["records"][0]
    assert sims[-1] <= record["meta"]["duration_game"]


def test_a_run_without_address_starts_and_stops_a_local_instance(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """No ``--address``: the run starts a Ray head of its own (``ray start``, no log monitor,
    no autoscaler monitor), runs the route on it, and at the end no process of that node is
    left and its temp dir is gone."""
    import letfuser_bench.backends.ray_head as ray_head

    made: list[ray_head.LocalHead] = []
    processes: list[str] = []
    original_init, original_start = ray_head.LocalHead.__init__, ray_head.LocalHead.start

    def spy_init(self: ray_head.LocalHead, num_cpus: int) -> None:
        original_init(self, num_cpus)
        made.append(self)

    def spy_start(self: ray_head.LocalHead) -> str:
        address = original_start(self)
        processes.extend(_commands_with(str(self._dir)))
        return address

    monkeypatch.setattr(ray_head.LocalHead, "__init__", spy_init)
    monkeypatch.setattr(ray_head.LocalHead, "start", spy_start)
    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    status, err = _main(capsys, "--scenario", "1WN", "--routes", str(route), "--agent", "constant", "--backend", "ray",
                        "--results", str(tmp_path / "out.json"))
    assert status == 0, err
    assert len(made) == 1 and any("raylet" in c for c in processes) and any("gcs_server" in c for c in processes)
    assert not any("log_monitor" in c or "autoscaler" in c for c in processes), processes
    assert not made[0]._dir.exists() and _commands_with(str(made[0]._dir)) == []


def _commands_with(text: str) -> list[str]:
    """The command lines of the live processes that contain ``text``."""
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmd = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            except OSError:
                continue
            if text in cmd:
                out.append(cmd)
    return out


def _killer(tmp_path: Path, times: int) -> str:
    """An agent that, the first ``times`` route runs, SIGKILLs the Ray worker its route runs under
    (its process's parent) at tick 5, and otherwise drives straight on."""
    path = tmp_path / "killer.py"
    path.write_text(textwrap.dedent(f'''
        import os, signal
        from pathlib import Path
        from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

        COUNT = Path({str(tmp_path / "kills")!r})

        class Killer(AutonomousAgent):
            def setup(self, path_to_conf_file):
                self.k = 0
            def sensors(self):
                return []
            def run_step(self, input_data, timestamp):
                self.k += 1
                kills = len(COUNT.read_text()) if COUNT.exists() else 0
                if self.k == 5 and kills < {times}:
                    COUNT.write_text("x" * (kills + 1))
                    os.kill(os.getppid(), signal.SIGKILL)  # the Ray worker running this task
                    import time; time.sleep(30)  # dies with it (PR_SET_PDEATHSIG)
                return VehicleControl(steer=0.0, throttle=0.5, brake=0.0)
    '''))
    return f"{path}:Killer"


@pytest.mark.parametrize("kills, status_expected, route_status", [
    (1, 0, "Completed"),  # run again, and recorded as if nothing happened
    (3, 1, "Failed - Simulation crashed"),  # three attempts lost: the run stops as Crashed
])
def test_a_killed_ray_worker_re_runs_its_route(head: str, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                               kills: int, status_expected: int, route_status: str) -> None:
    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    out = tmp_path / "out.json"
    t0 = time.monotonic()
    status, err = _main(capsys, "--scenario", "1WN", "--routes", str(route), "--agent", _killer(tmp_path, kills),
                        "--backend", "ray", "--address", head, "--results", str(out))
    assert status == status_expected, err
    assert len((tmp_path / "kills").read_text()) == kills
    record = json.loads(out.read_text())["_checkpoint"]["records"][0]
    assert record["status"] == route_status
    if kills == 3:
        assert "lost 3 times" in record["meta"]["error"] and "Crashed" in err
    assert time.monotonic() - t0 < 300  # three lost workers re-run without waiting out a timeout (a hang guard)


def test_collect_on_ray_writes_the_dataset_a_local_collect_writes(head: str, tmp_path: Path) -> None:
    from letfuser_bench.collect import main as collect

    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    common = ["--routes", str(route), "--scenario", "1WN,1WA"]
    assert collect([*common, "--out", str(tmp_path / "local")]) == 0
    assert collect([*common, "--out", str(tmp_path / "ray"), "--backend", "ray", "--address", head]) == 0

    def tree(root: Path) -> dict[str, bytes]:
        return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}

    local, on_ray = tree(tmp_path / "local"), tree(tmp_path / "ray")
    assert len(local) > 8 and any(k.endswith("/done") for k in local)
    assert on_ray == local
