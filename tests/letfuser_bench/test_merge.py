"""merge: the shards of one run joined into the file a single run writes; foreign,
overlapping and incomplete shards refused with one line each."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from letfuser_bench.merge import MergeError, main, merge_files
from letfuser_bench.results import ResultsFile, RunIdentity
from letfuser_bench.scoring.statistics import InfractionEvent, build_route_record
from letfuser_bench.scoring.statistics import InfractionType as T

WHOLE = RunIdentity(route_set="town05_short", route_file_sha256="ab" * 32, scenario="1WN",
                    agent="letfuser_bench.agents.baselines:BlindAgent", seed=0, repetitions=1)
RUNS = [("0", 100.0, 0), ("1", 50.0, 1), ("2", 100.0, 2), ("3", 30.0, 0), ("4", 100.0, 0)]


def _record(index: int, rid: str, rc: float, hits: int) -> dict:
    return build_route_record(index=index, route_id=rid, status="Completed" if rc == 100 else
                              "Failed - Agent timed out", route_completion=rc,
                              events=[InfractionEvent(T.COLLISION_VEHICLE, "hit")] * hits, route_length_m=100.0,
                              duration_game_s=5.0, duration_system_s=1.0)


def _whole(path: Path) -> Path:
    rf = ResultsFile.create(path, WHOLE, len(RUNS))
    rf.set_sensors(["carla_camera"])
    for i, run in enumerate(RUNS):
        rf.add_record(_record(i, *run))
    rf.finish()
    return path


def _shard(path: Path, k: int, n: int, identity: RunIdentity = WHOLE, drop: int = 0) -> Path:
    mine = list(range(len(RUNS)))[k::n]
    rf = ResultsFile.create(path, dataclasses.replace(identity, shard=f"{k}/{n}"), len(mine), run_indices=mine)
    rf.set_sensors(["carla_camera"])
    for local, index in enumerate(mine[:len(mine) - drop]):
        rf.add_record(_record(local, *RUNS[index]))
    rf.finish()
    return path


def _same(a: Path, b: Path) -> bool:
    def strip(data: dict) -> dict:
        for r in data["_checkpoint"]["records"] + [data["_checkpoint"]["global_record"]]:
            r.get("meta", {}).pop("duration_system", None)
        return data
    return strip(json.loads(a.read_text())) == strip(json.loads(b.read_text()))


def test_shards_join_into_the_single_run_file(tmp_path: Path) -> None:
    parts = [_shard(tmp_path / f"p{k}.json", k, 3) for k in (2, 0, 1)]
    merge_files(parts, tmp_path / "joined.json")
    assert _same(tmp_path / "joined.json", _whole(tmp_path / "whole.json"))
    ResultsFile.load(tmp_path / "joined.json").verify()


@pytest.mark.parametrize("case, needle", [
    ("foreign", "from another run"),
    ("overlap", "comes twice"),
    ("incomplete", "incomplete"),
    ("missing", "are missing"),
    ("mixed_n", "is a shard of 3"),
    ("whole", "not a shard"),
])
def test_bad_shards_are_refused_with_one_line(case: str, needle: str, tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    parts = [_shard(tmp_path / "p0.json", 0, 3), _shard(tmp_path / "p1.json", 1, 3)]
    third = {
        "foreign": lambda: _shard(tmp_path / "p2.json", 2, 3, dataclasses.replace(WHOLE, seed=1)),
        "overlap": lambda: _shard(tmp_path / "p2.json", 1, 3),
        "incomplete": lambda: _shard(tmp_path / "p2.json", 2, 3, drop=1),
        "missing": lambda: None,
        "mixed_n": lambda: _shard(tmp_path / "p2.json", 1, 2),
        "whole": lambda: _whole(tmp_path / "p2.json"),
    }[case]()
    if third is not None:
        parts.append(third)
    out = tmp_path / "joined.json"
    with pytest.raises(MergeError, match=needle):
        merge_files(parts, out)
    assert main([*map(str, parts), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err
    assert not out.exists() and not list(tmp_path.glob(".joined.json*"))


def test_an_existing_output_needs_overwrite(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    parts = [str(_shard(tmp_path / f"p{k}.json", k, 2)) for k in (0, 1)]
    out = tmp_path / "joined.json"
    out.write_text("{}")
    assert main([*parts, "-o", str(out)]) == 2 and "--overwrite" in capsys.readouterr().err
    assert main([*parts, "-o", str(out), "--overwrite"]) == 0
    assert _same(out, _whole(tmp_path / "whole.json"))
