"""The local supervisor: route jobs in worker processes it watches, kills and replaces.

Every route runs in a :mod:`route worker <letfuser_bench.backends.worker>` (also with one
worker), never in the supervising process, so that nothing an agent does can end,
hang or outlive the evaluation. The supervisor loop:

1. Hand each idle worker the next job; wait (``multiprocessing.connection.wait``, at most
   :data:`POLL_S`) on every busy worker's pipe and process sentinel.
2. Read every message a worker sent (progress, ``done``) before looking at its death, so a
   worker that finished its job and then died loses nothing.
3. A busy worker whose process ended without ``done`` died (``os._exit``, a native crash,
   the kernel's OOM kill). Its :class:`~letfuser_bench.backends.guard.SharedPhase` says
   whose code ran: the agent's setup → ``Failed - Agent couldn't be set up``; ``run_step``
   or another agent method → ``Failed - Agent crashed`` (the run goes on with a fresh
   worker); the harness (simulator) → ``Failed - Simulation crashed``, which stops the
   run as the leaderboard does (entry status ``Crashed``; the route stays pending).
4. A worker whose agent phase (setup or drive) has lasted longer than the job's agent timeout
   plus :data:`KILL_GRACE_S` is killed (SIGKILL) and its route recorded as in 3. The drive
   loop itself records a slow ``run_step`` at the timeout; the worker then reports that its
   agent thread lingers (``retire``) and is replaced, so no agent code survives its route.
5. Workers that stop are replaced by fresh ones; at the end (or on any exception, e.g. a
   user's Ctrl-C) every worker is stopped and joined, killed if it does not exit.

A record the supervisor writes for a dead or killed worker carries the route completion and
simulated time of the worker's last progress message (deterministic for a deterministic
fault) and no infraction (they died with the worker).
"""
from __future__ import annotations

import collections
import multiprocessing as mp
import multiprocessing.connection
import os
import signal
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from letfuser_bench.backends.guard import Phase, SharedPhase
from letfuser_bench.backends.worker import worker_main
from letfuser_bench.evaluator import RouteJob, RouteOutcome
from letfuser_bench.scoring.rules import get_ruleset
from letfuser_bench.scoring.statistics import Failure, build_route_record

__all__ = ["Supervisor", "WorkerFailure", "fault_outcome", "POLL_S", "KILL_GRACE_S", "STOP_WAIT_S"]

POLL_S = 0.2
"""Longest wait between two looks at the workers [s]."""
KILL_GRACE_S = 2.0
"""How long an agent phase may outlast the agent timeout before its worker is killed [s]."""
STOP_WAIT_S = 5.0
"""How long a stopped worker may take to exit before it is killed [s]."""

ProgressFn = Callable[[int, float, float], None]
"""``progress(index, rc [%], sim_time [s])``."""


class WorkerFailure(RuntimeError):
    """The harness raised inside a route worker (a bug, not an agent fault): its traceback."""


def _context() -> Any:
    return mp.get_context("fork") if sys.platform.startswith("linux") else mp.get_context("spawn")


def fault_outcome(job: RouteJob, failure: Failure, detail: str, rc: float = 0.0, sim_s: float = 0.0,
                  wall_s: float = 0.0) -> RouteOutcome:
    """The record of a route whose worker died or was stopped: ``failure``'s status, route
    completion ``rc`` [%] and simulated time ``sim_s`` [s] of the last progress message,
    ``detail`` in ``meta.agent_error`` (agent faults) or ``meta.error`` (simulator faults).
    A simulator fault stops the run (``stop_run``)."""
    rules = get_ruleset(job.ruleset)
    rec = build_route_record(index=job.index, route_id=job.route.id, status=failure.status, route_completion=rc,
                             events=[], route_length_m=job.route.dense.keypoint_length, duration_game_s=sim_s,
                             duration_system_s=wall_s, ruleset=rules, lane_length_m=job.route.dense.length)
    simulator = failure == Failure.SIMULATION_CRASHED
    rec["meta"]["error" if simulator else "agent_error"] = detail
    return RouteOutcome(rec, stop_run=simulator, error=detail, wall_time=wall_s, sim_time=sim_s)


def _exit_text(code: int | None) -> str:
    if code is None:
        return "still running"
    if code < 0:
        try:
            return f"killed by signal {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit status {code}"


@dataclass
class _Running:
    job: RouteJob
    started: float = field(default_factory=time.monotonic)
    rc: float = 0.0
    sim_s: float = 0.0


class _Worker:
    """One supervised route-worker process, its pipe and its shared phase."""

    def __init__(self, agent: Any) -> None:
        ctx = _context()
        self.phase = SharedPhase(ctx)
        self.conn, child = ctx.Pipe(duplex=True)
        target = agent if ctx.get_start_method() == "fork" else getattr(agent, "spec", agent)
        self.process = ctx.Process(target=worker_main, args=(child, self.phase, target, os.getpid()), daemon=True,
                                   name="route-worker")
        self.process.start()
        child.close()
        self.running: _Running | None = None

    def assign(self, job: RouteJob) -> None:
        self.running = _Running(job)
        self.conn.send(job)

    def kill(self) -> None:
        """SIGKILL and reap."""
        if self.process.is_alive():
            self.process.kill()
        self.process.join(STOP_WAIT_S)
        self.conn.close()

    def stop(self) -> None:
        """Ask to exit, wait :data:`STOP_WAIT_S`, then kill."""
        try:
            self.conn.send(None)
        except (OSError, ValueError):
            pass
        self.process.join(STOP_WAIT_S)
        self.kill()


