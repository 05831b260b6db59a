"""Route workers under supervision: every agent fault recorded, nothing hung, nothing left behind.

Each fault test runs ``letfuser_bench.run.main`` in this process on a 20 m route (the start
of smoke route 0, straight, timeout 21 s) with a tiny agent file that drives straight on and
misbehaves at tick :data:`FAULT_TICK`, then checks the record, the exit status, the wall time
and that no child process is left.
"""
from __future__ import annotations

import json
import multiprocessing as mp
import os
import time
from pathlib import Path

import pytest

from letfuser_bench.backends.guard import Phase, SharedPhase

FAULT_TICK = 5

ROUTE_XML = ('<routes>' + ''.join(
    f'<route id="{rid}" town="Town05">'
    '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
    '<waypoint x="221.750" y="428.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
    '</route>' for rid in (0, 1)) + '</routes>')


def _agent(tmp_path: Path, name: str, *, step: str = "", setup: str = "", top: str = "") -> str:
    """An agent file that drives straight at throttle 0.5; ``step`` runs at tick FAULT_TICK of
    the first route run (a marker file says the fault happened), ``setup`` in setup."""
    marker = tmp_path / f"{name}.fault"
    path = tmp_path / f"{name}.py"
    path.write_text(
        "import ctypes, os, signal, sys, time\n"
        "from pathlib import Path\n"
        "from letfuser_bench.agents.base import AutonomousAgent, VehicleControl\n"
        f"{top}\n"
        f"MARKER = Path({str(marker)!r})\n"
        "class Faulty(AutonomousAgent):\n"
        "    def setup(self, path_to_conf_file):\n"
        "        self.k = 0\n"
        f"        {setup or 'pass'}\n"
        "    def sensors(self):\n"
        "        return []\n"
        "    def run_step(self, input_data, timestamp):\n"
        "        self.k += 1\n"
        f"        if self.k == {FAULT_TICK} and not MARKER.exists():\n"
        "            MARKER.write_text('x')\n"
        f"            {step or 'pass'}\n"
        "        return VehicleControl(steer=0.0, throttle=0.5, brake=0.0)\n")
    return f"{path}:Faulty"


def _children() -> list[int]:
    """PIDs of this process's live children (from /proc: no psutil)."""
    me, out = os.getpid(), []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        if int(fields[1]) == me and fields[0] != "Z":
            out.append(int(entry.name))
    return out


def _run(tmp_path: Path, capsys: pytest.CaptureFixture[str], agent: str, *extra: str,
         name: str = "out.json") -> tuple[int, dict | None, str, float]:
    """main() on the two 20 m routes: (exit status, results file or None, stderr, wall [s])."""
    from letfuser_bench.run import main

    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    out = tmp_path / name
    capsys.readouterr()
    t0 = time.monotonic()
    status = main(["--scenario", "1WN", "--routes", str(route), "--agent", agent, "--results", str(out),
                   "--quiet", "--overwrite", *extra])
    wall = time.monotonic() - t0
    err = capsys.readouterr().err
    assert mp.active_children() == [] and _children() == [], "a worker outlived the run"
    return status, (json.loads(out.read_text()) if out.exists() else None), err, wall


def _records(data: dict) -> list[dict]:
    return data["_checkpoint"]["records"]


def _faulted_and_clean(data: dict) -> tuple[dict, dict]:
    """The record of the route run that met the fault and the other one (with two workers either
    route may reach the fault first)."""
    records = _records(data)
    assert len(records) == 2
    faulted = [r for r in records if r["status"] != "Completed"]
    assert len(faulted) == 1, [r["status"] for r in records]
    return faulted[0], next(r for r in records if r is not faulted[0])


# --------------------------------------------------------------------------- BaseException from agent code

@pytest.mark.parametrize("workers", ["1", "2"])
@pytest.mark.parametrize("raise_it, needle", [("sys.exit(3)", "SystemExit"),
                                              ("raise KeyboardInterrupt", "KeyboardInterrupt"),
                                              ("raise GeneratorExit", "GeneratorExit")])
def test_a_base_exception_in_run_step_is_an_agent_crash_and_the_run_goes_on(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], workers: str, raise_it: str, needle: str) -> None:
    status, data, err, _ = _run(tmp_path, capsys, _agent(tmp_path, "exits", step=raise_it), "--workers", workers)
    assert status == 0, err
    first, second = _faulted_and_clean(data)
    assert first["status"] == "Failed - Agent crashed" and needle in first["meta"]["agent_error"]
    assert second["status"] == "Completed", "the next route runs with a fresh agent"


