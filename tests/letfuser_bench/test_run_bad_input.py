"""Bad input to ``python -m letfuser_bench.run``: one line naming the problem and the fix, exit
status 2, nothing written. Called in this process (``main([...])``): no drive starts."""
from __future__ import annotations

import json
import os
from pathlib import Path

import pytest


def _main(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str]:
    """``letfuser_bench.run.main`` in this process: (exit status, what it wrote to stderr)."""
    from letfuser_bench.run import main

    capsys.readouterr()
    try:
        status = main([*args, "--quiet"])
    except SystemExit as e:  # argparse's own refusals
        status = int(e.code)
    return status, capsys.readouterr().err


@pytest.mark.parametrize("args, needle", [
    (["--scenario", "1WX"], "1WN"),
    (["--scenario", "1WN", "--routes", "nowhere_at_all"], "smoke"),
    (["--scenario", "1WN", "--agent", "no_such_agent"], "expert"),
    (["--scenario", "1WN", "--agent", "/tmp/definitely/missing.py"], "missing.py"),
    (["--scenario", "1WN", "--seed", "-3"], "--seed"),
    (["--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0-9"], "routes-subset"),
])
def test_bad_input_exits_2_with_one_clear_line(args: list[str], needle: str, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    status, err = _main(capsys, *args, "--results", str(tmp_path / "x.json"))
    assert status == 2
    lines = [l for l in err.strip().splitlines() if l.strip()]
    assert len(lines) == 1 and needle in lines[0], err
    assert not (tmp_path / "x.json").exists(), "nothing half written"


def test_bad_route_file_names_the_problem(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaa">]><routes></routes>')
    status, err = _main(capsys, "--scenario", "1WN", "--routes", str(bad), "--results", str(tmp_path / "x.json"))
    assert status == 2 and "entity" in err.lower()


@pytest.mark.parametrize("content, needle", [(None, "not found"), (b"\x00not a safetensors file", "weights file")])
def test_missing_or_corrupt_weights_exit_2_naming_the_file_and_how_to_train(
        content: bytes | None, needle: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    weights = tmp_path / "w.safetensors"
    if content is not None:
        weights.write_bytes(content)
    config = tmp_path / "agent.json"
    config.write_text(json.dumps({"model": "lite", "weights": str(weights)}))
    out = tmp_path / "x.json"
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "letfuser", "--agent-config",
                        str(config), "--results", str(out))
    assert status == 2
    lines = [l for l in err.strip().splitlines() if l.strip()]
    assert len(lines) == 1 and str(weights) in lines[0] and needle in lines[0], err
    assert "python -m letfuser_bench.train" in lines[0]
    assert not out.exists()


# --------------------------------------------------------------------------- the rows

def _one_line(err: str) -> str:
    lines = [l for l in err.strip().splitlines() if l.strip()]
    assert len(lines) == 1, err
    return lines[0]


def _left_in(folder: Path) -> list[str]:
    """What a refused run left in ``folder`` (should be nothing new: no file, lock or temporary)."""
    return sorted(p.name for p in folder.iterdir())


@pytest.mark.parametrize("extra, needle", [
    (["--resume", "--overwrite"], "--resume and --overwrite"),
    (["--agent-config", "/dev/zero"], "not a regular file or a folder"),
    (["--agent-config", "/nonexistent/agent.json"], "no such file"),
    (["--routes-subset", "0-999999999999"], "route id 3 is not in the file"),
    (["--routes-subset", "999999999999999999999"], "is not in the file"),
    (["--routes-subset", "0-999999999999", "--routes-subset-by", "position"], "route 999999999999 does not exist"),
    (["--agent-timeout", "inf"], "finite"),
    (["--agent-timeout", "nan"], "finite"),
    (["--agent-timeout=-inf"], "finite"),
    (["--agent-timeout", "1e300"], "at most 86400"),
    (["--repetitions", "999999999999"], "from 1 to 1000"),
])
def test_flag_values_exit_2_before_anything_is_built(extra: list[str], needle: str, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                        "--results", str(tmp_path / "x.json"), *extra)
    assert status == 2 and needle in _one_line(err), err
    assert _left_in(tmp_path) == []


@pytest.mark.parametrize("make, overwrite, needle", [
    (lambda tmp: tmp, False, "is a directory"),          # the output folder as --results
    (lambda tmp: tmp, True, "is a directory"),           # ... also with --overwrite
    (lambda tmp: Path("/dev/null"), True, "under /dev"),
    (lambda tmp: Path("/proc/self/x.json"), False, "under /proc"),
    (lambda tmp: Path("/sys/x.json"), False, "under /sys"),
    (lambda tmp: (os.mkfifo(tmp / "fifo"), tmp / "fifo")[1], True, "is a FIFO"),
    (lambda tmp: ((tmp / "link").symlink_to("/dev/null"), tmp / "link")[1], True, "under /dev"),
    (lambda tmp: ((tmp / "afile").write_text("x"), tmp / "afile" / "x.json")[1], False, "not a folder"),
])
def test_results_path_that_is_not_a_file_exits_2_and_is_left_alone(
        make, overwrite: bool, needle: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    work = tmp_path / "w"
    work.mkdir()
    target = make(work)
    before = os.lstat(target) if os.path.lexists(target) else None
    listing = _left_in(work)
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                        "--results", str(target), *(["--overwrite"] if overwrite else []))
    assert status == 2 and needle in _one_line(err), err
    if before is not None:
        after = os.lstat(target)
        assert (after.st_mode, after.st_ino) == (before.st_mode, before.st_ino), "the path was replaced"
    assert _left_in(work) == listing


def test_unwritable_results_folder_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                           monkeypatch: pytest.MonkeyPatch) -> None:
    """A folder the user cannot write (simulated for root, who can write anywhere)."""
    import letfuser_bench.results as results_mod

    locked = tmp_path / "ro"
    locked.mkdir()
    real_access = os.access
    monkeypatch.setattr(results_mod.os, "access",
                        lambda p, mode, **kw: False if Path(p) == locked else real_access(p, mode, **kw))
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                        "--results", str(locked / "sub" / "x.json"))
    assert status == 2 and "not writable" in _one_line(err) and str(locked) in err
    assert _left_in(locked) == []


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes anywhere")
def test_unwritable_results_folder_exits_2_for_real(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    locked = tmp_path / "ro"
    locked.mkdir(mode=0o500)
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                        "--results", str(locked / "x.json"))
    assert status == 2 and "not writable" in _one_line(err)


