"""Results file: layout, atomic writes, where it writes, lock, resume, mismatch and tamper refusal, table."""
import json
import os

import pytest

import letfuser_bench.results as results_mod
from letfuser_bench.results import (
    META_KEY,
    ResultsFile,
    ResultsFileError,
    ResultsMismatchError,
    RunIdentity,
    atomic_write_json,
    file_sha256,
    render_table,
)
from letfuser_bench.scoring.statistics import InfractionEvent, build_route_record
from letfuser_bench.scoring.statistics import InfractionType as T

IDENTITY = RunIdentity(route_set="town05_short", route_file_sha256="ab" * 32, scenario="1WN",
                       agent="letfuser_bench.agents.baselines:StillAgent", seed=7, repetitions=1)


def rec(index, status="Failed - Agent got blocked", rc=10.0, events=()):
    return build_route_record(index=index, route_id=index, status=status, route_completion=rc,
                              events=list(events), route_length_m=100.0, duration_game_s=5.0,
                              duration_system_s=1.0)


def on_disk(path):
    return json.loads(path.read_text())


def test_create_writes_leaderboard_layout(tmp_path):
    path = tmp_path / "sub" / "results.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=3)
    data = on_disk(path)
    assert set(data) == {"_checkpoint", "entry_status", "eligible", "sensors", "labels", "values", META_KEY}
    assert data["_checkpoint"] == {"global_record": {}, "progress": [0, 3], "records": []}
    assert data["entry_status"] == "Started" and data["eligible"] is False
    assert data[META_KEY]["identity"]["agent"] == "letfuser_bench.agents.baselines:StillAgent"
    assert rf.pending_indices() == [0, 1, 2] and rf.progress == (0, 3)


def test_add_record_advances_progress_and_recomputes_global(tmp_path):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=2)
    rf.add_record(rec(0, "Completed", 100.0, [InfractionEvent(T.COLLISION_VEHICLE, "hit")]))
    data = on_disk(path)
    assert data["_checkpoint"]["progress"] == [1, 2]
    assert data["_checkpoint"]["global_record"]["scores"]["score_composed"] == pytest.approx(30.0)
    assert data["values"][0] == "30.000" and len(data["labels"]) == 12
    rf.add_record(rec(1))
    assert on_disk(path)["_checkpoint"]["progress"] == [2, 2]
    assert rf.finish() == ("Finished with agent errors", True)
    assert on_disk(path)["entry_status"] == "Finished with agent errors"


def test_crash_during_write_leaves_old_file_intact(tmp_path, monkeypatch):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=2)
    rf.add_record(rec(0))
    before = path.read_bytes()

    def boom(*args, **kwargs):
        raise OSError("disk on fire")

    monkeypatch.setattr(results_mod.os, "replace", boom)
    with pytest.raises(OSError, match="disk on fire"):
        rf.add_record(rec(1))
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["r.json"]  # no temporary file left behind

    monkeypatch.undo()
    real_fsync = os.fsync
    calls = []

    def fsync_then_die(fd):
        calls.append(fd)
        raise KeyboardInterrupt  # killed mid-write, after the data went to the temp file

    monkeypatch.setattr(results_mod.os, "fsync", fsync_then_die)
    with pytest.raises(KeyboardInterrupt):
        rf.add_record(rec(1))
    monkeypatch.setattr(results_mod.os, "fsync", real_fsync)
    assert calls and path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["r.json"]
    assert ResultsFile.load(path).records == [on_disk(path)["_checkpoint"]["records"][0]]


def test_atomic_write_refuses_nan(tmp_path):
    path = tmp_path / "x.json"
    atomic_write_json(path, {"a": 1})
    with pytest.raises(ValueError):
        atomic_write_json(path, {"a": float("nan")})
    assert on_disk(path) == {"a": 1}


def test_resume_continues_from_progress_and_never_duplicates(tmp_path):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=3)
    rf.add_record(rec(0))
    # the process dies while route 1 runs: no record for it
    resumed = ResultsFile.open(path, IDENTITY, 3, resume=True)
    assert resumed.resumed and resumed.progress == (1, 3) and resumed.pending_indices() == [1, 2]
    assert [r["index"] for r in resumed.records] == [0]
    resumed.add_record(rec(1))
    resumed.add_record(rec(1, rc=20.0))  # the same index again replaces, never appends
    data = on_disk(path)
    assert [r["index"] for r in data["_checkpoint"]["records"]] == [0, 1]
    assert data["_checkpoint"]["records"][1]["scores"]["score_route"] == 20.0
    assert data["_checkpoint"]["progress"] == [2, 3]