def test_sys_exit_in_setup_is_an_agent_that_could_not_be_set_up(tmp_path: Path,
                                                                capsys: pytest.CaptureFixture[str]) -> None:
    status, data, err, _ = _run(tmp_path, capsys, _agent(tmp_path, "setup_exit", setup="sys.exit(0)"))
    assert status == 0, err
    assert [r["status"] for r in _records(data)] == ["Failed - Agent couldn't be set up"] * 2
    assert "SystemExit" in _records(data)[0]["meta"]["agent_error"]


def test_sys_exit_at_import_is_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    status, data, err, _ = _run(tmp_path, capsys, _agent(tmp_path, "import_exit", top="sys.exit(1)"))
    lines = [line for line in err.splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and "SystemExit" in lines[0] and data is None


# --------------------------------------------------------------------------- workers that die

@pytest.mark.parametrize("workers", ["1", "2"])
@pytest.mark.parametrize("kill, needle", [("os._exit(3)", "exit status 3"),
                                          # a native crash; SIGABRT where a crash handler (Ray's, once imported) aborts
                                          ("ctypes.string_at(0)", ("SIGSEGV", "SIGABRT")),
                                          ("os.kill(os.getpid(), signal.SIGKILL)", "SIGKILL")])
def test_a_worker_that_dies_in_the_agent_is_recorded_and_replaced(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], workers: str, kill: str,
        needle: str | tuple[str, ...]) -> None:
    status, data, err, wall = _run(tmp_path, capsys, _agent(tmp_path, "dies", step=kill), "--workers", workers)
    assert status == 0, err
    first, second = _faulted_and_clean(data)
    assert first["status"] == "Failed - Agent crashed", first
    needles = (needle,) if isinstance(needle, str) else needle
    assert any(n in first["meta"]["agent_error"] for n in needles) and "run_step" in first["meta"]["agent_error"]
    assert second["status"] == "Completed", "a fresh worker runs the next route"
    assert data["entry_status"] == "Finished with agent errors"


