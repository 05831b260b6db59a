"""Expert data collection: layout, keys, labels, resumability; the recorder is a callback of the drive loop."""
from __future__ import annotations

import json
import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from letfuser_bench.collect import main
from letfuser_bench.envs.sensors import decode_depth
from letfuser_bench.evaluator import route_seed
from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.training.collection import CollectJob, collect_route, lateral_offset, route_directions
from letfuser_bench.training.collection import route_folder as _folder
from letfuser_bench.training.dataset import LeTFuserDataset
from letfuser_bench.training.noise import NoiseSchedule


@pytest.fixture(scope="module")
def clean_route(smoke_recordings) -> tuple[CollectJob, Path, int, str]:
    """The expert's clean recording of smoke route 2 in 1WN (conftest.py)."""
    rec = smoke_recordings["clean"]
    assert rec.job == CollectJob(str(ROUTES_DIR / "smoke.xml"), 2, "1WN", rec.job.out, 0)
    return rec.job, rec.folder, rec.frames, rec.status


def _measurements(folder: Path) -> list[dict]:
    return [json.loads(f.read_text()) for f in sorted((folder / "measurements").glob("*.json"))]


def test_collect_one_route_in_the_transfuser_layout(clean_route) -> None:
    job, folder, n, status = clean_route
    assert status == "completed" and n > 20
    for sub in ("rgb", "depth", "semantics", "measurements"):
        assert len(list((folder / sub).iterdir())) == n
    rgb = cv2.imread(str(folder / "rgb" / "0003.png"))
    assert rgb.shape == (160, 768, 3)
    depth_png = cv2.imread(str(folder / "depth" / "0003.png"))
    bgra = np.concatenate([depth_png, np.full(depth_png.shape[:2] + (1,), 255, np.uint8)], axis=2)
    depth = decode_depth(bgra)
    assert depth.shape == (160, 768) and depth[:10].mean() > 500 and depth[-5:].mean() < 20
    sem = cv2.imread(str(folder / "semantics" / "0003.png"), cv2.IMREAD_UNCHANGED)
    assert sem.shape == (160, 768) and sem.max() <= 22 and 7 in np.unique(sem)
    m = [json.loads((folder / "measurements" / f"{k:04d}.json").read_text()) for k in range(n)]
    keys = {"x", "y", "theta", "speed", "target_speed", "x_command", "y_command", "command", "waypoints", "steer",
            "throttle", "brake", "junction", "vehicle_hazard", "light_hazard", "walker_hazard", "stop_sign_hazard",
            "angle", "light_state", "red_light"}
    assert keys <= set(m[0])
    # waypoints: the next saved positions in the current ego frame (x forward, y right)
    k = 5
    c, s = math.cos(m[k]["theta"]), math.sin(m[k]["theta"])
    dx, dy = m[k + 1]["x"] - m[k]["x"], m[k + 1]["y"] - m[k]["y"]
    assert np.allclose(m[k]["waypoints"][0], [c * dx + s * dy, -s * dx + c * dy])
    # resumable: a finished route is skipped
    assert collect_route(job)[2] == "skipped"


def test_collect_cli_rejects_bad_input(tmp_path: Path, capsys) -> None:
    assert main(["--towns", "atlantis", "--out", str(tmp_path)]) == 2
    assert "atlantis" in capsys.readouterr().err
    assert main(["--scenario", "1WX", "--out", str(tmp_path)]) == 2


def test_noise_schedule_covers_its_share_and_is_seeded() -> None:
    ticks = 20 * 3600
    sched = NoiseSchedule(0.2, seed=7, max_ticks=ticks)
    active = np.array([sched.offset(t) != 0.0 for t in range(ticks)])
    assert 0.15 < active.mean() < 0.25
    assert not active[:60].any(), "no burst during the start-up standstill"
    peaks = np.abs([b.peak for b in sched.bursts])
    assert peaks.min() >= 0.25 and peaks.max() <= 0.6
    assert {np.sign(b.peak) for b in sched.bursts} == {-1.0, 1.0}
    for t in range(4000):  # overlaps() agrees with offset() on every window
        assert sched.overlaps(t, t + 30) == any(sched.offset(u) != 0.0 for u in range(t, t + 31))
    assert NoiseSchedule(0.2, seed=7, max_ticks=ticks).bursts == sched.bursts
    assert NoiseSchedule(0.2, seed=8, max_ticks=ticks).bursts != sched.bursts
    assert NoiseSchedule(0.0, seed=7, max_ticks=ticks).bursts == []
    with pytest.raises(ValueError, match="noise share"):
        NoiseSchedule(1.0, seed=7, max_ticks=ticks)


