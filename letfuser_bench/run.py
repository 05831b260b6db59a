"""Evaluate an agent on a route set: ``python -m letfuser_bench.run --scenario 1WA``.

Prints a progress bar over routes, then a table of every route and the
global DS / RC / IP, and writes the leaderboard results file (atomically,
after every route). Exit status: 0 when the evaluation finished (even if the
agent failed routes), 2 for bad input, 1 for an internal failure.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
import traceback
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

__all__ = ["main", "parse_subset", "BadInput"]

DEFAULT_AGENT = "letfuser"  # the shipped lite weights (agents/letfuser/weights/MODEL_CARD.md)


class BadInput(Exception):
    """A user error: printed as one line, exit status 2."""


def parse_subset(text: str, n: int) -> list[int]:
    """'0-4,7' → [0, 1, 2, 3, 4, 7] (route positions, each < n)."""
    out: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                a, b = (int(x) for x in part.split("-", 1))
                rng = list(range(a, b + 1))
                if a > b:
                    raise ValueError
            else:
                rng = [int(part)]
        except ValueError:
            raise BadInput(f"--routes-subset {text!r}: use comma-separated indices and ranges like 0-4,7") from None
        for k in rng:
            if not 0 <= k < n:
                raise BadInput(f"--routes-subset {text!r}: route {k} does not exist (the set has routes 0-{n - 1})")
            if k not in out:
                out.append(k)
    if not out:
        raise BadInput("--routes-subset selects no route")
    return sorted(out)


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.run", description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", required=True, help="1WN (normal traffic) or 1WA (adversarial events)")
    ap.add_argument("--routes", default="short", help="short | long | smoke | a shipped set name | PATH to a route XML")
    ap.add_argument("--agent", default=DEFAULT_AGENT,
                    help="registered name (expert, letfuser, still, constant, blind), package.module:Class, "
                         "path/to/file.py:Class, or path/to/file.py with get_entry_point()")
    ap.add_argument("--agent-config", default="", help="file handed to the agent's setup()")
    ap.add_argument("--results", default=None, help="results file (default results/<scenario>_<routes>_<agent>.json)")
    ap.add_argument("--resume", action="store_true", help="continue the results file from its progress")
    ap.add_argument("--overwrite", action="store_true", help="replace an existing results file")
    ap.add_argument("--seed", default="0", help="run seed (non-negative integer)")
    ap.add_argument("--repetitions", default="1", help="runs per route")
    ap.add_argument("--workers", default="1", help="parallel worker processes")
    ap.add_argument("--record", default=None, metavar="DIR", help="write one MP4 of the composite view per route")
    ap.add_argument("--routes-subset", default=None, help="route positions to run, e.g. 0-4,7 (each in the traffic of a full run)")
    ap.add_argument("--agent-timeout", default="60", help="seconds one run_step may take")
    ap.add_argument("--track", default=None, help="sensor limits: lb1 (4 cameras) or letfuser (6 cameras); "
                                                  "default: letfuser for the LeTFuser agent, lb1 otherwise")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


def _int(name: str, value: str, lo: int) -> int:
    try:
        v = int(value)
    except ValueError:
        raise BadInput(f"--{name} {value!r}: must be an integer >= {lo}") from None
    if v < lo:
        raise BadInput(f"--{name} {value!r}: must be an integer >= {lo}")
    return v


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return _run(args)
    except BadInput as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: the results file holds every finished route; rerun with --resume", file=sys.stderr)
        return 130
    except Exception:  # noqa: BLE001 - an internal failure, reported as such
        traceback.print_exc()
        print("internal error: please report it with the traceback above", file=sys.stderr)
        return 1


def _preflight_child(cls: type, config: str, conn) -> None:
    from agents.base import AgentInputError

    message, fingerprint = "", ""
    try:
        agent = cls(config)
        try:
            fingerprint = str(agent.fingerprint()) if hasattr(agent, "fingerprint") else ""
        except Exception:  # noqa: BLE001 - agent code: the run goes on without it
            fingerprint = ""
        try:
            agent.destroy()
        except Exception:  # noqa: BLE001 - agent code
            pass
    except AgentInputError as e:
        message = str(e)
    except Exception:  # noqa: BLE001 - agent code: recorded per route as the leaderboard does
        pass
    conn.send((message, fingerprint))
    conn.close()


def _preflight(cls: type, config: str, name: str) -> str:
    """Build the agent once before anything is written: a bad config or weights file is the
    user's input (exit 2); any other setup fault is left for the routes to record. Returns
    the agent's :meth:`~agents.base.AutonomousAgent.fingerprint` (``""`` if it has none).

    It runs in a forked child so that this process never starts torch's OpenMP threads,
    which a later fork of the route workers would inherit in a broken state (a hang).
    """
    import multiprocessing as mp

    ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    receiver, sender = ctx.Pipe(duplex=False)
    child = ctx.Process(target=_preflight_child, args=(cls, config, sender), daemon=True)
    child.start()
    sender.close()
    try:
        message, fingerprint = receiver.recv() if receiver.poll(300) else ("", "")
    except EOFError:  # the child died: the routes will record whatever kills the agent
        message, fingerprint = "", ""
    child.join(30)
    if message:
        raise BadInput(f"--agent {name}: {message}")
    return fingerprint


def agent_fingerprint(config: str, fingerprint: str) -> str:
    """sha256 over the agent config file's bytes (no file, e.g. a folder or none: empty) and
    the agent's own fingerprint: what :attr:`RunIdentity.agent_fingerprint` stores."""
    import hashlib

    digest = hashlib.sha256(Path(config).read_bytes() if config and Path(config).is_file() else b"")
    digest.update(b"\0" + fingerprint.encode())
    return digest.hexdigest()