def test_a_worker_that_dies_in_the_simulator_stops_the_run_as_crashed(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    import letfuser_bench.backends.worker as worker

    monkeypatch.setattr(worker, "run_route", lambda job, cls, progress=None: os._exit(7))  # forked workers inherit it
    status, data, err, _ = _run(tmp_path, capsys, "constant", "--workers", "2")
    assert status == 1 and "Crashed" in err and "exit status 7" in err
    assert data["entry_status"] == "Crashed"
    assert _records(data)[0]["status"] == "Failed - Simulation crashed"
    assert data["_checkpoint"]["progress"][0] == 0, "the route stays pending for --resume"


# --------------------------------------------------------------------------- agents that overrun

@pytest.mark.parametrize("workers", ["1", "2"])
@pytest.mark.parametrize("hang", ["while True: pass", "time.sleep(30)"])
def test_an_agent_that_overruns_run_step_is_stopped(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     workers: str, hang: str) -> None:
    status, data, err, wall = _run(tmp_path, capsys, _agent(tmp_path, "hangs", step=hang), "--workers", workers,
                                   "--agent-timeout", "1")
    assert status == 0, err
    first, second = _faulted_and_clean(data)
    assert first["status"] == "Failed - Agent crashed" and "agent timeout" in first["meta"]["agent_error"]
    assert second["status"] == "Completed"
    assert wall < 25, f"the run took {wall:.0f} s"


def test_a_setup_that_blocks_is_stopped_at_the_agent_timeout(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    status, data, err, wall = _run(tmp_path, capsys, _agent(tmp_path, "blocks", setup="while True: time.sleep(1)"),
                                   "--workers", "2", "--agent-timeout", "2")
    assert status == 0, err
    assert [r["status"] for r in _records(data)] == ["Failed - Agent couldn't be set up"] * 2
    assert "setup" in _records(data)[0]["meta"]["agent_error"]
    # the up-front check waits one timeout, the two routes (in parallel) one timeout and the grace
    assert wall < 2 + 2 + 2 + 10, f"the run took {wall:.0f} s"


# --------------------------------------------------------------------------- the user's Ctrl-C

def test_a_user_ctrl_c_stops_the_run_with_130_and_an_intact_file(tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    """The agent of the second route sends SIGINT to the harness process, as a terminal's Ctrl-C
    does (workers ignore SIGINT: only the parent stops)."""
    agent = _agent(tmp_path, "ctrl_c", top="RUNS = [0]", setup="RUNS[0] += 1",
                   step="os.kill(os.getppid(), signal.SIGINT) if RUNS[0] == 2 else MARKER.unlink(); "
                        "time.sleep(5 if RUNS[0] == 2 else 0)")
    from letfuser_bench.results import ResultsFile

    status, data, err, _ = _run(tmp_path, capsys, agent)
    assert status == 130 and "--resume" in err
    ResultsFile.load(tmp_path / "out.json").verify()  # whole, and its checksum holds
    assert [r["status"] for r in _records(data)] == ["Completed"], "the first route is kept, the second pending"


# --------------------------------------------------------------------------- determinism, progress

@pytest.fixture(scope="module")
def expert_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[int, dict | None, str, list]]:
    """The expert on the two routes, 2 repetitions each, with 1 and with 2 workers:
    {workers: (exit status, results file, stderr, progress messages (index, RC, sim [s]))}.
    One drive feeds both the file comparison and the progress check."""
    import contextlib
    import io

    from letfuser_bench.backends.progress import ProgressBoard
    from letfuser_bench.run import main

    tmp_path = tmp_path_factory.mktemp("expert_runs")
    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    original = ProgressBoard.progress
    runs = {}
    for workers in ("1", "2"):
        seen: list[tuple[int, float, float]] = []
        out = tmp_path / f"w{workers}.json"
        err = io.StringIO()
        with pytest.MonkeyPatch.context() as mp_:
            mp_.setattr(ProgressBoard, "progress",
                        lambda self, i, rc, sim, seen=seen: (seen.append((i, rc, sim)), original(self, i, rc, sim)))
            with contextlib.redirect_stderr(err):
                status = main(["--scenario", "1WN", "--routes", str(route), "--agent", "expert", "--results",
                               str(out), "--quiet", "--overwrite", "--workers", workers, "--repetitions", "2"])
        assert mp.active_children() == [] and _children() == [], "a worker outlived the run"
        runs[workers] = (status, json.loads(out.read_text()) if out.exists() else None, err.getvalue(), seen)
    return runs


def test_the_file_is_the_same_with_one_or_two_workers(expert_runs) -> None:
    files = []
    for workers in ("1", "2"):
        status, data, err, _ = expert_runs[workers]
        assert status == 0, err
        files.append(data)
    from letfuser_bench.backends.compare import same_results

    assert same_results(*files) == []


def test_sim_budget_bounds_what_is_left() -> None:
    from letfuser_bench.backends.progress import SimBudget

    b = SimBudget({0: 20.0, 1: 30.0, 2: 10.0})
    assert (b.done_s, b.left_s, b.total_s) == (0.0, 60.0, 60.0)
    b.advance(0, 5.0)
    b.advance(1, 40.0)  # capped at its timeout
    assert (b.done_s, b.left_s) == (35.0, 25.0)
    b.finish(0, 8.0)  # ended early: the bound shrinks by what it did not use
    assert (b.done_s, b.left_s, b.total_s) == (38.0, 10.0, 48.0)


def test_workers_send_progress_for_every_route(expert_runs) -> None:
    status, data, err, seen = expert_runs["2"]
    assert status == 0, err
    jobs = len(_records(data))
    assert jobs == 4  # two routes, two repetitions
    assert {i for i, _, _ in seen} == set(range(jobs))
    for index in range(jobs):
        sims = [s for i, _, s in seen if i == index]
        rcs = [rc for i, rc, _ in seen if i == index]
        assert sims == sorted(sims) and sims[-1] > 1.0 and rcs == sorted(rcs) and rcs[-1] > 0


@pytest.mark.parametrize("args, needle", [
    (["--backend", "ray"], "pip install -e '.[ray]'"),
    (["--address", "127.0.0.1:6379"], "--backend ray"),
])
def test_backend_flags_refused_in_one_line_and_nothing_written(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                               monkeypatch: pytest.MonkeyPatch, args: list[str],
                                                               needle: str) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` fails: Ray is not installed
    status, data, err, _ = _run(tmp_path, capsys, "constant", *args)
    lines = [line for line in err.splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and needle in lines[0], err
    assert data is None and list(tmp_path.iterdir()) == [tmp_path / "start.xml"], "nothing written"


@pytest.mark.parametrize("address", ["localhost", "10.0.0.1:99999", "a b:1"])
def test_a_malformed_address_is_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str], address: str) -> None:
    pytest.importorskip("ray", reason="the address is checked once Ray is importable")
    status, data, err, _ = _run(tmp_path, capsys, "constant", "--backend", "ray", "--address", address)
    assert status == 2 and "HOST:PORT" in err and data is None


def test_an_unreachable_ray_head_is_bad_input_within_seconds(tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("ray", reason="the address is tried once Ray is importable")
    status, data, err, wall = _run(tmp_path, capsys, "constant", "--backend", "ray", "--address", "127.0.0.1:1")
    lines = [line for line in err.splitlines() if line.strip() and not line.startswith("[")]  # Ray's own log lines
    assert status == 2 and len(lines) == 1 and "no Ray head answers" in lines[0], err
    assert data is None and wall < 30


def _flip_phase(phase, seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        phase.restore(phase.set(Phase.AGENT))


def test_the_supervisor_never_reads_a_torn_phase() -> None:
    """A worker enters and leaves run_step while its supervisor reads the (phase, start) pair:
    the phase of one call beside the start of an older one made a call on time look overdue
    (the soak test caught drives killed as agent timeouts). The seqlock read never tears."""
    ctx = mp.get_context("fork")
    phase = SharedPhase(ctx)
    phase.begin_job(0)
    time.sleep(1.2)  # the harness phase, whose start a torn read would pair with AGENT, is old now
    writer = ctx.Process(target=_flip_phase, args=(phase, 2.5))
    writer.start()
    torn = reads = 0
    end = time.monotonic() + 2.0
    while time.monotonic() < end:
        which, since = phase.snapshot()
        reads += 1
        torn += which == Phase.AGENT and time.monotonic() - since > 1.0
    writer.join()
    assert reads > 1000 and torn == 0


def test_supervisor_steps_yield_between_looks_then_the_outcome_run_gives(tmp_path: Path) -> None:
    """``Supervisor.steps`` (what a Ray task forwards progress between) yields ``None`` after
    every look that ended no job, progress arrives in between, and its one outcome is the
    record ``run`` gives for the same job."""
    from letfuser_bench.agent_loader import resolve_agent
    from letfuser_bench.backends.supervisor import Supervisor
    from letfuser_bench.evaluator import RouteJob
    from letfuser_bench.routes import load_route_set

    route = tmp_path / "start.xml"
    route.write_text(ROUTE_XML)
    _, planned = load_route_set(str(route))
    agent = resolve_agent("constant")
    job = RouteJob(index=0, route=planned[0], agent_spec=agent.spec, agent_config="", scenario="1WN", seed=0,
                   repetition=0)
    supervisor = Supervisor(agent, 1)
    try:
        seen: list[tuple[int, float, float]] = []
        steps = list(supervisor.steps([job], lambda *msg: seen.append(msg)))
        (index, outcome), = list(supervisor.run([job]))
    finally:
        supervisor.close()
    assert steps[-1] is not None and all(s is None for s in steps[:-1]) and len(steps) > 2
    assert steps[-1][0] == index == 0
    sims = [s for _, _, s in seen]
    assert seen and sims == sorted(sims) and sims[-1] > 0
    strip = {"duration_system"}
    assert ({k: v for k, v in steps[-1][1].record["meta"].items() if k not in strip}
            == {k: v for k, v in outcome.record["meta"].items() if k not in strip})
    assert steps[-1][1].record["scores"] == outcome.record["scores"]


def test_a_local_ray_instance_that_cannot_start_is_bad_input(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    """``--backend ray`` without ``--address`` starts its own ``ray start --head``; when that
    fails the run is one line of bad input, nothing written, nothing left behind."""
    pytest.importorskip("ray", reason="the local instance is started once Ray is importable")
    import letfuser_bench.backends.ray_head as ray_head

    made: list[ray_head.LocalHead] = []
    original = ray_head.LocalHead.__init__

    def spy(self: ray_head.LocalHead, num_cpus: int) -> None:
        original(self, num_cpus)
        made.append(self)

    monkeypatch.setattr(ray_head.LocalHead, "__init__", spy)
    monkeypatch.setattr(ray_head, "HEAD_FLAGS", ("--no-such-option",))
    status, data, err, wall = _run(tmp_path, capsys, "constant", "--backend", "ray")
    lines = [line for line in err.splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and "cannot reach a local Ray instance" in lines[0], err
    assert "no-such-option" in lines[0] and data is None and wall < 60
    assert len(made) == 1 and not made[0]._dir.exists()
