"""Generate the shipped route sets (seeded, deterministic). Run once; the output is committed.

    python -m letfuser_bench.route_generation --out routes

* ``town05_short.xml``: 32 routes of 100–500 m through about 3 junctions, mixing turns and crossings;
* ``town05_long.xml``: 10 routes of 1000–2000 m through about 10 junctions, several on the ring highway;
* ``smoke.xml``: 3 routes of at most 150 m for CI;
* ``train_<town>.xml``: routes on the training towns for data collection;
* ``town05_val.xml``: 12 validation routes of short-route length in town05, each starting and ending
  at least :data:`APART_M` from every start and end of the evaluation sets (short, long, smoke).

Each route carries 1WA scenario triggers (2.0 layout); 1WN ignores them.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from letfuser_bench.envs.world.network import SIGNAL
from letfuser_bench.envs.world.town import TRAIN_TOWNS, Town, make_town
from letfuser_bench.routes import RouteDefinition, plan, write_route_file
from letfuser_bench.scoring.statistics import STATUS_COMPLETED
from letfuser_bench.training.split import EVALUATION_FILES, SAME_ROUTE_M

__all__ = ["RouteSetSpec", "SETS", "generate_set", "expert_status", "file_digest", "main", "VERIFIED_FILE"]

VERIFIED_FILE = "verified.json"
"""Per route file: its SHA-256 and the expert's 1WN status on each route (written by this script)."""


@dataclass(frozen=True)
class RouteSetSpec:
    """What one route set asks for."""

    file: str
    town: str
    count: int
    length: tuple[float, float]  #: [m]
    junctions: tuple[int, int]  #: intersections passed (min, max)
    highway_share: float  #: fraction of routes that must use the ring highway
    events_per_route: tuple[int, int]
    seed: int
    #: route files (in the output folder, else the shipped ones) whose routes' starts and ends this
    #: set keeps :data:`APART_M` from (the validation set: the evaluation sets)
    apart_from: tuple[str, ...] = ()


APART_M = 2.0 * SAME_ROUTE_M
"""A route of a set with ``apart_from`` starts at least this far [m] from every start and ends at least
this far from every end of those files' routes (twice :data:`letfuser_bench.training.split.SAME_ROUTE_M`,
the distance at which two routes count as the same one)."""

SETS: list[RouteSetSpec] = [
    RouteSetSpec("town05_short.xml", "town05", 32, (100.0, 500.0), (2, 4), 0.0, (2, 3), 1005),
    RouteSetSpec("town05_long.xml", "town05", 10, (1000.0, 2000.0), (8, 13), 0.5, (6, 9), 2005),
    RouteSetSpec("smoke.xml", "town05", 3, (70.0, 150.0), (1, 1), 0.0, (1, 1), 3005),
] + [RouteSetSpec(f"train_{t}.xml", t, 40, (200.0, 700.0), (1, 6), 0.2, (2, 4), 4000 + i)
     for i, t in enumerate(TRAIN_TOWNS)] + [
    # validation: short-route lengths and triggers in the evaluation town, apart from every evaluation route
    RouteSetSpec("town05_val.xml", "town05", 12, (100.0, 500.0), (2, 4), 0.0, (2, 3), 5005,
                 apart_from=EVALUATION_FILES),
]


