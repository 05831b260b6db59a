"""Where route jobs run: supervised local processes (``local``) or Ray tasks (``ray``).

:func:`run_jobs` is the one entry point. Whatever the backend, the results file is
written by this process alone, atomically after every route, with the records committed
in job order (a record waits for the routes before it), so the file equals a
``--workers 1`` run's record for record (wall-clock fields aside) and a run that stops
(invalid sensors, a simulator crash) stops at the same route. Each backend yields
``(index, outcome)`` pairs and calls ``progress(index, rc, sim_s)``; every route runs in a
supervised worker process (:mod:`letfuser_bench.backends.supervisor`).
"""
from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from typing import Any

from letfuser_bench.backends.options import BACKENDS, AgentRef, BackendError, BackendOptions, check_address
from letfuser_bench.backends.progress import ProgressBoard
from letfuser_bench.evaluator import RouteJob, RouteOutcome

__all__ = ["BACKENDS", "AgentRef", "BackendError", "BackendOptions", "check_address", "prepare", "run_jobs"]


def prepare(options: BackendOptions) -> None:
    """Make sure ``options`` can run before anything is written: Ray importable and its cluster
    reached (the connection is kept for :func:`run_jobs`). BackendError says what is wrong."""
    if options.kind not in BACKENDS:
        raise BackendError(f"--backend {options.kind!r}: valid backends are {', '.join(BACKENDS)}")
    if options.kind == "ray":
        from letfuser_bench.backends.ray_backend import connect

        connect(options)


def _outcomes(options: BackendOptions, jobs: Sequence[RouteJob], agent: AgentRef,
              progress: Callable[[int, float, float], None]) -> Iterator[tuple[int, RouteOutcome]]:
    if options.kind == "ray":
        from letfuser_bench.backends.ray_backend import ray_outcomes

        return ray_outcomes(jobs, agent, options, progress)
    from letfuser_bench.backends.local import local_outcomes

    return local_outcomes(jobs, agent, options.workers, progress, options.shared_model)


def run_jobs(jobs: list[RouteJob], agent_cls: type, spec: str, results: Any, workers: int = 1, quiet: bool = False,
             on_outcome: Callable[[RouteOutcome], None] | None = None,
             backend: BackendOptions | None = None) -> bool:
    """Run ``jobs`` on ``backend`` (default: ``workers`` local processes), adding each record to
    ``results`` in job order (and handing each outcome to ``on_outcome``, if given, after it is
    saved). Returns True if the run was stopped (invalid sensors: Rejected; simulator crash:
    Crashed)."""
    options = backend if backend is not None else BackendOptions("local", workers)
    board = ProgressBoard(jobs, quiet)
    order = [j.index for j in jobs]
    waiting: dict[int, RouteOutcome] = {}
    committed = 0
    source = _outcomes(options, jobs, AgentRef(agent_cls, spec), board.progress)
    try:
        for index, outcome in source:
            board.finished(index, outcome.record, outcome.sim_time)
            waiting[index] = outcome
            while committed < len(order) and order[committed] in waiting:
                ready = waiting.pop(order[committed])
                committed += 1
                if ready.sensors and not results.data.get("sensors"):
                    from letfuser_bench.sensor_limits import sensor_icons

                    results.set_sensors(sensor_icons(ready.sensors))
                results.add_record(ready.record)
                if on_outcome is not None:
                    on_outcome(ready)
                if ready.stop_run:
                    return True
        return False
    finally:
        source.close()
        board.close()
