"""Join the shards of one run into the file a single run writes: ``python -m letfuser_bench.merge``.

    python -m letfuser_bench.run --scenario 1WN --shard 0/2 --results part0.json   # on one machine
    python -m letfuser_bench.run --scenario 1WN --shard 1/2 --results part1.json   # on another
    python -m letfuser_bench.merge part0.json part1.json -o full.json

Each shard's file names its shard (``identity.shard``, ``"K/N"``) and, for each of
its records, the index the record has in the whole run (``run_indices``). The
shards are joined only when they belong to one run and make it up exactly:

* every file passes the results file's own checks (its numbers follow from its
  records, its checksum matches: :meth:`ResultsFile.verify`);
* their identities are equal in every field but ``shard`` (route file and
  subset, scenario, agent, its config and weights, seed, repetitions, rule set,
  sensor track), they are shards of the same N, and no shard comes twice;
* every shard is complete (no route pending), and together they hold each of
  the run's route runs once.

The output is the file a run without ``--shard`` writes (identity with
``shard`` empty, records re-indexed, the global record, labels, values and
entry status recomputed), but for the wall-clock ``duration_system`` fields:
it is written once, atomically. A refusal is one line and exit status 2; nothing
is written.
"""
from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

from letfuser_bench.results import (
    OutputPathError,
    ResultsFile,
    ResultsFileError,
    ResultsLock,
    RunIdentity,
    resolve_output_file,
)

__all__ = ["MergeError", "merge_files", "main"]


class MergeError(Exception):
    """The files are not the shards of one run (one line: the file and the fix)."""


def _shard_of(results: ResultsFile) -> tuple[int, int]:
    text = results.identity.shard
    if not text or results.run_indices is None:
        raise MergeError(f"{results.path}: not a shard (made without --shard); merge joins the files of "
                         "--shard K/N runs")
    k, n = (int(x) for x in text.split("/"))
    return k, n


def merge_files(paths: Sequence[str | os.PathLike[str]], out: str | os.PathLike[str]) -> ResultsFile:
    """Check that ``paths`` are the complete shards of one run and write the joined file to
    ``out`` (atomically). Raises MergeError or ResultsFileError naming the file."""
    if not paths:
        raise MergeError("no shard given; pass the results files of every --shard K/N run")
    shards: list[tuple[ResultsFile, int, int]] = []
    for path in paths:
        results = ResultsFile.load(path)
        results.verify()
        k, n = _shard_of(results)
        shards.append((results, k, n))
    first, _, n = shards[0]
    whole = dataclasses.replace(first.identity, shard="")
    seen: dict[int, Path] = {}
    for results, k, nk in shards:
        if nk != n:
            raise MergeError(f"{results.path}: shard {k}/{nk}, but {first.path} is a shard of {n}; pass the shards "
                             "of one --shard split")
        if k in seen:
            raise MergeError(f"{results.path}: shard {k}/{n} comes twice (also {seen[k]}); pass each shard once")
        seen[k] = results.path
        diffs = whole.differences(dataclasses.replace(results.identity, shard=""))
        if diffs:
            raise MergeError(f"{results.path}: from another run than {first.path} ({'; '.join(diffs)})")
        if not results.is_complete:
            pending = results.pending_indices()
            raise MergeError(f"{results.path}: shard {k}/{n} is incomplete ({len(pending)} of "
                             f"{results.total_routes} route runs pending); finish it with --resume first")
    missing = sorted(set(range(n)) - set(seen))
    if missing:
        raise MergeError(f"shards {', '.join(f'{k}/{n}' for k in missing)} are missing; pass all {n} shards")
    records: dict[int, dict] = {}
    for results, _, _ in shards:
        for record in results.records:
            index = results.run_indices[record["index"]]
            if index in records:
                raise MergeError(f"{results.path}: its route run {index} is also in another shard; the shards "
                                 "overlap (made from different selections?)")
            records[index] = {**record, "index": index}
    total = len(records)
    if sorted(records) != list(range(total)):
        raise MergeError(f"the shards' route runs are {sorted(records)[:5]}..., not 0 to {total - 1}: they do not "
                         "make up one run")
    return _write(out, whole, records, first.data.get("sensors") or [])


def _write(out: str | os.PathLike[str], identity: RunIdentity, records: dict[int, dict],
           sensors: list[str]) -> ResultsFile:
    target = Path(out)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.merge.", suffix=".tmp", dir=target.parent)
    os.close(fd)
    try:
        joined = ResultsFile.create(tmp, identity, len(records))
        if sensors:
            joined.set_sensors(sensors)
        for index in sorted(records):
            joined.add_record(records[index])
        joined.finish()
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return ResultsFile.load(target)


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.merge", description=__doc__.splitlines()[0])
    ap.add_argument("shards", nargs="+", help="the results files of every --shard K/N run of one evaluation")
    ap.add_argument("-o", "--output", required=True, help="the joined results file")
    ap.add_argument("--overwrite", action="store_true", help="replace an existing output file")
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """CLI entry point; returns the exit status (0 joined, 2 refused)."""
    args = _parser().parse_args(argv)
    try:
        target = resolve_output_file(args.output)
    except OutputPathError as e:
        print(f"error: -o {args.output}: {e}", file=sys.stderr)
        return 2
    if target.exists() and not args.overwrite:
        print(f"error: -o {args.output}: the file exists; pass --overwrite to replace it, or another path",
              file=sys.stderr)
        return 2
    if any(Path(p).resolve() == target for p in args.shards):
        print(f"error: -o {args.output} is one of the shards; write the joined file elsewhere", file=sys.stderr)
        return 2
    lock = ResultsLock(target)
    try:
        lock.acquire()
        joined = merge_files(args.shards, target)
    except (MergeError, ResultsFileError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    finally:
        lock.release()
    print(joined.render())
    print(f"\nmerged {len(args.shards)} shards into {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
