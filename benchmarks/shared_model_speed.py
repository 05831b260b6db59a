"""One inference server for all route workers (``--shared-model``) beside a network per worker.

Runs the same LeTFuser evaluation once per configuration, each as its own
``python -m letfuser_bench.run`` process, one after the other, and prints side by side:

* routes per hour and simulated seconds per wall second (the routes' wall time, as the run
  prints it: start-up excluded);
* the peak memory of the run's process tree [MB], as the sum of the processes' PSS
  (proportional set size: pages shared between forked workers counted once in all);
* whether the results file equals the ``--workers 2`` one (wall-clock fields aside,
  :func:`letfuser_bench.backends.compare.same_results`).

    python benchmarks/shared_model_speed.py [--routes short --subset 0-3] [--scenario 1WN]

By default the runs drive :data:`DEFAULT_ROUTES` copies of a 20 m route on town05 (each in
its own traffic): the shipped network runs every tick whether or not the car moves, so the
throughput holds for longer routes, and the three runs take a few minutes, not hours.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from letfuser_bench.backends.compare import same_results

CONFIGS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("--workers 2", ("--workers", "2")),
    ("--workers 2 --shared-model exact", ("--workers", "2", "--shared-model", "exact")),
    ("--workers 2 --shared-model batched", ("--workers", "2", "--shared-model", "batched")),
)
DEFAULT_ROUTES = 4
"""Routes in the default route file (two per worker)."""
ROUTE = ('<route id="{id}" town="Town05">'
         '<waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />'
         '<waypoint x="221.750" y="428.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" /></route>')
SAMPLE_EVERY_S = 0.5
"""How often the process tree's memory is read [s]."""


def _children(pid: int) -> list[int]:
    """Every descendant of ``pid`` (from /proc)."""
    parents: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            parents.setdefault(ppid, []).append(int(entry))
    out, todo = [], [pid]
    while todo:
        kids = parents.get(todo.pop(), [])
        out += kids
        todo += kids
    return out


def _pss_mb(pid: int) -> float:
    """Sum of the PSS of ``pid`` and its descendants [MB]."""
    total = 0
    for p in [pid, *_children(pid)]:
        try:
            for line in Path(f"/proc/{p}/smaps_rollup").read_text().splitlines():
                if line.startswith("Pss:"):
                    total += int(line.split()[1])
        except OSError:
            continue
    return total / 1024


def run_once(label: str, extra: tuple[str, ...], args: argparse.Namespace, out: Path) -> dict[str, float | str]:
    """One evaluation in a process of its own: routes' wall time [s], sim time [s], peak PSS [MB]."""
    cmd = [sys.executable, "-m", "letfuser_bench.run", "--scenario", args.scenario, "--routes", args.routes,
           "--quiet", "--overwrite", "--results", str(out), *extra]
    if args.subset:
        cmd += ["--routes-subset", args.subset]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    peak = [0.0]

    def sample() -> None:
        while proc.poll() is None:
            peak[0] = max(peak[0], _pss_mb(proc.pid))
            time.sleep(SAMPLE_EVERY_S)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    stdout, stderr = proc.communicate()
    sampler.join()
    if proc.returncode != 0:
        raise SystemExit(f"{label}: exit {proc.returncode}\n{stderr[-2000:]}")
    m = re.search(r"routes in ([0-9.]+) s wall", stdout)
    data = json.loads(out.read_text())
    records = data["_checkpoint"]["records"]
    return {"label": label, "routes_s": float(m.group(1)) if m else float("nan"), "n": len(records),
            "sim_s": sum(r["meta"]["duration_game"] for r in records), "peak_mb": peak[0], "cmd": " ".join(cmd[1:])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default=None, help="route set or file (default: the 20 m routes above)")
    ap.add_argument("--subset", default="", help="--routes-subset of the runs ('' = the whole set)")
    ap.add_argument("--scenario", default="1WN")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        if args.routes is None:
            args.routes = str(Path(tmp) / "straight.xml")
            Path(args.routes).write_text("<routes>" + "".join(ROUTE.format(id=i) for i in range(DEFAULT_ROUTES))
                                         + "</routes>")
        files = [Path(tmp) / f"run{i}.json" for i in range(len(CONFIGS))]
        rows = [run_once(label, extra, args, f) for (label, extra), f in zip(CONFIGS, files)]
        datas = [json.loads(f.read_text()) for f in files]
    print(f"{Path(args.routes).name} routes {args.subset or 'all'}, {args.scenario}, the shipped LeTFuser, "
          f"{os.cpu_count()} cores")
    print(f"{'configuration':<38}{'routes/h':>10}{'sim s/wall s':>14}{'peak PSS [MB]':>15}  file = --workers 2")
    for r, d in zip(rows, datas):
        same = "yes" if not same_results(d, datas[0]) else "no (differs)"
        print(f"{r['label']:<38}{3600 * r['n'] / r['routes_s']:>10.1f}{r['sim_s'] / r['routes_s']:>14.2f}"
              f"{r['peak_mb']:>15.0f}  {same}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
