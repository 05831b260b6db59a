"""compare: two results files paired route by route, B − A with its uncertainty."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from letfuser_bench.compare import BadInput, compare_files
from letfuser_bench.results import ResultsFile, RunIdentity
from letfuser_bench.scoring.statistics import InfractionEvent, build_route_record
from letfuser_bench.scoring.statistics import InfractionType as T

IDENTITY = RunIdentity(route_set="town05_short", route_file_sha256="ab" * 32, scenario="1WN",
                       agent="letfuser_bench.agents.baselines:StillAgent", seed=0, repetitions=1)


def _write(path: Path, route_rc: list[tuple[str, float, int]], identity: RunIdentity = IDENTITY) -> Path:
    """A results file with one completed-or-not record per (route id, RC [%], vehicle collisions)."""
    rf = ResultsFile.create(path, identity, total_routes=len(route_rc))
    for i, (rid, rc, hits) in enumerate(route_rc):
        events = [InfractionEvent(T.COLLISION_VEHICLE, "hit")] * hits
        rf.add_record(build_route_record(index=i, route_id=rid, status="Completed" if rc == 100 else
                                         "Failed - Agent timed out", route_completion=rc, events=events,
                                         route_length_m=100.0, duration_game_s=5.0, duration_system_s=1.0))
    return path


def test_pairs_by_route_id_and_gives_the_paired_difference(tmp_path: Path) -> None:
    a = _write(tmp_path / "a.json", [("R0", 100.0, 0), ("R1", 50.0, 0), ("R2", 100.0, 1)])
    # B is a subset run in another order: R2 then R1, no R0
    b = _write(tmp_path / "b.json", [("R2", 100.0, 0), ("R1", 80.0, 0)],
               dataclasses.replace(IDENTITY, route_set="town05_short[1-2]"))
    cmp = compare_files(str(a), str(b))
    assert [p.route_id for p in cmp.pairs] == ["RouteScenario_R1", "RouteScenario_R2"]
    # R1: 50 -> 80 (no infraction); R2: 100 * 0.6 (one vehicle collision) -> 100
    assert [(p.ds_a, p.ds_b) for p in cmp.pairs] == [pytest.approx((50.0, 80.0)), pytest.approx((60.0, 100.0))]
    assert cmp.mean_diff == pytest.approx(35.0)
    assert cmp.std_error == pytest.approx(5.0)  # diffs 30 and 40: std 7.07, / sqrt(2)
    assert 30.0 <= cmp.interval[0] <= cmp.interval[1] <= 40.0
    assert (cmp.b_better, cmp.b_worse) == (2, 0)
    assert cmp.only_a == ["RouteScenario_R0#0"] and cmp.only_b == []
    assert compare_files(str(a), str(b)) == cmp, "the bootstrap is seeded"


def test_repetitions_pair_with_repetitions(tmp_path: Path) -> None:
    a = _write(tmp_path / "a.json", [("R0", 100.0, 0), ("R0", 40.0, 0)])
    b = _write(tmp_path / "b.json", [("R0", 100.0, 0), ("R0", 60.0, 0)])
    cmp = compare_files(str(a), str(b))
    assert [(p.repetition, p.ds_b - p.ds_a) for p in cmp.pairs] == [(0, 0.0), (1, pytest.approx(20.0))]


def test_different_route_files_or_nothing_in_common_are_refused(tmp_path: Path) -> None:
    a = _write(tmp_path / "a.json", [("R0", 100.0, 0)])
    other = _write(tmp_path / "o.json", [("R0", 100.0, 0)], dataclasses.replace(IDENTITY, route_file_sha256="cd" * 32))
    with pytest.raises(BadInput, match="different route files"):
        compare_files(str(a), str(other))
    disjoint = _write(tmp_path / "d.json", [("R9", 100.0, 0)])
    with pytest.raises(BadInput, match="no route in common"):
        compare_files(str(a), str(disjoint))


def test_cli_prints_the_table_and_exits_2_on_a_bad_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from letfuser_bench.compare import main

    a = _write(tmp_path / "a.json", [("R0", 100.0, 0), ("R1", 50.0, 0)])
    b = _write(tmp_path / "b.json", [("R0", 100.0, 1), ("R1", 50.0, 0)])
    assert main([str(a), str(b)]) == 0
    out = capsys.readouterr().out
    assert "R0" in out and "-40.0" in out and "DS B - A: -20.0" in out
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    assert main([str(a), str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.json" in err


def test_a_hand_edited_file_is_refused(tmp_path: Path) -> None:
    import json

    a = _write(tmp_path / "a.json", [("R0", 100.0, 0), ("R1", 50.0, 0)])
    b = _write(tmp_path / "b.json", [("R0", 100.0, 0), ("R1", 50.0, 0)])
    data = json.loads(b.read_text())
    data["_checkpoint"]["records"][1]["scores"]["score_composed"] = 1e9
    b.write_text(json.dumps(data))
    with pytest.raises(BadInput, match="record #1"):
        compare_files(str(a), str(b))
