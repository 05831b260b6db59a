"""Evaluate an agent on a route set: ``python -m letfuser_bench.run --scenario 1WA``.

Prints a progress bar over routes, then a table of every route and the
global DS / RC / IP, and writes the leaderboard results file (atomically,
after every route). Exit status: 0 when the evaluation finished (even if the
agent failed routes); 2 for bad input, and for an agent whose sensors the
track forbids (the run stops, entry status ``Rejected``); 1 when the simulator
crashed (the run stops, entry status ``Crashed``: rerun with ``--resume``) or
for an internal failure. A run that stops prints its reason on stderr.

Every check of the user's input (flags, route file, results and record paths,
the results file's lock and, on ``--resume``, the file's tamper checks) is
decided before any agent is built; a refusal writes nothing (no results file,
no folder, no lock file).
"""
from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

__all__ = ["main", "parse_subset", "BadInput"]

DEFAULT_AGENT = "letfuser"  # the shipped lite weights (agents/letfuser/weights/MODEL_CARD.md)
MAX_AGENT_TIMEOUT_S = 86_400.0  #: the longest --agent-timeout accepted: one day [s]
MAX_REPETITIONS = 1_000  #: the most --repetitions accepted (runs per route)


class BadInput(Exception):
    """A user error: printed as one line, exit status 2."""


def parse_subset(text: str, n: int) -> list[int]:
    """'0-4,7' → [0, 1, 2, 3, 4, 7] (route positions, each < n). Every bound is checked
    against ``n`` before a range is expanded, so a huge range costs nothing."""
    out: set[int] = set()
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                a, b = (int(x) for x in part.split("-", 1))
            else:
                a = b = int(part)
            if a > b:
                raise ValueError
        except ValueError:
            raise BadInput(f"--routes-subset {text!r}: use comma-separated indices and ranges like 0-4,7") from None
        for k in (a, b):
            if not 0 <= k < n:
                raise BadInput(f"--routes-subset {text!r}: route {k} does not exist (the set has routes 0-{n - 1})")
        out.update(range(a, b + 1))
    if not out:
        raise BadInput("--routes-subset selects no route")
    return sorted(out)


LEADERBOARD_ENV: dict[str, str] = {
    "routes": "ROUTES",
    "agent": "TEAM_AGENT",
    "agent_config": "TEAM_CONFIG",
    "results": "CHECKPOINT_ENDPOINT",
    "track": "CHALLENGE_TRACK_CODENAME",
    "repetitions": "REPETITIONS",
    "resume": "RESUME",
    "debug": "DEBUG_CHALLENGE",
    "record": "RECORD_PATH",
}
"""``run_evaluation.sh``'s variables, read for a flag the command line leaves out (an empty
value counts as unset)."""

DEFAULTS: dict[str, Any] = {"routes": "short", "agent": DEFAULT_AGENT, "agent_config": "", "results": None,
                            "track": None, "repetitions": "1", "resume": False, "debug": "0", "record": None}
"""Values of the flags that neither the command line nor :data:`LEADERBOARD_ENV` gives."""

IGNORED_LEADERBOARD_FLAGS: tuple[str, ...] = ("--host", "--port", "--trafficManagerPort", "--trafficManagerSeed",
                                              "--carlaProviderSeed", "--timeout", "--scenarios")
"""Flags of ``leaderboard_evaluator.py`` that mean nothing here (there is no CARLA server, and the
scenario triggers come with the route file): accepted, with a note, and ignored."""