def _run(args: argparse.Namespace) -> int:
    from envs.scenarios.base import SCENARIOS
    from letfuser_bench.agent_loader import AgentSpecError, resolve_agent
    from letfuser_bench.results import ResultsFile, ResultsFileError, RunIdentity, file_sha256
    from letfuser_bench.routes import RouteFileError, load_route_set
    from letfuser_bench.sensor_limits import SENSOR_TRACKS

    if args.scenario not in SCENARIOS:
        raise BadInput(f"--scenario {args.scenario!r}: valid scenarios are {', '.join(SCENARIOS)}")
    seed = _int("seed", args.seed, 0)
    reps = _int("repetitions", args.repetitions, 1)
    workers = _int("workers", args.workers, 1)
    try:
        agent_timeout = float(args.agent_timeout)
        if not agent_timeout > 0:
            raise ValueError
    except ValueError:
        raise BadInput(f"--agent-timeout {args.agent_timeout!r}: must be a positive number of seconds") from None
    try:
        resolved = resolve_agent(args.agent)
    except AgentSpecError as e:
        raise BadInput(str(e)) from None
    if args.agent_config and not Path(args.agent_config).exists():
        raise BadInput(f"--agent-config {args.agent_config!r}: no such file")
    track = args.track or ("letfuser" if args.agent == "letfuser" or resolved.spec.startswith("agents.letfuser") else "lb1")
    if track not in SENSOR_TRACKS:
        raise BadInput(f"--track {track!r}: valid tracks are {', '.join(SENSOR_TRACKS)}")
    try:
        route_file, planned = load_route_set(args.routes)
    except RouteFileError as e:
        raise BadInput(str(e)) from None
    positions = parse_subset(args.routes_subset, len(planned)) if args.routes_subset else list(range(len(planned)))
    set_name = route_file.stem
    agent_name = args.agent if "/" not in args.agent and ":" not in args.agent else resolved.cls.__name__
    results_path = Path(args.results or f"results/{args.scenario}_{set_name}_{agent_name}.json")
    if results_path.exists() and not args.resume and not args.overwrite:
        raise BadInput(f"--results {results_path}: the file exists; pass --resume to continue it, "
                       f"--overwrite to replace it, or another --results path")
    fingerprint = _preflight(resolved.cls, args.agent_config, args.agent)  # after the cheap checks: it builds the agent
    try:
        results_path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise BadInput(f"--results {results_path}: cannot create its folder ({e.strerror})") from None
    identity = RunIdentity(
        route_set=set_name + (f"[{args.routes_subset}]" if args.routes_subset else ""),
        route_file_sha256=file_sha256(route_file), scenario=args.scenario, agent=resolved.spec,
        agent_config=args.agent_config, seed=seed, repetitions=reps, sensor_track=track,
        agent_fingerprint=agent_fingerprint(args.agent_config, fingerprint),
    )
    jobs_all = []
    from letfuser_bench.evaluator import RouteJob

    for n, pos in enumerate(positions):
        for rep in range(reps):
            jobs_all.append(RouteJob(index=n * reps + rep, route=planned[pos], agent_spec=resolved.spec,
                                     agent_config=args.agent_config, scenario=args.scenario, seed=seed,
                                     repetition=rep, sensor_track=track, agent_timeout=agent_timeout,
                                     record_dir=args.record, seed_index=pos * reps + rep))
    try:
        results = ResultsFile.open(results_path, identity, len(jobs_all), resume=args.resume)
    except ResultsFileError as e:
        raise BadInput(str(e)) from None
    pending = set(results.pending_indices())
    jobs = [j for j in jobs_all if j.index in pending]
    if results.resumed:
        print(f"resuming {results_path}: {len(jobs_all) - len(jobs)} of {len(jobs_all)} routes already done")
    from letfuser_bench.parallel import run_jobs

    t0 = time.perf_counter()
    stopped = run_jobs(jobs, resolved.cls, resolved.spec, results, workers=workers, quiet=args.quiet)
    if not stopped:
        results.finish()
    print()
    print(results.render())
    wall = time.perf_counter() - t0
    print(f"\nresults: {results_path}  ({len(jobs)} routes in {wall:.0f} s wall)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
