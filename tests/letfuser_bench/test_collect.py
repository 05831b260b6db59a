"""Expert data collection: layout, keys, labels, resumability."""
from __future__ import annotations

import json
import math
from pathlib import Path

import cv2
import numpy as np

from envs.sensors import decode_depth
from letfuser_bench.collect import CollectJob, collect_route, main
from routes import ROUTES_DIR


def test_collect_one_route_in_the_transfuser_layout(tmp_path: Path) -> None:
    job = CollectJob(str(ROUTES_DIR / "smoke.xml"), 2, "1WN", str(tmp_path), 0)
    folder, n, status = collect_route(job)
    folder = Path(folder)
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