LEADERBOARD_TRACKS: tuple[str, ...] = ("SENSORS", "MAP")
"""The leaderboard's track names ``--track`` accepts beside the sensor-limit tracks."""


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.run", description=__doc__.splitlines()[0],
                                 epilog="Leaderboard style: --checkpoint is --results, --resume=True|False, "
                                        "--track SENSORS, the run_evaluation.sh variables (ROUTES, TEAM_AGENT, "
                                        "TEAM_CONFIG, CHECKPOINT_ENDPOINT, CHALLENGE_TRACK_CODENAME, REPETITIONS, "
                                        "RESUME, DEBUG_CHALLENGE, RECORD_PATH) stand in for absent flags; "
                                        + ", ".join(IGNORED_LEADERBOARD_FLAGS) + " are ignored.")
    ap.add_argument("--scenario", required=True, help="1WN (normal traffic) or 1WA (adversarial events)")
    ap.add_argument("--routes", default=None, help="short | long | smoke | a shipped set name | PATH to a route XML "
                                                   "(default: short)")
    ap.add_argument("--agent", default=None,
                    help="registered name (expert, letfuser, still, constant, blind), package.module:Class, "
                         "path/to/file.py:Class, or path/to/file.py with get_entry_point() (default: letfuser)")
    ap.add_argument("--agent-config", default=None, help="file handed to the agent's setup()")
    ap.add_argument("--results", "--checkpoint", dest="results", default=None,
                    help="results file (default results/<scenario>_<routes>_<agent>.json)")
    ap.add_argument("--resume", nargs="?", const="True", default=None, metavar="True|False",
                    help="continue the results file from its progress (not with --overwrite)")
    ap.add_argument("--overwrite", action="store_true", help="replace an existing results file (not with --resume)")
    ap.add_argument("--seed", default="0", help="run seed (non-negative integer)")
    ap.add_argument("--repetitions", default=None, help=f"runs per route (1-{MAX_REPETITIONS}, default 1)")
    ap.add_argument("--workers", default="1", help="parallel worker processes; capped at the number of route "
                                                   "runs still to do")
    ap.add_argument("--record", default=None, metavar="DIR", help="write one MP4 of the composite view per route")
    ap.add_argument("--routes-subset", default=None,
                    help="route ids to run, e.g. 0-4,7 as the leaderboard takes them (each in the traffic of a "
                         "full run); positions with --routes-subset-by position")
    ap.add_argument("--routes-subset-by", default="id", choices=("id", "position"),
                    help="what --routes-subset counts: route ids (the leaderboard's way) or positions in the file")
    ap.add_argument("--shard", default=None, metavar="K/N",
                    help="run shard K (0 to N-1) of N: every N-th selected route from the K-th, each in the traffic "
                         "of the whole run; python -m letfuser_bench.merge joins the N files")
    ap.add_argument("--agent-timeout", default="60",
                    help=f"seconds one run_step may take (more than 0, at most {MAX_AGENT_TIMEOUT_S:.0f})")
    ap.add_argument("--track", default=None,
                    help="sensor limits: lb1 (4 cameras) or letfuser (6 cameras); the leaderboard's SENSORS is "
                         "the agent's default (letfuser for the LeTFuser agent, lb1 otherwise); there is no MAP")
    ap.add_argument("--debug", default=None, metavar="LEVEL",
                    help="0: quiet about agent faults; 1 or more: print each agent fault with its traceback")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    ap.add_argument("--backend", default="local", choices=("local", "ray"),
                    help="where routes run: local (--workers supervised processes) or ray (one Ray task per route; "
                         "pip install -e '.[ray]'; docs/cluster.md)")
    ap.add_argument("--address", default=None, metavar="auto|HOST:PORT",
                    help="--backend ray: the cluster (auto, or a head node's HOST:PORT); default: a local Ray "
                         "instance sized to this machine's cores")
    from letfuser_bench.backends.inference import SHARE_MODES

    ap.add_argument("--shared-model", default="off", choices=SHARE_MODES,
                    help="--backend local: off (each worker builds the agent's network), exact (one inference "
                         "process serves every worker's network, results unchanged) or batched (it batches "
                         "their run_step calls: faster, not bit-reproducible); agents that support it: letfuser")
    for flag in IGNORED_LEADERBOARD_FLAGS:
        ap.add_argument(flag, default=None, help=argparse.SUPPRESS)
    return ap


def _parse_bool(name: str, value: Any) -> bool:
    """``--resume=True`` and the like: True/False, 1/0, yes/no, on/off (any case)."""
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in ("true", "1", "yes", "on"):
        return True
    if text in ("false", "0", "no", "off"):
        return False
    raise BadInput(f"--{name} {value!r}: give True or False (or 1 / 0)")


