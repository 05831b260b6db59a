"""What would have happened: replay a 1WA event from its activation with a scripted ego.

:func:`rollout` copies the world and the scenario runner as they are (every actor, light
and generator state; the town itself is shared, it never changes), swaps the ego for
:class:`RouteKinematicEgo`, which follows the route's centre line from the ego's place at a
given speed, optionally braking at a constant deceleration, and steps the copy with the
same :meth:`World.step` and :meth:`ScenarioRunner.tick` a drive uses, for ``horizon``
seconds. The result says whether the ego's footprint touched one of the event's actors.
:func:`rollout_from_trigger` replays an event from a :func:`snapshot` taken at its firing
instead, through its activation: the conflict test for an event a drive never activated.

The copy leaves the original untouched, and both are deterministic: the same state gives
the same result, bit for bit.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.actors.ego import EgoParams, EgoState, EgoVehicle
from letfuser_bench.envs.scenarios.adversarial import ActorKey, ScenarioRunner
from letfuser_bench.envs.simulation import DT, World
from letfuser_bench.envs.world.routing import DenseRoute

__all__ = ["CONFLICT_HORIZON", "BRAKE_DECEL", "TRIGGER_MIN_SPEED", "ACTIVATION_WAIT", "RouteKinematicEgo", "Rollout",
           "rollout", "rollout_from_trigger", "snapshot"]

CONFLICT_HORIZON = 6.0  #: "collides within a few seconds": the counterfactual's horizon [s]
BRAKE_DECEL = 8.0  #: the braking ego's deceleration (the issue's bound; the car's full brake) [m/s²]
TRIGGER_MIN_SPEED = 4.0  #: replayed from its trigger, an ego slower than this keeps the expert's cruise speed [m/s]
ACTIVATION_WAIT = 60.0  #: replayed from its trigger, an event that has not activated after this is no conflict [s]


class RouteKinematicEgo(EgoVehicle):
    """An ego that ignores its controls: it moves along the route's centre line from arc
    length ``start`` [m] at ``speed`` [m/s], decelerating at ``decel`` [m/s²] (0: constant
    speed) down to a stop. Contacts do not stop it (the first one is what is measured)."""

    def __init__(self, route: DenseRoute, start: float, speed: float, decel: float,
                 params: EgoParams | None = None) -> None:
        self.route = route
        self.d = float(start)
        self.v = float(speed)
        self.decel = float(decel)
        super().__init__(self._state(), params)

    def _state(self) -> EgoState:
        r = self.route
        d = min(self.d, float(r.cum[-1]))
        x = float(np.interp(d, r.cum, r.points[:, 0]))
        y = float(np.interp(d, r.cum, r.points[:, 1]))
        k = int(min(np.searchsorted(r.cum, d), len(r) - 1))
        return EgoState(x, y, float(r.yaw[k]), self.v, -self.decel if self.v > 0 else 0.0)

    def step(self, steer: float, throttle: float, brake: float, dt: float) -> EgoState:
        v_new = max(self.v - self.decel * dt, 0.0)
        self.d += 0.5 * (self.v + v_new) * dt
        self.v = v_new
        self.state = self._state()
        return self.state

    # the world's contact handlers (old and new names) leave this ego on its path
    def crash_stop(self, *args: object, **kwargs: object) -> None:
        """No-op: the scripted ego is not stopped by contacts."""

    def stop_against(self, *args: object, **kwargs: object) -> None:
        """No-op: the scripted ego is not stopped by contacts."""


@dataclass(frozen=True)
class Rollout:
    """Outcome of a counterfactual replay.

    Attributes:
        collided: the ego touched one of the event's actors within the horizon.
        time: seconds from the start of the replay to the first contact [s] (inf: none).
        travelled: distance the scripted ego covered until the contact or the horizon [m].
    """

    collided: bool
    time: float
    travelled: float


def snapshot(runner: ScenarioRunner) -> tuple[World, ScenarioRunner]:
    """A copy of the runner's world and of the runner as they are now (the town is shared)."""
    world = runner.world
    town = world.town
    memo = {id(town): town}
    for value in vars(town).values():  # the town's parts are shared by reference too
        memo[id(value)] = value
    return copy.deepcopy((world, runner), memo)


def _scripted(world: World, runner: ScenarioRunner, speed: float | None, decel: float) -> RouteKinematicEgo:
    """Swap the copy's ego for a route-following one from the ego's place (at its speed by default)."""
    r = runner.route
    ego = world.ego.state
    k = runner.ego_index
    fwd = np.array([math.cos(r.yaw[k]), math.sin(r.yaw[k])])
    start = float(r.cum[k] + (ego.position - r.points[k]) @ fwd)
    v = float(ego.speed if speed is None else speed)
    world.ego = RouteKinematicEgo(r, start, v, decel, world.ego_params)
    return world.ego


def rollout(runner: ScenarioRunner, actors: frozenset[ActorKey], speed: float | None = None,
            decel: float = 0.0, horizon: float = CONFLICT_HORIZON) -> Rollout:
    """Replay the world from now with the ego on its route at ``speed`` [m/s] (default: its
    current speed), braking at ``decel`` [m/s²], for ``horizon`` [s]; contacts count only
    with ``actors`` (keys as :class:`~letfuser_bench.envs.simulation.Collision` reports them)."""
    sim_world, sim_runner = snapshot(runner)
    kin = _scripted(sim_world, sim_runner, speed, decel)
    start = kin.d
    n = int(round(horizon / DT))
    for i in range(n):
        report = sim_world.step(0.0, 0.0, 0.0)
        if any((int(c.cls), int(c.other_id)) in actors for c in report.collisions):
            return Rollout(True, (i + 1) * DT, kin.d - start)
        sim_runner.tick(sim_world.time)
    return Rollout(False, math.inf, kin.d - start)


def rollout_from_trigger(copy_at_trigger: tuple[World, ScenarioRunner], trigger: int,
                         horizon: float = CONFLICT_HORIZON) -> Rollout:
    """Replay an event from its firing (``copy_at_trigger``: :func:`snapshot` taken then) with an
    ego that keeps its speed (at least :data:`TRIGGER_MIN_SPEED`) and its route: it runs until
    the event (the one at dense ``trigger``) activates, at most :data:`ACTIVATION_WAIT`, then
    ``horizon`` [s] more; collided: the ego touched the event's actors. For events the drive
    itself never activated (its car left the route or stopped first). Consumes the copy."""
    sim_world, sim_runner = copy_at_trigger
    kin = _scripted(sim_world, sim_runner, max(float(sim_world.ego.state.speed), TRIGGER_MIN_SPEED), 0.0)
    start = kin.d
    seen = len(sim_runner.activations)
    actors: frozenset[ActorKey] | None = None
    left = math.inf
    for i in range(int(round((ACTIVATION_WAIT + horizon) / DT))):
        report = sim_world.step(0.0, 0.0, 0.0)
        if actors is not None and any((int(c.cls), int(c.other_id)) in actors for c in report.collisions):
            return Rollout(True, (i + 1) * DT, kin.d - start)
        sim_runner.tick(sim_world.time)
        if actors is None:
            act = next((a for a in sim_runner.activations[seen:] if a.trigger == trigger), None)
            if act is not None:
                actors, left = act.actors, horizon
            elif (i + 1) * DT >= ACTIVATION_WAIT:
                break
        else:
            left -= DT
            if left <= 0.0:
                break
    return Rollout(False, math.inf, kin.d - start)
