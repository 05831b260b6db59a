"""The agent guard: which side of a route worker is running, and agent faults of any kind.

A route worker runs the harness (simulator, criteria) and the agent's code in one
process. Its supervisor (:mod:`letfuser_bench.backends.supervisor`) must tell, when
the worker dies or stops answering, whose code was running. The guard answers it:

1. :func:`guard_agent_class` makes a subclass of the agent's class (same name,
   module and behaviour) whose constructor and ``sensors()`` mark the phase
   :data:`Phase.SETUP`, and whose ``run_step``, ``set_global_plan``,
   ``set_privileged`` and ``destroy`` mark :data:`Phase.AGENT`, in a
   :class:`SharedPhase` (shared memory the supervisor reads without a message);
   on return the previous phase is restored.
2. The moment each phase began is stored (``time.monotonic``, one clock for every
   process of the machine), so the supervisor can stop an agent that overruns the
   agent timeout.
3. ``run_step``'s ``timestamp`` (the simulated time [s]) is stored too: the
   progress messages carry it.
4. Any ``BaseException`` that is not an ``Exception`` (``SystemExit``,
   ``KeyboardInterrupt`` raised by the agent itself, ``GeneratorExit``) raised by
   agent code becomes :class:`AgentExit`, an ``Exception``: the drive loop then
   records it as the leaderboard does (``Failed - Agent couldn't be set up`` in the
   constructor, ``Failed - Agent crashed`` in ``run_step``). A user's Ctrl-C never
   reaches agent code: route workers ignore SIGINT, their parent handles it.
"""
from __future__ import annotations

import enum
import functools
import multiprocessing as mp
import threading
import time
from collections.abc import Callable
from typing import Any

__all__ = ["AgentExit", "Phase", "SharedPhase", "guard_agent_class", "AGENT_METHODS", "SETUP_METHODS"]


class Phase(enum.IntEnum):
    """Whose code a route worker runs now."""

    IDLE = 0  #: waiting for a job
    HARNESS = 1  #: the drive loop: simulator, criteria, callbacks
    SETUP = 2  #: the agent's constructor (its ``setup``) or ``sensors()``
    AGENT = 3  #: ``run_step`` or another agent method during the drive


SETUP_METHODS: tuple[str, ...] = ("sensors",)
"""Agent methods (besides the constructor) that run in :data:`Phase.SETUP`."""
AGENT_METHODS: tuple[str, ...] = ("run_step", "set_global_plan", "set_privileged", "destroy")
"""Agent methods that run in :data:`Phase.AGENT` (each one only if the class has it)."""


class AgentExit(Exception):
    """A ``BaseException`` that is not an ``Exception`` (``SystemExit``, ``KeyboardInterrupt``,
    ``GeneratorExit``) raised by agent code, turned into an agent fault."""

    def __init__(self, original: BaseException) -> None:
        detail = str(original)
        super().__init__(f"the agent raised {type(original).__name__}" + (f" ({detail})" if detail else ""))
        self.original = original


