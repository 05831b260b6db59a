"""How an agent's controls meet the car: throttle it commands, how it tracks its own speed plan.

Drives an agent over a route set (1WN, seed 0) and prints, over the ticks where the agent
asks to move (its target speed, or LeTFuser's desired speed, is at least 0.5 m/s):

* the commanded throttle's percentiles (on ticks with throttle > 0) and how often it hits
  the clip (0.75);
* how often the control flips between throttle and brake from one tick to the next;
* the speed-tracking error against the agent's own target (the expert's ``target_speed``;
  LeTFuser's PID ``desired_speed``), and for LeTFuser the PID's and the MLP's throttle and
  the share of ticks each is above the ``min_throttle`` activity threshold.

    python benchmarks/control_trace.py --agent expert --routes smoke
    python benchmarks/control_trace.py --agent letfuser --routes smoke
"""
from __future__ import annotations

import argparse
import sys
from typing import Any

import numpy as np

from letfuser_bench.agent_loader import resolve_agent
from letfuser_bench.callbacks import DriveCallback
from letfuser_bench.evaluator import RouteJob, run_route
from letfuser_bench.routes import load_route_set
from letfuser_bench.run import _sensor_track

MOVING_TARGET = 0.5  #: a tick counts as "asked to move" at a target speed of at least this [m/s]


class _Trace(DriveCallback):
    def __init__(self) -> None:
        self.rows: list[dict[str, float]] = []

    def on_control(self, tick: Any) -> None:
        c = tick.executed
        row = {"throttle": float(c.throttle), "brake": float(c.brake), "speed": float(tick.env.world.ego.state.speed)}
        agent = tick.agent
        d = getattr(agent, "last_decision", None)
        if d is not None:  # LeTFuser
            row.update(target=float(d.desired_speed), pid_throttle=float(d.pid_throttle),
                       mlp_throttle=float(d.mlp_throttle))
        dec = getattr(agent, "decision", None)
        if dec is not None:  # expert
            row["target"] = float(dec.target_speed)
        self.rows.append(row)


class _TraceEnd(RuntimeError):
    """Raised by a capped agent to end its route (the harness records it as an agent error)."""


def _capped(cls: type, seconds: float) -> type:
    """``cls`` whose ``run_step`` ends the route after ``seconds`` [s] of simulated time."""

    class Capped(cls):  # type: ignore[misc, valid-type]
        def run_step(self, input_data: dict[str, Any], timestamp: float) -> Any:
            if timestamp > seconds:
                raise _TraceEnd(f"trace ends after {seconds} s")
            return super().run_step(input_data, timestamp)

    Capped.__name__ = Capped.__qualname__ = cls.__name__
    return Capped


def _summary(rows: list[dict[str, float]], min_throttle: float) -> None:
    keys = rows[0].keys()
    col = {k: np.array([r[k] for r in rows]) for k in keys}
    moving = col["target"] >= MOVING_TARGET if "target" in col else col["speed"] > 0.1
    thr, brk = col["throttle"], col["brake"]
    on = moving & (thr > 0)
    print(f"ticks {len(rows)}, asked to move {int(moving.sum())}")
    if on.any():
        q = np.percentile(thr[on], [5, 25, 50, 75, 95])
        print("throttle on moving ticks (>0): p5 {:.3f}  p25 {:.3f}  median {:.3f}  p75 {:.3f}  p95 {:.3f}".format(*q))
        print(f"  at the 0.75 clip: {100 * np.mean(thr[on] >= 0.75 - 1e-9):.1f} %   "
              f"throttle 0 while asked to move: {100 * np.mean(thr[moving] == 0):.1f} %")
    mode = np.where(thr > 0, 1, np.where(brk > 0, -1, 0))
    flips = (mode[1:] * mode[:-1] == -1) & moving[1:]
    print(f"throttle<->brake flips on moving ticks: {100 * flips.sum() / max(moving.sum(), 1):.1f} %")
    if "target" in col:
        steady = moving & (col["speed"] > 0.5)
        err = col["speed"][steady] - col["target"][steady]
        print(f"speed - target while moving: mean {err.mean():+.3f} m/s, mean |err| {np.abs(err).mean():.3f} m/s, "
              f"p95 |err| {np.percentile(np.abs(err), 95):.3f} m/s; mean target {col['target'][steady].mean():.2f} m/s")
    if "pid_throttle" in col:
        p, m = col["pid_throttle"][moving], col["mlp_throttle"][moving]
        print(f"PID throttle: median {np.median(p):.3f}, p95 {np.percentile(p, 95):.3f}, "
              f">= {min_throttle}: {100 * np.mean(p >= min_throttle):.1f} %")
        print(f"MLP throttle: median {np.median(m):.3f}, p95 {np.percentile(m, 95):.3f}, "
              f">= {min_throttle}: {100 * np.mean(m >= min_throttle):.1f} %")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--agent", default="expert", help="registered agent name (default: expert)")
    ap.add_argument("--routes", default="smoke", help="route set (default: smoke)")
    ap.add_argument("--scenario", default="1WN", choices=("1WN", "1WA"))
    ap.add_argument("--limit", type=int, default=0, help="first N routes only (0: all)")
    ap.add_argument("--max-seconds", type=float, default=0.0,
                    help="end each route after this many simulated seconds (0: drive it out)")
    args = ap.parse_args(argv)
    if args.limit < 0:
        print(f"error: --limit {args.limit}: give a whole number >= 0", file=sys.stderr)
        return 2
    if not args.max_seconds >= 0.0:
        print(f"error: --max-seconds {args.max_seconds}: give a number of seconds >= 0", file=sys.stderr)
        return 2
    resolved = resolve_agent(args.agent)
    cls = _capped(resolved.cls, args.max_seconds) if args.max_seconds > 0 else resolved.cls
    track = _sensor_track(None, args.agent, resolved.spec)  # the agent's default, as the run CLI picks it
    _, planned = load_route_set(args.routes)
    if args.limit:
        planned = planned[: args.limit]
    trace = _Trace()
    for i, route in enumerate(planned):
        job = RouteJob(index=i, route=route, agent_spec=resolved.spec, agent_config="", scenario=args.scenario,
                       seed=0, repetition=0, sensor_track=track)
        rec = run_route(job, cls, callbacks=[trace]).record
        print(f"route {i}: {rec['status']}, DS {rec['scores']['score_composed']:.2f}")
    from letfuser_bench.agents.letfuser.controller import ControllerConfig

    if not trace.rows:
        print("error: the agent drove no tick (see the route statuses above)", file=sys.stderr)
        return 1
    _summary(trace.rows, ControllerConfig().min_throttle)
    return 0


if __name__ == "__main__":
    sys.exit(main())