def test_simulation_crash_reruns_the_route_on_resume(tmp_path):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=3)
    rf.add_record(rec(0))
    rf.add_record(rec(1, "Failed - Simulation crashed"))
    data = on_disk(path)
    assert data["entry_status"] == "Crashed" and data["eligible"] is False
    assert data["_checkpoint"]["progress"] == [1, 3]
    resumed = ResultsFile.open(path, IDENTITY, 3, resume=True)
    assert resumed.entry_status == "Started"
    assert resumed.pending_indices() == [1, 2]
    resumed.add_record(rec(1, "Failed - Agent crashed"))
    resumed.add_record(rec(2, "Completed", 100.0))
    data = on_disk(path)
    assert [(r["index"], r["status"]) for r in data["_checkpoint"]["records"]] == [
        (0, "Failed - Agent got blocked"), (1, "Failed - Agent crashed"), (2, "Completed")]
    assert resumed.finish() == ("Finished with agent errors", True)


def test_invalid_sensors_rejects(tmp_path):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=2)
    rf.add_record(rec(0, "Failed - Agent's sensors were invalid", rc=0.0))
    assert rf.entry_status == "Rejected" and rf.progress == (0, 2)


def test_resume_refuses_another_run(tmp_path):
    path = tmp_path / "r.json"
    ResultsFile.create(path, IDENTITY, total_routes=3).add_record(rec(0))
    before = path.read_bytes()
    other = RunIdentity(**{**IDENTITY.to_json(), "agent": "letfuser_bench.agents.baselines:BlindAgent",
                           "scenario": "1WA"})
    with pytest.raises(ResultsMismatchError) as err:
        ResultsFile.open(path, other, 3, resume=True)
    message = str(err.value)
    assert str(path) in message and "agent" in message and "scenario" in message and "\n" not in message
    with pytest.raises(ResultsMismatchError, match="routes × repetitions: file has 3, this run has 4"):
        ResultsFile.open(path, IDENTITY, 4, resume=True)
    with pytest.raises(ResultsMismatchError, match="route_file_sha256"):
        ResultsFile.open(path, RunIdentity(**{**IDENTITY.to_json(), "route_file_sha256": "cd" * 32}), 3, resume=True)
    assert path.read_bytes() == before  # refused without touching the file


def test_resume_refuses_other_agent_weights_and_files_without_a_fingerprint(tmp_path):
    made = RunIdentity(**{**IDENTITY.to_json(), "agent_fingerprint": "a1" * 32})
    path = tmp_path / "r.json"
    ResultsFile.create(path, made, total_routes=3).add_record(rec(0))
    assert ResultsFile.open(path, made, 3, resume=True).resumed
    with pytest.raises(ResultsMismatchError, match="the agent's config or weights differ .file has a1a1"):
        ResultsFile.open(path, RunIdentity(**{**made.to_json(), "agent_fingerprint": "b2" * 32}), 3, resume=True)
    old = tmp_path / "old.json"  # written before the field existed
    data = json.loads(path.read_text())
    del data[META_KEY]["identity"]["agent_fingerprint"]
    old.write_text(json.dumps(data))
    with pytest.raises(ResultsMismatchError, match="records no digest of the agent's config and weights"):
        ResultsFile.open(old, made, 3, resume=True)
    data[META_KEY]["identity"]["agent_fingerprint"] = 5  # hand-edited: still one clear line, no traceback
    old.write_text(json.dumps(data))
    with pytest.raises(ResultsMismatchError, match="config or weights differ .file has 5"):
        ResultsFile.open(old, made, 3, resume=True)


def test_resume_refuses_foreign_or_broken_files(tmp_path):
    leaderboard_file = tmp_path / "lb.json"
    leaderboard_file.write_text(json.dumps({"_checkpoint": {"global_record": {}, "progress": [1, 2], "records": []}}))
    with pytest.raises(ResultsMismatchError, match="no '_letfuser_bench' run identity"):
        ResultsFile.open(leaderboard_file, IDENTITY, 2, resume=True)
    broken = tmp_path / "broken.json"
    broken.write_text("{ not json")
    with pytest.raises(ResultsFileError, match="not valid JSON"):
        ResultsFile.open(broken, IDENTITY, 2, resume=True)
    duplicated = tmp_path / "dup.json"
    rf = ResultsFile.create(duplicated, IDENTITY, 2)
    rf.add_record(rec(0))
    data = on_disk(duplicated)
    data["_checkpoint"]["records"].append(data["_checkpoint"]["records"][0])
    duplicated.write_text(json.dumps(data))
    with pytest.raises(ResultsFileError, match="two records with index 0"):
        ResultsFile.load(duplicated)


