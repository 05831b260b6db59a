"""Recordings shared by the collection and training tests: the expert's drives of smoke route 2
in 1WN, made once per test run (each is about 15-30 s on an idle machine)."""
from __future__ import annotations

import multiprocessing as mp
from dataclasses import dataclass
from pathlib import Path

import pytest

from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.training.collection import CollectJob, collect_route

SMOKE_ROUTE = 2  #: the smoke route recorded (a short town05 route with a turn)
NOISE_SHARE = 0.2  #: the noisy recording's share of ticks under a steering burst [-]


@dataclass(frozen=True)
class Recording:
    """One recorded drive: the job, its folder, the frames saved and collect_route's status."""

    job: CollectJob
    folder: Path
    frames: int
    status: str


@pytest.fixture(scope="session")
def smoke_recordings(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Recording]:
    """{'clean': the expert's clean recording, 'noisy': the same route under steering noise}.

    The two drives run in two processes side by side (the suite itself runs in one, so the
    second of CI's two cores is otherwise idle); the folders are the tests' to read, not to change."""
    jobs = {
        "clean": CollectJob(str(ROUTES_DIR / "smoke.xml"), SMOKE_ROUTE, "1WN", str(tmp_path_factory.mktemp("clean")),
                            0),
        "noisy": CollectJob(str(ROUTES_DIR / "smoke.xml"), SMOKE_ROUTE, "1WN", str(tmp_path_factory.mktemp("noisy")),
                            0, noise=NOISE_SHARE),
    }
    with mp.get_context("fork").Pool(len(jobs)) as pool:
        out = pool.map(collect_route, list(jobs.values()), chunksize=1)
    return {name: Recording(job, Path(folder), n, status)
            for (name, job), (folder, n, status) in zip(jobs.items(), out)}
