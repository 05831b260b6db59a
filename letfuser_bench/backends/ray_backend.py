"""The Ray backend: each route job a Ray task, on one machine or a cluster.

* **Seeding.** A task runs the same :class:`~letfuser_bench.evaluator.RouteJob` the local
  backend runs (its seed comes from the run seed and the route's index, never from where it
  runs), through the same drive loop, so its record equals a ``--workers 1`` record (but
  for the wall-clock ``duration_system``).
* **Supervision.** Inside the task the route runs in a child process under the local
  :class:`~letfuser_bench.backends.supervisor.Supervisor` (one slot, kept between the tasks
  a Ray worker runs): an agent that overruns the agent timeout is killed, an agent that
  kills its process is recorded, exactly as locally. The child dies with the Ray worker
  (``PR_SET_PDEATHSIG``), so a cancelled or lost task leaves no process behind.
* **Progress.** A task is a streaming generator: it yields ``("progress", index, rc, sim_s)``
  at most :data:`FORWARD_EVERY_S` apart while its route runs, then ``("done", outcome)``. The
  items go straight from the task's worker to the driver, which owns the task and waits on
  every task's stream at once (``ray.wait``); there is no actor, so a run costs no Ray worker
  process beyond the ones that run routes, and the driver sleeps until an item arrives.
  A task never waits on the driver (no backpressure): a task blocked in Ray lends its CPU to
  another task, and a third route would then share the two cores of two.
* **Worker faults.** A task whose worker or node is lost (any ``RayError`` but a
  ``RayTaskError``: ``WorkerCrashedError``, ``NodeDiedError``, ``OutOfMemoryError``, ...)
  is submitted again, at most :data:`MAX_RETRIES` times; then the route is recorded as the
  leaderboard records a crashed simulation (``Failed - Simulation crashed``, which stops the
  run; ``--resume`` runs it again). Ray's own retries are off (``max_retries=0``) so that the
  count is the driver's. A ``RayTaskError`` is the harness failing: an internal error.
* **The results file** is written by the driver alone (:func:`letfuser_bench.backends.run_jobs`).
"""
from __future__ import annotations

import collections
import logging
import os
import socket
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from letfuser_bench.backends.options import AgentRef, BackendError, BackendOptions
from letfuser_bench.backends.ray_head import LocalHead
from letfuser_bench.backends.supervisor import ProgressFn, Supervisor, WorkerFailure, fault_outcome
from letfuser_bench.evaluator import RouteJob, RouteOutcome
from letfuser_bench.scoring.statistics import Failure

__all__ = ["import_ray", "connect", "ray_outcomes", "ray_map", "LostTask", "route_task", "MAX_RETRIES",
           "FORWARD_EVERY_S"]

MAX_RETRIES = 2
"""Times a route whose Ray worker was lost is run again before it is recorded as crashed."""
FORWARD_EVERY_S = 1.0
"""Least wall time between two progress items a task sends the driver [s] (the bar redraws at
most every ``progress.REFRESH_S``; a route of the short set yields about 10)."""

_connected_here = False  # this process called ray.init (connect), so it calls ray.shutdown
_local_head: LocalHead | None = None  # the local instance connect started, stopped by disconnect
_task_supervisors: dict[str, Supervisor] = {}  # in a Ray worker: agent spec → its one-slot supervisor


def import_ray() -> Any:
    """The ``ray`` module, or a BackendError saying how to install it."""
    try:
        import ray
    except ImportError:
        raise BackendError("--backend ray: Ray is not installed in this environment; install the extra with "
                           "pip install -e '.[ray]' (or pick --backend local)") from None
    return ray


def connect(options: BackendOptions) -> None:
    """Join the Ray cluster ``options.address`` names (None: start a local instance with this
    machine's cores, :class:`~letfuser_bench.backends.ray_head.LocalHead`), unless this process
    already is connected. BackendError if it cannot."""
    global _connected_here, _local_head
    ray = import_ray()
    if ray.is_initialized():
        return
    kwargs: dict[str, Any] = {"logging_level": logging.WARNING, "configure_logging": True, "log_to_driver": True}
    if options.address not in (None, "auto"):
        _check_reachable(options.address)
    head = None
    try:
        if options.address is None:
            head = LocalHead(os.cpu_count() or 1)
            ray.init(address=head.start(), **kwargs)
        else:
            ray.init(address=options.address, **kwargs)
    except Exception as exc:  # noqa: BLE001 - HeadStartError, ConnectionError, ValueError, RuntimeError, ...
        if head is not None:
            head.stop()
        where = "a local Ray instance" if options.address is None else f"the Ray cluster at {options.address}"
        first = " ".join(str(exc).split())[:200]
        raise BackendError(f"--backend ray: cannot reach {where} ({type(exc).__name__}: {first}); start its head "
                           "with ray start --head (docs/cluster.md) or leave --address out") from None
    _connected_here, _local_head = True, head


REACH_TIMEOUT_S = 5.0
"""How long to wait for a head node's port to accept a TCP connection [s] (``ray.init`` itself
retries an unreachable address for minutes)."""


def _check_reachable(address: str) -> None:
    """BackendError unless ``HOST:PORT`` accepts a TCP connection within :data:`REACH_TIMEOUT_S`."""
    host, _, port = address.rpartition(":")
    try:
        with socket.create_connection((host.strip("[]"), int(port)), timeout=REACH_TIMEOUT_S):
            pass
    except OSError as exc:
        raise BackendError(f"--address {address}: no Ray head answers there ({exc.strerror or exc}); start one "
                           "with ray start --head --port PORT (docs/cluster.md), or leave --address out") from None