def _walk(town: Town, rng: np.random.Generator, spec: RouteSetSpec,
          want_highway: bool) -> list[tuple[int, float, float]] | None:
    """A random walk over lane successors: [(lane, s_from, s_to)]."""
    L = town.lanes
    g = town.graph
    street_kind = np.array([g.streets[L.street[i]].plan.kind if L.street[i] >= 0 else "conn" for i in range(L.n)])
    starts = np.flatnonzero((L.junction < 0) & (L.length > 40.0) & (street_kind != "ramp"))
    lane = int(starts[rng.integers(starts.size)])
    lo, hi = spec.length
    target = float(rng.uniform(lo, hi))
    s0 = float(rng.uniform(5.0, max(L.length[lane] - 30.0, 6.0)))
    pieces = [(lane, s0, float(L.length[lane]))]
    total = L.length[lane] - s0
    cur = lane
    junctions = 0
    highway = street_kind[lane] == "highway"
    while total < target:
        succ = L.successors[cur]
        if not succ:
            return None
        cur = int(succ[rng.integers(len(succ))])
        if L.junction[cur] >= 0 and g.junctions[L.junction[cur]].is_intersection:
            junctions += 1
        highway |= street_kind[cur] == "highway"
        remaining = target - total
        if L.junction[cur] < 0 and L.length[cur] > remaining + 8.0:
            pieces.append((cur, 0.0, remaining))
            total = target
            break
        pieces.append((cur, 0.0, float(L.length[cur])))
        total += L.length[cur]
    if not (spec.junctions[0] <= junctions <= spec.junctions[1]):
        return None
    if want_highway and not highway:
        return None
    if L.junction[pieces[-1][0]] >= 0 or not (lo <= total <= hi):
        return None
    return pieces


def _keypoints(town: Town, pieces: list[tuple[int, float, float]]) -> np.ndarray:
    L = town.lanes
    pts = [L.position(np.array([pieces[0][0]]), np.array([pieces[0][1]]))[0]]
    for lane, s0, s1 in pieces[1:-1]:
        if L.junction[lane] < 0:
            pts.append(L.position(np.array([lane]), np.array([0.5 * (s0 + s1)]))[0])
    last = pieces[-1]
    pts.append(L.position(np.array([last[0]]), np.array([last[2]]))[0])
    return np.array(pts)