def test_resume_without_a_file_starts_new_and_no_resume_overwrites(tmp_path):
    path = tmp_path / "r.json"
    rf = ResultsFile.open(path, IDENTITY, 2, resume=True)
    assert not rf.resumed and path.exists()
    rf.add_record(rec(0))
    fresh = ResultsFile.open(path, IDENTITY, 2, resume=False)
    assert fresh.records == [] and on_disk(path)["_checkpoint"]["progress"] == [0, 2]


def test_add_record_validates(tmp_path):
    rf = ResultsFile.create(tmp_path / "r.json", IDENTITY, total_routes=2)
    with pytest.raises(ResultsFileError, match="outside 0..1"):
        rf.add_record(rec(5))
    with pytest.raises(ValueError, match="unknown entry status"):
        rf.set_entry_status("Done")


def test_sensors_and_single_route_nan_std(tmp_path):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, total_routes=1)
    rf.set_sensors(["carla_gnss", "carla_imu"])
    rf.add_record(rec(0, "Completed", 100.0))
    data = on_disk(path)
    assert data["sensors"] == ["carla_gnss", "carla_imu"]
    assert data["_checkpoint"]["global_record"]["scores_std_dev"]["score_composed"] == "NaN"
    assert rf.finish() == ("Finished", True)


def test_render_table(tmp_path):
    rf = ResultsFile.create(tmp_path / "r.json", IDENTITY, total_routes=3)
    rf.add_record(rec(0, "Completed", 100.0, [InfractionEvent(T.COLLISION_VEHICLE, "hit"),
                                              InfractionEvent(T.COLLISION_VEHICLE, "hit again")]))
    rf.add_record(rec(1))
    table = render_table(rf.data)
    assert "RouteScenario_0" in table and "Completed" in table and "veh×2" in table
    assert "not run" in table and "Failed - Agent got blocked" in table
    assert "DS 15.333 ±" in table  # (36 + 10 + 0) / 3 and "2 of 3 routes ran" in table
    assert rf.render() == table


def test_file_sha256(tmp_path):
    f = tmp_path / "routes.xml"
    f.write_bytes(b"<routes/>")
    import hashlib

    assert file_sha256(f) == hashlib.sha256(b"<routes/>").hexdigest()


# --------------------------------------------------------------------------- where it writes

def test_atomic_write_follows_a_symlink_and_keeps_it(tmp_path):
    target = tmp_path / "real.json"
    link = tmp_path / "link.json"
    link.symlink_to(target.name)
    atomic_write_json(link, {"a": 1})
    assert link.is_symlink() and on_disk(target) == {"a": 1}
    assert results_mod.resolve_output_file(link) == target.resolve()


@pytest.mark.parametrize("make", [lambda p: p.mkdir(), lambda p: os.mkfifo(p)])
def test_atomic_write_refuses_a_directory_or_fifo_and_leaves_it(tmp_path, make):
    path = tmp_path / "thing"
    make(path)
    mode = os.lstat(path).st_mode
    with pytest.raises(results_mod.OutputPathError):
        atomic_write_json(path, {"a": 1})
    assert os.lstat(path).st_mode == mode and not list(tmp_path.glob(".thing.*.tmp"))


@pytest.mark.parametrize("path, needle", [
    ("/dev/null", "under /dev"), ("/proc/1/x.json", "under /proc"), ("/sys/kernel/x.json", "under /sys"),
])
def test_resolve_output_file_refuses_system_trees(path, needle):
    with pytest.raises(results_mod.OutputPathError, match=needle):
        results_mod.resolve_output_file(path)


def test_resolve_output_file_takes_a_new_path_in_a_new_folder(tmp_path):
    assert results_mod.resolve_output_file(tmp_path / "a" / "b" / "x.json") == tmp_path / "a" / "b" / "x.json"
    assert not (tmp_path / "a").exists(), "nothing is created"


