"""Compare two results files route by route: ``python -m letfuser_bench.compare A.json B.json``.

Both files must be runs over the same route file (its SHA-256 is in each file's
identity); records are paired by route id and repetition, so a full run pairs
with a ``--routes-subset`` run on the routes they share. It prints one row per
paired route (DS of A and B, their difference, both statuses), then the mean
DS, RC and IP of each over the paired routes, and the mean paired difference
in DS with its standard error and a 95 % bootstrap interval (10,000 resamples
of the routes, seeded: the same files give the same figures). Per-route DS
varies far more between routes than between agents, so a difference over a few
routes says little; the interval says how little.

Exit status: 0, or 2 for bad input (a missing or malformed file, a file edited
by hand — scores that do not follow from its records, or a records checksum
that does not match, see ``ResultsFile.verify`` —, files over different route
files, no route in common).
"""
from __future__ import annotations

import argparse
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["PairedRoute", "Comparison", "compare_files", "main"]

BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 0


class BadInput(Exception):
    """A user error: printed as one line, exit status 2."""


@dataclass(frozen=True)
class PairedRoute:
    """One route (and repetition) run in both files; DS and RC in [%], IP in [0, 1]."""

    route_id: str
    repetition: int
    status_a: str
    status_b: str
    ds_a: float
    ds_b: float
    rc_a: float
    rc_b: float
    ip_a: float
    ip_b: float


@dataclass(frozen=True)
class Comparison:
    """The paired routes and the statistics of B − A over them."""

    pairs: list[PairedRoute]
    only_a: list[str]
    only_b: list[str]
    mean_diff: float  # mean of DS_b − DS_a over the pairs [DS points]
    std_error: float  # standard error of that mean [DS points]; 0 for a single pair
    interval: tuple[float, float]  # 95 % bootstrap interval of the mean difference [DS points]
    b_better: int
    b_worse: int
    identity_a: dict[str, Any]  # the files' run identities (scenario, agent, seed, ...)
    identity_b: dict[str, Any]

    def mean(self, field: str) -> float:
        """Mean of one PairedRoute field over the pairs."""
        return float(np.mean([getattr(p, field) for p in self.pairs]))


def _load(path: str) -> dict[str, Any]:
    from letfuser_bench.results import ResultsFile, ResultsFileError

    try:
        results = ResultsFile.load(path)
        results.verify()  # a hand-edited score would move the comparison
        return results.data
    except ResultsFileError as exc:
        raise BadInput(f"{exc}; pass a file written by python -m letfuser_bench.run") from None


def _keyed(data: dict[str, Any]) -> dict[tuple[str, int], dict[str, Any]]:
    """Records by (route id, repetition): the n-th record of a route id is its repetition n."""
    seen: Counter[str] = Counter()
    out = {}
    for rec in sorted(data["_checkpoint"]["records"], key=lambda r: int(r["index"])):
        rid = str(rec["route_id"])
        out[(rid, seen[rid])] = rec
        seen[rid] += 1
    return out


def _route_file_digest(data: dict[str, Any], path: str) -> str:
    try:
        return str(data["_letfuser_bench"]["identity"]["route_file_sha256"])
    except (KeyError, TypeError):
        raise BadInput(f"{path}: the file names no route file (no _letfuser_bench.identity); "
                       f"pass a file written by python -m letfuser_bench.run") from None


def _bootstrap_interval(diffs: np.ndarray) -> tuple[float, float]:
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    picks = rng.integers(0, len(diffs), size=(BOOTSTRAP_RESAMPLES, len(diffs)))
    means = diffs[picks].mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    return float(lo), float(hi)


