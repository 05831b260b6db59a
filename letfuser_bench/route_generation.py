"""Generate the shipped route sets (seeded, deterministic). Run once; the output is committed.

    python -m letfuser_bench.route_generation --out routes

* ``town05_short.xml``: 32 routes of 100–500 m through about 3 junctions, mixing turns and crossings;
* ``town05_long.xml``: 10 routes of 1000–2000 m through about 10 junctions, several on the ring highway;
* ``smoke.xml``: 3 routes of at most 150 m for CI;
* ``train_<town>.xml``: routes on the training towns for data collection.

Each route carries 1WA scenario triggers (2.0 layout); 1WN ignores them.
"""
from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from envs.world.network import SIGNAL
from envs.world.town import TRAIN_TOWNS, Town, make_town
from letfuser_bench.routes import RouteDefinition, plan, write_route_file

__all__ = ["RouteSetSpec", "SETS", "generate_set", "main"]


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


SETS: list[RouteSetSpec] = [
    RouteSetSpec("town05_short.xml", "town05", 32, (100.0, 500.0), (2, 4), 0.0, (2, 3), 1005),
    RouteSetSpec("town05_long.xml", "town05", 10, (1000.0, 2000.0), (8, 13), 0.5, (6, 9), 2005),
    RouteSetSpec("smoke.xml", "town05", 3, (70.0, 150.0), (1, 1), 0.0, (1, 1), 3005),
] + [RouteSetSpec(f"train_{t}.xml", t, 40, (200.0, 700.0), (1, 6), 0.2, (2, 4), 4000 + i)
     for i, t in enumerate(TRAIN_TOWNS)]


def _walk(town: Town, rng: np.random.Generator, spec: RouteSetSpec, want_highway: bool) -> list[tuple[int, float, float]] | None:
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


def generate_set(spec: RouteSetSpec) -> list[tuple[str, str, np.ndarray, float, list]]:
    """Routes of one set, deterministic in ``spec.seed``."""
    town = make_town(spec.town)
    rng = np.random.default_rng(spec.seed)
    routes = []
    has_highway = any(st.plan.kind == "highway" for st in town.graph.streets)
    n_highway = int(round(spec.highway_share * spec.count)) if has_highway else 0
    moves_seen: set[str] = set()
    attempts = 0
    while len(routes) < spec.count:
        attempts += 1
        if attempts > 200000:
            raise RuntimeError(f"could not generate {spec.file}")
        want_hw = len(routes) < n_highway
        pieces = _walk(town, rng, spec, want_hw)
        if pieces is None:
            continue
        kp = _keypoints(town, pieces)
        first_yaw = float(town.lanes.heading(np.array([pieces[0][0]]), np.array([pieces[0][1]]))[0])
        rid = str(len(routes))
        try:
            planned = plan(RouteDefinition(rid, spec.town, kp, first_yaw, ()))
        except ValueError:
            continue
        walk_len = sum(s1 - s0 for _, s0, s1 in pieces)
        if abs(planned.dense.length - walk_len) > 0.05 * walk_len:
            continue  # the planner would take another way: keep only routes it reproduces
        moves = {town.lanes.movement[int(l)] for l in np.unique(planned.dense.lanes) if town.lanes.junction[int(l)] >= 0}
        moves_seen |= moves
        n_ev = int(rng.integers(spec.events_per_route[0], spec.events_per_route[1] + 1))
        scen = _events(town, planned.dense, rng, n_ev)
        routes.append((rid, spec.town, kp, first_yaw, scen))
    return routes


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description="Generate LeTFuser bench's route sets (seeded).")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent.parent / "routes"), help="output folder")
    ap.add_argument("--only", default="", help="comma-separated file names to generate (default: all)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    only = {x for x in args.only.split(",") if x}
    for spec in SETS:
        if only and spec.file not in only:
            continue
        routes = generate_set(spec)
        write_route_file(out / spec.file, routes)
        lengths = []
        for rid, town, kp, yaw, scen in routes:
            lengths.append(plan(RouteDefinition(rid, town, kp, yaw, ())).dense.length)
        print(f"{spec.file}: {len(routes)} routes, {min(lengths):.0f}–{max(lengths):.0f} m, "
              f"{sum(len(r[4]) for r in routes)} scenario triggers")


if __name__ == "__main__":
    main()
