"""DAgger: exact expert labels from a copied state, determinism, resume after a kill, the CLI.

The drives are of a 20 m route, with the route-following ``blind`` baseline standing in for the
network where the network itself does not matter (the frames, labels and resume logic are the
same for any driving agent)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from letfuser_bench.training.collection import SAVE_EVERY
from letfuser_bench.training.dagger_frames import HORIZON_TICKS, DaggerJob, DaggerRecorder, drive_route
from letfuser_bench.training.mixing import SegmentSchedule, from_tick

TINY_ROUTE = ('<routes><route id="0" town="Town05">'
              '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
              '<waypoint x="221.750" y="423.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
              '</route></routes>')
FORK_TICK = 40  #: the frame whose label is checked against a real continued drive (2 s into the route)


@pytest.fixture(scope="module")
def tiny_route(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("routes") / "tiny_dagger.xml"
    path.write_text(TINY_ROUTE)
    return path


def _job(route: Path, out: Path, beta: float = 0.0, seed: int = 0, round_number: int = 1) -> DaggerJob:
    return DaggerJob(str(route), 0, "1WN", round_number, beta, seed, "train", str(out / "frames"),
                     str(out / "drives"), agent_spec="blind")


def _tree(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _frame(frames: Path, tick: int) -> list[dict]:
    (folder,) = frames.glob(f"*_t{tick:05d}")
    return [json.loads(p.read_text()) for p in sorted((folder / "measurements").glob("*.json"))]


@pytest.fixture(scope="module")
def network_drive(tiny_route: Path, tmp_path_factory) -> tuple[Path, dict]:
    """The stand-in network drives the whole route (β = 0); every saved frame is labelled."""
    out = tmp_path_factory.mktemp("beta0")
    return out, drive_route(_job(tiny_route, out))


@pytest.mark.e2e  # a network drive of about 45 s on 2 idle cores (module fixture)
def test_the_label_is_what_the_expert_does_when_it_continues_from_that_state(network_drive, tiny_route: Path,
                                                                            tmp_path: Path) -> None:
    out, summary = network_drive
    assert summary["frames"] > 5, summary
    assert summary["fork_mismatches"] == 0 and summary["network_frames"] == summary["frames"]
    label = _frame(out / "frames", FORK_TICK)
    assert len(label) == 4 and label[0]["driver"] == "network" and label[0]["tick"] == FORK_TICK
    # the same drive, but the expert takes the car at FORK_TICK and keeps it: the real continuation
    continued = drive_route(_job(tiny_route, tmp_path), schedule=from_tick(FORK_TICK))
    assert continued["fork_mismatches"] == 0
    real = [_frame(tmp_path / "frames", FORK_TICK + j)[0] for j in range(0, HORIZON_TICKS + 1, SAVE_EVERY)]
    for key in ("x", "y", "theta", "speed"):  # bit for bit, 0.5, 1.0 and 1.5 s on
        assert [r[key] for r in label] == [r[key] for r in real], key
    for key in ("steer", "throttle", "brake", "target_speed", "light_hazard", "vehicle_hazard", "waypoints"):
        assert label[0][key] == real[0][key], key
    before = _frame(tmp_path / "frames", FORK_TICK - SAVE_EVERY)[0]
    assert before["driver"] == "network" and real[0]["driver"] == "expert"
    assert label[1]["x"] != _frame(out / "frames", FORK_TICK + SAVE_EVERY)[0]["x"] or \
        label[1]["y"] != _frame(out / "frames", FORK_TICK + SAVE_EVERY)[0]["y"]  # the network went elsewhere


@pytest.mark.e2e  # a network drive of about 45 s on 2 idle cores (module fixture)
def test_the_trainer_loads_dagger_frames_with_the_experts_waypoints(network_drive) -> None:
    import numpy as np

    from letfuser_bench.training.dataset import LeTFuserDataset, route_folders, to_code_frame

    out, summary = network_drive
    folders = route_folders(out / "frames")
    assert len(folders) == summary["frames"] and not list((out / "frames").glob(".*"))
    ds = LeTFuserDataset(folders)
    assert len(ds) == summary["frames"]
    k = [i for i, (d, _, _) in enumerate(ds.items) if d.name.endswith(f"_t{FORK_TICK:05d}")][0]
    item = ds[k]
    meas = _frame(out / "frames", FORK_TICK)
    want = [to_code_frame(m["x"] - meas[0]["x"], m["y"] - meas[0]["y"], meas[0]["theta"]) for m in meas[1:]]
    np.testing.assert_allclose(item["waypoints"].numpy(), np.array(want, np.float32))
    assert item["rgb"].shape == (3, 160, 768) and float(item["steer"]) == pytest.approx(meas[0]["steer"])
    done = json.loads((folders[0] / "done").read_text())
    assert done["split"] == "train" and done["dagger"]["round"] == 1 and done["status"] == "completed"


@pytest.mark.e2e
def test_same_seed_same_frames_bit_for_bit(tiny_route: Path, tmp_path: Path) -> None:
    """Mixed drives (β = 0.5: the expert stops where the stand-in network would not, so each runs to
    the route's timeout, about a minute): same seed, same bytes; another seed, other frames. The fast
    check of determinism is the killed drive's, below."""
    a = drive_route(_job(tiny_route, tmp_path / "a", beta=0.5, seed=3))
    b = drive_route(_job(tiny_route, tmp_path / "b", beta=0.5, seed=3))
    assert b["frames"] == a["frames"]
    assert a["frames"] > 5 and 0 < a["network_frames"] < a["frames"]  # mixed: both drove
    assert _tree(tmp_path / "a" / "frames") == _tree(tmp_path / "b" / "frames")
    c = drive_route(_job(tiny_route, tmp_path / "c", beta=0.5, seed=4))
    assert c["reset_seed"] != a["reset_seed"]
    assert _tree(tmp_path / "c" / "frames") != _tree(tmp_path / "a" / "frames")


@pytest.mark.e2e  # a network drive of about 45 s on 2 idle cores (module fixture)
def test_a_killed_drive_is_driven_again_to_the_same_frames(network_drive, tiny_route: Path, tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    """Killed after three frames and driven again, the route gives the frames of an uninterrupted
    drive with the same seed, byte for byte (determinism and resume in one)."""
    reference, summary = network_drive
    real_write = DaggerRecorder._write_frame
    written = []

    def dying_write(self, tick, records):
        if len(written) == 3:
            raise KeyboardInterrupt  # the process is killed while recording
        written.append(tick.index)
        real_write(self, tick, records)

    monkeypatch.setattr(DaggerRecorder, "_write_frame", dying_write)
    with pytest.raises(KeyboardInterrupt):
        drive_route(_job(tiny_route, tmp_path))
    assert len(list((tmp_path / "frames").iterdir())) == 3 and not (tmp_path / "drives").exists()
    monkeypatch.setattr(DaggerRecorder, "_write_frame", real_write)
    again = drive_route(_job(tiny_route, tmp_path))
    assert again["frames"] == summary["frames"]
    assert _tree(tmp_path / "frames") == _tree(reference / "frames")
    assert drive_route(_job(tiny_route, tmp_path))["skipped"] is True  # done: not driven a third time


def test_segment_schedule_draws_beta_per_segment_and_is_seeded() -> None:
    s = SegmentSchedule(0.3, seed=11)
    ticks = [s(t) for t in range(20 * 2000)]
    segments = ticks[::20]
    assert all(ticks[20 * k: 20 * k + 20] == [segments[k]] * 20 for k in range(50))
    assert 0.25 < sum(segments) / len(segments) < 0.35
    assert [SegmentSchedule(0.3, seed=11)(t) for t in range(400)] == ticks[:400]
    assert not any(SegmentSchedule(0.0, 1)(t) for t in range(400)) and all(SegmentSchedule(1.0, 1)(t)
                                                                           for t in range(400))
    with pytest.raises(ValueError, match="beta"):
        SegmentSchedule(1.5, 0)


def test_round_jobs_decay_beta_and_refuse_evaluation_routes(tiny_route: Path, tmp_path: Path) -> None:
    from letfuser_bench.route_sets import ROUTES_DIR
    from letfuser_bench.training.dagger_loop import DaggerOptions, round_jobs

    options = DaggerOptions(rounds=3, beta=0.8, beta_decay=0.5, routes=(str(tiny_route),),
                            val_routes=str(ROUTES_DIR / "town05_val.xml"), data=None, out=str(tmp_path),
                            epochs_per_round=1, scenarios=("1WN", "1WA"))
    assert [j.beta for j in round_jobs(options, 3, "net.json")] == [0.2, 0.2]
    assert {j.reset_seed for r in (1, 2) for j in round_jobs(options, r, "net.json")}.__len__() == 4
    bad = DaggerOptions(**{**options.__dict__, "routes": (str(ROUTES_DIR / "smoke.xml"),)})
    with pytest.raises(ValueError, match="evaluation"):
        round_jobs(bad, 1, "net.json")


@pytest.mark.parametrize("flags, needle", [
    (["--rounds", "0"], "--rounds"),
    (["--beta", "1.5"], "--beta"),
    (["--beta-decay", "nan"], "--beta-decay"),
    (["--epochs-per-round", "x"], "--epochs-per-round"),
    (["--workers", "0"], "--workers"),
    (["--routes", "short"], "evaluation route set"),
    (["--routes", "town05_val,smoke"], "evaluation route set"),
    (["--val-routes", "long"], "evaluation route set"),
    (["--val-routes", "town05_val,train_town01"], "one route set"),
    (["--routes", "nowhere.xml"], "nowhere.xml"),
    (["--data", "/no/such/folder"], "--data"),
    (["--init", "/no/such.safetensors"], "--init"),
    (["--train-args", "--epochs 3"], "--epochs is set by DAgger"),
    (["--train-args", "--lr 7"], "--lr"),
    (["--train-args", "--bogus 1"], "not flags of"),
    (["--scenario", "1WX"], "--scenario"),
])
def test_dagger_cli_names_bad_input_in_one_line_and_writes_nothing(tmp_path: Path, capsys, flags: list[str],
                                                                   needle: str) -> None:
    from letfuser_bench.dagger import main

    out = tmp_path / "dagger"
    assert main(["--out", str(out), *flags]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0], err
    assert not out.exists()


def test_a_rerun_with_other_options_is_refused(tmp_path: Path, capsys) -> None:
    from letfuser_bench.training.dagger_loop import DaggerOptions, OptionsMismatch, _check_same_run

    base = dict(rounds=1, beta=0.5, beta_decay=0.5, routes=("a.xml",), val_routes="v.xml", data=None,
                out=str(tmp_path), epochs_per_round=1)
    _check_same_run(tmp_path, DaggerOptions(**base))
    _check_same_run(tmp_path, DaggerOptions(**{**base, "rounds": 4, "workers": 2}))  # may grow, may change
    with pytest.raises(OptionsMismatch, match="--beta: 0.5 → 0.7"):
        _check_same_run(tmp_path, DaggerOptions(**{**base, "beta": 0.7}))


@pytest.mark.e2e
def test_a_killed_round_continues_and_logs(tiny_route: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A whole round on the tiny route (the shipped network drives, trains one epoch, is scored on the
    tiny route): killed in training, started again, it reuses the drives and finishes the log."""
    import letfuser_bench.training.trainer as trainer
    from letfuser_bench.dagger import main

    flags = ["--out", str(tmp_path / "d"), "--routes", str(tiny_route), "--val-routes", str(tiny_route),
             "--scenario", "1WN", "--epochs-per-round", "1",
             "--train-args", "--epoch-frames 2 --val-frames 2 --batch-size 2 --quiet"]
    real_train = trainer.train

    def killed(options):
        raise KeyboardInterrupt

    monkeypatch.setattr(trainer, "train", killed)
    with pytest.raises(KeyboardInterrupt):
        main(flags)
    drives = json.loads(next((tmp_path / "d" / "round_01" / "drives").glob("*.json")).read_text())
    monkeypatch.setattr(trainer, "train", real_train)
    assert main(flags) == 0
    log = json.loads((tmp_path / "d" / "dagger_log.json").read_text())
    (r,) = log["rounds"]
    assert r["frames_added"] == drives["frames"] > 0 and r["fork_mismatches"] == 0
    assert r["train"]["epochs"] == 1 and r["train"]["val_source"] == "held-out training routes"
    assert set(r["closed_loop"]) == {"1WN"} and 0.0 <= r["closed_loop"]["1WN"]["DS"] <= 100.0
    assert r["label_error_m"] is not None and r["label_ms_per_frame"] > 0
    assert "| 1 | 0.500 |" in (tmp_path / "d" / "dagger_log.md").read_text()
    assert main(flags) == 0  # finished: nothing to do