def _events(town: Town, dense, rng: np.random.Generator, n_events: int) -> list[tuple[str, str, np.ndarray]]:
    """Junction events by movement at signalised junctions, mid-block events elsewhere."""
    L = town.lanes
    out = []
    entries = [k for k in range(1, len(dense)) if dense.junction[k] >= 0 > dense.junction[k - 1] and k > 30]
    rng.shuffle(entries)
    used: list[int] = []
    for k in entries[: max(1, n_events // 2)]:
        j = town.graph.junctions[int(dense.junction[k])]
        move = L.movement[int(dense.lanes[k])]
        if j.kind == SIGNAL:
            choices = {"left": ["S8", "DoubleGreen"], "right": ["S9", "S4"], "straight": ["S7", "DoubleGreen"]}[move]
        else:
            choices = ["S4"] if move in ("left", "right") else []
        if not choices:
            continue
        t = choices[int(rng.integers(len(choices)))]
        kt = max(k - 25, 0)
        out.append((t, kt))
        used.append(k)
    mid = ["S2", "S3", "S5", "S6", "Jaywalker"]
    tries = 0
    while len(out) < n_events and tries < 50:
        tries += 1
        k = int(rng.integers(10, max(len(dense) - 60, 11)))
        # clear of junctions for the next 50 m and of other events
        if np.any(dense.junction[k : k + 50] >= 0) or any(abs(k - e[1]) < 60 for e in out):
            continue
        out.append((mid[int(rng.integers(len(mid)))], k))
    out.sort(key=lambda e: e[1])
    return [(f"{t}_{n}", t, dense.points[k]) for n, (t, k) in enumerate(out)]


def _far_enough(kp: np.ndarray, avoid: np.ndarray | None) -> bool:
    """The route of keypoints ``kp`` starts at least :data:`APART_M` from every start of ``avoid``
    ((N, 2, 2) start and end points [m]) and ends at least that far from every end."""
    if avoid is None or len(avoid) == 0:
        return True
    start = np.linalg.norm(avoid[:, 0] - kp[0][:2], axis=1).min()
    end = np.linalg.norm(avoid[:, 1] - kp[-1][:2], axis=1).min()
    return bool(start >= APART_M and end >= APART_M)


def _draw(town: Town, rng: np.random.Generator, spec: RouteSetSpec, want_highway: bool,
          avoid: np.ndarray | None = None) -> tuple:
    """The next candidate route of the seeded stream: (town, keypoints, first yaw, triggers); with
    ``avoid``, only a route :func:`_far_enough` from those routes."""
    for _ in range(200000):
        pieces = _walk(town, rng, spec, want_highway)
        if pieces is None:
            continue
        kp = _keypoints(town, pieces)
        if not _far_enough(kp, avoid):
            continue
        first_yaw = float(town.lanes.heading(np.array([pieces[0][0]]), np.array([pieces[0][1]]))[0])
        try:
            planned = plan(RouteDefinition("candidate", spec.town, kp, first_yaw, ()))
        except ValueError:
            continue
        walk_len = sum(s1 - s0 for _, s0, s1 in pieces)
        if abs(planned.dense.length - walk_len) > 0.05 * walk_len:
            continue  # the planner would take another way: keep only routes it reproduces
        n_ev = int(rng.integers(spec.events_per_route[0], spec.events_per_route[1] + 1))
        return spec.town, kp, first_yaw, _events(town, planned.dense, rng, n_ev)
    raise RuntimeError(f"could not generate a route for {spec.file}")


def expert_status(route: tuple, slot: int) -> tuple[int, str, float]:
    """Run the expert in 1WN on ``route`` as route number ``slot`` of its file (the harness's
    default seed 0, so the same run as ``python -m letfuser_bench.run --agent expert``).
    Returns (slot, status, route completion [%])."""
    import tempfile

    from letfuser_bench.agents.expert import ExpertAgent
    from letfuser_bench.evaluator import RouteJob, run_route
    from letfuser_bench.routes import parse_route_file

    with tempfile.TemporaryDirectory() as tmp:  # through the XML, so the run sees the written digits
        path = Path(tmp) / "route.xml"
        write_route_file(path, [route])
        planned = plan(parse_route_file(path)[0], path)
    job = RouteJob(index=slot, route=planned, agent_spec="expert", agent_config="", scenario="1WN", seed=0,
                   repetition=0)
    rec = run_route(job, ExpertAgent).record
    return slot, rec["status"], float(rec["scores"]["score_route"])


def _statuses(routes: list[tuple], slots: list[int], workers: int) -> dict[int, tuple[str, float]]:
    args = [(routes[k], k) for k in slots]
    if workers <= 1 or len(args) <= 1:
        out = [expert_status(*a) for a in args]
    else:
        import multiprocessing as mp

        with mp.get_context("fork").Pool(workers, maxtasksperchild=8) as pool:
            out = pool.starmap(expert_status, args)
    return {slot: (status, rc) for slot, status, rc in out}


def generate_set(spec: RouteSetSpec, verify_workers: int = 0,
                 routes_dir: Path | None = None) -> tuple[list[tuple], dict[int, tuple[str, float]]]:
    """Routes of one set, deterministic in ``spec.seed``: [(id, town, keypoints, yaw, triggers)].

    A set with ``apart_from`` keeps clear of those files' routes (:func:`_far_enough`), read from
    ``routes_dir`` where it holds them, else from the shipped folder.

    With ``verify_workers`` > 0 the expert drives every route in 1WN (in that many processes)
    and a route it does not complete is replaced, in its slot, by the next candidate of the
    seeded stream, so the routes it completes keep their ids and seeds and the result does not
    depend on the number of workers. Returns the routes and {slot: (status, RC)}.
    """
    town = make_town(spec.town)
    rng = np.random.default_rng(spec.seed)
    has_highway = any(st.plan.kind == "highway" for st in town.graph.streets)
    n_highway = int(round(spec.highway_share * spec.count)) if has_highway else 0
    avoid = _endpoints_of(spec.apart_from, routes_dir)
    routes = [(str(k),) + _draw(town, rng, spec, k < n_highway, avoid) for k in range(spec.count)]
    if verify_workers <= 0:
        return routes, {}
    results = _statuses(routes, list(range(spec.count)), verify_workers)
    for _ in range(30):
        failed = sorted(k for k, (status, _) in results.items() if status != STATUS_COMPLETED)
        if not failed:
            return routes, dict(sorted(results.items()))
        for k in failed:
            print(f"{spec.file}: route {k} {results[k][0]} (RC {results[k][1]:.1f}); drawing another", file=sys.stderr)
            routes[k] = (str(k),) + _draw(town, rng, spec, k < n_highway, avoid)
        results.update(_statuses(routes, failed, verify_workers))
    raise RuntimeError(f"{spec.file}: the expert keeps failing routes {failed}; check the town or the expert")


def _endpoints_of(files: tuple[str, ...], routes_dir: Path | None) -> np.ndarray | None:
    """(start, end) keypoints (N, 2, 2) [m] of every route of ``files`` (None for no file)."""
    from letfuser_bench.route_sets import ROUTES_DIR
    from letfuser_bench.training.split import endpoints

    if not files:
        return None
    parts = []
    for f in files:
        path = routes_dir / f if routes_dir is not None and (routes_dir / f).is_file() else ROUTES_DIR / f
        if not path.is_file():
            raise RuntimeError(f"{f}: needed to keep clear of its routes, but found neither in {routes_dir} nor "
                               f"{ROUTES_DIR}; generate it first")
        parts.append(endpoints(path)[1])
    return np.concatenate(parts)


def file_digest(path: Path) -> str:
    """SHA-256 of a route file (what the verification record is tied to)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def write_verification(out: Path, file: str, results: dict[int, tuple[str, float]]) -> None:
    """Record in ``<out>/verified.json`` that the expert completed every route of ``file`` (atomic)."""
    rec_path = out / VERIFIED_FILE
    data = json.loads(rec_path.read_text()) if rec_path.exists() else {}
    data[file] = {"sha256": file_digest(out / file), "agent": "expert", "scenario": "1WN", "seed": 0,
                  "routes": {str(k): {"status": st, "route_completion": round(rc, 2)}
                             for k, (st, rc) in results.items()}}
    tmp = rec_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(dict(sorted(data.items())), indent=1) + "\n")
    os.replace(tmp, rec_path)


class ResultsMismatch(ValueError):
    """A results file cannot stand for the verification run (one line: what and how to fix)."""


def results_as_verification(results_path: Path, out: Path) -> tuple[str, dict[int, tuple[str, float]]]:
    """Read a finished ``python -m letfuser_bench.run --scenario 1WN --agent expert`` results file
    (seed 0, one repetition, rule set lb1, the whole route file) as the verification of the shipped
    set it ran: the same drives :func:`expert_status` makes. Returns (route file name, {slot:
    (status, RC)}); raises :class:`ResultsMismatch` when the file is not such a run of a set in ``out``.
    """
    try:
        data = json.loads(Path(results_path).read_text())
        ident = data["_letfuser_bench"]["identity"]
        ck = data["_checkpoint"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ResultsMismatch(f"{results_path}: not a readable results file of letfuser_bench.run ({exc})") from exc
    want = {"agent": "letfuser_bench.agents.expert:ExpertAgent", "scenario": "1WN", "seed": 0, "repetitions": 1,
            "ruleset": "lb1", "shard": ""}
    for key, value in want.items():
        if ident.get(key) != value:
            raise ResultsMismatch(f"{results_path}: {key} is {ident.get(key)!r}, the verification needs {value!r}; "
                                  "rerun with --scenario 1WN --agent expert and no --seed/--repetitions/--shard")
    digest = ident.get("route_file_sha256")
    match = [spec.file for spec in SETS if (out / spec.file).is_file() and file_digest(out / spec.file) == digest]
    if not match:
        raise ResultsMismatch(f"{results_path}: its route file (sha256 {digest}) is none of the sets in {out}; "
                              "run the expert on a shipped set")
    n = len(_routes_of_file(out / match[0]))
    records = sorted(ck.get("records", []), key=lambda r: r["index"])
    if [r["index"] for r in records] != list(range(n)):
        raise ResultsMismatch(f"{results_path}: has {len(records)} of the {n} routes of {match[0]}; "
                              "finish the run (--resume) first")
    return match[0], {int(r["index"]): (str(r["status"]), float(r["scores"]["score_route"])) for r in records}


def _routes_of_file(path: Path) -> list[tuple]:
    from letfuser_bench.routes import parse_route_file

    return [(d.id, d.town, d.keypoints, d.first_yaw, [(n, t, np.asarray(xy)) for n, t, xy in d.scenarios])
            for d in parse_route_file(path)]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Generate LeTFuser bench's route sets (seeded); with --workers N > 0 "
                                 "keep only routes the expert completes in 1WN and record that in verified.json.")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent.parent / "routes"), help="output folder")
    ap.add_argument("--only", default="", help="comma-separated file names to generate (default: all)")
    ap.add_argument("--workers", default="2", help="expert verification processes (0: generate without verifying)")
    ap.add_argument("--verify-only", action="store_true",
                    help="do not generate: run the expert on the existing files and record the result")
    ap.add_argument("--from-results", nargs="+", default=[], metavar="FILE",
                    help="do not drive: record as verification the finished results files of "
                         "'python -m letfuser_bench.run --scenario 1WN --agent expert --routes SET' (same drives)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    if args.from_results:
        if args.only or args.verify_only:
            print("error: --from-results takes neither --only nor --verify-only (the files name their sets)",
                  file=sys.stderr)
            return 2
        try:
            verified = [results_as_verification(Path(f), out) for f in args.from_results]
        except ResultsMismatch as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        incomplete = []
        for file, results in verified:
            write_verification(out, file, results)
            done = sum(st == STATUS_COMPLETED for st, _ in results.values())
            print(f"{file}: expert completed {done}/{len(results)} in 1WN (from the results file)")
            if done < len(results):
                incomplete.append(file)
        if incomplete:
            print(f"the expert did not complete every route of {', '.join(incomplete)} (see verified.json)",
                  file=sys.stderr)
            return 1
        return 0
    only = {x for x in args.only.split(",") if x}
    names = {spec.file for spec in SETS}
    try:
        workers = int(args.workers)
        if workers < 0:
            raise ValueError
    except ValueError:
        print(f"error: --workers {args.workers!r}: give a whole number >= 0", file=sys.stderr)
        return 2
    if only - names:
        print(f"error: --only: unknown set(s) {', '.join(sorted(only - names))}; valid: {', '.join(sorted(names))}",
              file=sys.stderr)
        return 2
    if args.verify_only and workers == 0:
        print("error: --verify-only needs --workers >= 1", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    failed_sets = []
    for spec in SETS:
        if only and spec.file not in only:
            continue
        if args.verify_only:
            if not (out / spec.file).is_file():
                print(f"error: --verify-only: {out / spec.file} does not exist; generate it first", file=sys.stderr)
                return 2
            routes = _routes_of_file(out / spec.file)
            results = _statuses(routes, list(range(len(routes))), workers)
        else:
            routes, results = generate_set(spec, verify_workers=workers, routes_dir=out)
            write_route_file(out / spec.file, routes)
        if results:
            write_verification(out, spec.file, results)
        lengths = [plan(RouteDefinition(r[0], r[1], r[2], r[3], ())).dense.length for r in routes]
        done = sum(st == STATUS_COMPLETED for st, _ in results.values())
        if results and done < len(routes):
            failed_sets.append(spec.file)
        print(f"{spec.file}: {len(routes)} routes, {min(lengths):.0f}–{max(lengths):.0f} m, "
              f"{sum(len(r[4]) for r in routes)} scenario triggers"
              + (f"; expert completed {done}/{len(routes)} in 1WN" if results else ""))
    if failed_sets:
        print(f"the expert did not complete every route of {', '.join(failed_sets)} (see verified.json)",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