def parse_args(argv: list[str] | None, environ: Any = None) -> argparse.Namespace:
    """The command line, with :data:`LEADERBOARD_ENV` standing in for absent flags and
    :data:`DEFAULTS` for the rest; ``resume`` becomes a bool and ``debug`` an int. Each
    ignored leaderboard flag that was given prints one note on stderr."""
    environ = os.environ if environ is None else environ
    args = _parser().parse_args(argv)
    for dest, variable in LEADERBOARD_ENV.items():
        if getattr(args, dest) is None:
            value = environ.get(variable, "")
            setattr(args, dest, value if value.strip() else DEFAULTS[dest])
    args.resume = _parse_bool("resume", args.resume)
    args.debug = _int("debug", args.debug, 0)
    for flag in IGNORED_LEADERBOARD_FLAGS:
        if getattr(args, flag.lstrip("-").replace("-", "_")) is not None:
            print(f"note: {flag} ignored: LeTFuser bench runs no CARLA server, and scenario triggers come with "
                  "the route file", file=sys.stderr)
    return args


def select_routes(text: str | None, by: str, route_ids: list[str]) -> list[int]:
    """Route positions a ``--routes-subset`` selects, ascending: by route id (``by="id"``,
    ranges like ``0-4`` over integer ids, as the leaderboard reads them) or by position in
    the file (``by="position"``). None: every route. BadInput names a missing id."""
    if not text:
        return list(range(len(route_ids)))
    if by == "position":
        return parse_subset(text, len(route_ids))
    where = {rid: k for k, rid in enumerate(route_ids)}
    out: set[int] = set()
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        if part in where:
            out.add(where[part])
            continue
        try:
            a, b = (int(x) for x in part.split("-", 1))
            if a > b:
                raise ValueError
        except ValueError:
            raise BadInput(f"--routes-subset {text!r}: route id {part!r} is not in the file (its ids: "
                           f"{_id_summary(route_ids)}); give ids and ranges like 0-4,7, or "
                           f"--routes-subset-by position") from None
        for k in range(a, min(b, a + len(route_ids)) + 1):  # a range longer than the file has a missing id
            if str(k) not in where:
                raise BadInput(f"--routes-subset {text!r}: route id {k} is not in the file (its ids: "
                               f"{_id_summary(route_ids)})")
            out.add(where[str(k)])
    if not out:
        raise BadInput("--routes-subset selects no route")
    return sorted(out)


def _id_summary(route_ids: list[str]) -> str:
    shown = ", ".join(route_ids[:8])
    return shown + (f", ... ({len(route_ids)} routes)" if len(route_ids) > 8 else "")


def parse_shard(text: str | None) -> tuple[int, int] | None:
    """``"K/N"`` → (K, N) with 0 <= K < N; None for no ``--shard``."""
    if text is None:
        return None
    try:
        k_text, n_text = text.split("/")
        k, n = int(k_text), int(n_text)
    except ValueError:
        raise BadInput(f"--shard {text!r}: give K/N, shard K (from 0) of N, e.g. 0/4") from None
    if not 0 <= k < n:
        raise BadInput(f"--shard {text!r}: K counts from 0 to N-1 (the shards of 4 are 0/4, 1/4, 2/4 and 3/4)")
    return k, n


def _check_agent_config(path: str) -> None:
    """``--agent-config`` must be a regular file or a folder (a checkpoint folder is a common
    leaderboard TEAM_CONFIG); a device, FIFO or socket would be read for ever."""
    import stat

    if not path:
        return
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise BadInput(f"--agent-config {path!r}: no such file") from None
    except OSError as e:
        raise BadInput(f"--agent-config {path!r}: cannot be read ({e.strerror})") from None
    if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):
        raise BadInput(f"--agent-config {path!r}: not a regular file or a folder; pass the agent's config file")


def _sensor_track(given: str | None, agent: str, spec: str) -> str:
    """The sensor-limit track: ``--track`` as given, the leaderboard's SENSORS read as the
    agent's default (letfuser for the LeTFuser agent, lb1 otherwise); MAP refused."""
    from letfuser_bench.sensor_limits import SENSOR_TRACKS

    default = "letfuser" if agent == "letfuser" or spec.startswith("letfuser_bench.agents.letfuser") else "lb1"
    if given is None or given == "SENSORS":
        return default
    if given == "MAP":
        raise BadInput("--track MAP: this benchmark has no MAP track (no HD-map sensor); run with --track SENSORS "
                       f"or one of {', '.join(SENSOR_TRACKS)}")
    if given not in SENSOR_TRACKS:
        raise BadInput(f"--track {given!r}: valid tracks are {', '.join(SENSOR_TRACKS)} (SENSORS: the agent's "
                       "default)")
    return given