def disconnect() -> None:
    """``ray.shutdown()`` if :func:`connect` connected this process, and stop the local instance
    it started, if any."""
    global _connected_here, _local_head
    if _connected_here:
        import ray

        ray.shutdown()
        _connected_here = False
    if _local_head is not None:
        _local_head.stop()
        _local_head = None


def _supervisor(spec: str) -> Supervisor:
    """This Ray worker's one-slot supervisor for agent ``spec`` (made on first use, then kept:
    a Ray worker runs many tasks, and its idle route process serves the next one)."""
    supervisor = _task_supervisors.get(spec)
    if supervisor is None:
        from letfuser_bench.agent_loader import resolve_agent

        supervisor = _task_supervisors[spec] = Supervisor(AgentRef(resolve_agent(spec).cls, spec), 1)
    return supervisor


def route_task(job: RouteJob, spec: str) -> Iterator[tuple[Any, ...]]:
    """The body of one Ray task (a streaming generator): run ``job`` under this Ray worker's
    supervisor; yield ``("progress", index, rc, sim_s)`` at most every :data:`FORWARD_EVERY_S`
    while it runs, then ``("done", outcome)``. Each item goes straight to the driver that owns
    the task (no actor in between)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    latest: list[tuple[int, float, float]] = []
    last = time.monotonic()

    def note(index: int, rc: float, sim_s: float) -> None:
        latest[:] = [(index, rc, sim_s)]

    for step in _supervisor(spec).steps([job], note):
        if step is not None:
            yield ("done", step[1])
            return
        now = time.monotonic()
        if latest and now - last >= FORWARD_EVERY_S:
            last = now
            yield ("progress", *latest.pop())


def ray_outcomes(jobs: Sequence[RouteJob], agent: AgentRef, options: BackendOptions,
                 progress: ProgressFn | None = None) -> Iterator[tuple[int, RouteOutcome]]:
    """``(index, outcome)`` of every job as its task ends (module docstring). Closing the
    iterator cancels the tasks still running; a Ray instance this process started stops."""
    ray = import_ray()
    connect(options)
    pending: dict[Any, RouteJob] = {}
    try:
        task = ray.remote(num_cpus=1, max_retries=0, num_returns="streaming")(route_task)
        attempts: collections.Counter[int] = collections.Counter()

        def submit(job: RouteJob) -> None:
            attempts[job.index] += 1
            pending[task.remote(job, agent.spec)] = job

        for job in jobs:
            submit(job)
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for stream in ready:
                job = pending[stream]
                try:
                    item = ray.get(next(stream))
                except StopIteration:  # ended without its outcome: treated as a lost worker
                    item = None
                    error: Exception = ray.exceptions.WorkerCrashedError()
                except ray.exceptions.RayTaskError as exc:
                    raise WorkerFailure(f"route {job.route.id} (record {job.index}): the harness failed in its Ray "
                                        f"task:\n{exc}") from None
                except ray.exceptions.RayError as exc:
                    item, error = None, exc
                if item is not None and item[0] == "progress":
                    if progress is not None:
                        progress(*item[1:])
                    continue
                del pending[stream]
                if item is not None:
                    yield job.index, item[1]
                    continue
                if attempts[job.index] <= MAX_RETRIES:
                    submit(job)
                    continue
                first = " ".join(str(error).split())[:300]
                yield job.index, fault_outcome(job, Failure.SIMULATION_CRASHED,
                                               f"the Ray worker running the route was lost {attempts[job.index]} "
                                               f"times ({type(error).__name__}: {first})")
    finally:
        for stream in pending:
            try:
                ray.cancel(stream, force=True)
            except Exception:  # noqa: BLE001 - already gone
                pass
        disconnect()


@dataclass(frozen=True)
class LostTask:
    """What :func:`ray_map` yields for an item whose task was lost more than :data:`MAX_RETRIES`
    times: the last loss, in words."""

    detail: str


def ray_map(func: Callable[[Any], Any], items: Sequence[Any], options: BackendOptions) -> Iterator[tuple[int, Any]]:
    """``(position, func(item))`` for every item, each a Ray task (one CPU), in the order they
    finish; a task whose Ray worker or node was lost runs again, at most :data:`MAX_RETRIES`
    times, then yields a :class:`LostTask`. ``func`` must be a picklable top-level function that
    gives the same result wherever it runs (``collect``'s route recorder). ``func`` raising is the
    harness failing: WorkerFailure. Closing the iterator cancels the tasks still running."""
    ray = import_ray()
    connect(options)
    pending: dict[Any, int] = {}
    try:
        task = ray.remote(num_cpus=1, max_retries=0)(func)
        attempts: collections.Counter[int] = collections.Counter()

        def submit(position: int) -> None:
            attempts[position] += 1
            pending[task.remote(items[position])] = position

        for position in range(len(items)):
            submit(position)
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                position = pending.pop(ref)
                try:
                    yield position, ray.get(ref)
                except ray.exceptions.RayTaskError as exc:
                    raise WorkerFailure(f"item {position} ({items[position]!r}): the harness failed in its Ray "
                                        f"task:\n{exc}") from None
                except ray.exceptions.RayError as exc:
                    if attempts[position] <= MAX_RETRIES:
                        submit(position)
                        continue
                    first = " ".join(str(exc).split())[:300]
                    yield position, LostTask(f"its Ray worker was lost {attempts[position]} times "
                                             f"({type(exc).__name__}: {first})")
    finally:
        for ref in pending:
            try:
                ray.cancel(ref, force=True)
            except Exception:  # noqa: BLE001 - already gone
                pass
        disconnect()