class Supervisor:
    """Runs route jobs in up to ``slots`` supervised worker processes (module docstring).

    ``agent``: the agent class (inherited by forked workers) or an object with ``.cls`` and
    ``.spec`` (``agent_loader.ResolvedAgent``); spawned workers resolve ``.spec`` again.
    Workers persist between :meth:`run` calls (the Ray backend runs one job per call) until
    :meth:`close`.
    """

    def __init__(self, agent: Any, slots: int) -> None:
        self.agent = getattr(agent, "cls", agent) if _context().get_start_method() == "fork" else agent
        self.slots = max(1, int(slots))
        self._idle: list[_Worker] = []
        self._busy: list[_Worker] = []

    def _spawn(self) -> _Worker:
        return _Worker(self.agent)

    def run(self, jobs: Sequence[RouteJob], progress: ProgressFn | None = None) -> Iterator[tuple[int, RouteOutcome]]:
        """Yield ``(index, outcome)`` for every job, in the order they finish. Closing the
        iterator early (or an exception) kills the workers still busy; idle ones stay."""
        steps = self.steps(jobs, progress)
        try:
            for step in steps:
                if step is not None:
                    yield step
        finally:
            steps.close()  # its own finally kills the busy workers now, not when it is collected

    def steps(self, jobs: Sequence[RouteJob],
              progress: ProgressFn | None = None) -> Iterator[tuple[int, RouteOutcome] | None]:
        """:meth:`run`, yielding also ``None`` after every look at the workers that ended no job
        (at most :data:`POLL_S` apart), so that a caller can act between looks (the Ray task
        forwards progress then)."""
        todo = collections.deque(jobs)
        try:
            while todo or self._busy:
                while todo and len(self._busy) < self.slots:
                    worker = self._idle.pop() if self._idle else self._spawn()
                    if not worker.process.is_alive():
                        worker.kill()
                        continue
                    worker.assign(todo.popleft())
                    self._busy.append(worker)
                waits = [w.conn for w in self._busy] + [w.process.sentinel for w in self._busy]
                multiprocessing.connection.wait(waits, timeout=POLL_S)
                ended = False
                for worker in list(self._busy):
                    outcome = self._look(worker, progress)
                    if outcome is not None:
                        ended = True
                        yield outcome
                if not ended:
                    yield None
        finally:
            for worker in self._busy:
                worker.kill()
            self._busy.clear()

    def _release(self, worker: _Worker, keep: bool) -> None:
        self._busy.remove(worker)
        worker.running = None
        if keep:
            self._idle.append(worker)
        else:
            worker.kill()

    def _look(self, worker: _Worker, progress: ProgressFn | None) -> tuple[int, RouteOutcome] | None:
        """Read ``worker``'s messages, then judge its health; an ``(index, outcome)`` if its job ended."""
        run = worker.running
        assert run is not None
        try:
            while worker.conn.poll():
                msg = worker.conn.recv()
                if msg[0] == "progress":
                    run.rc, run.sim_s = msg[2], msg[3]
                    if progress is not None:
                        progress(msg[1], msg[2], msg[3])
                elif msg[0] == "done":
                    self._release(worker, keep=not msg[3])
                    return msg[1], msg[2]
                elif msg[0] == "error":
                    self._release(worker, keep=False)
                    raise WorkerFailure(f"route {run.job.route.id} (record {msg[1]}): the harness failed in its "
                                        f"worker:\n{msg[2]}")
        except (EOFError, OSError):
            pass  # the pipe broke: the worker died; judged below
        wall = time.monotonic() - run.started
        phase, since = worker.phase.snapshot()
        if not worker.process.is_alive() or worker.conn.closed:
            worker.process.join(STOP_WAIT_S)
            how = _exit_text(worker.process.exitcode)
            failure, where = _blame(phase)
            self._release(worker, keep=False)
            return run.job.index, fault_outcome(run.job, failure, f"the route worker died ({how}) in {where}",
                                                run.rc, run.sim_s, wall)
        limit = run.job.agent_timeout
        if phase in (Phase.SETUP, Phase.AGENT) and time.monotonic() - since > limit + KILL_GRACE_S:
            failure, where = _blame(phase)
            self._release(worker, keep=False)
            return run.job.index, fault_outcome(
                run.job, failure, f"{where} ran beyond the agent timeout ({limit:g} s): its worker was stopped",
                run.rc, run.sim_s, wall)
        return None

    def close(self) -> None:
        """Stop every worker (idle and busy) and reap them."""
        for worker in self._busy + self._idle:
            worker.stop()
        self._busy.clear()
        self._idle.clear()


def _blame(phase: Phase) -> tuple[Failure, str]:
    """Whose fault a worker's death or overrun in ``phase`` is, and where it happened (words)."""
    if phase == Phase.SETUP:
        return Failure.AGENT_SETUP, "the agent's setup"
    if phase == Phase.AGENT:
        return Failure.AGENT_CRASHED, "the agent's code (run_step)"
    return Failure.SIMULATION_CRASHED, "the simulator"