@pytest.mark.parametrize("make, needle", [
    (lambda tmp: ((tmp / "video.mp4").write_text("x"), tmp / "video.mp4")[1], "is a regular file"),
    (lambda tmp: ((tmp / "f").write_text("x"), tmp / "f" / "videos")[1], "not a folder"),
    (lambda tmp: Path("/proc/videos"), "under /proc"),
])
def test_record_naming_a_file_or_an_impossible_place_exits_2(make, needle: str, tmp_path: Path,
                                                            capsys: pytest.CaptureFixture[str]) -> None:
    record = make(tmp_path)
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                        "--results", str(tmp_path / "out" / "x.json"), "--record", str(record))
    assert status == 2 and "--record" in _one_line(err) and needle in err, err
    assert not (tmp_path / "out").exists(), "no folder made for a refused run"


def test_a_new_results_folder_is_removed_when_the_run_is_refused(tmp_path: Path,
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """The folder (and lock) are made before the agent is built; a refusal after that takes them back."""
    weights = tmp_path / "missing.safetensors"
    config = tmp_path / "agent.json"
    config.write_text(json.dumps({"model": "lite", "weights": str(weights)}))
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "letfuser",
                        "--agent-config", str(config), "--results", str(tmp_path / "a" / "b" / "x.json"))
    assert status == 2 and str(weights) in _one_line(err)
    assert not (tmp_path / "a").exists()


