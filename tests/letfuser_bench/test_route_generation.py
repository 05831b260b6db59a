"""The shipped route sets: reproducible from their seeds, and completed by the expert in 1WN."""
from __future__ import annotations

import json

import numpy as np
import pytest

from letfuser_bench import route_generation as rg
from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.routes import RouteDefinition, parse_route_file, plan
from letfuser_bench.scoring.statistics import STATUS_COMPLETED


def _verification() -> dict:
    return json.loads((ROUTES_DIR / rg.VERIFIED_FILE).read_text())


def test_every_shipped_route_file_is_verified_as_it_is() -> None:
    """Each shipped XML has an expert 1WN record tied to its exact bytes, covering every route."""
    record = _verification()
    shipped = sorted(p.name for p in ROUTES_DIR.glob("*.xml"))
    assert shipped == sorted(spec.file for spec in rg.SETS)
    for name in shipped:
        assert name in record, f"{name} was never verified: python -m letfuser_bench.route_generation --verify-only"
        entry = record[name]
        assert entry["sha256"] == rg.file_digest(ROUTES_DIR / name), f"{name} changed after its verification"
        ids = [d.id for d in parse_route_file(ROUTES_DIR / name)]
        assert sorted(entry["routes"]) == sorted(ids)
        bad = {k: v for k, v in entry["routes"].items() if v["status"] != STATUS_COMPLETED}
        assert not bad, f"{name}: the expert did not complete {bad}"


TRAINING_FILES = [s.file for s in rg.SETS if s.file.startswith("train_")]
#: processes driving the spot checks side by side: the suite runs in one process, so on the two
#: cores CI has the second one is otherwise idle (each drive is 12-37 s on an idle machine)
SPOT_CHECK_WORKERS = 2


def _shortest(name: str) -> tuple[tuple, int]:
    """The shortest route (along the lanes) of a shipped training file, and its slot in the file."""
    routes = rg._routes_of_file(ROUTES_DIR / name)
    lengths = [plan(RouteDefinition(r[0], r[1], r[2], r[3], ())).dense.length for r in routes]
    slot = int(np.argmin(lengths))
    return routes[slot], slot


@pytest.fixture(scope="module")
def shortest_training_drives() -> dict[str, tuple[str, str, float]]:
    """The expert's 1WN drive of each training file's shortest route, all files' drives in
    :data:`SPOT_CHECK_WORKERS` processes: {file: (route id, status, route completion [%])}."""
    import multiprocessing as mp

    picks = {name: _shortest(name) for name in TRAINING_FILES}
    with mp.get_context("fork").Pool(SPOT_CHECK_WORKERS, maxtasksperchild=1) as pool:
        out = pool.starmap(rg.expert_status, list(picks.values()), chunksize=1)
    return {name: (route[0], status, rc) for (name, (route, _)), (_, status, rc) in zip(picks.items(), out)}


@pytest.mark.parametrize("name", TRAINING_FILES)
def test_shortest_training_route_is_still_completed_by_the_expert(
        name: str, shortest_training_drives: dict[str, tuple[str, str, float]]) -> None:
    """A live spot check that the record still holds with today's simulator and expert."""
    route_id, status, rc = shortest_training_drives[name]
    assert status == STATUS_COMPLETED and rc == 100.0
    assert _verification()[name]["routes"][route_id]["status"] == status


def test_generation_without_verification_reproduces_the_shipped_smoke_set(tmp_path) -> None:
    assert rg.main(["--out", str(tmp_path), "--only", "smoke.xml", "--workers", "0"]) == 0
    assert (tmp_path / "smoke.xml").read_bytes() == (ROUTES_DIR / "smoke.xml").read_bytes()


def test_verified_generation_replaces_a_failed_route_in_its_slot(monkeypatch) -> None:
    """Routes the expert completes keep their slot; a failed one is redrawn from the same stream,
    whatever the number of workers."""
    spec = rg.RouteSetSpec("toy.xml", "town05", 4, (70.0, 150.0), (1, 1), 0.0, (1, 1), 3005)
    plain, _ = rg.generate_set(spec)
    calls = []

    def fake_status(route, slot):
        calls.append(slot)
        failing = slot == 2 and np.array_equal(route[2], plain[2][2])
        return slot, "Failed - Agent got blocked" if failing else STATUS_COMPLETED, 50.0 if failing else 100.0

    monkeypatch.setattr(rg, "expert_status", fake_status)
    routes, results = rg.generate_set(spec, verify_workers=1)
    assert [r[0] for r in routes] == ["0", "1", "2", "3"]
    for k in (0, 1, 3):
        np.testing.assert_array_equal(routes[k][2], plain[k][2])
    fifth = rg.generate_set(rg.RouteSetSpec("toy.xml", "town05", 5, (70.0, 150.0), (1, 1), 0.0, (1, 1), 3005))[0][4]
    np.testing.assert_array_equal(routes[2][2], fifth[2])  # the next candidate of the same stream
    assert all(st == STATUS_COMPLETED for st, _ in results.values())
    assert calls == [0, 1, 2, 3, 2]


def test_bad_arguments_exit_2(capsys, tmp_path) -> None:
    assert rg.main(["--out", str(tmp_path), "--only", "nope.xml"]) == 2
    assert "nope.xml" in capsys.readouterr().err
    assert rg.main(["--out", str(tmp_path), "--workers", "-1"]) == 2
    assert rg.main(["--out", str(tmp_path), "--verify-only", "--workers", "0"]) == 2
    assert not list(tmp_path.iterdir())
