"""Do the 1WA events bite? Per event type: triggers, conflicts, and what agents make of them.

For every route of a route file driven in 1WA by each agent, it records each event that
fired (the ego reached its trigger) and, when the event's actor started its action
(its activation), replays the world from that instant twice with a scripted ego on the
route (:func:`letfuser_bench.envs.scenarios.counterfactual.rollout`): once at the ego's
speed (a *conflict* if it touches the event's actors within the horizon), once braking at
8 m/s² from there (*avoidable* if it then does not). The agent's own outcome is *collided*
if its car touched one of the event's actors after the activation, else *avoided*.

Targets (issue "1WA that bites"): at least 90 % of triggers are conflicts; ``constant`` and
``blind`` collide in at least 70 % of the conflicts they meet; the expert avoids at least 80 %.

    python benchmarks/scenario_conflicts.py                       # short set, expert, constant, blind
    python benchmarks/scenario_conflicts.py --routes 0,2 --agents expert
"""
from __future__ import annotations

import argparse
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field

from letfuser_bench.agent_loader import AgentSpecError, resolve_agent
from letfuser_bench.callbacks import DriveCallback, RouteStart, Tick
from letfuser_bench.envs.scenarios.adversarial import Activation
from letfuser_bench.envs.scenarios.base import EVENT_TYPES
from letfuser_bench.envs.scenarios.counterfactual import BRAKE_DECEL, CONFLICT_HORIZON, rollout
from letfuser_bench.evaluator import RouteJob, run_route
from letfuser_bench.routes import RouteFileError, load_route_set

DEFAULT_AGENTS = ("expert", "constant", "blind")


@dataclass
class EventRecord:
    """One fired event in one drive.

    Attributes:
        type: event type; route: route id; agent: agent name.
        activated: its actor started its action.
        conflict: the constant-speed counterfactual from the activation collides.
        avoidable: the braking counterfactual from the activation does not.
        collided: the agent's car touched the event's actors after the activation.
    """

    type: str
    route: str
    agent: str
    activated: bool = False
    conflict: bool = False
    avoidable: bool = False
    collided: bool = False


@dataclass
class ConflictWatcher(DriveCallback):
    """Drive-loop callback: replays each activation and watches the agent's contacts."""

    agent: str
    records: list[EventRecord] = field(default_factory=list)

    def on_route_start(self, start: RouteStart) -> None:
        self._route = str(start.job.route.id)
        self._seen = 0
        self._acts: list[tuple[Activation, EventRecord]] = []
        self._runner = start.env.scenario_runner
        self._fired = 0

    def on_tick(self, tick: Tick) -> None:
        runner = tick.env.scenario_runner
        while self._fired < len(runner.fired):
            self._fired += 1
        for act in runner.activations[self._seen:]:
            rec = EventRecord(act.type, self._route, self.agent, activated=True)
            rec.conflict = rollout(runner, act.actors).collided
            rec.avoidable = not rollout(runner, act.actors, decel=BRAKE_DECEL).collided
            self._acts.append((act, rec))
        self._seen = len(runner.activations)
        for c in tick.env.last_collisions:
            key = (int(c.cls), int(c.other_id))
            for act, rec in self._acts:
                if key in act.actors:
                    rec.collided = True

    def on_route_end(self, end) -> None:
        runner = getattr(self, "_runner", None)
        if runner is None:
            return
        activated = defaultdict(list)
        for act, rec in self._acts:
            activated[act.type].append(rec)
        for _t, etype in runner.fired:
            recs = activated[etype]
            self.records.append(recs.pop(0) if recs else EventRecord(etype, self._route, self.agent))


def _pct(n: int, d: int) -> str:
    return f"{100.0 * n / d:5.1f}%" if d else "    -"


def summarise(records: list[EventRecord], agents: tuple[str, ...]) -> str:
    """The table: per event type and agent, triggers, activated, conflicts, avoidable, collided, avoided."""
    lines = [f"{'type':<12}{'agent':<10}{'triggers':>9}{'activated':>10}{'conflict':>10}{'avoidable':>10}"
             f"{'collided':>10}{'avoided':>9}   (shares of triggers; collided/avoided of conflicts)"]
    types = [t for t in EVENT_TYPES if any(r.type == t for r in records)] + ["all"]
    for t in types:
        for a in agents:
            rs = [r for r in records if r.agent == a and (t == "all" or r.type == t)]
            if not rs:
                continue
            conf = [r for r in rs if r.conflict]
            coll = sum(r.collided for r in conf)
            lines.append(f"{t:<12}{a:<10}{len(rs):>9}{_pct(sum(r.activated for r in rs), len(rs)):>10}"
                         f"{_pct(len(conf), len(rs)):>10}{_pct(sum(r.avoidable for r in rs), len(rs)):>10}"
                         f"{_pct(coll, len(conf)):>10}{_pct(len(conf) - coll, len(conf)):>9}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--route-file", default="routes/town05_short.xml", help="route file (default: the short 1WA set)")
    ap.add_argument("--routes", default="", help="comma-separated route ids to run (default: all)")
    ap.add_argument("--agents", default=",".join(DEFAULT_AGENTS), help="comma-separated agent names")
    ap.add_argument("--seed", type=int, default=0, help="run seed (routes get the seeds of a full run)")
    args = ap.parse_args(argv)
    try:
        path, planned = load_route_set(args.route_file)
    except RouteFileError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    ids = [r.id for r in planned]
    wanted = [s.strip() for s in args.routes.split(",") if s.strip()] or ids
    unknown = [w for w in wanted if w not in ids]
    if unknown:
        print(f"error: --routes {','.join(unknown)}: no such route id in {path}; ids are {ids[0]}..{ids[-1]}",
              file=sys.stderr)
        return 2
    agents = tuple(a.strip() for a in args.agents.split(",") if a.strip())
    try:
        classes = {a: resolve_agent(a) for a in agents}
    except AgentSpecError as e:
        print(f"error: --agents: {e}", file=sys.stderr)
        return 2
    records: list[EventRecord] = []
    t0 = time.perf_counter()
    for a in agents:
        watcher = ConflictWatcher(a)
        resolved = classes[a]
        for n, route in enumerate(planned):
            if route.id not in wanted:
                continue
            job = RouteJob(index=n, route=route, agent_spec=resolved.spec, agent_config="", scenario="1WA",
                           seed=args.seed, repetition=0)
            before = len(watcher.records)
            out = run_route(job, resolved.cls, callbacks=[watcher])
            events = " ".join(f"{r.type}:{'C' if r.conflict else '-'}{'A' if r.avoidable else '-'}"
                              f"{'x' if r.collided else 'o'}" for r in watcher.records[before:])
            print(f"  {a:<9} route {route.id:>3}: {out.record.get('status', '?')}, {out.sim_time:6.1f} s simulated;"
                  f" {events}  (C conflict, A avoidable, x collided, o avoided)", file=sys.stderr, flush=True)
        records.extend(watcher.records)
    print(f"1WA conflicts on {path.name}, routes {','.join(wanted)}, seed {args.seed} "
          f"(horizon {CONFLICT_HORIZON:g} s, braking {BRAKE_DECEL:g} m/s²; {time.perf_counter() - t0:.0f} s)")
    print(summarise(records, agents))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
