"""Soak test of the harness: many route runs, agent faults of every kind, SIGKILLs and resumes.

"Nothing lost, nothing silent", under load. Builds a route file of ``--routes`` short routes
(default 200) from the smoke set (each smoke route cut to 15-40 m of its first straight, start
and length varied per route, ids "0".."N-1"), writes one agent file whose behaviour on a route
is chosen from its global plan (a digest of the plan's GPS points, looked up in a table this
script writes next to the agent), and evaluates it with ``python -m letfuser_bench.run
--workers W --agent-timeout 2`` (``--agent-timeout``) twice:

* the reference: one uninterrupted run;
* the soak: the same command, killed ``--kills`` times (SIGKILL to its whole process group; it
  runs in a session of its own) and continued with ``--resume`` after each kill, then to the end.
  Each segment is killed after the CLI's start-up time (the reference's wall time less the
  route time it prints) plus a seeded uniform 0.3-1.5 × G, G being the reference's route time
  for the routes still without a record, shared among the kills left (+1), so that most kills
  land mid-route and the run rarely ends before its last kill (then fewer kills are counted).

Behaviours, in a fixed cycle over the route index (of every 20 routes: 14 drive, 2 raise, and
one each of the others):

    drive   throttle 0.5, then brake from tick B (B past the route's end for 3 drives in 4):
            deterministic
    raise   RuntimeError at tick N
    exit    sys.exit() in run_step at tick N
    hang    ``while True: pass`` at tick N (beyond --agent-timeout)
    die     os._exit(3) at tick N
    native  ctypes.string_at(0) at tick N (SIGSEGV)

Checks (any failure: exit status 1):

* records: each results file holds exactly one record per route (indices 0..N-1 once each,
  the right route id), progress [N, N], and no record of a stopped run (``Simulation crashed``,
  ``Rejected``); every snapshot read after a kill parses and holds no duplicate.
* equality: the soak file equals the reference route by route, ``meta.duration_system`` (wall
  clock) stripped. Every field is compared for the routes whose behaviour does not depend on
  timing (drive, raise, exit, die, native); a hang's record is compared on ``status``,
  ``index`` and ``route_id`` only (where the timeout strikes may differ from run to run; the
  leaderboard status may not). The global record is compared on its scores and infractions.
* expected statuses: a drive is never ``Failed - Agent crashed``; every fault route is, with
  an ``agent_error`` in its meta (none silent).
* leftovers: after each kill (5 s of grace), after each resumed run and at the end, no process
  is left whose cmdline holds the temporary folder or ``letfuser_bench``, or whose environment
  holds this soak's tag (worker processes whose cmdline names neither are caught that way),
  this script and its ancestors excluded. Processes of other people's runs (``letfuser_bench`` in the cmdline,
  without the tag) are counted apart and do not fail the check. Leftovers found are listed,
  written to the kept folder, and killed by pid so that later phases are not disturbed.
* memory: the RSS of each run's process tree (sum of VmRSS over the run and all its
  descendants) is sampled every second. The curve is reported as min / median / max per
  decile of the run's samples, and the least-squares slope [MiB/min] after the first decile
  (start-up). Fails when the median of the last decile exceeds the median of the second by
  more than max(64 MiB, 20 %).

    python benchmarks/soak.py [--routes 200] [--kills 10] [--seed 0] [--workers 2] [--keep DIR]
                              [--agent-timeout 2] [--scenario 1WN]

The kept folder holds the route file, the agent, ``reference.json`` and ``soak.json``, each
run's stdout / stderr, ``rss_*.csv``, ``leftovers.txt`` and ``summary.json``.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import textwrap
import threading
import time
import uuid
from collections import Counter
from pathlib import Path

import numpy as np

BEHAVIOUR_CYCLE = (["drive"] * 3 + ["raise"] + ["drive"] * 3 + ["exit"] + ["drive"] * 3 + ["hang"]
                   + ["drive"] * 2 + ["raise"] + ["die"] + ["drive"] * 2 + ["native"] + ["drive"])
assert len(BEHAVIOUR_CYCLE) == 20
TIMING_DEPENDENT = {"hang"}
FAULTS = {"raise", "exit", "hang", "die", "native"}
AGENT_TIMEOUT_S = 2
TAG_VAR = "LETFUSER_SOAK_TAG"
STOP_STATUSES = {"Failed - Simulation crashed", "Failed - Agent's sensors were invalid"}

PLAN_KEY_SOURCE = '''def plan_key(gps_plan):
    """Digest of a global plan's GPS points (the route's identity, as the agent sees it)."""
    pts = [(round(float(g["lat"]), 9), round(float(g["lon"]), 9)) for g, _ in gps_plan]
    return hashlib.sha1(repr(pts).encode()).hexdigest()
'''
_NS: dict = {"hashlib": hashlib}
exec(PLAN_KEY_SOURCE, _NS)  # noqa: S102 - the same source as the agent file's
plan_key = _NS["plan_key"]

AGENT_SOURCE = textwrap.dedent('''
    """Soak agent: its behaviour on a route is looked up by a digest of the route's global plan."""
    import ctypes
    import hashlib
    import json
    import os
    import sys
    from pathlib import Path

    from letfuser_bench.agents.base import AutonomousAgent, VehicleControl

    TABLE = json.loads((Path(__file__).parent / "behaviours.json").read_text())


    PLAN_KEY


    class SoakAgent(AutonomousAgent):
        def setup(self, path_to_conf_file):
            self.tick = 0
            self.spec = None

        def sensors(self):
            return [{"type": "sensor.speedometer", "id": "speed"}]

        def run_step(self, input_data, timestamp):
            if self.spec is None:
                key = plan_key(self._global_plan)
                if key not in TABLE:
                    raise RuntimeError(f"soak: unknown route plan {key}")
                self.spec = TABLE[key]
            self.tick += 1
            kind, n = self.spec["behaviour"], self.spec["tick"]
            if kind == "drive":
                if self.tick >= n:
                    return VehicleControl(steer=0.0, throttle=0.0, brake=1.0)
                return VehicleControl(steer=0.0, throttle=0.5, brake=0.0)
            if self.tick >= n:
                if kind == "raise":
                    raise RuntimeError(f"soak: raise at tick {n}")
                if kind == "exit":
                    sys.exit(f"soak: sys.exit at tick {n}")
                if kind == "hang":
                    while True:
                        pass
                if kind == "die":
                    os._exit(3)
                if kind == "native":
                    ctypes.string_at(0)
            return VehicleControl(steer=0.0, throttle=0.5, brake=0.0)
