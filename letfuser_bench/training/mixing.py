"""DAgger's mixed driver: the network drives, the privileged expert rides along and sometimes takes over.

:class:`ExpertMixer` is a callback and a control hook of THE drive loop
(:func:`letfuser_bench.evaluator.run_route`), as :class:`~letfuser_bench.training.noise.SteeringNoise`
is. Every tick the expert answers for the world the network saw (its PID histories and route
index follow the car whoever drives, so it is always the expert "from this state"); a schedule
says whose control the car gets. :class:`SegmentSchedule` gives the expert the car for whole
segments of :data:`SEGMENT_TICKS`, each with probability β, from a seeded stream (β = 0: the
network alone; β = 1: the expert alone). At every tick where a frame will be saved the mixer
first takes a :func:`~letfuser_bench.training.state_copy.fork` of (env, expert), from which the
recorder rolls out the exact label.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from letfuser_bench.agents.base import VehicleControl
from letfuser_bench.callbacks import DriveCallback, RouteStart

__all__ = ["ExpertMixer", "SegmentSchedule", "SEGMENT_TICKS", "from_tick"]

SEGMENT_TICKS = 20
"""Ticks in one β draw (1 s at 20 Hz): long enough for a takeover to steer the car somewhere, short
enough that a route of a minute mixes about 60 draws."""


class SegmentSchedule:
    """Whether the expert drives at a tick: per segment of ``segment_ticks``, with probability
    ``beta``, drawn from ``np.random.default_rng(seed)`` in segment order.

    Args:
        beta: share of segments the expert drives, in [0, 1].
        seed: seed of the draws.
        segment_ticks: ticks per segment (:data:`SEGMENT_TICKS`).
    """

    def __init__(self, beta: float, seed: int, segment_ticks: int = SEGMENT_TICKS) -> None:
        if not 0.0 <= beta <= 1.0:
            raise ValueError(f"beta must lie in [0, 1], got {beta}")
        self.beta = float(beta)
        self.segment_ticks = int(segment_ticks)
        self._rng = np.random.default_rng(seed)
        self._draws: list[bool] = []

    def __call__(self, tick: int) -> bool:
        segment = tick // self.segment_ticks
        while len(self._draws) <= segment:
            self._draws.append(bool(self._rng.random() < self.beta))
        return self._draws[segment]


def from_tick(first: int) -> Callable[[int], bool]:
    """A schedule that hands the car to the expert from tick ``first`` on (a "continued" drive)."""
    return lambda tick: tick >= first


class ExpertMixer(DriveCallback):
    """The expert beside the driving agent; the control hook that picks whose control the car gets.

    Give the instance to ``run_route`` both as a callback (it sets the expert up on the route) and
    as a hook (it answers for every tick).

    Args:
        schedule: ``schedule(tick)`` True when the expert's control is applied.
        fork_every: take a state copy at the ticks that are multiples of this (the saved frames);
            0 takes none.

    Attributes (after each tick's hook call):
        expert: the :class:`~letfuser_bench.agents.expert.ExpertAgent`.
        expert_control: its control for the tick; expert_drives: whether the car got it.
        fork_seconds: wall time [s] of every state copy so far.
    """

    def __init__(self, schedule: Callable[[int], bool], fork_every: int = 0) -> None:
        self.schedule = schedule
        self.fork_every = int(fork_every)
        self.expert: Any = None
        self.expert_control: VehicleControl | None = None
        self.expert_drives = False
        self.fork_seconds: list[float] = []
        self._env: Any = None
        self._fork: tuple[Any, Any] | None = None
        self._quiet: Any = None

    def on_route_start(self, start: RouteStart) -> None:
        from letfuser_bench.agents.expert import ExpertAgent
        from letfuser_bench.evaluator import global_plans
        from letfuser_bench.training.state_copy import quiet_suite

        self._env = start.env
        self.expert = ExpertAgent("")
        self.expert.set_global_plan(*global_plans(start.env.route))
        self.expert.set_privileged(start.env.world, start.env.route)
        self._quiet = quiet_suite(start.env)

    def executed(self, tick: int, control: VehicleControl) -> VehicleControl:
        """The expert answers for ``tick`` (after a state copy on a fork tick); the car gets its
        control where the schedule says so, else the agent's."""
        if self.expert is None:
            raise RuntimeError("ExpertMixer.executed before on_route_start: give it to run_route as a callback too")
        if self.fork_every and tick % self.fork_every == 0:
            from letfuser_bench.training.state_copy import fork

            t0 = time.perf_counter()
            self._fork = fork(self._env, self.expert, self._quiet)
            self.fork_seconds.append(time.perf_counter() - t0)
        self.expert_control = self.expert.run_step({}, float(self._env.world.time))
        self.expert_drives = bool(self.schedule(tick))
        return self.expert_control if self.expert_drives else control

    def take_fork(self) -> tuple[Any, Any]:
        """The (env, expert) copy of this tick (once; RuntimeError when there is none)."""
        if self._fork is None:
            raise RuntimeError("ExpertMixer.take_fork: no state copy at this tick (fork_every)")
        pair, self._fork = self._fork, None
        return pair
