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
    python benchmarks/scenario_conflicts.py --workers 2                # the same table, two processes

It also prints each agent's mean DS / RC / IP over the routes it drove (the leaderboard's
global averages).
"""
from __future__ import annotations

import argparse
import multiprocessing
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field

from letfuser_bench.agent_loader import AgentSpecError, resolve_agent
from letfuser_bench.callbacks import DriveCallback, RouteStart, Tick
from letfuser_bench.envs.scenarios.adversarial import Activation
from letfuser_bench.envs.scenarios.base import EVENT_TYPES
from letfuser_bench.envs.scenarios.counterfactual import (
    BRAKE_DECEL,
    CONFLICT_HORIZON,
    rollout,
    rollout_from_trigger,
    snapshot,
)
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
    """Drive-loop callback: replays each activation and watches the agent's contacts.

    An event that fired but never activated in the drive (the car left the route or stopped
    first) is replayed from its firing instead (:func:`rollout_from_trigger`): it is a conflict
    if an ego keeping its speed and route from the trigger would have collided."""

    agent: str
    records: list[EventRecord] = field(default_factory=list)

    def on_route_start(self, start: RouteStart) -> None:
        self._route = str(start.job.route.id)
        self._seen = 0
        self._acts: dict[int, tuple[Activation, EventRecord]] = {}  # by trigger index
        self._runner = start.env.scenario_runner
        self._fired = 0
        self._at_trigger: dict[int, tuple] = {}  # trigger index → snapshot at the firing

    def on_tick(self, tick: Tick) -> None:
        runner = tick.env.scenario_runner
        for ev in runner.fired_events[self._fired:]:
            self._at_trigger[ev.trigger] = snapshot(runner)
        self._fired = len(runner.fired_events)
        for act in runner.activations[self._seen:]:
            rec = EventRecord(act.type, self._route, self.agent, activated=True)
            rec.conflict = rollout(runner, act.actors).collided
            rec.avoidable = not rollout(runner, act.actors, decel=BRAKE_DECEL).collided
            self._acts[act.trigger] = (act, rec)
            self._at_trigger.pop(act.trigger, None)
        self._seen = len(runner.activations)
        for c in tick.env.last_collisions:
            key = (int(c.cls), int(c.other_id))
            for act, rec in self._acts.values():
                if key in act.actors:
                    rec.collided = True

    def on_route_end(self, end) -> None:
        runner = getattr(self, "_runner", None)
        if runner is None:
            return
        for ev in runner.fired_events:
            if ev.trigger in self._acts:
                self.records.append(self._acts[ev.trigger][1])
            else:
                rec = EventRecord(ev.type, self._route, self.agent)
                copy_at_trigger = self._at_trigger.pop(ev.trigger, None)  # None: the drive ended as it fired
                if copy_at_trigger is not None:
                    rec.conflict = rollout_from_trigger(copy_at_trigger, ev.trigger).collided
                self.records.append(rec)


def _pct(n: int, d: int) -> str:
    return f"{100.0 * n / d:5.1f}%" if d else "    -"


def summarise(records: list[EventRecord], agents: tuple[str, ...]) -> str:
    """The table: per event type and agent, triggers, and as shares of them: activated in the
    drive, conflicts, avoidable; then collided / avoided as shares of the conflicts the agent met
    (activated in its drive)."""
    lines = [f"{'type':<12}{'agent':<10}{'triggers':>9}{'activated':>10}{'conflict':>10}{'avoidable':>10}"
             f"{'met':>6}{'collided':>10}{'avoided':>9}   (shares of triggers; collided/avoided of the conflicts met)"]
    types = [t for t in EVENT_TYPES if any(r.type == t for r in records)] + ["all"]
    for t in types:
        for a in agents:
            rs = [r for r in records if r.agent == a and (t == "all" or r.type == t)]
            if not rs:
                continue
            conf = [r for r in rs if r.conflict]
            met = [r for r in conf if r.activated]
            coll = sum(r.collided for r in met)
            lines.append(f"{t:<12}{a:<10}{len(rs):>9}{_pct(sum(r.activated for r in rs), len(rs)):>10}"
                         f"{_pct(len(conf), len(rs)):>10}{_pct(sum(r.avoidable for r in rs), len(rs)):>10}"
                         f"{len(met):>6}{_pct(coll, len(met)):>10}{_pct(len(met) - coll, len(met)):>9}")
    return "\n".join(lines)


def _drive(agent: str, index: int, seed: int, route_file: str) -> tuple[list[EventRecord], str, dict]:
    """Drive route number ``index`` of ``route_file`` in 1WA with ``agent``: its event records, a
    one-line summary and its route record (a worker's job; module level so that it pickles)."""
    _path, planned = load_route_set(route_file)
    route = planned[index]
    resolved = resolve_agent(agent)
    watcher = ConflictWatcher(agent)
    job = RouteJob(index=index, route=route, agent_spec=resolved.spec, agent_config="", scenario="1WA",
                   seed=seed, repetition=0)
    out = run_route(job, resolved.cls, callbacks=[watcher])
    events = " ".join(f"{r.type}:{'C' if r.conflict else '-'}{'A' if r.avoidable else '-'}"
                      f"{'x' if r.collided else 'o' if r.activated else '.'}" for r in watcher.records)
    line = (f"  {agent:<9} route {route.id:>3}: {out.record.get('status', '?')}, {out.sim_time:6.1f} s simulated;"
            f" {events}  (C conflict, A avoidable, x collided, o avoided, . never activated)")
    return watcher.records, line, out.record


def _scores(records: list[dict]) -> str:
    """Mean DS / RC / IP over route records, as the leaderboard's global record averages them."""
    keys = ("score_composed", "score_route", "score_penalty")
    vals = [[float(r.get("scores", {}).get(k, 0.0)) for r in records] for k in keys]
    ds, rc, ip = (sum(v) / len(v) if v else 0.0 for v in vals)
    return f"DS {ds:.1f} / RC {rc:.1f} / IP {ip:.3f} over {len(records)} routes"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--route-file", default="routes/town05_short.xml", help="route file (default: the short 1WA set)")
    ap.add_argument("--routes", default="", help="comma-separated route ids to run (default: all)")
    ap.add_argument("--agents", default=",".join(DEFAULT_AGENTS), help="comma-separated agent names")
    ap.add_argument("--seed", type=int, default=0, help="run seed (routes get the seeds of a full run)")
    ap.add_argument("--workers", type=int, default=1,
                    help="drives run in this many processes (the table does not depend on it)")
    ap.add_argument("--budget", type=float, default=0.0,
                    help="wall seconds after which drives not yet started are skipped; the table then covers "
                         "the routes every agent finished (default 0: no limit)")
    args = ap.parse_args(argv)
    if args.workers < 1:
        print(f"error: --workers {args.workers}: must be at least 1", file=sys.stderr)
        return 2
    if not args.budget >= 0.0:
        print(f"error: --budget {args.budget}: must be 0 (no limit) or a number of seconds", file=sys.stderr)
        return 2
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
        for a in agents:
            resolve_agent(a)
    except AgentSpecError as e:
        print(f"error: --agents: {e}", file=sys.stderr)
        return 2
    # route-major, so that a run cut short by --budget has every agent on the same routes
    jobs = [(a, n, args.seed, str(path)) for n, route in enumerate(planned) if route.id in wanted for a in agents]
    t0 = time.perf_counter()
    results: dict[int, tuple[list[EventRecord], str, dict]] = {}
    with ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_drive, *job): j for j, job in enumerate(jobs)}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, timeout=5.0, return_when=FIRST_COMPLETED)
            for f in done:
                if not f.cancelled():
                    results[futures[f]] = f.result()
                    print(results[futures[f]][1], file=sys.stderr, flush=True)
            if args.budget and time.perf_counter() - t0 > args.budget:
                for f in pending:
                    f.cancel()  # not started: skipped; the running ones finish
    complete = [n for n in sorted({job[1] for job in jobs})
                if all(j in results for j, job in enumerate(jobs) if job[1] == n)]
    order = [j for j, job in enumerate(jobs) if job[1] in complete]  # job order, whatever order they finished in
    records = [rec for j in order for rec in results[j][0]]
    ran = [planned[n].id for n in complete]
    cut = f"; cut short by --budget: {len(ran)} of {len(wanted)} routes" if len(ran) < len(wanted) else ""
    print(f"1WA conflicts on {path.name}, routes {','.join(ran)}, seed {args.seed} "
          f"(horizon {CONFLICT_HORIZON:g} s, braking {BRAKE_DECEL:g} m/s²; {time.perf_counter() - t0:.0f} s{cut})")
    print(summarise(records, agents))
    for a in agents:
        print(f"{a}: {_scores([results[j][2] for j in order if jobs[j][0] == a])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
