"""Evaluation speed: an agent (default: the expert) over the town05 route sets, 1WN and 1WA, with 1 and 2 workers.

Prints, per (route set, scenario, workers): wall time, simulated time, and
simulated seconds per wall second; then the total wall time of the four
(route set × scenario) evaluations with the faster worker count (target:
under 20 minutes on the 2-core machine).

    python benchmarks/eval_speed.py [--sets short,long] [--workers 1,2] [--agent expert] [--scenarios 1WN,1WA]

With ``--agent letfuser`` it measures the shipped LeTFuser in the loop (target:
at least 1 simulated second per wall second on 2 cores).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def run(route_set: str, scenario: str, workers: int, agent: str = "expert") -> tuple[float, float]:
    """(wall seconds, simulated seconds) of one CLI evaluation."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "r.json"
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "letfuser_bench.run", "--scenario", scenario, "--routes", route_set,
                        "--agent", agent, "--workers", str(workers), "--results", str(out), "--quiet"],
                       check=True, stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - t
        data = json.loads(out.read_text())
        sim = sum(r["meta"]["duration_game"] for r in data["_checkpoint"]["records"])
        ds = data["_checkpoint"]["global_record"]["scores"]["score_composed"]
        print(f"{agent} {route_set:6s} {scenario}  workers {workers}: wall {wall:7.1f} s, simulated {sim:8.1f} s, "
              f"{sim / wall:5.1f} sim s / wall s, DS {ds:.1f}", flush=True)
        return wall, sim


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", default="short,long")
    ap.add_argument("--workers", default="1,2")
    ap.add_argument("--agent", default="expert")
    ap.add_argument("--scenarios", default="1WN,1WA")
    args = ap.parse_args()
    best: dict[tuple[str, str], float] = {}
    for route_set in args.sets.split(","):
        for scenario in args.scenarios.split(","):
            for w in (int(x) for x in args.workers.split(",")):
                wall, _ = run(route_set, scenario, w, args.agent)
                key = (route_set, scenario)
                best[key] = min(best.get(key, float("inf")), wall)
    total = sum(best.values())
    print(f"\nall {len(best)} evaluations with the faster worker count: {total / 60:.1f} min (target < 20 min)")


if __name__ == "__main__":
    main()
