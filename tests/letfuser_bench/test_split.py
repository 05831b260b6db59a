"""The honest split: no evaluation route (start–end pair) or evaluation seed reaches training or validation data."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from letfuser_bench import route_generation as rg
from letfuser_bench.collect import jobs, main, parse_args
from letfuser_bench.evaluator import route_seed
from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.routes import write_route_file
from letfuser_bench.training.collection import SCENARIO_STREAM
from letfuser_bench.training.split import (
    EVALUATION_FILES,
    SAME_ROUTE_M,
    VALIDATION_SEED,
    endpoints,
    evaluation_endpoints,
    evaluation_matches,
    evaluation_reset_seeds,
    folder_split,
    route_file_split,
    split_folders,
)

VAL = ROUTES_DIR / "town05_val.xml"


def test_validation_routes_start_and_end_apart_from_every_evaluation_route() -> None:
    ids, val = endpoints(VAL)
    assert len(ids) == 12
    _, ev = evaluation_endpoints()
    assert len(ev) == 32 + 10 + 3
    starts = np.linalg.norm(val[:, None, 0] - ev[None, :, 0], axis=2)
    ends = np.linalg.norm(val[:, None, 1] - ev[None, :, 1], axis=2)
    assert starts.min() >= rg.APART_M and ends.min() >= rg.APART_M
    assert rg.APART_M > SAME_ROUTE_M and evaluation_matches(val, "town05") == []
    assert route_file_split(VAL)[0] == "val"
    assert rg.SETS[-1].apart_from == EVALUATION_FILES and rg.SETS[-1].seed not in {s.seed for s in rg.SETS[:-1]}


def test_an_evaluation_route_is_found_under_any_file_name(tmp_path: Path) -> None:
    routes = rg._routes_of_file(ROUTES_DIR / "town05_short.xml")
    copy = tmp_path / "my_routes.xml"
    write_route_file(copy, [("7", r[1], r[2], r[3], r[4]) for r in routes[5:6]])
    split, why = route_file_split(copy)
    assert split == "eval" and "town05_short.xml route 5" in why
    for name in EVALUATION_FILES:
        assert route_file_split(ROUTES_DIR / name)[0] == "eval"
    assert route_file_split(ROUTES_DIR / "train_town02.xml")[0] == "train"


@pytest.mark.parametrize("routes", ["short", "long", "smoke", "town05_short"])
def test_collect_refuses_evaluation_route_sets_for_training_or_validation(tmp_path: Path, capsys, routes: str) -> None:
    out = tmp_path / "data"
    assert main(["--routes", routes, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "evaluation route set" in err[0] and "--for-evaluation-analysis" in err[0]
    assert not out.exists()


def test_collect_refuses_a_file_holding_an_evaluation_route(tmp_path: Path, capsys) -> None:
    routes = rg._routes_of_file(ROUTES_DIR / "town05_long.xml")
    copy = tmp_path / "mine.xml"
    write_route_file(copy, [routes[2]])
    assert main(["--routes", str(copy), "--out", str(tmp_path / "data")]) == 2
    assert "town05_long.xml route" in capsys.readouterr().err


def test_evaluation_analysis_is_marked_eval_and_keeps_the_evaluation_seed(tmp_path: Path) -> None:
    todo = jobs(parse_args(["--routes", "short", "--out", str(tmp_path), "--max-routes", "2",
                            "--for-evaluation-analysis"]))
    assert {j.split for j in todo} == {"eval"} and {j.seed for j in todo} == {0}


def test_collected_town05_data_is_validation_with_its_own_seed(tmp_path: Path) -> None:
    """``--towns town05`` records the validation set, never with a seed the evaluation draws."""
    val_jobs = jobs(parse_args(["--towns", "town05", "--out", str(tmp_path)]))
    assert {Path(j.route_file).name for j in val_jobs} == {"town05_val.xml"}
    assert {j.split for j in val_jobs} == {"val"} and {j.seed for j in val_jobs} == {VALIDATION_SEED}
    reseeded = jobs(parse_args(["--routes", "town05_val", "--out", str(tmp_path), "--seed", "2"]))
    assert {j.seed for j in reseeded} == {VALIDATION_SEED + 2}
    evaluation = evaluation_reset_seeds()
    for j in val_jobs + reseeded:
        assert route_seed(j.seed, j.route_index, SCENARIO_STREAM[j.scenario]) not in evaluation
    train_jobs = jobs(parse_args(["--towns", "train", "--out", str(tmp_path), "--max-routes", "1"]))
    assert {j.split for j in train_jobs} == {"train"} and {j.seed for j in train_jobs} == {0}
    assert all("town05" not in Path(j.route_file).name for j in train_jobs)


def test_dagger_drives_never_use_an_evaluation_seed() -> None:
    from letfuser_bench.training.dagger_frames import dagger_seed

    evaluation = evaluation_reset_seeds()
    drawn = {dagger_seed(s, r, i, sc) for s in range(3) for r in range(1, 7) for i in range(40)
             for sc in ("1WN", "1WA")}
    assert len(drawn) == 3 * 6 * 40 * 2 and not drawn & evaluation
    assert VALIDATION_SEED != 0  # the closed-loop validation's run seed (python -m letfuser_bench.run --seed)


def _folder(root: Path, name: str, done: dict, frames: int = 5) -> Path:
    """A route folder of measurements only (the loader reads no image before an item is asked for)."""
    d = root / name
    (d / "measurements").mkdir(parents=True)
    for k in range(frames):
        m = {"x": float(k), "y": 0.0, "theta": 0.0, "speed": 2.0, "x_command": 20.0, "y_command": 0.0}
        (d / "measurements" / f"{k:04d}.json").write_text(json.dumps(m))
    (d / "done").write_text(json.dumps({"status": "completed", **done}))
    return d


def test_the_trainer_validates_on_validation_folders_and_never_reads_evaluation_ones(tmp_path: Path) -> None:
    from letfuser_bench.training.options import TrainOptions
    from letfuser_bench.training.trainer import _datasets

    train = _folder(tmp_path, "town02_1WN_route0", {"split": "train", "route_set": "train_town02.xml"})
    val = _folder(tmp_path, "town05_1WN_route1_s31", {"split": "val", "route_set": "town05_val.xml"})
    legacy = _folder(tmp_path, "town05_1WN_route2", {})  # an old data set's town05 folder: town05_short
    relabelled = _folder(tmp_path, "town05_1WN_route3", {"split": "train", "route_set": "town05_short.xml"})
    analysis = _folder(tmp_path, "town05_1WA_route4", {"split": "eval", "route_set": "town05_long.xml"})
    split = split_folders(tmp_path)
    assert (split.train, split.val, split.val_source) == ([train], [val], "validation routes")
    assert sorted(split.eval) == sorted([legacy, relabelled, analysis])
    train_set, val_set = _datasets(TrainOptions(config="lite", data=str(tmp_path), quiet=True),
                                   np.random.default_rng(0))
    assert {d for d, _, _ in train_set.items} == {train} and {d for d, _, _ in val_set.items} == {val}


def test_an_old_data_set_still_loads_and_validates_on_held_out_training_routes(tmp_path: Path, capsys) -> None:
    from letfuser_bench.training.options import TrainOptions
    from letfuser_bench.training.trainer import _datasets

    old = [_folder(tmp_path, f"town0{t}_1WN_route{k}", {}) for t in (1, 2) for k in range(6)]
    _folder(tmp_path, "town05_1WN_route0", {})
    split = split_folders(tmp_path)
    assert split.val == old[-1:] and split.train == old[:-1] and split.val_source == "held-out training routes"
    train_set, val_set = _datasets(TrainOptions(config="lite", data=str(tmp_path)), np.random.default_rng(0))
    assert {d for d, _, _ in val_set.items} == {old[-1]}
    assert "no validation routes" in capsys.readouterr().err


def test_an_unknown_split_is_named(tmp_path: Path) -> None:
    d = _folder(tmp_path, "town02_1WN_route0", {"split": "test"})
    with pytest.raises(ValueError, match="unknown split 'test'"):
        folder_split(d)
