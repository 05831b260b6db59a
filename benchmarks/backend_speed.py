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

    python benchmarks/backend_speed.py [--routes smoke] [--routes-subset 0-7] [--scenario 1WN]
                                       [--agent expert] [--cpu] [--keep DIR]

``--routes-subset`` picks routes by position in the set (``0-7``: the first eight). ``--cpu``
also samples the CPU time of every process of each run (``/proc``, every
:data:`SAMPLE_S`) and prints it by role: the driver, the route processes, each Ray worker
process, and the Ray daemons (GCS, raylet, log monitor, dashboard, agents). ``--keep DIR``
keeps the two results files (``DIR/workers2.json``, ``DIR/ray.json``): with the short set and
the expert, the first is the results table's expert row for that scenario.
"""
from __future__ import annotations

import argparse
import collections
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from letfuser_bench.backends.compare import same_results

SAMPLE_S = 0.5
"""Wall time between two looks at the processes' CPU times [s] (a process that ends loses at
most this much of its CPU time from the table)."""
RAY_AGENT_TITLES: frozenset[str] = frozenset({"ray::DashboardAgent", "ray::RuntimeEnvAgent"})
"""The titles of the per-node agents the raylet starts (not workers)."""
_TICK_S = 1.0 / os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 0.01


def _proc_table() -> dict[int, tuple[int, float]]:
    """Every process now: pid → (parent pid, user + system CPU time [s])."""
    out: dict[int, tuple[int, float]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        out[int(entry)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) * _TICK_S)
    return out


def _title(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as fh:
            return fh.read().replace(b"\0", b" ").decode(errors="replace").strip()
    except OSError:
        return ""


class TreeCpu:
    """The CPU time of every process descending from ``root``, sampled while it runs.

    Each process is kept with its parent, its last CPU time seen [s] and every title
    (``/proc/PID/cmdline``: Ray renames its workers ``ray::IDLE``, ``ray::route_task``...) it
    showed, so that :meth:`by_role` can sort them once the run has ended.
    """

    def __init__(self, root: int) -> None:
        self.root = root
        self.parent: dict[int, int] = {}
        self.cpu: dict[int, float] = {}
        self.titles: dict[int, list[str]] = collections.defaultdict(list)

    def sample(self) -> None:
        """One look at the tree."""
        table = _proc_table()
        children: dict[int, list[int]] = collections.defaultdict(list)
        for pid, (ppid, _) in table.items():
            children[ppid].append(pid)
        stack = [self.root]
        while stack:
            pid = stack.pop()
            if pid not in table:
                continue
            stack.extend(children[pid])
            self.parent[pid] = table[pid][0]
            self.cpu[pid] = table[pid][1]
            title = _title(pid)
            if title and title not in self.titles[pid]:
                self.titles[pid].append(title)

    def _ray_worker(self, pid: int) -> bool:
        """Whether ``pid`` was a Ray worker process: it starts as ``python .../default_worker.py``,
        then shows ``ray::IDLE``, ``ray::route_task``... (Ray's agents show ``ray::`` titles too)."""
        titles = self.titles.get(pid, [])
        if any(t.split()[0] in RAY_AGENT_TITLES for t in titles if t):
            return False
        return any(t.startswith("ray::") or (len(t.split()) > 1 and t.split()[1].endswith("/default_worker.py"))
                   for t in titles)

    def role(self, pid: int) -> str:
        """What process ``pid`` was (see :meth:`by_role`)."""
        if pid == self.root:
            return "driver"
        titles = self.titles.get(pid, [""])
        parent = self.parent.get(pid, -1)
        if parent == self.root and titles[0] == self.titles[self.root][0]:
            return "route process"  # the local backend's forked worker
        if self._ray_worker(parent):
            return "route process"  # forked by a Ray worker
        if self._ray_worker(pid):
            names = [t.split()[0][5:] for t in titles if t.startswith("ray::")]
            busy = [n for n in names if n != "IDLE"]
            return f"ray worker ({'+'.join(dict.fromkeys(busy)) if busy else 'IDLE'})"
        for title in titles:
            if title.split()[0] in RAY_AGENT_TITLES:
                return title.split()[0][5:]
        words = titles[0].split()
        if len(words) > 2 and words[1:3] == ["-m", "ray.scripts.scripts"]:
            return "ray start"
        for word in words[:3]:
            base = os.path.basename(word)
            if base.endswith(".py") or base in ("gcs_server", "raylet"):
                return base
        return os.path.basename(words[0]) if words else "?"

    def by_role(self) -> dict[str, list[float]]:
        """Role → the CPU times [s] of its processes, largest first."""
        out: dict[str, list[float]] = collections.defaultdict(list)
        for pid, cpu in self.cpu.items():
            out[self.role(pid)].append(cpu)
        return {k: sorted(v, reverse=True) for k, v in sorted(out.items())}


def run_once(label: str, extra: list[str], args: argparse.Namespace, out: Path,
             env: dict[str, str] | None = None) -> dict[str, object]:
    """One evaluation in a process of its own: wall times [s], the results file's sim time [s]
    and, with ``args.cpu``, the CPU time of its processes by role [s]."""
    cmd = [sys.executable, "-m", "letfuser_bench.run", "--scenario", args.scenario, "--routes", args.routes,
           "--agent", args.agent, "--quiet", "--overwrite", "--results", str(out), *extra]
    if args.routes_subset:
        cmd += ["--routes-subset", args.routes_subset, "--routes-subset-by", "position"]
    tree: TreeCpu | None = None
    t0 = time.perf_counter()
    with tempfile.TemporaryFile("w+") as out_f, tempfile.TemporaryFile("w+") as err_f:
        proc = subprocess.Popen(cmd, stdout=out_f, stderr=err_f, text=True, env=env)
        if args.cpu:
            tree = TreeCpu(proc.pid)
            while proc.poll() is None:
                tree.sample()
                time.sleep(SAMPLE_S)
        proc.wait()
        wall = time.perf_counter() - t0
        out_f.seek(0)
        err_f.seek(0)
        stdout, stderr = out_f.read(), err_f.read()
    if proc.returncode != 0:
        raise SystemExit(f"{label}: exit {proc.returncode}\n{stderr[-2000:]}")
    m = re.search(r"routes in ([0-9.]+) s wall", stdout)
    data = json.loads(out.read_text())
    sim = sum(r["meta"]["duration_game"] for r in data["_checkpoint"]["records"])
    system = sum(r["meta"]["duration_system"] for r in data["_checkpoint"]["records"])
    return {"label": label, "command_s": wall, "routes_s": float(m.group(1)) if m else float("nan"), "sim_s": sim,
            "route_sum_s": system, "cmd": " ".join(cmd[1:]), "cpu": tree.by_role() if tree else None}


def print_rows(rows: list[dict[str, object]]) -> None:
    """The wall-time table, and with ``--cpu`` the CPU-by-role table, of ``rows``."""
    print(f"{'backend':<20}{'command [s]':>13}{'routes [s]':>12}{'sim s / wall s':>16}{'sum of route walls [s]':>24}")
    for r in rows:
        print(f"{r['label']:<20}{r['command_s']:>13.1f}{r['routes_s']:>12.1f}"
              f"{float(r['sim_s']) / float(r['routes_s']):>16.2f}{r['route_sum_s']:>24.1f}")
    for r in rows:
        cpu = r["cpu"]
        if not cpu:
            continue
        assert isinstance(cpu, dict)
        routes = sum(cpu.get("route process", []))
        rest = sum(sum(v) for k, v in cpu.items() if k != "route process")
        print(f"\nCPU of {r['label']} [s]: route processes {routes:.1f}, everything else {rest:.1f}")
        for role, times in cpu.items():
            print(f"  {role:<34}{sum(times):>8.1f}  ({len(times)}: {', '.join(f'{t:.1f}' for t in times[:6])})")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--routes", default="smoke")
    ap.add_argument("--routes-subset", default="", help="positions in the route set, e.g. 0-7")
    ap.add_argument("--scenario", default="1WN")
    ap.add_argument("--agent", default="expert")
    ap.add_argument("--cpu", action="store_true", help="CPU time of every process of each run, by role")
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
    subset = f" (positions {args.routes_subset})" if args.routes_subset else ""
    print(f"{args.routes} routes{subset}, {args.scenario}, --agent {args.agent}, {rows[0]['sim_s']:.1f} simulated s")
    print_rows(rows)
    local, ray = rows
    print(f"\nray / workers 2: command {float(ray['command_s']) / float(local['command_s']) - 1:+.1%}, "
          f"routes {float(ray['routes_s']) / float(local['routes_s']) - 1:+.1%} (target: at most +10 %)")
    print("results files identical (wall-clock fields aside):", "yes" if not diffs else f"NO: {diffs[:5]}")
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())