def _int(name: str, value: str, lo: int, hi: int | None = None) -> int:
    """``--name value`` as an integer in [lo, hi] (no upper bound when ``hi`` is None)."""
    bounds = f">= {lo}" if hi is None else f"from {lo} to {hi}"
    try:
        v = int(value)
    except ValueError:
        raise BadInput(f"--{name} {value!r}: must be an integer {bounds}") from None
    if v < lo or (hi is not None and v > hi):
        raise BadInput(f"--{name} {value!r}: must be an integer {bounds}")
    return v


def _seconds(name: str, value: str, hi: float) -> float:
    """``--name value`` as a finite number of seconds in (0, hi] [s]."""
    try:
        v = float(value)
    except ValueError:
        v = math.nan
    if not (math.isfinite(v) and 0 < v <= hi):
        raise BadInput(f"--{name} {value!r}: must be a finite number of seconds, more than 0 and at most {hi:.0f}")
    return v


def _make_folders(folder: Path) -> list[Path]:
    """Create ``folder`` and its missing parents; returns those created, deepest first
    (so a refused run can remove them). BadInput if one cannot be created."""
    missing: list[Path] = []
    probe = folder
    while not probe.exists():
        missing.append(probe)
        probe = probe.parent
    for path in reversed(missing):
        try:
            path.mkdir()
        except FileExistsError:
            pass
        except OSError as e:
            _remove_empty(missing)
            raise BadInput(f"--results: cannot create the folder {path} ({e.strerror}); "
                           "pass a results path in a folder you can write") from None
    return missing


def _remove_empty(folders: list[Path]) -> None:
    """Remove each of ``folders`` (deepest first) that is empty; keep the rest."""
    for path in folders:
        try:
            path.rmdir()
        except OSError:
            pass


def _stop_message(results, jobs: list, track: str) -> tuple[str, int]:
    """Why a stopped run stopped (one line for stderr) and its exit status: 2 for invalid
    sensors (``Rejected``), 1 for a simulator crash (``Crashed``)."""
    from letfuser_bench.results import RERUN_STATUSES
    from letfuser_bench.scoring.statistics import ENTRY_REJECTED

    ran = {j.index for j in jobs}
    stopping = [r for r in results.records if r["index"] in ran and r["status"] in RERUN_STATUSES]
    record = stopping[0] if stopping else None
    meta = record["meta"] if record else {}
    reason = " ".join(str(meta.get("agent_error") or meta.get("error") or "no reason recorded").split())
    if len(reason) > 300:
        reason = reason[:297] + "..."
    where = f"route {record['route_id']} (record {record['index']}): {record['status']}: " if record else ""
    if results.entry_status == ENTRY_REJECTED:
        return (f"error: the run stopped (entry status {results.entry_status}): {where}{reason}; make the agent's "
                f"sensors fit --track {track} (letfuser_bench.sensor_limits), then rerun with --resume", 2)
    return (f"error: the run stopped (entry status {results.entry_status}): {where}{reason}; the simulator "
            "failed (the record's meta.error holds the exception): rerun with --resume to run the route again, "
            "and report it if it repeats", 1)


def main(argv: list[str] | None = None) -> int:
    try:
        return _run(parse_args(argv))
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


PREFLIGHT_IMPORT_WAIT_S = 300.0
"""How long a spawned check may take to import the agent's module [s], before its setup is
timed against ``--agent-timeout``."""