''').replace("PLAN_KEY\n", PLAN_KEY_SOURCE)


# ----------------------------------------------------------------------------------------- routes
def build_routes(n: int, folder: Path) -> tuple[Path, dict[str, dict], list[str]]:
    """Write ``routes.xml`` (n routes cut from the smoke set) and ``behaviours.json``;
    return the route file, the behaviour table (plan digest → spec) and the behaviour per index."""
    from letfuser_bench.evaluator import global_plans
    from letfuser_bench.routes import load_route_set, write_route_file

    _, smoke = load_route_set("smoke")
    straights = []
    for r in smoke:
        d = r.dense
        dyaw = np.abs(np.angle(np.exp(1j * (d.yaw - d.yaw[0]))))
        bad = np.nonzero((dyaw > np.radians(1.0)) | (d.junction >= 0))[0]
        end = float(d.cum[bad[0] - 1]) if len(bad) else d.length
        straights.append((r, end - 1.0))

    def at(r, s: float) -> np.ndarray:
        d = r.dense
        return np.array([np.interp(s, d.cum, d.points[:, 0]), np.interp(s, d.cum, d.points[:, 1])])

    routes, lengths = [], []
    for k in range(n):
        r, straight = straights[k % len(straights)]
        j = k // len(straights)
        s0 = (j * 0.731) % 4.0  # start 0-4 m into the straight
        top = min(40.0, straight - s0)
        if top < 15.0:
            raise SystemExit(f"smoke route {r.id}: its first straight ({straight:.1f} m) is too short")
        length = 15.0 + (j * 7.37) % (top - 15.0)
        pts = np.stack([at(r, s0), at(r, s0 + length)])
        yaw = float(np.interp(s0, r.dense.cum, np.unwrap(r.dense.yaw)))
        routes.append((str(k), r.town, pts, yaw, []))
        lengths.append(length)
    path = folder / "routes.xml"
    write_route_file(path, routes)

    _, planned = load_route_set(str(path))  # the check that the file loads
    assert [p.id for p in planned] == [str(k) for k in range(n)], "route ids"
    table, kinds = {}, []
    for k, p in enumerate(planned):
        gps, _ = global_plans(p.dense)
        key = plan_key(gps)
        if key in table:
            raise SystemExit(f"routes {table[key]['index']} and {k} have the same global plan")
        kind = BEHAVIOUR_CYCLE[k % len(BEHAVIOUR_CYCLE)]
        if kind == "drive":  # 3 drives in 4 never brake (the route ends first), 1 in 4 stops at tick 20-59
            tick = 10_000 if k % 4 else 20 + (k * 13) % 40
        else:
            tick = 5 + (k * 7) % 30
        table[key] = {"index": k, "behaviour": kind, "tick": tick, "length_m": round(lengths[k], 2)}
        kinds.append(kind)
    (folder / "behaviours.json").write_text(json.dumps(table, indent=1))
    return path, table, kinds


# ------------------------------------------------------------------------------------- processes
def _read(path: str) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        return b""


def _children_map() -> dict[int, list[int]]:
    kids: dict[int, list[int]] = {}
    for name in os.listdir("/proc"):
        if not name.isdigit():
            continue
        stat = _read(f"/proc/{name}/stat").decode(errors="replace")
        if not stat:
            continue
        try:
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
        except (IndexError, ValueError):
            continue
        kids.setdefault(ppid, []).append(int(name))
    return kids


def tree_rss_kib(root: int) -> tuple[int, int]:
    """(sum of VmRSS [KiB] over root and its descendants, number of processes)."""
    kids = _children_map()
    todo, total, count = [root], 0, 0
    while todo:
        pid = todo.pop()
        for line in _read(f"/proc/{pid}/status").decode(errors="replace").splitlines():
            if line.startswith("VmRSS:"):
                total += int(line.split()[1])
                count += 1
                break
        todo.extend(kids.get(pid, []))
    return total, count


def _ancestors() -> set[int]:
    """This process and its ancestors (a wrapper such as ``timeout`` holds the folder in its cmdline)."""
    out, pid = set(), os.getpid()
    while pid > 1 and pid not in out:
        out.add(pid)
        stat = _read(f"/proc/{pid}/stat").decode(errors="replace")
        try:
            pid = int(stat.rsplit(")", 1)[1].split()[1])
        except (IndexError, ValueError):
            break
    return out


def scan_processes(folder: Path, tag: str) -> tuple[list[tuple[int, str]], list[tuple[int, str]]]:
    """(ours, foreign): live processes whose cmdline holds the folder or ``letfuser_bench`` or
    whose environment holds the tag; ours are those with the folder or the tag."""
    mine = _ancestors()
    ours, foreign = [], []
    for name in os.listdir("/proc"):
        if not name.isdigit() or int(name) in mine:
            continue
        pid = int(name)
        cmd = _read(f"/proc/{pid}/cmdline").replace(b"\0", b" ").decode(errors="replace").strip()
        env = _read(f"/proc/{pid}/environ")
        state = ""
        for line in _read(f"/proc/{pid}/status").decode(errors="replace").splitlines():
            if line.startswith("State:"):
                state = line.split(None, 1)[1]
        if state.startswith("Z"):  # a zombie holds no resources; its parent is gone or reaps it
            continue
        tagged = f"{TAG_VAR}={tag}".encode() in env
        if tagged or str(folder) in cmd:
            ours.append((pid, f"[{state}] {cmd}"))
        elif "letfuser_bench" in cmd:
            foreign.append((pid, cmd))
    return ours, foreign


class Run:
    """One ``letfuser_bench.run`` process in a session of its own, its RSS sampled every second."""

    def __init__(self, cmd: list[str], env: dict, log: Path, rss: list[tuple[float, int, int]], t0: float):
        self.log_out = open(log.with_suffix(".out"), "w")
        self.log_err = open(log.with_suffix(".err"), "w")
        self.proc = subprocess.Popen(cmd, stdout=self.log_out, stderr=self.log_err, env=env,
                                     start_new_session=True)
        self.rss, self.t0 = rss, t0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._sample, daemon=True)
        self._thread.start()

    def _sample(self) -> None:
        while not self._stop.is_set() and self.proc.poll() is None:
            kib, n = tree_rss_kib(self.proc.pid)
            if kib:
                self.rss.append((time.monotonic() - self.t0, kib, n))
            self._stop.wait(1.0)

    def wait(self, timeout: float | None = None) -> int:
        rc = self.proc.wait(timeout)
        self._finish()
        return rc

    def kill(self) -> None:
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()
        self._finish()

    def _finish(self) -> None:
        self._stop.set()
        self._thread.join()
        self.log_out.close()
        self.log_err.close()


# ---------------------------------------------------------------------------------------- checks
def load_records(path: Path) -> tuple[dict, list[dict]]:
    data = json.loads(path.read_text())
    return data, data["_checkpoint"]["records"]


def check_one_each(name: str, path: Path, n: int, kinds: list[str]) -> list[str]:
    problems = []
    try:
        data, recs = load_records(path)
    except (OSError, ValueError, KeyError) as exc:
        return [f"{name}: results file unreadable: {exc}"]
    idx = Counter(int(r["index"]) for r in recs)
    missing = sorted(set(range(n)) - set(idx))
    dups = sorted(i for i, c in idx.items() if c > 1)
    extra = sorted(set(idx) - set(range(n)))
    if missing:
        problems.append(f"{name}: {len(missing)} routes without a record: {missing[:20]}")
    if dups:
        problems.append(f"{name}: {len(dups)} routes with more than one record: {dups[:20]}")
    if extra:
        problems.append(f"{name}: records of unknown indices {extra[:20]}")
    for r in recs:
        if str(r["route_id"]) not in (str(r["index"]), f"RouteScenario_{r['index']}"):
            problems.append(f"{name}: record {r['index']} has route id {r['route_id']!r}")
        if r["status"] in STOP_STATUSES:
            problems.append(f"{name}: record {r['index']} is {r['status']!r} (a stopped run)")
        k = int(r["index"])
        if 0 <= k < n:
            err = r["meta"].get("agent_error")
            if kinds[k] in FAULTS and (r["status"] != "Failed - Agent crashed" or not err):
                problems.append(f"{name}: route {k} ({kinds[k]}) is {r['status']!r}, agent_error {err!r}")
            if kinds[k] == "drive" and (r["status"] == "Failed - Agent crashed" or err):
                problems.append(f"{name}: drive route {k} is {r['status']!r}, agent_error {err!r}")
    if data["_checkpoint"].get("progress") != [n, n]:
        problems.append(f"{name}: progress {data['_checkpoint'].get('progress')} (want [{n}, {n}])")
    return problems


def _strip(rec: dict) -> dict:
    rec = json.loads(json.dumps(rec))
    rec.get("meta", {}).pop("duration_system", None)
    return rec


def _diff_fields(a, b, prefix="") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b), key=str):
            out += _diff_fields(a.get(k), b.get(k), f"{prefix}.{k}" if prefix else str(k))
        return out
    return [] if a == b else [prefix or "<root>"]


def compare_files(ref: Path, soak: Path, kinds: list[str]) -> tuple[list[str], Counter]:
    problems, timing_diffs = [], Counter()
    try:
        dref, rref = load_records(ref)
        dsoak, rsoak = load_records(soak)
    except (OSError, ValueError, KeyError) as exc:
        return [f"compare: unreadable: {exc}"], timing_diffs
    by_ref = {int(r["index"]): _strip(r) for r in rref}
    by_soak = {int(r["index"]): _strip(r) for r in rsoak}
    for k in sorted(set(by_ref) & set(by_soak)):
        a, b = by_ref[k], by_soak[k]
        kind = kinds[k] if k < len(kinds) else "?"
        if kind in TIMING_DEPENDENT:
            for f in ("status", "index", "route_id"):
                if a.get(f) != b.get(f):
                    problems.append(f"route {k} ({kind}): {f} {a.get(f)!r} (reference) != {b.get(f)!r} (soak)")
            for f in _diff_fields(a, b):
                timing_diffs[f] += 1
        else:
            fields = _diff_fields(a, b)
            if fields:
                problems.append(f"route {k} ({kind}): differs in {fields[:6]}")
    g = (dref["_checkpoint"]["global_record"], dsoak["_checkpoint"]["global_record"])
    for f in ("scores", "infractions", "status"):
        if g[0].get(f) != g[1].get(f):
            problems.append(f"global record: {f} differs: {g[0].get(f)} (reference) != {g[1].get(f)} (soak)")
    if dref.get("entry_status") != dsoak.get("entry_status"):
        problems.append(f"entry_status {dref.get('entry_status')!r} != {dsoak.get('entry_status')!r}")
    return problems, timing_diffs


def snapshot_check(path: Path, n: int) -> tuple[int, list[str]]:
    """Records in a results file read right after a kill, and its problems."""
    if not path.exists():
        return 0, []
    try:
        _, recs = load_records(path)
    except (OSError, ValueError, KeyError) as exc:
        return 0, [f"results file unreadable after a kill: {exc}"]
    idx = Counter(int(r["index"]) for r in recs)
    dups = sorted(i for i, c in idx.items() if c > 1)
    return len(recs), ([f"duplicate records after a kill: {dups[:20]}"] if dups else [])


def rss_curve(samples: list[tuple[float, int, int]]) -> dict:
    """min / median / max [MiB] per decile of the samples, slope after the first decile [MiB/min]."""
    if len(samples) < 10:
        return {"samples": len(samples), "deciles": [], "slope_mib_per_min": float("nan"), "growth_mib": 0.0,
                "flat": True}
    t = np.array([s[0] for s in samples])
    m = np.array([s[1] for s in samples]) / 1024.0
    parts = np.array_split(np.arange(len(samples)), 10)
    deciles = [(float(m[p].min()), float(np.median(m[p])), float(m[p].max())) for p in parts]
    rest = np.concatenate(parts[1:])
    slope = float(np.polyfit(t[rest], m[rest], 1)[0] * 60.0) if np.ptp(t[rest]) > 0 else 0.0
    growth = deciles[-1][1] - deciles[1][1]
    flat = growth <= max(64.0, 0.20 * deciles[1][1])
    return {"samples": len(samples), "deciles": deciles, "slope_mib_per_min": slope, "growth_mib": growth,
            "flat": bool(flat), "procs_max": max(s[2] for s in samples)}


# ------------------------------------------------------------------------------------------ main
def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", type=int, default=200, help="route runs (default 200)")
    ap.add_argument("--kills", type=int, default=10, help="SIGKILLs of the soak run, each followed by --resume")
    ap.add_argument("--seed", type=int, default=0, help="seed of the kill moments (the run seed stays 0)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scenario", default="1WN")
    ap.add_argument("--agent-timeout", type=float, default=AGENT_TIMEOUT_S,
                    help=f"the run's --agent-timeout [s] (default {AGENT_TIMEOUT_S})")
    ap.add_argument("--keep", default=None, metavar="DIR", help="work in DIR and keep it (default: a temp folder)")
    args = ap.parse_args()
    if args.routes < 1 or args.kills < 0:
        ap.error("--routes must be at least 1 and --kills at least 0")

    if args.keep:
        folder = Path(args.keep).resolve()
        folder.mkdir(parents=True, exist_ok=True)
        tmp = None
    else:
        tmp = tempfile.TemporaryDirectory(prefix="letfuser_soak_")
        folder = Path(tmp.name)
    try:
        return soak(args, folder)
    finally:
        if tmp is not None:
            tmp.cleanup()


def soak(args: argparse.Namespace, folder: Path) -> int:
    t_start = time.monotonic()
    n = args.routes
    routes, table, kinds = build_routes(n, folder)
    (folder / "soak_agent.py").write_text(AGENT_SOURCE)
    tag = uuid.uuid4().hex
    env = dict(os.environ, SDL_VIDEODRIVER="dummy", **{TAG_VAR: tag})
    problems: list[str] = []
    leftover_log: list[str] = []

    def cmd(results: Path, resume: bool) -> list[str]:
        c = [sys.executable, "-m", "letfuser_bench.run", "--scenario", args.scenario, "--routes", str(routes),
             "--agent", f"{folder / 'soak_agent.py'}:SoakAgent", "--workers", str(args.workers),
             "--agent-timeout", f"{args.agent_timeout:g}", "--results", str(results), "--quiet"]
        return c + (["--resume"] if resume else [])

    def leftovers(when: str, grace: float = 5.0) -> int:
        deadline = time.monotonic() + grace
        while True:
            ours, foreign = scan_processes(folder, tag)
            if not ours or time.monotonic() >= deadline:
                break
            time.sleep(0.25)
        if ours:
            listing = "; ".join(f"{p} {c[:160]}" for p, c in ours)
            problems.append(f"{len(ours)} process(es) left behind {when}: {listing}")
            leftover_log.append(f"== {when}")
            leftover_log.extend(f"{p} {c}" for p, c in ours)
            for pid, _ in ours:  # processes of our own runs: end them so the next phase is clean
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
        return len(ours)

    print(f"soak: {n} routes, {args.kills} kills, seed {args.seed}, --workers {args.workers}, "
          f"--agent-timeout {args.agent_timeout:g}, "
          f"folder {folder}", flush=True)
    print("behaviours:", dict(Counter(kinds)), flush=True)
    left_ref = leftovers("before the runs", grace=0.0)

    # the reference: one uninterrupted run
    ref_path = folder / "reference.json"
    for p in (ref_path, folder / "soak.json"):
        p.unlink(missing_ok=True)
    rss_ref: list[tuple[float, int, int]] = []
    t0 = time.monotonic()
    run = Run(cmd(ref_path, False), env, folder / "reference", rss_ref, t0)
    rc = run.wait()
    ref_wall = time.monotonic() - t0
    print(f"reference: exit {rc} in {ref_wall:.0f} s", flush=True)
    if rc != 0:
        problems.append(f"reference run: exit status {rc} (see reference.err)")
    left_ref += leftovers("after the reference run")

    # the soak: killed and resumed
    rng = random.Random(args.seed)
    soak_path = folder / "soak.json"
    rss_soak: list[tuple[float, int, int]] = []
    kills = resumes = fresh_starts = 0
    left_soak = 0
    segments = []
    t0 = time.monotonic()
    m = re.search(r"routes in ([0-9.]+) s wall", (folder / "reference.out").read_text())
    routes_wall = float(m.group(1)) if m else ref_wall
    startup = max(0.0, ref_wall - routes_wall)  # the CLI's own start (imports, checks) before the first route
    last_count = 0
    for attempt in range(args.kills + 1):
        resume = soak_path.exists()
        resumes += resume
        fresh_starts += not resume
        log = folder / f"soak_{attempt:02d}"
        ts = time.monotonic()
        run = Run(cmd(soak_path, resume), env, log, rss_soak, t0)
        final = attempt == args.kills
        if final:
            rc = run.wait()
            killed = False
        else:
            # the route time still to run (the reference's, pro rata), shared among the kills left
            mean_gap = routes_wall * (n - last_count) / n / (args.kills - attempt + 1)
            delay = startup + rng.uniform(0.3, 1.5) * mean_gap
            try:
                rc = run.wait(timeout=delay)
                killed = False
            except subprocess.TimeoutExpired:
                run.kill()
                rc, killed = -9, True
                kills += 1
        count, snap_problems = snapshot_check(soak_path, n)
        problems += snap_problems
        if count < last_count:
            problems.append(f"segment {attempt}: the results file went from {last_count} to {count} records")
        segments.append({"segment": attempt, "resume": resume, "killed": killed, "rc": rc,
                         "kill_after_s": None if final else round(delay, 1),
                         "seconds": round(time.monotonic() - ts, 1), "records": count})
        print(f"soak segment {attempt}: {'--resume' if resume else 'fresh'}, "
              f"{'killed' if killed else f'exit {rc}'} after {time.monotonic() - ts:.1f} s, {count} records",
              flush=True)
        left_soak += leftovers(f"after soak segment {attempt} ({'kill' if killed else 'exit'})")
        last_count = count
        if not killed:
            if rc != 0:
                problems.append(f"soak segment {attempt}: exit status {rc} (see {log.name}.err)")
            if count >= n or rc != 0:
                if not final:
                    print(f"soak: the run ended before kill {attempt + 1}", flush=True)
                break
    if segments[-1]["killed"]:  # never reached an end (cannot happen: the last segment is waited for)
        problems.append("the soak run never finished")
    soak_wall = time.monotonic() - t0
    left_end = leftovers("at the end", grace=5.0)

    # checks
    kinds_ok = check_one_each("reference", ref_path, n, kinds) + check_one_each("soak", soak_path, n, kinds)
    problems += kinds_ok
    cmp_problems, timing_diffs = compare_files(ref_path, soak_path, kinds)
    problems += cmp_problems
    curves = {"reference": rss_curve(rss_ref), "soak": rss_curve(rss_soak)}
    for name, c in curves.items():
        if not c["flat"]:
            problems.append(f"{name}: RSS grew by {c['growth_mib']:.0f} MiB (median of the last decile against "
                            f"the second), slope {c['slope_mib_per_min']:+.1f} MiB/min")
    for name, samples in (("reference", rss_ref), ("soak", rss_soak)):
        (folder / f"rss_{name}.csv").write_text("t_s,rss_kib,processes\n"
                                                + "".join(f"{t:.1f},{k},{p}\n" for t, k, p in samples))
    (folder / "leftovers.txt").write_text("\n".join(leftover_log) + ("\n" if leftover_log else ""))

    statuses: dict[str, Counter] = {}
    n_records = {}
    for name, path in (("reference", ref_path), ("soak", soak_path)):
        try:
            _, recs = load_records(path)
        except (OSError, ValueError, KeyError):
            recs = []
        n_records[name] = len(recs)
        statuses[name] = Counter(r["status"] for r in recs)
    by_kind: dict[str, Counter] = {}
    try:
        for r in load_records(soak_path)[1]:
            by_kind.setdefault(kinds[int(r["index"])], Counter())[r["status"]] += 1
    except (OSError, ValueError, KeyError, IndexError):
        pass
    _, foreign = scan_processes(folder, tag)

    # summary
    total_wall = time.monotonic() - t_start
    print()
    print(f"{'':<34}{'reference':>14}{'soak':>14}")
    print(f"{'routes':<34}{n:>14}{n:>14}")
    print(f"{'records':<34}{n_records['reference']:>14}{n_records['soak']:>14}")
    for st in sorted(set(statuses["reference"]) | set(statuses["soak"])):
        print(f"{'  ' + st:<34}{statuses['reference'][st]:>14}{statuses['soak'][st]:>14}")
    print(f"{'kills (SIGKILL to the group)':<34}{'-':>14}{kills:>14}")
    print(f"{'resumes (--resume)':<34}{'-':>14}{resumes:>14}")
    print(f"{'fresh starts':<34}{1:>14}{fresh_starts:>14}")
    print(f"{'wall time [s]':<34}{ref_wall:>14.0f}{soak_wall:>14.0f}")
    print(f"{'leftover processes':<34}{left_ref:>14}{left_soak + left_end:>14}")
    for name in ("reference", "soak"):
        c = curves[name]
        print(f"RSS of the {name} run's process tree [MiB], {c['samples']} samples (1 s), up to "
              f"{c.get('procs_max', 0)} processes:")
        print("  decile   " + "".join(f"{k + 1:>8}" for k in range(len(c["deciles"]))))
        for j, label in enumerate(("min", "median", "max")):
            print(f"  {label:<9}" + "".join(f"{d[j]:>8.0f}" for d in c["deciles"]))
        print(f"  slope after the first decile {c['slope_mib_per_min']:+.2f} MiB/min, last-decile median "
              f"{c['growth_mib']:+.0f} MiB against the second: {'flat' if c['flat'] else 'GROWING'}")
    print("soak statuses by behaviour:")
    for kind in ("drive", "raise", "exit", "hang", "die", "native"):
        if kind in by_kind:
            print(f"  {kind:<7} " + ", ".join(f"{s}: {c}" for s, c in sorted(by_kind[kind].items())))
    if timing_diffs:
        print("hang records: fields that differed from the reference (allowed):", dict(timing_diffs))
    if foreign:
        print(f"(other people's letfuser_bench processes seen, not counted: {len(foreign)})")
    print(f"total wall time {total_wall:.0f} s")
    summary = {"routes": n, "kills": kills, "resumes": resumes, "fresh_starts": fresh_starts,
               "segments": segments, "records": n_records,
               "statuses": {k: dict(v) for k, v in statuses.items()},
               "by_behaviour": {k: dict(v) for k, v in by_kind.items()},
               "wall_s": {"reference": ref_wall, "soak": soak_wall, "total": total_wall},
               "leftovers": {"reference": left_ref, "soak": left_soak, "end": left_end},
               "rss": curves, "timing_diffs": dict(timing_diffs), "problems": problems}
    (folder / "summary.json").write_text(json.dumps(summary, indent=1))
    if problems:
        print(f"\nFAILED: {len(problems)} check(s)")
        for p in problems[:60]:
            print("  -", p)
        return 1
    print("\nall checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