def test_noisy_collection_records_recovery_and_the_loader_skips_perturbed_frames(clean_route,
                                                                                 smoke_recordings) -> None:
    clean_job, clean_folder, _, _ = clean_route
    noisy = smoke_recordings["noisy"]  # recorded beside the clean drive (conftest.py)
    job = CollectJob(clean_job.route_file, clean_job.route_index, "1WN", noisy.job.out, 0, noise=0.2)
    assert noisy.job == job
    folder, n, status = noisy.folder, noisy.frames, noisy.status
    assert (status == "completed"
            and folder.name == "town05_1WN_route" + clean_folder.name.split("route")[1] + "_noise20")
    m = _measurements(folder)
    clean = _measurements(clean_folder)
    assert all(abs(r["steer_noise"]) <= 0.6 for r in m) and any(r["steer_noise"] != 0.0 for r in m)
    assert all(r["steer_noise"] == 0.0 and not r["perturbed"] for r in clean)
    # the bursts push the car off the route centre; the expert's own controls are what is recorded
    worst = max(abs(r["route_offset"]) for r in m)
    assert worst > max(abs(r["route_offset"]) for r in clean) + 0.2
    # the car got the expert's steer plus the burst; the label is the expert's own steer
    assert all(r["steer_executed"] == min(1.0, max(-1.0, r["steer"] + r["steer_noise"])) for r in m)
    assert any(r["steer_executed"] != r["steer"] for r in m if r["steer_noise"] != 0.0)
    # a frame is flagged exactly when a burst touches the ticks its waypoint labels depend on
    sched = NoiseSchedule(0.2, route_seed(0, clean_job.route_index, 0), max_ticks=10**6)
    assert [r["perturbed"] for r in m] == [sched.overlaps(10 * k, 10 * k + 30) for k in range(n)]
    flagged = [k for k, r in enumerate(m) if r["perturbed"]]
    assert 0 < len(flagged) < n
    ds = LeTFuserDataset([folder])
    assert sorted(k for _, k, _ in ds.items) == [k for k in range(n - 3) if not m[k]["perturbed"]]
    done = json.loads((folder / "done").read_text())
    assert done["noise"] == 0.2 and done["perturbed_frames"] == len(flagged)


