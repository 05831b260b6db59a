"""Run route jobs in one process or in N worker processes.

Each route's result depends only on the run seed, its position in the route
file and its repetition: not on which other routes run (``RouteJob.seed_index``),
nor on how many workers share the cores (every route gets the same torch thread
count, ``evaluator.AGENT_TORCH_THREADS``). So the records are the same whatever
the number of workers; they are added to the results file (atomically) as they
arrive, keyed by index, so the file is
ordered by route and identical to a one-worker run (but for wall-clock
durations).
"""
from __future__ import annotations

import multiprocessing as mp
import sys
from typing import Any

from letfuser_bench.evaluator import RouteJob, RouteOutcome, run_route

__all__ = ["run_jobs"]


def _worker(args: tuple[RouteJob, str]) -> RouteOutcome:
    job, spec = args
    import os

    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    from letfuser_bench.agent_loader import resolve_agent

    cls = resolve_agent(spec).cls
    return run_route(job, cls)


def _progress_bar(total: int, quiet: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, unit="route", disable=quiet, file=sys.stderr, dynamic_ncols=True)


def run_jobs(jobs: list[RouteJob], agent_cls: type, spec: str, results, workers: int = 1, quiet: bool = False) -> bool:
    """Run ``jobs``, adding each record to ``results``. Returns True if the run was stopped
    (invalid sensors: Rejected; simulator crash: Crashed)."""
    bar = _progress_bar(len(jobs), quiet)
    stopped = False

    def take(outcome: RouteOutcome, job: RouteJob) -> bool:
        if outcome.sensors and not results.data.get("sensors"):
            from letfuser_bench.sensor_limits import sensor_icons

            results.set_sensors(sensor_icons(outcome.sensors))
        results.add_record(outcome.record)
        rec = outcome.record
        bar.set_postfix_str(f"route {job.route.id}: {rec['status']}, RC {rec['scores']['score_route']:.1f}")
        bar.update(1)
        return outcome.stop_run

    try:
        if workers <= 1 or len(jobs) <= 1:
            for job in jobs:
                bar.set_description(f"route {job.route.id}")

                def prog(rc: float, job=job) -> None:
                    bar.set_postfix_str(f"route {job.route.id}: RC {rc:.1f}")

                if take(run_route(job, agent_cls, prog), job):
                    stopped = True
                    break
        else:
            ctx = mp.get_context("fork") if sys.platform.startswith("linux") else mp.get_context("spawn")
            # every route pins torch's threads itself (evaluator.AGENT_TORCH_THREADS), so the
            # workers share the cores and a record does not depend on their number
            with ctx.Pool(processes=workers, maxtasksperchild=4) as pool:
                for job, outcome in zip(jobs, pool.imap(_worker, [(j, spec) for j in jobs])):
                    if take(outcome, job):
                        stopped = True
                        pool.terminate()
                        break
    finally:
        bar.close()
    return stopped
