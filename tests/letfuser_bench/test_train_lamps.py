"""The lamp detector and its training: lamp targets, learning a red lamp, the file, the CLI."""
from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
import torch

from agents.letfuser.lamp_detector import LampDetector, load_lamp_detector, save_lamp_detector
from agents.letfuser.weights import WeightsError
from letfuser_bench.lamps import TRAFFIC_LIGHT
from letfuser_bench.train_lamps import (average_precision, evaluate_lamp_detector, lamp_frames, lamp_targets,
                                        load_frame, main, select_frames, train_lamp_detector)

H, W = 160, 768
LIT = {"red": (255, 40, 30), "green": (40, 255, 80)}
HOUSING = (35, 35, 35)


def _strip(rng: np.random.Generator, lamp: str | None, x: int, y: int, h: int = H,
           w: int = W) -> tuple[np.ndarray, np.ndarray]:
    """RGB and semantic tags of an h×w strip: sky over grey road, a signal head at (x, y) [px]
    whose lit lamp is ``lamp``, and a red car-like block that is no lamp."""
    H, W = h, w
    rgb = np.zeros((H, W, 3), np.uint8)
    rgb[: H // 2] = (120, 160, 210)
    rgb[H // 2:] = (90, 90, 90)
    rgb = np.clip(rgb.astype(int) + rng.integers(-8, 9, rgb.shape), 0, 255).astype(np.uint8)
    sem = np.full((H, W), 11, np.uint8)  # sky
    sem[H // 2:] = 7  # road
    cx, cy = int(rng.integers(0, W - 30)), H // 2 + int(rng.integers(0, H // 2 - 12))
    rgb[cy:cy + 12, cx:cx + 30] = (200, 25, 25)  # a red car: red, but no traffic light
    sem[cy:cy + 12, cx:cx + 30] = 10
    rgb[y - 2:y + 12, x - 3:x + 7] = HOUSING
    sem[y - 2:y + 12, x - 3:x + 7] = TRAFFIC_LIGHT
    if lamp is not None:
        oy = 0 if lamp == "red" else 6
        rgb[y + oy:y + oy + 4, x:x + 4] = LIT[lamp]
    return rgb, sem


def _write_route(root: Path, name: str, n: int, seed: int) -> None:
    """A recorded route folder: ``n`` frames alternating a red (label 1) and a green light; one
    in four frames (a green one) is a stop for a stop sign."""
    rng = np.random.default_rng(seed)
    folder = root / name
    for sub in ("rgb", "semantics", "measurements"):
        (folder / sub).mkdir(parents=True)
    for k in range(n):
        red = k % 2 == 0
        x, y = int(rng.integers(340, 420)), int(rng.integers(20, 50))
        rgb, sem = _strip(rng, "red" if red else "green", x, y)
        cv2.imwrite(str(folder / "rgb" / f"{k:04d}.png"), rgb[:, :, ::-1])
        cv2.imwrite(str(folder / "semantics" / f"{k:04d}.png"), sem)
        m = {"red_light": int(red), "light_state": 2 if red else 0, "stop_sign_hazard": k % 4 == 1}
        (folder / "measurements" / f"{k:04d}.json").write_text(json.dumps(m))
    (folder / "done").write_text(json.dumps({"frames": n, "status": "completed"}))


@pytest.fixture(scope="module")
def lamp_set(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("lamps")
    _write_route(root, "town02_1WN_route0", 24, 0)
    _write_route(root, "town05_1WN_route0", 12, 1)
    return root


def test_lamp_targets_mark_the_lit_lamp_cells_by_colour() -> None:
    rgb, sem = _strip(np.random.default_rng(0), "red", 400, 30)
    t = lamp_targets(sem, rgb)
    assert t.shape == (3, H // 2, W // 2) and t.dtype == np.uint8
    ys, xs = np.nonzero(t[0])
    assert (ys.min(), ys.max(), xs.min(), xs.max()) == (15, 16, 200, 201)  # the 4x4 px lamp at (400, 30)
    assert t[1].sum() == 0 and t[2].sum() == 0  # the housing, the unlit lamps and the red car are no lamp


def test_frames_and_selection_split_town05_off(lamp_set: Path) -> None:
    frames = lamp_frames(lamp_set)
    assert len(frames) == 36
    train, val = select_frames(frames, negatives=4, seed=0)
    assert {f.town for f in train} == {"town02"} and {f.town for f in val} == {"town05"} and len(val) == 12
    assert sum(f.red_light for f in train) == 12 and len(train) == 16  # every positive, 4 negatives
    train, _ = select_frames(frames, negatives=4, seed=0, stop_signs=True)
    # every positive, every stop-sign stop, 4 other negatives
    assert sum(f.red_light for f in train) == 12 and sum(f.stop_sign for f in train) == 6 and len(train) == 22
    assert len(set(train)) == len(train)
    rgb, t = load_frame(frames[0])
    assert rgb.shape == (3, H, W) and t[0].sum() > 0


def test_the_detector_learns_a_red_lamp_and_not_a_red_car() -> None:
    from agents.letfuser.lamp_detector import LampDetectorConfig

    h, w = 32, 128  # a small strip, so that the test trains in seconds

    def frames(n: int, seed: int):
        rng = np.random.default_rng(seed)
        rgbs, targets, labels = [], [], []
        for k in range(n):
            red = k % 2 == 0
            # both colours at every column of the head's grid (8 px cells), so that it has seen each
            x = 2 + 8 * ((k // 2) % 15) + int(rng.integers(0, 3))
            rgb, sem = _strip(rng, "red" if red else "green", x, 3, h, w)
            rgbs.append(rgb.transpose(2, 0, 1))
            targets.append(lamp_targets(sem, rgb))
            labels.append(int(red))
        return np.stack(rgbs), np.stack(targets), np.array(labels)

    cfg = LampDetectorConfig(width=8, hidden=8, pool=4, strip_height=h, strip_width=w)
    tr_rgb, tr_t, tr_y = frames(64, 0)
    va_rgb, va_t, va_y = frames(32, 1)
    model, log = train_lamp_detector(tr_rgb, tr_t, tr_y, pixel_steps=400, head_epochs=200, batch=32, quiet=True,
                                     config=cfg, crop=(h, 64))
    m = evaluate_lamp_detector(model, va_rgb, va_t, va_y)
    assert m["red_light_precision"] >= 0.9 and m["red_light_recall"] >= 0.9, m  # chance: 0.5
    assert m["lamp_red_recall"] > 0.5 and m["lamp_green_recall"] > 0.5, m
    # the red car (360 px a frame against the lamp's 16) is not a lamp: flagging it would give ~0.04
    assert m["lamp_red_precision"] > 0.3, m
    assert log[0]["stage"] == 1.0 and log[-1]["stage"] == 2.0


def test_average_precision() -> None:
    assert average_precision(np.array([0.9, 0.8, 0.1]), np.array([1, 1, 0])) == 1.0
    assert average_precision(np.array([0.9, 0.8, 0.1]), np.array([0, 1, 0])) == 0.5


def test_detector_file_round_trip_and_bad_files(tmp_path: Path) -> None:
    torch.manual_seed(0)
    model = LampDetector().eval()
    path = save_lamp_detector(model, tmp_path / "lamps.safetensors", {"metrics": {"red_light_ap": 0.5}})
    loaded, extra = load_lamp_detector(path)
    x = torch.randint(0, 256, (1, 3, H, W), dtype=torch.uint8)
    with torch.inference_mode():
        assert torch.equal(loaded(x)["red_light"], model(x)["red_light"])
    assert extra == {"metrics": {"red_light_ap": 0.5}} and not list(tmp_path.glob("*.tmp"))
    with pytest.raises(WeightsError, match="missing.safetensors.*not found.*train_lamps"):
        load_lamp_detector(tmp_path / "missing.safetensors")
    (tmp_path / "junk.safetensors").write_bytes(b"not a file")
    with pytest.raises(WeightsError, match="junk.safetensors.*not a valid safetensors"):
        load_lamp_detector(tmp_path / "junk.safetensors")
    from safetensors.torch import save_file
    save_file({"x": torch.zeros(1)}, str(tmp_path / "other.safetensors"), metadata={"format": "something"})
    with pytest.raises(WeightsError, match="other.safetensors.*not a lamp-detector file"):
        load_lamp_detector(tmp_path / "other.safetensors")


def test_cli_writes_a_file_with_its_town05_figures(lamp_set: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "lamps.safetensors"
    assert main(["--data", str(lamp_set), "--out", str(out), "--pixel-steps", "2", "--head-epochs", "2",
                 "--workers", "0", "--quiet"]) == 0
    _, extra = load_lamp_detector(out)
    assert extra["validation_town"] == "town05" and extra["metrics"]["positives"] == 6.0
    assert extra["training_frames"] == 24 and extra["training_positives"] == 12
    printed = json.loads(capsys.readouterr().out)
    assert printed["out"] == str(out) and "red_light_recall" in printed


@pytest.mark.parametrize("args, problem", [
    (["--negatives", "x"], "--negatives"),
    (["--pixel-steps", "0"], "--pixel-steps"),
    (["--pos-weight", "-1"], "--pos-weight"),
    (["--out", "lamps.pt"], ".safetensors"),
])
def test_cli_bad_input_is_named_and_nothing_is_written(lamp_set: Path, tmp_path: Path, capsys, args, problem) -> None:
    out = str(tmp_path / "lamps.safetensors")
    base = {"--data": str(lamp_set), "--out": out}
    for flag, value in zip(args[::2], args[1::2]):
        base[flag] = value
    assert main([x for kv in base.items() for x in kv] + ["--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and problem in err and len(err.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


def test_cli_needs_training_red_lights_and_town05(tmp_path: Path, capsys) -> None:
    _write_route(tmp_path / "only05", "town05_1WN_route0", 4, 0)
    assert main(["--data", str(tmp_path / "only05"), "--out", str(tmp_path / "x.safetensors"), "--quiet"]) == 2
    assert "no training frame" in capsys.readouterr().err
    _write_route(tmp_path / "no05", "town02_1WN_route0", 4, 0)
    assert main(["--data", str(tmp_path / "no05"), "--out", str(tmp_path / "x.safetensors"), "--quiet"]) == 2
    assert "no town05 recordings" in capsys.readouterr().err


def test_training_is_reproducible_bit_for_bit() -> None:
    from agents.letfuser.lamp_detector import LampDetectorConfig

    rng = np.random.default_rng(0)
    pairs = [_strip(rng, "red" if k % 2 else "green", 20 + 8 * k, 3, 32, 128) for k in range(8)]
    rgbs = np.stack([rgb.transpose(2, 0, 1) for rgb, _ in pairs])
    targets = np.stack([lamp_targets(sem, rgb) for rgb, sem in pairs])
    labels = np.arange(8) % 2
    cfg = LampDetectorConfig(width=4, hidden=4, pool=4, strip_height=32, strip_width=128)
    runs = [train_lamp_detector(rgbs, targets, labels, pixel_steps=5, head_epochs=3, batch=4, quiet=True,
                                config=cfg, crop=(32, 64), seed=7)[0].state_dict() for _ in range(2)]
    assert all(torch.equal(runs[0][k], runs[1][k]) for k in runs[0])