def _preflight_child(target: type | str, config: str, conn) -> None:
    from letfuser_bench.agents.base import AgentInputError

    message, fingerprint = "", ""
    torch = sys.modules.get("torch")
    if torch is not None:  # a forked child of a process that ran torch: one thread, as the route workers
        from letfuser_bench.evaluator import AGENT_TORCH_THREADS

        torch.set_num_threads(AGENT_TORCH_THREADS)
    try:
        if isinstance(target, str):  # a spawned child: resolve the spec again
            from letfuser_bench.agent_loader import resolve_agent

            target = resolve_agent(target).cls
        conn.send(("ready", ""))  # imports done: the agent timeout counts from here
        agent = target(config)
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
    except BaseException:  # noqa: BLE001 - agent code (sys.exit() too): recorded per route as the leaderboard does
        pass
    conn.send(("done", message, fingerprint))
    conn.close()


def _preflight(cls: type, config: str, name: str, timeout_s: float = 300.0, spec: str | None = None) -> str:
    """Build the agent once before anything is written: a bad config or weights file is the
    user's input (exit 2); any other setup fault is left for the routes to record. Returns
    the agent's :meth:`~agents.base.AutonomousAgent.fingerprint` (``""`` if it has none).

    It runs in a forked child so that this process never starts torch's OpenMP threads,
    which a later fork of the route workers would inherit in a broken state (a hang). Where
    this process has run torch already (``main`` called from a program that uses it), the
    child works with one torch thread, as every route worker does, so it never enters the
    thread pool it inherited. Off Linux the child is spawned and resolves ``spec`` itself.
    """
    import multiprocessing as mp

    spawn = spec is not None and not sys.platform.startswith("linux")
    ctx = mp.get_context("spawn" if spawn else "fork")
    receiver, sender = ctx.Pipe(duplex=False)
    child = ctx.Process(target=_preflight_child, args=(spec if spawn else cls, config, sender), daemon=True)
    child.start()
    sender.close()
    message, fingerprint = "", ""
    try:
        first = receiver.recv() if receiver.poll(PREFLIGHT_IMPORT_WAIT_S if spawn else timeout_s) else None
        if first is not None and first[0] == "ready":  # a spawned child's imports took their time
            first = receiver.recv() if receiver.poll(timeout_s) else None
        if first is not None and first[0] == "done":
            message, fingerprint = first[1], first[2]
    except EOFError:  # the child died: the routes will record whatever kills the agent
        pass
    child.join(1.0)
    if child.is_alive():  # setup overran the agent timeout: the routes record it
        child.kill()
        child.join()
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
    from letfuser_bench.agent_loader import AgentSpecError, resolve_agent
    from letfuser_bench.envs.scenarios.base import SCENARIOS
    from letfuser_bench.results import (
        OutputPathError,
        ResultsFile,
        ResultsFileError,
        ResultsLock,
        check_output_folder,
        remove_stale_temporaries,
        resolve_output_file,
    )
    from letfuser_bench.routes import RouteFileError, load_route_set
    if args.resume and args.overwrite:
        raise BadInput("--resume and --overwrite contradict each other: pass --resume to continue the results "
                       "file, or --overwrite to replace it")
    if args.scenario not in SCENARIOS:
        raise BadInput(f"--scenario {args.scenario!r}: valid scenarios are {', '.join(SCENARIOS)}")
    seed = _int("seed", args.seed, 0)
    reps = _int("repetitions", args.repetitions, 1, MAX_REPETITIONS)
    workers = _int("workers", args.workers, 1)
    agent_timeout = _seconds("agent-timeout", args.agent_timeout, MAX_AGENT_TIMEOUT_S)
    backend = _backend_options(args.backend, args.address, workers, args.shared_model)
    try:
        resolved = resolve_agent(args.agent)
    except AgentSpecError as e:
        raise BadInput(str(e)) from None
    _check_agent_config(args.agent_config)
    track = _sensor_track(args.track, args.agent, resolved.spec)
    try:
        route_file, planned = load_route_set(args.routes)
    except RouteFileError as e:
        raise BadInput(str(e)) from None
    positions = select_routes(args.routes_subset, args.routes_subset_by, [r.id for r in planned])
    shard = parse_shard(args.shard)
    if shard is not None and shard[1] > len(positions):
        raise BadInput(f"--shard {args.shard}: {shard[1]} shards of {len(positions)} selected routes would leave "
                       "some empty; use at most as many shards as routes")
    set_name = route_file.stem
    agent_name = args.agent if "/" not in args.agent and ":" not in args.agent else resolved.cls.__name__
    results_path = Path(args.results or f"results/{args.scenario}_{set_name}_{agent_name}.json")
    try:
        target = resolve_output_file(results_path)  # a symlink's target; refuses dirs, devices, /proc, ...
    except OutputPathError as e:
        raise BadInput(f"--results {results_path}: {e}") from None
    if args.record is not None:
        try:
            check_output_folder(args.record)
        except OutputPathError as e:
            raise BadInput(f"--record {args.record}: {e}") from None
    if target.exists() and not args.resume and not args.overwrite:
        raise BadInput(f"--results {results_path}: the file exists; pass --resume to continue it, "
                       f"--overwrite to replace it, or another --results path")
    created = _make_folders(target.parent)
    lock = ResultsLock(target)
    try:
        try:
            lock.acquire()  # held to the end: a second run on this file is refused
        except ResultsFileError as e:
            raise BadInput(str(e)) from None
        remove_stale_temporaries(target)  # a killed run's; ours only, under the lock
        if args.resume and target.exists():  # the tamper checks, before the agent is built
            try:
                ResultsFile.load(target).verify()
            except ResultsFileError as e:
                raise BadInput(str(e)) from None
        return _evaluate(args, CheckedRun(resolved, track, route_file, tuple(planned), tuple(positions), set_name,
                                          results_path, target, seed, reps, workers, agent_timeout,
                                          _absolute(args.agent_config), _absolute(args.record) or None, shard,
                                          backend))
    finally:
        lock.release()
        _remove_empty(created)