def test_collect_cli_rejects_a_bad_noise_share(tmp_path: Path, capsys) -> None:
    out = tmp_path / "never"
    for bad in ("1.5", "-0.1", "abc", "nan", "0.125"):
        assert main(["--noise", bad, "--routes", "smoke", "--max-routes", "1", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert "--noise" in err and "[0, 1)" in err and bad in err and not out.exists()
    for flag in ("--workers", "--seed", "--max-routes"):
        assert main([flag, "two", "--routes", "smoke", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert flag in err and "'two'" in err and len(err.strip().splitlines()) == 1 and not out.exists()


def test_lateral_offset_is_positive_right_of_the_driving_direction() -> None:
    east = np.stack([np.arange(0.0, 20.0), np.zeros(20)], axis=1)  # driving east (+x)
    fwd = route_directions(east)
    assert lateral_offset(east, fwd, np.array([5.0, 1.5])) == pytest.approx(1.5)  # south = right (y south)
    assert lateral_offset(east, fwd, np.array([5.0, -0.7])) == pytest.approx(-0.7)
    north = east[:, ::-1] * np.array([1.0, -1.0])  # driving north (-y): right is east
    assert lateral_offset(north, route_directions(north), np.array([2.0, -5.0])) == pytest.approx(2.0)


def test_noisy_and_reseeded_recordings_get_folders_of_their_own() -> None:
    base = dict(route_file="x.xml", route_index=0, scenario="1WN", out="/d")
    assert _folder(CollectJob(**base, seed=0), "town01", "3").name == "town01_1WN_route3"
    assert _folder(CollectJob(**base, seed=1), "town01", "3").name == "town01_1WN_route3_s1"
    assert _folder(CollectJob(**base, seed=1, noise=0.2), "town01", "3").name == "town01_1WN_route3_s1_noise20"


def test_collection_drives_through_the_one_drive_loop(monkeypatch, tmp_path: Path) -> None:
    """collect_route has no loop of its own: it hands run_route its recorder and the noise hook."""
    import letfuser_bench.evaluator as evaluator
    from letfuser_bench.training.noise import SteeringNoise

    seen = {}

    def fake_run_route(job, agent_cls, progress=None, callbacks=(), hooks=()):
        seen.update(job=job, agent=agent_cls, callbacks=list(callbacks), hooks=list(hooks))
        for cb in callbacks:
            cb.on_route_end(evaluator.RouteEnd(job, None, False))
        return None

    monkeypatch.setattr(evaluator, "run_route", fake_run_route)
    job = CollectJob(str(ROUTES_DIR / "smoke.xml"), 2, "1WA", str(tmp_path), 3, noise=0.1)
    folder, n, status = collect_route(job)
    assert n == 0 and status == "not started" and not (Path(folder) / "done").exists()
    assert seen["agent"].__name__ == "ExpertAgent"
    seed = route_seed(3, 2, 1)
    assert seen["job"].reset_seed == seed and seen["job"].env_seed == seed and seen["job"].lighting == "random"
    assert seen["job"].density in ("light", "normal", "busy")
    (hook,) = seen["hooks"]
    assert isinstance(hook, SteeringNoise) and hook in seen["callbacks"] and hook.seed == seed


def test_steering_noise_hook_offsets_only_the_steer_and_holds_it_in_range() -> None:
    from types import SimpleNamespace

    from letfuser_bench.agents.base import VehicleControl
    from letfuser_bench.training.noise import SteeringNoise

    hook = SteeringNoise(0.3, seed=5)
    with pytest.raises(RuntimeError, match="on_route_start"):
        hook.executed(0, VehicleControl(0.0, 0.5, 0.0))
    hook.on_route_start(SimpleNamespace(monitor=SimpleNamespace(timeout_s=600.0)))
    sched = hook.schedule
    assert sched.bursts == NoiseSchedule(0.3, 5, int(600.0 / 0.05) + 1, 0.05).bursts
    burst = sched.bursts[0]
    tick = burst.start + burst.length // 2
    out = hook.executed(tick, VehicleControl(0.9, 0.4, 0.1))
    assert out.steer == min(1.0, max(-1.0, 0.9 + sched.offset(tick))) and (out.throttle, out.brake) == (0.4, 0.1)
    assert hook.executed(0, VehicleControl(-0.2, 0.4, 0.0)).steer == -0.2  # no burst at the start
    with pytest.raises(ValueError, match="noise share"):
        SteeringNoise(1.0, seed=0)


def test_expert_decision_is_public_and_read_only(clean_route) -> None:
    from letfuser_bench.agents.expert import ExpertAgent, ExpertDecision

    agent = ExpertAgent("")
    assert agent.decision is None and agent.route_index == 0
    with pytest.raises(AttributeError):
        agent.route_index = 3  # type: ignore[misc]
    d = ExpertDecision(4.0, False, False, True, False, False, (1.0, 2.0), 0.1)
    with pytest.raises(AttributeError):
        d.target_speed = 0.0  # type: ignore[misc]


@pytest.mark.parametrize("flags, needle", [
    (["--address", "auto"], "only --backend ray"),
    (["--backend", "ray", "--address", "nohost"], "HOST:PORT"),
])
def test_collect_backend_flags_are_checked_before_anything_is_written(
        tmp_path: Path, capsys, flags: list[str], needle: str) -> None:
    pytest.importorskip("ray")
    out = tmp_path / "data"
    assert main(["--towns", "town05", "--out", str(out), *flags]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0]
    assert not out.exists()
