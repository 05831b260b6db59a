"""The local backend: route jobs in ``workers`` supervised processes on this machine."""
from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence

from letfuser_bench.backends.inference import InferenceServer
from letfuser_bench.backends.options import AgentRef
from letfuser_bench.backends.supervisor import ProgressFn, Supervisor
from letfuser_bench.evaluator import RouteJob, RouteOutcome

__all__ = ["local_outcomes"]


def local_outcomes(jobs: Sequence[RouteJob], agent: AgentRef, workers: int,
                   progress: ProgressFn | None = None, shared_model: str = "off") -> Iterator[tuple[int, RouteOutcome]]:
    """``(index, outcome)`` of every job as it finishes; every worker is stopped at the end,
    also when the iterator is closed early or an exception (Ctrl-C) passes through it. With
    ``shared_model`` ``exact`` or ``batched`` the workers' agents share one inference server
    (:mod:`letfuser_bench.backends.inference`), started before the first worker."""
    with contextlib.ExitStack() as stack:
        if shared_model != "off":
            stack.enter_context(InferenceServer(shared_model))
        supervisor = Supervisor(agent, min(max(1, workers), max(1, len(jobs))))
        try:
            yield from supervisor.run(jobs, progress)
        finally:
            supervisor.close()