def test_coincident_keypoints_exit_2_naming_route_and_keypoint(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "dup.xml"
    bad.write_text('<routes><route id="7" town="Town05">'
                   '<waypoint x="221.75" y="448.806" yaw="-90"/><waypoint x="221.75" y="448.806"/>'
                   '</route></routes>')
    status, err = _main(capsys, "--scenario", "1WN", "--routes", str(bad), "--agent", "still",
                        "--results", str(tmp_path / "x.json"))
    line = _one_line(err)
    assert status == 2 and "route 7" in line and "keypoint 1" in line and "coincides" in line
    assert not (tmp_path / "x.json").exists()


def test_utf16_route_file_with_an_entity_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "u16.xml"
    bad.write_bytes('<?xml version="1.0" encoding="UTF-16"?><!DOCTYPE r [<!ENTITY a "aaaa">]>'
                    '<routes><route id="&a;" town="Town05"/></routes>'.encode("utf-16"))
    status, err = _main(capsys, "--scenario", "1WN", "--routes", str(bad), "--agent", "still",
                        "--results", str(tmp_path / "x.json"))
    assert status == 2 and "DTD" in _one_line(err) and "aaaa" not in err


# --------------------------------------------------------------------------- lock, temporaries, tampering

def _results_file(path: Path, records: int = 1, total: int = 3) -> Path:
    """A results file written by the harness, with ``records`` blocked routes of ``total``."""
    from letfuser_bench.results import ResultsFile, RunIdentity
    from letfuser_bench.scoring.statistics import InfractionEvent, InfractionType, build_route_record

    rf = ResultsFile.create(path, RunIdentity(route_set="smoke", route_file_sha256="0" * 64, scenario="1WN",
                                              agent="letfuser_bench.agents.baselines:StillAgent"), total)
    for i in range(records):
        rf.add_record(build_route_record(
            index=i, route_id=i, status="Failed - Agent got blocked", route_completion=10.0,
            events=[InfractionEvent(InfractionType.VEHICLE_BLOCKED, "blocked"),
                    InfractionEvent(InfractionType.COLLISION_VEHICLE, "hit")],
            route_length_m=100.0, duration_game_s=5.0, duration_system_s=1.0))
    return path


def test_a_second_run_on_a_locked_results_file_exits_2_naming_the_holder(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import fcntl

    out = _results_file(tmp_path / "x.json")
    before = out.read_bytes()
    lock = tmp_path / "x.json.lock"
    fd = os.open(lock, os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # another open file: flock conflicts even in-process
        os.write(fd, b"424242\n")
        for extra in (["--resume"], ["--overwrite"]):
            status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                                "--results", str(out), *extra)
            line = _one_line(err)
            assert status == 2 and "PID 424242" in line and "another run" in line, err
            assert lock.exists(), "the holder's lock file stays"
        assert out.read_bytes() == before
    finally:
        os.close(fd)


def test_a_second_run_is_refused_while_a_child_process_holds_the_lock(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import subprocess
    import sys

    from letfuser_bench.results import ResultsLock

    out = tmp_path / "x.json"
    code = ("import sys, time; from letfuser_bench.results import ResultsLock; "
            f"ResultsLock({str(out)!r}).acquire(); print('held', flush=True); sys.stdin.read()")
    child = subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "held"
        status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still",
                            "--results", str(out))
        assert status == 2 and f"PID {child.pid}" in _one_line(err)
        assert not out.exists()
    finally:
        child.stdin.close()
        child.wait(10)
    with ResultsLock(out) as taken:  # the child is gone: the lock is free again
        assert taken.held


def test_stale_temporaries_of_this_results_file_are_removed_under_the_lock(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = _results_file(tmp_path / "x.json")
    data = json.loads(out.read_text())
    data["_checkpoint"]["records"][0]["scores"]["score_composed"] = 1e9
    out.write_text(json.dumps(data))  # refused on resume, after the lock is taken, before any agent
    ours = [tmp_path / ".x.json.ab_cd123.tmp", tmp_path / ".x.json.zzzzzzzz.tmp"]
    others = [tmp_path / ".x.json.foo.abcd1234.tmp", tmp_path / ".y.json.abcd1234.tmp", tmp_path / ".x.json.tmp"]
    for p in ours + others:
        p.write_text("{")
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still", "--results", str(out),
                        "--resume")
    assert status == 2
    assert not any(p.exists() for p in ours)
    assert all(p.exists() for p in others)
    assert not (tmp_path / "x.json.lock").exists()


def test_resume_refuses_a_hand_edited_score_naming_the_record(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    out = _results_file(tmp_path / "x.json", records=2)
    data = json.loads(out.read_text())
    data["_checkpoint"]["records"][1]["scores"]["score_composed"] = 1e9
    out.write_text(json.dumps(data))
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still", "--results", str(out),
                        "--resume")
    line = _one_line(err)
    assert status == 2 and "record #1" in line and "RouteScenario_1" in line and "DS" in line and "edited" in line
    assert json.loads(out.read_text()) == data, "the file is left as it was"


def test_resume_refuses_an_edit_the_scores_do_not_show_by_the_checksum(tmp_path: Path,
                                                                       capsys: pytest.CaptureFixture[str]) -> None:
    out = _results_file(tmp_path / "x.json")
    data = json.loads(out.read_text())
    data["_checkpoint"]["records"][0]["meta"]["duration_game"] = 1.0
    out.write_text(json.dumps(data))
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still", "--results", str(out),
                        "--resume")
    line = _one_line(err)
    assert status == 2 and str(out) in line and "checksum" in line and "edited" in line


# --------------------------------------------------------------------------- runs that stop, workers

def test_an_agent_whose_sensors_the_track_forbids_exits_2_with_the_reason(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    agent = tmp_path / "bad_sensors.py"
    agent.write_text(
        "from letfuser_bench.agents.base import AutonomousAgent, VehicleControl\n"
        "class BadSensors(AutonomousAgent):\n"
        "    def sensors(self):\n"
        "        return 'not a list'\n"
        "    def run_step(self, input_data, timestamp):\n"
        "        return VehicleControl(steer=0.0, throttle=0.0, brake=1.0)\n")
    out = tmp_path / "x.json"
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0", "--agent",
                        f"{agent}:BadSensors", "--results", str(out))
    line = _one_line(err)
    assert status == 2 and "Rejected" in line and "sensors() must return a list" in line and "--track" in line
    assert json.loads(out.read_text())["entry_status"] == "Rejected"


def test_a_crashed_simulator_exits_1_with_the_reason(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    import letfuser_bench.backends.worker as worker  # forked route workers inherit the patch
    from letfuser_bench.evaluator import RouteOutcome
    from letfuser_bench.scoring.statistics import Failure, build_route_record

    def crash(job, cls, progress=None):
        rec = build_route_record(index=job.index, route_id=job.route.id, status=Failure.SIMULATION_CRASHED.status,
                                 route_completion=0.0, events=[], route_length_m=job.route.dense.length,
                                 duration_game_s=0.0, duration_system_s=0.0)
        rec["meta"]["error"] = "RuntimeError: the physics exploded"
        return RouteOutcome(rec, stop_run=True)

    monkeypatch.setattr(worker, "run_route", crash)
    out = tmp_path / "x.json"
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still", "--results", str(out))
    line = _one_line(err)
    assert status == 1 and "Crashed" in line and "the physics exploded" in line and "--resume" in line
    assert "RouteScenario_0" in line
    assert not (tmp_path / "x.json.lock").exists()


def test_workers_are_capped_at_the_pending_route_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    import letfuser_bench.backends as backends

    seen: list[int] = []
    monkeypatch.setattr(backends, "run_jobs", lambda jobs, cls, spec, results, workers=1, quiet=False, on_outcome=None,
                        backend=None: seen.append((len(jobs), workers, backend.workers)) or False)
    status, _ = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "still", "--routes-subset",
                      "0-1", "--workers", "64", "--results", str(tmp_path / "x.json"))
    assert status == 0 and seen == [(2, 2, 2)]
    from letfuser_bench.run import _parser

    assert "capped" in " ".join(_parser().format_help().split())


@pytest.mark.parametrize("settings, needle", [
    ({"num_threads": -5}, '"num_threads" must be null or an integer'),
    ({"seed": 1e400}, '"seed" must be an integer'),
    ({"seed": True}, '"seed" must be an integer'),
    ({"controller": {"turn_kp": "fast"}}, "turn_kp must be a finite number"),
    ({"controller": {"turn_n": 0}}, "turn_n must be an integer"),
    ({"controller": {"max_throttle": 7}}, "max_throttle must be a number in (0, 1]"),
    ({"controller": {"cw_pid": [0.5, 0.5]}}, "cw_pid must be three finite numbers"),
    ({"tune_allocator": "yes"}, '"tune_allocator" must be true or false'),
])
def test_bad_letfuser_config_values_exit_2_before_the_first_route(settings: dict, needle: str, tmp_path: Path,
                                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """A bad value in the LeTFuser config is the user's input: one line, exit 2, no route run
    (not every route recorded as "couldn't be set up")."""
    from letfuser_bench.agents.letfuser.agent import DEFAULT_CONFIG

    shipped = json.loads(DEFAULT_CONFIG.read_text())
    shipped["weights"] = str((DEFAULT_CONFIG.parent / shipped["weights"]).resolve())
    config = tmp_path / "agent.json"
    config.write_text(json.dumps({**shipped, **settings}).replace("Infinity", "1e400"))
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--agent", "letfuser", "--agent-config",
                        str(config), "--results", str(tmp_path / "x.json"))
    lines = [line for line in err.strip().splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and needle in lines[0], err
    assert not (tmp_path / "x.json").exists()


def test_an_oversized_letfuser_config_is_refused_without_reading_it_all(tmp_path: Path) -> None:
    from letfuser_bench.agents.letfuser.agent import MAX_CONFIG_BYTES, AgentConfigError, load_agent_settings

    big = tmp_path / "big.json"
    big.write_bytes(b" " * (MAX_CONFIG_BYTES + 10) + b"{}")
    with pytest.raises(AgentConfigError, match="larger than"):
        load_agent_settings(big)
    with pytest.raises(AgentConfigError, match="not a regular file"):
        load_agent_settings("/dev/zero")