def compare_files(path_a: str, path_b: str) -> Comparison:
    """Pair the records of two results files and compute B − A; BadInput on unusable files."""
    data_a, data_b = _load(path_a), _load(path_b)
    if _route_file_digest(data_a, path_a) != _route_file_digest(data_b, path_b):
        raise BadInput(f"{path_a} and {path_b} were run over different route files (their route_file_sha256 "
                       f"differ); compare runs of the same --routes")
    recs_a, recs_b = _keyed(data_a), _keyed(data_b)
    common = [k for k in recs_a if k in recs_b]
    if not common:
        raise BadInput(f"{path_a} and {path_b} have no route in common; compare runs that share routes")
    pairs = []
    for key in common:
        a, b = recs_a[key]["scores"], recs_b[key]["scores"]
        pairs.append(PairedRoute(
            route_id=key[0], repetition=key[1],
            status_a=str(recs_a[key]["status"]), status_b=str(recs_b[key]["status"]),
            ds_a=float(a["score_composed"]), ds_b=float(b["score_composed"]),
            rc_a=float(a["score_route"]), rc_b=float(b["score_route"]),
            ip_a=float(a["score_penalty"]), ip_b=float(b["score_penalty"]),
        ))
    diffs = np.array([p.ds_b - p.ds_a for p in pairs])
    std_error = float(diffs.std(ddof=1) / np.sqrt(len(diffs))) if len(diffs) > 1 else 0.0
    return Comparison(
        pairs=pairs,
        only_a=[f"{k[0]}#{k[1]}" for k in recs_a if k not in recs_b],
        only_b=[f"{k[0]}#{k[1]}" for k in recs_b if k not in recs_a],
        mean_diff=float(diffs.mean()), std_error=std_error, interval=_bootstrap_interval(diffs),
        b_better=int((diffs > 0).sum()), b_worse=int((diffs < 0).sum()),
        identity_a=dict(data_a["_letfuser_bench"]["identity"]), identity_b=dict(data_b["_letfuser_bench"]["identity"]),
    )


def render(cmp: Comparison, name_a: str, name_b: str) -> str:
    """The per-route table and the summary lines."""
    rows = [("route", "DS A", "DS B", "B - A", "status A", "status B")]
    for p in cmp.pairs:
        rid = p.route_id if p.repetition == 0 else f"{p.route_id}#{p.repetition}"
        rows.append((rid, "%.1f" % p.ds_a, "%.1f" % p.ds_b, "%+.1f" % (p.ds_b - p.ds_a), p.status_a, p.status_b))
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = []
    for n, row in enumerate(rows):
        lines.append("  ".join(cell.rjust(widths[c]) if c in (1, 2, 3) else cell.ljust(widths[c])
                               for c, cell in enumerate(row)).rstrip())
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    n = len(cmp.pairs)
    lines += [
        "",
        f"A: {name_a}",
        f"B: {name_b}",
        f"{n} paired routes.  A: DS {cmp.mean('ds_a'):.1f} / RC {cmp.mean('rc_a'):.1f} / IP {cmp.mean('ip_a'):.3f}"
        f"   B: DS {cmp.mean('ds_b'):.1f} / RC {cmp.mean('rc_b'):.1f} / IP {cmp.mean('ip_b'):.3f}",
        f"DS B - A: {cmp.mean_diff:+.1f} ± {cmp.std_error:.1f} (standard error), 95 % bootstrap interval "
        f"[{cmp.interval[0]:+.1f}, {cmp.interval[1]:+.1f}]; B better on {cmp.b_better}, worse on {cmp.b_worse} routes",
    ]
    if cmp.only_a or cmp.only_b:
        lines.append(f"not paired: {len(cmp.only_a)} routes only in A, {len(cmp.only_b)} only in B")
    return "\n".join(lines)


def _describe(path: str, ident: dict[str, Any]) -> str:
    """The file's path and what it ran: scenario, route set, agent, agent config, seed."""
    config = ident.get("agent_config") or "no config"
    return f"{Path(path)} ({ident.get('scenario')}, {ident.get('route_set')}, {ident.get('agent')}, {config}, " \
           f"seed {ident.get('seed')})"


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.compare", description=__doc__.splitlines()[0])
    ap.add_argument("a", help="results file A (the reference)")
    ap.add_argument("b", help="results file B (compared with A: differences are B - A)")
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """CLI entry point; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        cmp = compare_files(args.a, args.b)
    except BadInput as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(render(cmp, _describe(args.a, cmp.identity_a), _describe(args.b, cmp.identity_b)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