class SharedPhase:
    """One worker's phase, in shared memory: written by the worker, read by its supervisor.

    Slots (doubles): phase (:class:`Phase`), the ``time.monotonic()`` it began at [s], the
    job's record index (-1: none), the last simulated time ``run_step`` saw [s], and a
    sequence count that makes the (phase, start) pair a seqlock: a writer makes it odd,
    writes the pair, makes it even again; :meth:`snapshot` reads until it sees the same
    even count before and after. A torn pair (the phase of one call with the start of
    another) would make a call look older than it is and kill a worker that is on time.
    """

    def __init__(self, ctx: Any = None) -> None:
        ctx = ctx or mp
        self._slots = ctx.RawArray("d", [float(Phase.IDLE), time.monotonic(), -1.0, 0.0, 0.0])
        self.active_calls = 0  # agent calls running now, in the worker's own process (not shared)
        self._calls_lock = threading.Lock()
        self._write_lock = threading.Lock()  # the agent's thread and the loop's both write the pair

    # the worker's side ------------------------------------------------------------
    def set(self, phase: Phase) -> tuple[float, float]:
        """Enter ``phase`` now; returns the (phase, start) it replaces (for :meth:`restore`)."""
        with self._write_lock:
            before = (self._slots[0], self._slots[1])
            self._write_pair(float(phase), time.monotonic())
        return before

    def restore(self, before: tuple[float, float]) -> None:
        """Go back to a (phase, start) pair from :meth:`set`."""
        with self._write_lock:
            self._write_pair(*before)

    def _write_pair(self, phase: float, start: float) -> None:
        self._slots[4] += 1.0  # odd: a write is under way
        self._slots[0], self._slots[1] = phase, start
        self._slots[4] += 1.0

    def begin_job(self, index: int) -> None:
        """A job starts: harness phase, record ``index``, simulated time 0."""
        self._slots[2] = float(index)
        self._slots[3] = 0.0
        self.set(Phase.HARNESS)

    def end_job(self) -> None:
        """The job's outcome is built: idle, no job."""
        self.set(Phase.IDLE)
        self._slots[2] = -1.0

    def count_call(self, step: int) -> None:
        """An agent call starts (``step`` +1) or returns (-1): :attr:`active_calls`, thread-safe."""
        with self._calls_lock:
            self.active_calls += step

    def __getstate__(self) -> dict[str, Any]:  # spawned workers: the locks are not picklable
        return {"_slots": self._slots, "active_calls": 0}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._calls_lock = threading.Lock()
        self._write_lock = threading.Lock()

    def set_sim_time(self, seconds: float) -> None:
        """The simulated time the agent was handed [s]."""
        self._slots[3] = float(seconds)

    # the supervisor's side --------------------------------------------------------
    def snapshot(self) -> tuple[Phase, float]:
        """(phase, ``time.monotonic()`` it began at [s]), read consistently (the seqlock)."""
        while True:
            count = self._slots[4]
            phase, start = self._slots[0], self._slots[1]
            if count % 2.0 == 0.0 and self._slots[4] == count:
                return Phase(int(phase)), float(start)
            time.sleep(0)  # a write is under way in the worker: it takes microseconds

    @property
    def phase(self) -> Phase:
        """The phase now."""
        return Phase(int(self._slots[0]))

    @property
    def since(self) -> float:
        """``time.monotonic()`` when the current phase began [s]."""
        return float(self._slots[1])

    @property
    def sim_time(self) -> float:
        """The last simulated time handed to ``run_step`` in this job [s]."""
        return float(self._slots[3])


def _guarded(method: Callable[..., Any], phase: SharedPhase, which: Phase) -> Callable[..., Any]:
    @functools.wraps(method)
    def call(self: Any, *args: Any, **kwargs: Any) -> Any:
        if method.__name__ == "run_step" and len(args) >= 2:
            try:
                phase.set_sim_time(float(args[1]))
            except (TypeError, ValueError):
                pass
        before = phase.set(which)
        phase.count_call(+1)
        try:
            return method(self, *args, **kwargs)
        except Exception:
            raise
        except BaseException as exc:  # noqa: BLE001 - SystemExit & co. from agent code: an agent fault
            raise AgentExit(exc) from exc
        finally:
            phase.count_call(-1)
            phase.restore(before)

    return call


def guard_agent_class(cls: type, phase: SharedPhase) -> type:
    """A subclass of ``cls`` (same ``__name__``, ``__qualname__``, ``__module__``) whose agent
    code marks ``phase`` and raises only ``Exception`` subclasses (see the module docstring)."""
    namespace: dict[str, Any] = {"__module__": cls.__module__, "__qualname__": cls.__qualname__,
                                 "__doc__": cls.__doc__, "__init__": _guarded(cls.__init__, phase, Phase.SETUP)}
    for name in SETUP_METHODS + AGENT_METHODS:
        if callable(getattr(cls, name, None)):
            namespace[name] = _guarded(getattr(cls, name), phase, Phase.SETUP if name in SETUP_METHODS else Phase.AGENT)
    return type(cls.__name__, (cls,), namespace)
