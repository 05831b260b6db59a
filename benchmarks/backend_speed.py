"""Backend throughput: ``--workers 2`` (local supervised processes) beside ``--backend ray``.

Runs the same evaluation once per backend, each as its own ``python -m letfuser_bench.run``
process on this machine, one after the other, and prints side by side:

* the command's wall time [s] (for Ray this includes starting a local Ray instance sized to
  the cores, and shutting it down);
* the routes' wall time [s] (what the run prints: from the first route job to the last
  record, the backend's start-up excluded);
* simulated seconds per wall second over the routes;
* the Ray backend's cost relative to ``--workers 2`` (target: at most +10 %);
* whether the two results files are identical (wall-clock fields aside,
  :func:`letfuser_bench.backends.compare.same_results`).

    python benchmarks/backend_speed.py [--routes smoke] [--scenario 1WN] [--agent expert] [--keep DIR]

``--keep DIR`` keeps the two results files (``DIR/workers2.json``, ``DIR/ray.json``): with the
short set and the expert, the first is the results table's expert row for that scenario.
"""
from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from letfuser_bench.backends.compare import same_results


def run_once(label: str, extra: list[str], args: argparse.Namespace, out: Path) -> dict[str, float | str]:
    """One evaluation in a process of its own: wall times [s] and the results file's sim time [s]."""
    cmd = [sys.executable, "-m", "letfuser_bench.run", "--scenario", args.scenario, "--routes", args.routes,
           "--agent", args.agent, "--quiet", "--overwrite", "--results", str(out), *extra]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise SystemExit(f"{label}: exit {res.returncode}\n{res.stderr[-2000:]}")
    m = re.search(r"routes in ([0-9.]+) s wall", res.stdout)
    data = json.loads(out.read_text())
    sim = sum(r["meta"]["duration_game"] for r in data["_checkpoint"]["records"])
    system = sum(r["meta"]["duration_system"] for r in data["_checkpoint"]["records"])
    return {"label": label, "command_s": wall, "routes_s": float(m.group(1)) if m else float("nan"), "sim_s": sim,
            "route_sum_s": system, "cmd": " ".join(cmd[1:])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default="smoke")
    ap.add_argument("--scenario", default="1WN")
    ap.add_argument("--agent", default="expert")
    ap.add_argument("--keep", type=Path, default=None, help="copy the two results files into this folder")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        rows = [run_once("--workers 2", ["--workers", "2"], args, Path(tmp) / "local.json"),
                run_once("--backend ray", ["--backend", "ray"], args, Path(tmp) / "ray.json")]
        diffs = same_results(*(json.loads((Path(tmp) / f).read_text()) for f in ("local.json", "ray.json")))
        if args.keep is not None:
            args.keep.mkdir(parents=True, exist_ok=True)
            for name, kept in (("local.json", "workers2.json"), ("ray.json", "ray.json")):
                shutil.copyfile(Path(tmp) / name, args.keep / kept)
    print(f"{args.routes} routes, {args.scenario}, --agent {args.agent}, {rows[0]['sim_s']:.1f} simulated s")
    print(f"{'backend':<16}{'command [s]':>13}{'routes [s]':>12}{'sim s / wall s':>16}{'sum of route walls [s]':>24}")
    for r in rows:
        print(f"{r['label']:<16}{r['command_s']:>13.1f}{r['routes_s']:>12.1f}{r['sim_s'] / r['routes_s']:>16.2f}"
              f"{r['route_sum_s']:>24.1f}")
    local, ray = rows
    print(f"ray / workers 2: command {ray['command_s'] / local['command_s'] - 1:+.1%}, "
          f"routes {ray['routes_s'] / local['routes_s'] - 1:+.1%} (target: at most +10 %)")
    print("results files identical (wall-clock fields aside):", "yes" if not diffs else f"NO: {diffs[:5]}")
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())