# --------------------------------------------------------------------------- the lock and temporaries

def test_lock_is_exclusive_names_its_owner_and_is_removed_on_release(tmp_path):
    path = tmp_path / "x.json"
    first = results_mod.ResultsLock(path).acquire()
    assert first.path == tmp_path / "x.json.lock"
    assert first.path.read_text().strip() == str(os.getpid())
    with pytest.raises(results_mod.ResultsLockedError, match=f"PID {os.getpid()}"):
        results_mod.ResultsLock(path).acquire()
    first.release()
    assert not first.path.exists() and not first.held
    with results_mod.ResultsLock(path) as again:
        assert again.held


def test_a_lock_file_left_by_a_killed_run_does_not_block(tmp_path):
    stale = tmp_path / "x.json.lock"
    stale.write_text("99999999\n")  # no process holds a flock on it
    with results_mod.ResultsLock(tmp_path / "x.json") as lock:
        assert lock.path.read_text().strip() == str(os.getpid())
    assert not stale.exists()


def test_remove_stale_temporaries_takes_only_this_files_own(tmp_path):
    ours = [tmp_path / ".x.json.a1b2c3d4.tmp", tmp_path / ".x.json.________.tmp"]
    others = [tmp_path / ".x.json.tmp", tmp_path / ".x.json.foo.a1b2c3d4.tmp", tmp_path / ".xjson.a1b2c3d4.tmp",
              tmp_path / ".x.json.A1B2C3D4.tmp", tmp_path / "x.json", tmp_path / ".y.json.a1b2c3d4.tmp"]
    for p in ours + others:
        p.write_text("{")
    removed = results_mod.remove_stale_temporaries(tmp_path / "x.json")
    assert sorted(removed) == sorted(ours)
    assert all(p.exists() for p in others) and not any(p.exists() for p in ours)


def test_the_atomic_writer_names_its_temporaries_as_the_cleaner_expects(tmp_path, monkeypatch):
    seen = []
    real = os.replace

    def spy(src, dst):
        seen.append(os.path.basename(src))
        real(src, dst)

    monkeypatch.setattr(results_mod.os, "replace", spy)
    atomic_write_json(tmp_path / "x.json", {})
    assert seen and results_mod._temporary_pattern("x.json").fullmatch(seen[0])


# --------------------------------------------------------------------------- tamper checks

def _resumable(tmp_path, events=()):
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, 3)
    rf.add_record(rec(0, events=[InfractionEvent(T.ROUTE_DEVIATION, "dev")],
                      status="Failed - Agent deviated from the route", rc=40.0))
    rf.add_record(rec(1, events=list(events), status="Failed - Agent got blocked", rc=55.5))
    return path


def _edit(path, change):
    data = on_disk(path)
    change(data)
    path.write_text(json.dumps(data))
    return data


def test_records_checksum_is_written_and_matches(tmp_path):
    path = _resumable(tmp_path)
    data = on_disk(path)
    assert data[META_KEY]["records_sha256"] == results_mod.records_sha256(data["_checkpoint"]["records"])
    ResultsFile.open(path, IDENTITY, 3, resume=True)  # its own file passes


@pytest.mark.parametrize("change, needle", [
    (lambda d: d["_checkpoint"]["records"][1]["scores"].__setitem__("score_composed", 1e9), "DS (score_composed)"),
    (lambda d: d["_checkpoint"]["records"][1]["scores"].__setitem__("score_penalty", 0.9), "IP (score_penalty)"),
    # RC is what the criteria measured: changed alone, it shows as a DS that no longer follows
    (lambda d: d["_checkpoint"]["records"][1]["scores"].__setitem__("score_route", 99.0), "DS (score_composed)"),
    (lambda d: d["_checkpoint"]["records"][1]["infractions"]["collisions_vehicle"].clear(), "IP (score_penalty)"),
    (lambda d: d["_checkpoint"]["records"][1].__setitem__("status", "Completed"), "route_completion > 99"),
    (lambda d: d["_checkpoint"]["records"][1]["scores"].__setitem__("score_route", 150.0), "route_completion"),
    (lambda d: (d["_checkpoint"]["records"][1].__setitem__("status", "Completed"),
                d["_checkpoint"]["records"][1]["scores"].update(score_route=99.5, score_composed=59.7)),
     "RC (score_route)"),  # a completed route has RC 100
])
def test_resume_refuses_numbers_that_do_not_follow_naming_the_record(tmp_path, change, needle):
    path = _resumable(tmp_path, events=[InfractionEvent(T.COLLISION_VEHICLE, "hit"),
                                        InfractionEvent(T.VEHICLE_BLOCKED, "stuck")])
    data = _edit(path, change)
    with pytest.raises(results_mod.ResultsTamperedError) as e:
        ResultsFile.open(path, IDENTITY, 3, resume=True)
    message = str(e.value)
    assert needle in message and "record #1 (index 1, RouteScenario_1)" in message and str(path) in message
    assert on_disk(path) == data, "a refused file is not rewritten"