def _backend_options(kind: str, address: str | None, workers: int, shared_model: str = "off") -> Any:
    """``--backend`` / ``--address`` / ``--shared-model`` as ``backends.BackendOptions``; BadInput
    for an address without Ray, a malformed address, Ray not installed, or a shared model on Ray."""
    from letfuser_bench.backends import BackendError, BackendOptions, check_address

    try:
        if kind != "ray":
            if address is not None:
                raise BackendError(f"--address {address}: only --backend ray reaches a cluster; add --backend ray")
            return BackendOptions("local", workers, shared_model=shared_model)
        if shared_model != "off":
            raise BackendError(f"--shared-model {shared_model}: the inference server serves local workers only; "
                               "drop it or use --backend local")
        from letfuser_bench.backends.ray_backend import import_ray

        import_ray()
        return BackendOptions("ray", workers, check_address(address) if address is not None else None)
    except BackendError as e:
        raise BadInput(str(e)) from None


def _prepare_backend(options: Any) -> None:
    """``backends.prepare``: BadInput when the backend cannot run (a Ray cluster unreachable)."""
    from letfuser_bench.backends import BackendError, prepare

    if options is None:
        return
    try:
        prepare(options)
    except BackendError as e:
        raise BadInput(str(e)) from None


def _absolute(path: str | None) -> str:
    """``path`` made absolute against the folder the run started in (``""`` for none)."""
    return str(Path(path).absolute()) if path else ""


def _fault_printer():
    """``--debug 1``: a callback printing each route's agent fault, with its traceback, on stderr."""

    def show(outcome: Any) -> None:
        meta = outcome.record.get("meta", {})
        if outcome.error or meta.get("agent_error"):
            print(f"\n[debug] route {outcome.record['route_id']} (record {outcome.record['index']}): "
                  f"{outcome.record['status']}\n{outcome.error or meta.get('agent_error')}", file=sys.stderr)

    return show


