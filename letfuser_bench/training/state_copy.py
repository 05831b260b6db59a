"""A copy of a running drive's state, and the expert's continuation from it: DAgger's exact labels.

The simulation has no snapshot/restore API; its whole state is plain Python objects and numpy
arrays (the world: ego, traffic and its random generator, lights, props; the env's progress,
timers and scenario runner; the expert's PID histories, route index and stop-sign record), so
:func:`fork` deep-copies the env and the privileged expert together, in one
:func:`copy.deepcopy` call (the expert's world and route are the copy's), and shares what never
changes while driving: the town (lanes, scenery, mesh), the dense route and the renderer's
prepared scene. The copy reads no camera: its sensor suite is empty (the expert reads the world,
not sensors). Driving the copy advances nothing of the original.

:func:`continue_expert` drives such a copy with the expert for the label horizon. The continuation
is bit for bit the drive the expert would make from that state
(``tests/letfuser_bench/test_dagger.py`` compares it with a real drive that hands the car to the
expert at that tick).
"""
from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["Continuation", "fork", "continue_expert", "quiet_suite"]


def quiet_suite(env: Any) -> Any:
    """An empty sensor suite on the env's prepared scene (built once per env, kept on no object of
    the original)."""
    from letfuser_bench.envs.driving_env import prepared_scene
    from letfuser_bench.envs.sensors import SensorSuite

    return SensorSuite([], prepared_scene(env.town))


def fork(env: Any, expert: Any, suite: Any | None = None) -> tuple[Any, Any]:
    """Independent copies of a :class:`~letfuser_bench.envs.driving_env.DrivingEnv` (observation mode
    ``"sensors"``, as the drive loop runs it) and of the :class:`~letfuser_bench.agents.expert.ExpertAgent`
    that drives on its world.

    Args:
        env: the env, between two ticks.
        expert: the expert, privileged on ``env.world`` and ``env.route``.
        suite: the empty sensor suite the copy reads (:func:`quiet_suite`; None: a new one; pass one to save the
            construction per copy).

    Raises:
        ValueError: the env is not in ``"sensors"`` mode, or the expert drives another world.
    """
    if env.observation_mode != "sensors":
        raise ValueError(f"fork needs the drive loop's observation mode 'sensors', not {env.observation_mode!r}")
    if getattr(expert, "_world", None) is not env.world:
        raise ValueError("fork: the expert is not privileged on this env's world (call set_privileged first)")
    memo: dict[int, Any] = {}
    for shared in (env.town, env.route, env._rig, getattr(env, "_topdown", None), env.observation_space,
                   env.action_space):
        if shared is not None:
            memo[id(shared)] = shared
    memo[id(env.suite)] = suite if suite is not None else quiet_suite(env)
    memo[id(env._last_frames)] = {}  # camera frames of the original: a copy renders nothing
    memo[id(env._last_input)] = {}
    return copy.deepcopy((env, expert), memo)


@dataclass
class Continuation:
    """What the expert did from a forked state.

    Attributes:
        first_control: its control at the forked tick (the label's steer, throttle, brake).
        records: what ``record`` returned at each label tick (``every``, ``2·every``, … ticks on).
        ended_at: the tick (counted from the fork) at which the copy's episode ended before the
            horizon (route completed or left, timeout, blocked); None when it ran the whole horizon.
    """

    first_control: Any
    records: list[Any] = field(default_factory=list)
    ended_at: int | None = None

    @property
    def complete(self) -> bool:
        """The continuation reached the horizon (every label tick is recorded)."""
        return self.ended_at is None


def continue_expert(env: Any, expert: Any, horizon: int, every: int,
                    record: Callable[[int, Any, Any, Any], Any]) -> Continuation:
    """Drive a forked (env, expert) pair with the expert for ``horizon`` ticks, as the drive loop
    does (``run_step`` on the tick's world, then ``env.step`` with its control).

    Args:
        env, expert: a pair from :func:`fork` (driven in place).
        horizon: ticks to drive (the label horizon; 30 ticks = 1.5 s at 20 Hz).
        every: ticks between label records.
        record: called as ``record(j, env, expert, control)`` at every tick ``j`` (from the fork, 0 <
            j ≤ horizon, a multiple of ``every``) after the expert has answered for it, before the step.
    """
    control = expert.run_step({}, float(env.world.time))
    out = Continuation(control)
    for j in range(1, horizon + 1):
        _, _, terminated, truncated, _ = env.step(np.array([control.steer, control.throttle, control.brake],
                                                           np.float64))
        if terminated or truncated:
            out.ended_at = j
            return out
        control = expert.run_step({}, float(env.world.time))
        if j % every == 0:
            out.records.append(record(j, env, expert, control))
    return out
