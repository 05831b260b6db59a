"""route_generation --from-results: a finished expert 1WN run of a shipped set is recorded as its
verification (the same drives as --verify-only), and anything else is refused with one line."""
from __future__ import annotations

import json
import shutil

import pytest

from letfuser_bench import route_generation as rg
from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.scoring.statistics import STATUS_COMPLETED


def _results(tmp_path, statuses=(STATUS_COMPLETED,) * 3, **identity) -> str:
    ident = {"agent": "letfuser_bench.agents.expert:ExpertAgent", "scenario": "1WN", "seed": 0, "repetitions": 1,
             "ruleset": "lb1", "shard": "", "route_file_sha256": rg.file_digest(ROUTES_DIR / "smoke.xml")}
    ident.update(identity)
    records = [{"index": k, "status": st, "scores": {"score_route": 100.0 if st == STATUS_COMPLETED else 42.0}}
               for k, st in enumerate(statuses)]
    path = tmp_path / "run.json"
    path.write_text(json.dumps({"_letfuser_bench": {"identity": ident}, "_checkpoint": {"records": records}}))
    return str(path)


@pytest.fixture
def out(tmp_path):
    d = tmp_path / "routes"
    d.mkdir()
    shutil.copy(ROUTES_DIR / "smoke.xml", d / "smoke.xml")
    return d


def test_a_finished_expert_run_is_recorded_for_its_set(tmp_path, out) -> None:
    assert rg.main(["--out", str(out), "--from-results", _results(tmp_path)]) == 0
    rec = json.loads((out / rg.VERIFIED_FILE).read_text())["smoke.xml"]
    assert rec["sha256"] == rg.file_digest(out / "smoke.xml") and rec["scenario"] == "1WN" and rec["seed"] == 0
    assert rec["routes"] == {str(k): {"status": STATUS_COMPLETED, "route_completion": 100.0} for k in range(3)}


def test_a_failed_route_is_recorded_and_the_exit_status_is_1(tmp_path, out, capsys) -> None:
    path = _results(tmp_path, (STATUS_COMPLETED, "Failed - Agent got blocked", STATUS_COMPLETED))
    assert rg.main(["--out", str(out), "--from-results", path]) == 1
    rec = json.loads((out / rg.VERIFIED_FILE).read_text())["smoke.xml"]["routes"]["1"]
    assert rec == {"status": "Failed - Agent got blocked", "route_completion": 42.0}
    assert "smoke.xml" in capsys.readouterr().err


@pytest.mark.parametrize("identity, says", [
    ({"agent": "letfuser_bench.agents.baselines:ConstantAgent"}, "agent"),
    ({"scenario": "1WA"}, "scenario"),
    ({"seed": 3}, "seed"),
    ({"route_file_sha256": "0" * 64}, "none of the sets"),
])
def test_other_runs_are_refused_with_one_line_and_exit_2(tmp_path, out, capsys, identity, says) -> None:
    assert rg.main(["--out", str(out), "--from-results", _results(tmp_path, **identity)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and says in err and "\n" not in err
    assert not (out / rg.VERIFIED_FILE).exists()


def test_an_unfinished_run_is_refused(tmp_path, out, capsys) -> None:
    assert rg.main(["--out", str(out), "--from-results", _results(tmp_path, (STATUS_COMPLETED,) * 2)]) == 2
    assert "finish the run" in capsys.readouterr().err