@dataclass(frozen=True)
class CheckedRun:
    """The user's input to one run, every part checked (:func:`_run`)."""

    resolved: Any
    """The agent (``agent_loader.resolve_agent``): ``.cls`` and canonical ``.spec``."""
    track: str
    """Sensor-limit track name."""
    route_file: Path
    """The route file."""
    planned: tuple
    """Every route of the file, planned (``routes.PlannedRoute``)."""
    positions: tuple[int, ...]
    """Route positions to run (``--routes-subset``), ascending."""
    set_name: str
    """Route-set name (the file's stem)."""
    results_path: Path
    """``--results`` as given (or the default)."""
    target: Path
    """Where the results file is written (a symlink's target; ``results.resolve_output_file``)."""
    seed: int
    """Run seed."""
    reps: int
    """Runs per route."""
    workers: int
    """Worker processes asked for (capped at the pending route runs when they start)."""
    agent_timeout: float
    """Seconds one ``run_step`` may take [s]."""
    agent_config: str = ""
    """The agent config as an absolute path (``""``: none): an agent that changes the working
    folder moves nothing the harness reads or writes."""
    record_dir: str | None = None
    """``--record`` as an absolute path, or None."""
    shard: tuple[int, int] | None = None
    """``--shard K/N`` as (K, N), or None (the whole selection)."""
    backend: Any = None
    """Where routes run (``backends.BackendOptions``); None: ``workers`` local processes."""


def _evaluate(args: argparse.Namespace, run: CheckedRun) -> int:
    """The checked run, under the results file's lock: preflight the agent, open the results
    file, drive the pending routes, print the table; the exit status."""
    from letfuser_bench.results import ResultsFile, ResultsFileError, RunIdentity, file_sha256

    fingerprint = _preflight(run.resolved.cls, args.agent_config, args.agent,  # the agent is built only now
                             run.agent_timeout, spec=run.resolved.spec)
    identity = RunIdentity(
        route_set=run.set_name + (f"[{args.routes_subset}]" if args.routes_subset else ""),
        route_file_sha256=file_sha256(run.route_file), scenario=args.scenario, agent=run.resolved.spec,
        agent_config=args.agent_config, seed=run.seed, repetitions=run.reps, sensor_track=run.track,
        agent_fingerprint=agent_fingerprint(args.agent_config, fingerprint),
        shard=f"{run.shard[0]}/{run.shard[1]}" if run.shard is not None else "",
    )
    from letfuser_bench.evaluator import RouteJob

    selected = list(enumerate(run.positions))  # (n-th selected route, its position in the file)
    if run.shard is not None:
        selected = selected[run.shard[0]::run.shard[1]]
    jobs_all, run_indices = [], []
    for n, pos in selected:
        for rep in range(run.reps):
            jobs_all.append(RouteJob(index=len(jobs_all), route=run.planned[pos], agent_spec=run.resolved.spec,
                                     agent_config=run.agent_config, scenario=args.scenario, seed=run.seed,
                                     repetition=rep, sensor_track=run.track, agent_timeout=run.agent_timeout,
                                     record_dir=run.record_dir, seed_index=pos * run.reps + rep))
            run_indices.append(n * run.reps + rep)  # this record's index in the whole run
    try:
        _prepare_backend(run.backend)  # Ray importable and reached before the file is written
        results = ResultsFile.open(run.target, identity, len(jobs_all), resume=args.resume,
                                   run_indices=run_indices if run.shard is not None else None)
    except ResultsFileError as e:
        raise BadInput(str(e)) from None
    pending = set(results.pending_indices())
    jobs = [j for j in jobs_all if j.index in pending]
    if results.resumed:
        print(f"resuming {run.results_path}: {len(jobs_all) - len(jobs)} of {len(jobs_all)} routes already done")
        if results.checksum_missing:
            print(f"note: {run.results_path} has no records checksum (an older version wrote it); its scores were "
                  "recomputed and agree, and the checksum is added now")
    from letfuser_bench.backends import BackendOptions, run_jobs

    t0 = time.perf_counter()
    workers = min(run.workers, max(len(jobs), 1))  # never more processes than route runs to do
    backend = run.backend or BackendOptions("local", workers)
    stopped = run_jobs(jobs, run.resolved.cls, run.resolved.spec, results, workers=workers, quiet=args.quiet,
                       on_outcome=_fault_printer() if args.debug >= 1 else None,
                       backend=dataclasses.replace(backend, workers=workers))
    if not stopped:
        results.finish()
    print()
    print(results.render())
    wall = time.perf_counter() - t0
    print(f"\nresults: {run.target}  ({len(jobs)} routes in {wall:.0f} s wall)")
    if stopped:
        message, status = _stop_message(results, jobs, run.track)
        print(message, file=sys.stderr)
        return status
    return 0


if __name__ == "__main__":
    sys.exit(main())