def test_resume_refuses_an_edit_caught_only_by_the_checksum(tmp_path):
    path = _resumable(tmp_path)
    _edit(path, lambda d: d["_checkpoint"]["records"][0].__setitem__("route_id", "RouteScenario_99"))
    with pytest.raises(results_mod.ResultsTamperedError, match="checksum.*edited"):
        ResultsFile.open(path, IDENTITY, 3, resume=True)


def test_a_file_without_a_checksum_is_accepted_when_its_numbers_follow_and_gets_one(tmp_path):
    path = _resumable(tmp_path)
    _edit(path, lambda d: d[META_KEY].pop("records_sha256"))
    rf = ResultsFile.open(path, IDENTITY, 3, resume=True)
    assert rf.checksum_missing and rf.resumed
    assert "records_sha256" in on_disk(path)[META_KEY]
    _edit(path, lambda d: (d[META_KEY].pop("records_sha256"),
                           d["_checkpoint"]["records"][0]["scores"].__setitem__("score_composed", 1e9)))
    with pytest.raises(results_mod.ResultsTamperedError, match="record #0"):
        ResultsFile.open(path, IDENTITY, 3, resume=True)


def test_out_of_lane_percentage_rounded_in_its_message_still_verifies(tmp_path):
    from letfuser_bench.scoring.statistics import outside_lanes_message

    lanes = [InfractionEvent(T.OUTSIDE_ROUTE_LANES, outside_lanes_message(12.3456, p), percentage=p)
             for p in (12.344999, 3.33333333)]
    path = _resumable(tmp_path, events=lanes + [InfractionEvent(T.VEHICLE_BLOCKED, "stuck")])
    ResultsFile.open(path, IDENTITY, 3, resume=True)  # passes: only the rounding differs
    _edit(path, lambda d: d["_checkpoint"]["records"][1]["scores"].__setitem__(
        "score_penalty", d["_checkpoint"]["records"][1]["scores"]["score_penalty"] + 1e-3))
    with pytest.raises(results_mod.ResultsTamperedError, match="IP"):
        ResultsFile.open(path, IDENTITY, 3, resume=True)


def test_the_checksum_leaves_out_wall_clock_time_only(tmp_path):
    """Two runs of the same inputs differ only in duration_system: their checksums agree."""
    a, b = rec(0), rec(0)
    b["meta"]["duration_system"] = 99.0
    assert results_mod.records_sha256([a]) == results_mod.records_sha256([b])
    b["meta"]["duration_game"] = 99.0
    assert results_mod.records_sha256([a]) != results_mod.records_sha256([b])


def test_records_carry_the_lane_length_beside_the_leaderboard_route_length(tmp_path):
    """meta.route_length is the leaderboard's keypoint length, meta.lane_length the lane length:
    a file with both verifies on resume; a lane_length that is not a number is refused."""
    path = tmp_path / "r.json"
    rf = ResultsFile.create(path, IDENTITY, 2)
    rf.add_record(build_route_record(index=0, route_id=0, status="Completed", route_completion=100.0, events=[],
                                     route_length_m=88.0, duration_game_s=5.0, duration_system_s=1.0,
                                     lane_length_m=100.0))
    data = on_disk(path)
    assert data["_checkpoint"]["records"][0]["meta"]["lane_length"] == 100.0
    assert data["_checkpoint"]["global_record"]["meta"]["total_length"] == 88.0
    ResultsFile.open(path, IDENTITY, 2, resume=True)
    _edit(path, lambda d: d["_checkpoint"]["records"][0]["meta"].__setitem__("lane_length", "long"))
    with pytest.raises(ResultsFileError, match="meta.lane_length must be a finite number"):
        ResultsFile.open(path, IDENTITY, 2, resume=True)
