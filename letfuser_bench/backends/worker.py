"""A route worker: one process that runs route jobs for its supervisor, one at a time.

Message protocol, over one duplex pipe per worker (each message a tuple, pickled):

parent → worker
    ``RouteJob``        run this route (the worker answers with progress, then ``done``)
    ``None``            stop: the worker exits
worker → parent
    ``("progress", index, rc, sim_s)``   every simulated second (the drive loop's 20 ticks): route completion so far
                                          [%] and simulated time [s] of job ``index``
    ``("done", index, outcome, retire)``  the job's :class:`~letfuser_bench.evaluator.RouteOutcome`;
                                          ``retire``: agent code still runs (a
                                          ``run_step`` past the agent timeout, in its thread),
                                          so the parent must replace this worker
    ``("error", index, text)``           the harness itself raised (a bug): the traceback

Beside the pipe, a :class:`~letfuser_bench.backends.guard.SharedPhase` tells the parent, at
any moment and even after a crash, whose code runs (harness, agent setup, agent drive) and
since when. The worker ignores SIGINT (a user's Ctrl-C is the parent's to handle) and, on
Linux, is killed with SIGKILL when its parent dies (``PR_SET_PDEATHSIG``): no worker
outlives its supervisor.
"""
from __future__ import annotations

import ctypes
import os
import signal
import sys
import traceback
from typing import Any

from letfuser_bench.backends.guard import SharedPhase, guard_agent_class
from letfuser_bench.evaluator import run_route

__all__ = ["worker_main", "die_with_parent", "run_route"]  # run_route: looked up per job (tests patch it)



def die_with_parent(parent_pid: int) -> None:
    """Linux: ask the kernel to SIGKILL this process when its parent dies; exit at once if the
    parent is already gone. Elsewhere nothing (multiprocessing's daemon flag still applies)."""
    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    if os.getppid() != parent_pid:
        os._exit(1)


def worker_main(conn: Any, phase: SharedPhase, agent: Any, parent_pid: int) -> None:
    """The worker's loop (the target of its process). ``agent`` is the agent class (fork) or its
    canonical spec (spawn, Ray), resolved here. Ends with ``os._exit``: a lingering agent thread
    must not hold the process."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(parent_pid)
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    this = sys.modules[__name__]  # run_route looked up per job (tests patch it)

    if isinstance(agent, str):
        from letfuser_bench.agent_loader import resolve_agent

        agent = resolve_agent(agent).cls
    cls = guard_agent_class(agent, phase)
    try:
        while True:
            job = conn.recv()
            if job is None:
                break
            phase.begin_job(job.index)

            def progress(rc: float, index: int = job.index) -> None:
                conn.send(("progress", index, float(rc), phase.sim_time))

            try:
                outcome = this.run_route(job, cls, progress)
            except BaseException:  # noqa: BLE001 - the harness failed: the parent reports it
                conn.send(("error", job.index, traceback.format_exc()))
                break
            phase.end_job()
            retire = phase.active_calls > 0  # a run_step past the agent timeout still runs
            conn.send(("done", job.index, outcome, retire))
            if retire:
                break
    except (EOFError, OSError):  # the parent is gone
        pass
    finally:
        try:
            conn.close()
        finally:
            os._exit(0)

