"""The results file: the leaderboard's "checkpoint" JSON, written atomically, resumable.

Layout (carla-simulator/leaderboard, leaderboard-1.0 branch,
``leaderboard/utils/statistics_manager.py`` and ``checkpoint_tools.py``)::

    {"_checkpoint": {"global_record": {...}, "progress": [next_index, total], "records": [...]},
     "entry_status": "...", "eligible": bool, "sensors": [...], "labels": [...], "values": [...],
     "_letfuser_bench": {"format_version": 1, "identity": {...}, "records_sha256": "..."}}

The leaderboard keys are exactly the leaderboard's. ``_letfuser_bench`` is an
extra top-level key that says which run made the file (route set and the
sha256 of its file, scenario, agent, seed, repetitions, rule set, sensor
track), so that resuming with another run is refused instead of mixing
results.

Semantics:

* Records are keyed by ``index`` (route × repetition, 0..total-1): adding a
  record with an index that exists replaces it, so nothing is recorded twice.
* ``progress[0]`` is the first index still to run. A route whose record says
  ``"Failed - Simulation crashed"`` or ``"Failed - Agent's sensors were
  invalid"`` stops the evaluation and stays pending, so a resumed run runs it
  again (as the leaderboard, which does not advance its progress then); a
  route that was in progress when the process died has no record and is
  pending too.
* Every change is written at once, atomically: a temporary file in the same
  directory, ``fsync``, ``os.replace``. A kill at any moment leaves either the
  old file or the new one.
* The global record, ``labels`` and ``values`` are recomputed on every write.
* Where it writes (:func:`resolve_output_file`): only a regular file or a new
  path. A symlink is followed: its target is written and the link kept.
  Directories, device nodes, FIFOs, sockets and anything under ``/proc``,
  ``/sys`` or ``/dev`` are refused.
* One run at a time (:class:`ResultsLock`): a run holds ``fcntl.flock`` on
  ``<results>.lock`` beside the file (which holds the owner's PID) from its
  first check to its end; a second run on the same file is refused, naming
  that PID. While holding it, a run removes the atomic writer's stale
  temporaries for that file (``.<name>.XXXXXXXX.tmp``, left by a kill:
  :func:`remove_stale_temporaries`).
* Tamper checks on resume (:meth:`ResultsFile.verify`): every record's RC, IP
  and DS are recomputed from its status, infractions and meta with the rule
  set (``scoring.statistics.build_route_record``) and must agree; and
  ``_letfuser_bench.records_sha256`` (sha256 over the canonical JSON of
  ``_checkpoint.records`` but their wall-clock ``duration_system``,
  :func:`records_sha256`, rewritten on every save)
  must match. A file written before the checksum existed has none: it is
  accepted once its numbers pass the recompute (:attr:`ResultsFile.checksum_missing`
  says so, and the next save adds the checksum).
"""
from __future__ import annotations

import errno
import fcntl
import hashlib
import json
import math
import os
import re
import stat
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

from letfuser_bench.scoring.rules import get_ruleset
from letfuser_bench.scoring.statistics import (
    ENTRY_CRASHED,
    ENTRY_REJECTED,
    ENTRY_STARTED,
    ENTRY_STATUSES,
    INFRACTION_KEYS,
    ROUTE_STATUSES,
    STATUS_PERFECT,
    Failure,
    InfractionEvent,
    InfractionType,
    build_global_record,
    build_route_record,
    final_entry_status,
    global_labels_values,
)

__all__ = [
    "FORMAT_VERSION",
    "META_KEY",
    "RERUN_STATUSES",
    "ResultsFileError",
    "ResultsMismatchError",
    "ResultsTamperedError",
    "ResultsLockedError",
    "OutputPathError",
    "ResultsLock",
    "resolve_output_file",
    "check_output_folder",
    "remove_stale_temporaries",
    "records_sha256",
    "RunIdentity",
    "ResultsFile",
    "file_sha256",
    "atomic_write_json",
    "render_table",
]

FORMAT_VERSION = 1
META_KEY = "_letfuser_bench"

RERUN_STATUSES: frozenset[str] = frozenset({Failure.SIMULATION_CRASHED.status, Failure.SENSORS_INVALID.status})
"""Route statuses that stop the evaluation and leave the route to run again on resume."""


class ResultsFileError(Exception):
    """The results file cannot be used (unreadable, not a results file, inconsistent).
    The message names the file; the CLI prints it and exits with status 2."""


class ResultsMismatchError(ResultsFileError):
    """The results file was made for another run (route set, scenario, agent, ...).
    The message names the file and every field that differs."""


class ResultsTamperedError(ResultsFileError):
    """The results file's numbers do not follow from its records, or its records checksum
    does not match: it was edited by hand. The message names the file (and the record)."""


class ResultsLockedError(ResultsFileError):
    """Another run holds the results file's lock. The message names its PID."""


class OutputPathError(ValueError):
    """A path the harness would write is not a place it may write (a directory, a device,
    a FIFO, /proc, an unwritable folder, ...). The message says what is wrong and the fix,
    without the path (the caller names the flag and the path)."""


@dataclass(frozen=True)
class RunIdentity:
    """What makes two runs the same run, for resuming. Stored in the file."""

    route_set: str
    """Route-set name as given (e.g. ``"town05_short"``)."""
    route_file_sha256: str
    """sha256 hex digest of the route file's bytes (:func:`file_sha256`)."""
    scenario: str
    """Scenario name (e.g. ``"1WN"``, ``"1WA"``)."""
    agent: str
    """Canonical agent spec (``agent_loader.resolve_agent(...).spec``)."""
    agent_config: str = ""
    """The agent's config / weights path as given (empty if none)."""
    seed: int = 0
    """Run seed."""
    repetitions: int = 1
    """Repetitions per route."""
    ruleset: str = "lb1"
    """Scoring rule-set name (``scoring.rules``)."""
    sensor_track: str = "lb1"
    """Sensor-limit track name (``sensor_limits``)."""
    agent_fingerprint: str = ""
    """sha256 over the agent config file's bytes and the agent's own fingerprint (its
    resolved settings and weights; ``run.agent_fingerprint``); empty in files written before it."""
    shard: str = ""
    """``"K/N"`` for shard K (from 0) of N of a run (``--shard``; ``python -m letfuser_bench.merge``
    joins the shards), ``""`` for a whole run."""

    def to_json(self) -> dict[str, Any]:
        """The identity as a JSON object."""
        return asdict(self)

    @classmethod
    def from_json(cls, data: Mapping[str, Any], *, source: str = "results file") -> RunIdentity:
        """Parse a stored identity; ResultsFileError naming ``source`` if malformed."""
        if not isinstance(data, Mapping):
            raise ResultsFileError(f"{source}: {META_KEY}.identity is not an object")
        names = {f.name for f in fields(cls)}
        missing = [n for n in ("route_set", "route_file_sha256", "scenario", "agent") if n not in data]
        if missing:
            raise ResultsFileError(f"{source}: {META_KEY}.identity lacks {', '.join(missing)}")
        try:
            return cls(**{k: v for k, v in data.items() if k in names})
        except TypeError as exc:
            raise ResultsFileError(f"{source}: {META_KEY}.identity is malformed: {exc}") from None

    def differences(self, other: RunIdentity) -> list[str]:
        """One ``"field: file has A, this run has B"`` line per differing field
        (``self`` is the file's identity, ``other`` this run's)."""
        out = []
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if a == b:
                continue
            if f.name == "agent_fingerprint":
                out.append("agent_fingerprint: the file records no digest of the agent's config and weights "
                           "(written by an older version)" if not a else
                           f"agent_fingerprint: the agent's config or weights differ (file has {str(a)[:12]}…, "
                           f"this run has {str(b)[:12]}…)")
            else:
                out.append(f"{f.name}: file has {a!r}, this run has {b!r}")
        return out


def file_sha256(path: str | os.PathLike[str]) -> str:
    """sha256 hex digest of a file's bytes (for ``RunIdentity.route_file_sha256``)."""
    digest = hashlib.sha256()
    with open(path, "rb") as fd:
        for chunk in iter(lambda: fd.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


SYSTEM_ROOTS: tuple[str, ...] = ("/proc", "/sys", "/dev")
"""Kernel and device trees the harness never writes under (after following symlinks)."""

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"))


def _kind(mode: int) -> str:
    if stat.S_ISREG(mode):
        return "a regular file"
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def _under_system_root(path: Path) -> str | None:
    for root in SYSTEM_ROOTS:
        if path == Path(root) or Path(root) in path.parents:
            return root
    return None


def _check_folder_writable(folder: Path) -> None:
    """OutputPathError unless ``folder`` (which may not exist yet) could be created and
    written: its nearest existing ancestor must be a writable directory."""
    probe = folder
    while not probe.exists():
        if probe.is_symlink():  # a dangling link on the way: its target cannot be created here
            raise OutputPathError(f"{probe} is a dangling symlink; remove it or pass another path")
        probe = probe.parent
    if not probe.is_dir():
        raise OutputPathError(f"{probe} is {_kind(probe.stat().st_mode)}, not a folder; pass a path in a folder")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise OutputPathError(f"the folder {probe} is not writable; pass a path in a folder you can write")


def resolve_output_file(path: str | os.PathLike[str]) -> Path:
    """Where a results file named ``path`` is really written: the path itself, or a
    symlink's final target (the link is kept), made absolute.

    OutputPathError if it names (or leads to) anything but a regular file or a new path
    (a directory, device node, FIFO, socket), lies under ``/proc``, ``/sys`` or ``/dev``,
    or sits in a folder that cannot be created or written. Nothing is created.
    """
    given = Path(path)
    if str(path).endswith(os.sep) or given.name in ("", ".", ".."):
        raise OutputPathError("names a folder; pass a file path such as results/run.json")
    try:
        target = Path(os.path.realpath(given, strict=False))
    except OSError as exc:  # e.g. a symlink loop
        raise OutputPathError(f"cannot be resolved ({exc.strerror or exc}); pass another path") from None
    root = _under_system_root(target)
    if root is not None:
        raise OutputPathError(f"lies under {root} (resolved: {target}); pass a path in an ordinary folder")
    try:
        info = os.stat(target)
    except (FileNotFoundError, NotADirectoryError):  # a new path (its folder is checked below)
        info = None
    except OSError as exc:
        raise OutputPathError(f"cannot be inspected ({exc.strerror or exc}); pass another path") from None
    if info is not None and not stat.S_ISREG(info.st_mode):
        what = _kind(info.st_mode)
        raise OutputPathError(f"is {what}, not a results file; pass a file path"
                              + (" inside it" if stat.S_ISDIR(info.st_mode) else ""))
    _check_folder_writable(target.parent)
    return target


def check_output_folder(path: str | os.PathLike[str]) -> Path:
    """Where a folder of outputs named ``path`` (e.g. ``--record DIR``) is written: an
    existing directory or a new path (symlinks followed), made absolute. OutputPathError
    if it is a file or another non-directory, lies under ``/proc``, ``/sys`` or ``/dev``,
    or cannot be created or written. Nothing is created."""
    try:
        target = Path(os.path.realpath(Path(path), strict=False))
    except OSError as exc:
        raise OutputPathError(f"cannot be resolved ({exc.strerror or exc}); pass another folder") from None
    root = _under_system_root(target)
    if root is not None:
        raise OutputPathError(f"lies under {root} (resolved: {target}); pass an ordinary folder")
    if target.exists() and not target.is_dir():
        raise OutputPathError(f"is {_kind(target.stat().st_mode)}, not a folder; pass a folder (new or existing)")
    _check_folder_writable(target)
    return target


class ResultsLock:
    """An exclusive ``fcntl.flock`` on ``<results>.lock`` beside a results file, held
    for a whole run; the lock file holds the owner's PID (for the refusal message).

    ``acquire`` never waits: if another process holds it, :class:`ResultsLockedError`
    names that PID. ``release`` removes the lock file (before unlocking, so no one can
    take a lock on a file that is gone; an acquirer that raced with it sees the inode
    change and retries). A killed run leaves the file but not the lock (the kernel drops
    it), so the next run takes it. Use as a context manager or call the two methods.
    """

    def __init__(self, results_path: str | os.PathLike[str]) -> None:
        target = Path(results_path)
        self.path = target.with_name(target.name + ".lock")
        """The lock file: ``<results>.lock``."""
        self._fd: int | None = None

    @property
    def held(self) -> bool:
        """True while this object holds the lock."""
        return self._fd is not None

    def acquire(self) -> ResultsLock:
        """Take the lock (at once or never); ResultsLockedError if another run holds it,
        ResultsFileError if the lock file cannot be made."""
        if self._fd is not None:
            return self
        for _ in range(100):
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0) | os.O_CLOEXEC, 0o644)
            except OSError as exc:
                raise ResultsFileError(f"{self.path}: cannot create the lock file ({exc.strerror or exc}); "
                                       "pass a results path in a folder you can write") from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                if exc.errno not in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK):
                    os.close(fd)
                    raise ResultsFileError(f"{self.path}: cannot lock ({exc.strerror or exc})") from None
                try:
                    owner = os.pread(fd, 64, 0).decode("ascii", "replace").strip() or "unknown"
                finally:
                    os.close(fd)
                raise ResultsLockedError(
                    f"{self.path.with_name(self.path.name[:-len('.lock')])}: another run (PID {owner}) is "
                    f"writing this results file (it holds {self.path}); wait for it to end or pass "
                    "another --results path") from None
            try:
                same = os.path.samestat(os.fstat(fd), os.stat(self.path, follow_symlinks=False))
            except FileNotFoundError:
                same = False
            if not same:  # the owner removed it between our open and our lock: take the new one
                os.close(fd)
                continue
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()}\n".encode("ascii"), 0)
            self._fd = fd
            return self
        raise ResultsFileError(f"{self.path}: the lock file keeps changing; is another run starting?")

    def release(self) -> None:
        """Remove the lock file and drop the lock (nothing if not held)."""
        if self._fd is None:
            return
        fd, self._fd = self._fd, None
        try:
            os.unlink(self.path)
        except FileNotFoundError:
            pass
        finally:
            os.close(fd)

    def __enter__(self) -> ResultsLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


def _temporary_pattern(name: str) -> re.Pattern[str]:
    """The names :func:`atomic_write_json` gives its temporaries for a file called ``name``:
    ``.<name>.`` + tempfile's 8 random characters + ``.tmp``."""
    return re.compile(rf"\.{re.escape(name)}\.[a-z0-9_]{{8}}\.tmp")


def remove_stale_temporaries(path: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporaries a killed writer left beside the results file ``path``
    (regular files named as :func:`atomic_write_json` names them for that file, and no
    other); returns what was removed. Call only while holding its :class:`ResultsLock`,
    so no live writer's temporary is taken."""
    target = Path(path)
    folder = target.parent
    pattern = _temporary_pattern(target.name)
    removed: list[Path] = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        if pattern.fullmatch(entry.name) and entry.is_file(follow_symlinks=False):
            try:
                os.unlink(entry.path)
                removed.append(Path(entry.path))
            except FileNotFoundError:
                pass
    return removed


WALL_CLOCK_KEYS: tuple[str, ...] = ("duration_system",)
"""Record ``meta`` keys left out of :func:`records_sha256`: wall-clock time, which differs
between two runs of the same inputs (and feeds no score), so the checksum stays a
function of the run's inputs like the rest of the file."""


def records_sha256(records: Sequence[Mapping[str, Any]]) -> str:
    """sha256 hex digest of the canonical JSON of ``records`` (sorted keys, no spaces,
    ASCII; floats as Python writes them, which a JSON round trip keeps exactly), each
    record's :data:`WALL_CLOCK_KEYS` left out of its ``meta``: what
    ``_letfuser_bench.records_sha256`` stores."""
    canonical = []
    for record in records:
        record = dict(record)
        if isinstance(record.get("meta"), Mapping):
            record["meta"] = {k: v for k, v in record["meta"].items() if k not in WALL_CLOCK_KEYS}
        canonical.append(record)
    text = json.dumps(canonical, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)
    return hashlib.sha256(text.encode("ascii")).hexdigest()


def _default_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def atomic_write_json(path: str | os.PathLike[str], data: Any) -> None:
    """Write ``data`` as JSON to ``path`` atomically.

    The text is serialised first (``allow_nan=False``: the file is always
    valid JSON), written to a temporary file in the same directory, flushed
    and fsynced, then renamed over ``path`` with ``os.replace``; the directory
    is fsynced after. On any error the temporary file is removed and ``path``
    is left as it was.

    A symlink at ``path`` is followed (its target is replaced, the link kept);
    an existing target that is not a regular file (directory, device, FIFO)
    raises :class:`OutputPathError` and nothing is written.
    """
    target = Path(os.path.realpath(path))
    text = json.dumps(data, indent=4, sort_keys=True, allow_nan=False) + "\n"
    directory = target.parent
    directory.mkdir(parents=True, exist_ok=True)
    try:
        info = os.stat(target)
    except FileNotFoundError:
        info = None
    if info is not None and not stat.S_ISREG(info.st_mode):
        raise OutputPathError(f"{target} is {_kind(info.st_mode)}, not a regular file: not replaced")
    mode = info.st_mode & 0o777 if info is not None else _default_mode()
    fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp_name, mode)
        os.replace(tmp_name, target)
    except BaseException:
        try:
            os.unlink(tmp_name)
        except FileNotFoundError:
            pass
        raise
    try:
        dir_fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(dir_fd)
    except OSError:
        pass
    finally:
        os.close(dir_fd)


def _empty_results(identity: RunIdentity, total_routes: int,
                   run_indices: Sequence[int] | None = None) -> dict[str, Any]:
    meta: dict[str, Any] = {"format_version": FORMAT_VERSION, "identity": identity.to_json()}
    if run_indices is not None:
        meta["run_indices"] = [int(i) for i in run_indices]
    return {
        "_checkpoint": {"global_record": {}, "progress": [0, total_routes], "records": []},
        "entry_status": ENTRY_STARTED,
        "eligible": False,
        "sensors": [],
        "labels": [],
        "values": [],
        META_KEY: meta,
    }


_LANES_PERCENT = re.compile(r"\(([0-9]+(?:\.[0-9]+)?)% of the completed route\)")
"""The percentage in ``statistics.outside_lanes_message`` (rounded there to 2 decimals)."""
_LANES_PERCENT_ROUNDING = 0.005
"""Largest error of that rounded percentage [%]."""


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


class ResultsFile:
    """One results file on disk and its contents in memory.

    Make one with :meth:`open` (the harness's entry point), :meth:`create` or
    :meth:`load`. Every mutating method writes the file before it returns.
    """

    def __init__(self, path: str | os.PathLike[str], data: dict[str, Any], *, resumed: bool = False) -> None:
        self.path = Path(path)
        self.data = data
        self.resumed = resumed
        """True when :meth:`open` continued an existing file."""
        self._records: dict[int, dict[str, Any]] = {}
        self.checksum_missing = False
        """True when :meth:`verify` found a file without ``records_sha256`` (an older
        version wrote it); its scores were recomputed instead. The next save adds it."""
        self._check_structure()

    # ------------------------------------------------------------------ constructors

    @classmethod
    def create(cls, path: str | os.PathLike[str], identity: RunIdentity, total_routes: int,
               run_indices: Sequence[int] | None = None) -> ResultsFile:
        """A new, empty results file for ``total_routes`` (routes × repetitions),
        written now (an existing file at ``path`` is replaced). A shard's file also
        stores ``run_indices``: for each of its record indices, the index that record
        has in the whole run (what :mod:`letfuser_bench.merge` maps it back to)."""
        if not _is_int(total_routes) or total_routes < 1:
            raise ValueError(f"total_routes must be a positive int, got {total_routes!r}")
        if run_indices is not None and len(run_indices) != total_routes:
            raise ValueError(f"run_indices has {len(run_indices)} entries for {total_routes} route runs")
        get_ruleset(identity.ruleset)  # fail early on an unknown rule set
        results = cls(path, _empty_results(identity, total_routes, run_indices))
        results.save()
        return results

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> ResultsFile:
        """Read an existing results file; ResultsFileError if it is unreadable or malformed."""
        target = Path(path)
        try:
            text = target.read_text(encoding="utf-8")
        except OSError as exc:
            raise ResultsFileError(f"{target}: cannot read the results file: {exc.strerror or exc}") from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ResultsFileError(f"{target}: not valid JSON ({exc}); not a results file") from None
        if not isinstance(data, dict):
            raise ResultsFileError(f"{target}: not a results file (top level is not an object)")
        return cls(target, data)

    @classmethod
    def open(
        cls,
        path: str | os.PathLike[str],
        identity: RunIdentity,
        total_routes: int,
        *,
        resume: bool,
        run_indices: Sequence[int] | None = None,
    ) -> ResultsFile:
        """The results file for this run.

        ``resume=False``: a new file (an existing one is replaced, as the
        leaderboard does without ``--resume``). ``resume=True``: continue the
        file at ``path`` if there is one — its records are kept and the run
        goes on from :meth:`pending_indices` — after checking that it was not
        edited (:meth:`verify`, :class:`ResultsTamperedError` otherwise) and that
        it was made for the same run (:class:`ResultsMismatchError` otherwise); with no
        file there, a new one is made (``resumed`` is then False).
        """
        target = Path(path)
        if not resume or not target.exists():
            return cls.create(target, identity, total_routes, run_indices)
        results = cls.load(target)
        results.verify()
        results._check_same_run(identity, total_routes)
        results.resumed = True
        results.data["entry_status"] = ENTRY_STARTED
        results.data["eligible"] = False
        results._refresh()
        results.save()
        return results

    # ------------------------------------------------------------------ checks

    def _check_structure(self) -> None:
        data, where = self.data, str(self.path)
        checkpoint = data.get("_checkpoint")
        if not isinstance(checkpoint, dict):
            raise ResultsFileError(f"{where}: not a results file (no '_checkpoint' object)")
        progress = checkpoint.get("progress")
        if not (isinstance(progress, list) and len(progress) == 2 and all(_is_int(p) for p in progress)):
            raise ResultsFileError(f"{where}: '_checkpoint.progress' must be [next_index, total], got {progress!r}")
        total = progress[1]
        if total < 1 or not 0 <= progress[0] <= total:
            raise ResultsFileError(f"{where}: '_checkpoint.progress' {progress!r} is inconsistent")
        records = checkpoint.get("records")
        if not isinstance(records, list):
            raise ResultsFileError(f"{where}: '_checkpoint.records' must be a list")
        self._records = {}
        for position, record in enumerate(records):
            self._check_record(record, total, f"{where}: record #{position}")
            index = record["index"]
            if index in self._records:
                raise ResultsFileError(f"{where}: two records with index {index}")
            self._records[index] = record
        meta = data.get(META_KEY)
        if not isinstance(meta, dict) or "identity" not in meta:
            raise ResultsMismatchError(
                f"{where}: has no '{META_KEY}' run identity, so it was not made by this benchmark "
                "and cannot be resumed; pass a new results path"
            )
        if meta.get("format_version") != FORMAT_VERSION:
            raise ResultsFileError(
                f"{where}: results format version {meta.get('format_version')!r}, expected {FORMAT_VERSION}"
            )
        self._identity = RunIdentity.from_json(meta["identity"], source=where)
        for key, default in (("entry_status", ENTRY_STARTED), ("eligible", False), ("sensors", []),
                             ("labels", []), ("values", [])):
            data.setdefault(key, default)
        checkpoint.setdefault("global_record", {})

    @staticmethod
    def _check_record(record: Any, total: int, where: str) -> None:
        if not isinstance(record, dict):
            raise ResultsFileError(f"{where}: a record must be an object")
        for key in ("index", "route_id", "status", "infractions", "scores", "meta"):
            if key not in record:
                raise ResultsFileError(f"{where}: record lacks '{key}'")
        index = record["index"]
        if not _is_int(index) or not 0 <= index < total:
            raise ResultsFileError(f"{where}: record index {index!r} outside 0..{total - 1}")
        if record["status"] not in ROUTE_STATUSES + (STATUS_PERFECT,):
            raise ResultsFileError(f"{where}: unknown route status {record['status']!r}")
        infractions = record["infractions"]
        if not isinstance(infractions, dict) or any(
            not isinstance(infractions.get(k, []), list) for k in INFRACTION_KEYS
        ):
            raise ResultsFileError(f"{where}: 'infractions' must map each key to a list of messages")
        for key in ("score_composed", "score_route", "score_penalty"):
            value = record["scores"].get(key) if isinstance(record["scores"], dict) else None
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
                raise ResultsFileError(f"{where}: scores.{key} must be a finite number, got {value!r}")
        for key in ("route_length", "duration_game", "duration_system"):
            value = record["meta"].get(key) if isinstance(record["meta"], dict) else None
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
                raise ResultsFileError(f"{where}: meta.{key} must be a finite number, got {value!r}")
        if "lane_length" in record["meta"]:  # the route's length along the lanes, beside the leaderboard's
            value = record["meta"]["lane_length"]
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
                raise ResultsFileError(f"{where}: meta.lane_length must be a finite number, got {value!r}")

    def verify(self) -> None:
        """Refuse a file that was edited by hand (:class:`ResultsTamperedError`).

        1. Every record's RC, IP and DS are recomputed with the file's rule set by
           ``statistics.build_route_record`` from its status, RC, infractions (an
           ``outside_route_lanes`` message gives its percentage) and meta: a
           ``Completed`` record must have RC = 100, IP must be the product of its
           infraction factors and DS = max(RC × IP, 0). The tolerance covers only the
           rounding of the lanes percentage in its message (0.005 % per event).
        2. ``_letfuser_bench.records_sha256`` must equal :func:`records_sha256` of the
           records as stored. A file without it (written before the checksum existed)
           passes on step 1 alone; :attr:`checksum_missing` is then True.
        """
        ruleset = get_ruleset(self._identity.ruleset)
        stored = self.data["_checkpoint"]["records"]
        for position, record in enumerate(stored):
            where = f"{self.path}: record #{position} (index {record['index']}, {record['route_id']})"
            expected = self._recomputed_scores(record, ruleset, where)
            scores = record["scores"]
            for key, label in (("score_route", "RC"), ("score_penalty", "IP"), ("score_composed", "DS")):
                value, want, tol = float(scores[key]), expected[key][0], expected[key][1]
                if not abs(value - want) <= tol:
                    raise ResultsTamperedError(
                        f"{where}: {label} ({key}) is {value!r} but its status and infractions give {want!r} "
                        f"under rule set {ruleset.name}; the file was edited by hand: rerun those routes "
                        "into a new results file")
        checksum = self.data[META_KEY].get("records_sha256")
        self.checksum_missing = checksum is None
        if checksum is not None and checksum != records_sha256(stored):
            raise ResultsTamperedError(
                f"{self.path}: the records do not match the file's checksum ({META_KEY}.records_sha256): the file "
                "was edited after the run wrote it; restore it, or pass a new results path")

    @staticmethod
    def _recomputed_scores(record: Mapping[str, Any], ruleset: Any, where: str) -> dict[str, tuple[float, float]]:
        """``{score key: (value the rules give, tolerance)}`` for one stored record."""
        events: list[InfractionEvent] = []
        lanes_events = 0
        try:
            for key in INFRACTION_KEYS:
                for message in record["infractions"].get(key, []):
                    percentage = None
                    if key == InfractionType.OUTSIDE_ROUTE_LANES.value:
                        found = _LANES_PERCENT.search(message) if isinstance(message, str) else None
                        if found is None:
                            raise ValueError(f"outside_route_lanes message {message!r} does not give its percentage")
                        percentage = float(found.group(1))
                        lanes_events += 1
                    events.append(InfractionEvent(InfractionType(key), message, percentage))
            rebuilt = build_route_record(
                index=int(record["index"]), route_id=str(record["route_id"]), status=str(record["status"]),
                route_completion=record["scores"]["score_route"], events=events,
                route_length_m=record["meta"]["route_length"], duration_game_s=record["meta"]["duration_game"],
                duration_system_s=record["meta"]["duration_system"], ruleset=ruleset)
        except (ValueError, TypeError) as exc:
            raise ResultsTamperedError(f"{where}: {exc}; the file was edited by hand or is damaged: rerun those "
                                       "routes into a new results file") from None
        ip_tol = 1e-9 + lanes_events * _LANES_PERCENT_ROUNDING / 100.0
        rc = float(rebuilt["scores"]["score_route"])
        return {
            "score_route": (rc, 1e-9),
            "score_penalty": (float(rebuilt["scores"]["score_penalty"]), ip_tol),
            "score_composed": (float(rebuilt["scores"]["score_composed"]), 1e-9 * 100.0 + rc * ip_tol),
        }

    def _check_same_run(self, identity: RunIdentity, total_routes: int) -> None:
        diffs = self._identity.differences(identity)
        if self.total_routes != total_routes:
            diffs.append(f"routes × repetitions: file has {self.total_routes}, this run has {total_routes}")
        if diffs:
            raise ResultsMismatchError(
                f"{self.path}: cannot resume, the results file was made for a different run "
                f"({'; '.join(diffs)}); pass a new results path, or --overwrite instead of --resume to replace it "
                f"(shards of one run are joined by python -m letfuser_bench.merge)"
            )

    # ------------------------------------------------------------------ views

    @property
    def identity(self) -> RunIdentity:
        """The run identity stored in the file."""
        return self._identity

    @property
    def run_indices(self) -> list[int] | None:
        """A shard's map from its record indices to the whole run's (None: a whole run)."""
        stored = self.data[META_KEY].get("run_indices")
        return None if stored is None else [int(i) for i in stored]

    @property
    def total_routes(self) -> int:
        """Routes × repetitions asked for (``progress[1]``)."""
        return int(self.data["_checkpoint"]["progress"][1])

    @property
    def progress(self) -> tuple[int, int]:
        """``(next_index, total)``: the first index still to run, and the total."""
        p = self.data["_checkpoint"]["progress"]
        return int(p[0]), int(p[1])

    @property
    def records(self) -> list[dict[str, Any]]:
        """The route records, ordered by index."""
        return [self._records[i] for i in sorted(self._records)]

    def record(self, index: int) -> dict[str, Any] | None:
        """The record with ``index``, or None if that route has none."""
        return self._records.get(index)

    def pending_indices(self) -> list[int]:
        """Indices still to run, ascending: no record yet, or a record whose
        status is one of :data:`RERUN_STATUSES`."""
        return [
            i for i in range(self.total_routes)
            if i not in self._records or self._records[i]["status"] in RERUN_STATUSES
        ]

    @property
    def is_complete(self) -> bool:
        """True when every route has a final record."""
        return not self.pending_indices()

    @property
    def entry_status(self) -> str:
        """The top-level ``entry_status``."""
        return str(self.data["entry_status"])

    @property
    def eligible(self) -> bool:
        """The top-level ``eligible``."""
        return bool(self.data["eligible"])

    @property
    def global_record(self) -> dict[str, Any]:
        """``_checkpoint.global_record`` (recomputed on every write)."""
        return self.data["_checkpoint"]["global_record"]

    # ------------------------------------------------------------------ changes

    def add_record(self, record: Mapping[str, Any], *, entry_status: str | None = None) -> None:
        """Store a route record (from ``statistics.build_route_record``), replacing
        any record with the same index, and write the file.

        A record with a status in :data:`RERUN_STATUSES` sets the entry status
        (``"Crashed"`` for a simulation crash, ``"Rejected"`` for invalid
        sensors) unless ``entry_status`` says otherwise; the route stays
        pending. ``progress[0]`` becomes the first pending index.
        """
        record = json.loads(json.dumps(record, allow_nan=False))  # a JSON-clean deep copy
        self._check_record(record, self.total_routes, f"{self.path}: new record")
        self._records[record["index"]] = record
        if entry_status is None:
            if record["status"] == Failure.SIMULATION_CRASHED.status:
                entry_status = ENTRY_CRASHED
            elif record["status"] == Failure.SENSORS_INVALID.status:
                entry_status = ENTRY_REJECTED
        if entry_status is not None:
            self._set_entry_status(entry_status)
        self._refresh()
        self.save()

    def set_sensors(self, sensors: Sequence[str]) -> None:
        """Store the top-level ``sensors`` list (leaderboard icon names, see
        ``sensor_limits.sensor_icons``) and write the file."""
        self.data["sensors"] = [str(s) for s in sensors]
        self.save()

    def set_entry_status(self, entry_status: str) -> None:
        """Set a running-state entry status (``"Started"``, ``"Rejected"``,
        ``"Crashed"``; ``eligible`` False) and write the file."""
        self._set_entry_status(entry_status)
        self.save()

    def _set_entry_status(self, entry_status: str) -> None:
        if entry_status not in ENTRY_STATUSES:
            raise ValueError(f"unknown entry status {entry_status!r}; valid: {', '.join(ENTRY_STATUSES)}")
        self.data["entry_status"] = entry_status
        self.data["eligible"] = False

    def finish(self) -> tuple[str, bool]:
        """End of the run: set ``entry_status`` / ``eligible`` as the
        leaderboard does (``statistics.final_entry_status``), write, return them."""
        self._refresh()
        status, eligible = final_entry_status(self.records, list(self.progress), self.total_routes)
        self.data["entry_status"] = status
        self.data["eligible"] = eligible
        self.save()
        return status, eligible

    def _refresh(self) -> None:
        checkpoint = self.data["_checkpoint"]
        checkpoint["records"] = self.records
        pending = self.pending_indices()
        checkpoint["progress"] = [pending[0] if pending else self.total_routes, self.total_routes]
        ruleset = get_ruleset(self._identity.ruleset)
        global_record = build_global_record(self.records, self.total_routes, ruleset)
        checkpoint["global_record"] = global_record
        labels, values = global_labels_values(global_record)
        self.data["labels"] = labels
        self.data["values"] = values

    def save(self) -> None:
        """Write the file atomically (:func:`atomic_write_json`), with the records'
        checksum (:func:`records_sha256`) in ``_letfuser_bench.records_sha256``."""
        self.data[META_KEY]["records_sha256"] = records_sha256(self.data["_checkpoint"]["records"])
        atomic_write_json(self.path, self.data)

    def render(self) -> str:
        """The human table (:func:`render_table`)."""
        return render_table(self.data)


# --------------------------------------------------------------------------- table

_SHORT = {
    "collisions_pedestrian": "ped",
    "collisions_vehicle": "veh",
    "collisions_layout": "layout",
    "red_light": "red",
    "stop_infraction": "stop",
    "outside_route_lanes": "lanes",
    "route_dev": "dev",
    "route_timeout": "timeout",
    "vehicle_blocked": "blocked",
}


def _infraction_summary(infractions: Mapping[str, Iterable[str]]) -> str:
    parts = []
    for key in INFRACTION_KEYS:
        messages = list(infractions.get(key, []))
        if messages:
            parts.append(f"{_SHORT[key]}×{len(messages)}")
    return ", ".join(parts) if parts else "-"


def _fmt_std(value: Any) -> str:
    return "%.3f" % value if isinstance(value, (int, float)) and not isinstance(value, bool) else str(value)


def render_table(data: Mapping[str, Any]) -> str:
    """A plain-text table of a results file's contents: one row per route ×
    repetition (routes that never ran say so), then the global DS, RC, IP
    with their standard deviations, infractions per km and the entry status."""
    checkpoint = data["_checkpoint"]
    total = int(checkpoint["progress"][1])
    by_index = {int(r["index"]): r for r in checkpoint["records"]}
    rows = [("#", "route", "status", "DS", "RC", "IP", "infractions")]
    for i in range(total):
        r = by_index.get(i)
        if r is None:
            rows.append((str(i), "-", "not run", "-", "-", "-", "-"))
            continue
        s = r["scores"]
        rows.append((
            str(i),
            str(r["route_id"]),
            str(r["status"]),
            "%.3f" % s["score_composed"],
            "%.3f" % s["score_route"],
            "%.3f" % s["score_penalty"],
            _infraction_summary(r["infractions"]),
        ))
    widths = [max(len(row[c]) for row in rows) for c in range(len(rows[0]))]
    right = {0, 3, 4, 5}
    lines = []
    for n, row in enumerate(rows):
        cells = [cell.rjust(widths[c]) if c in right else cell.ljust(widths[c]) for c, cell in enumerate(row)]
        lines.append("  ".join(cells).rstrip())
        if n == 0:
            lines.append("  ".join("-" * w for w in widths))
    g = checkpoint.get("global_record") or {}
    if g:
        scores, std = g["scores"], g.get("scores_std_dev", {})
        lines.append("")
        lines.append(
            f"{len(by_index)} of {total} routes ran.  "
            f"DS {scores['score_composed']:.3f} ± {_fmt_std(std.get('score_composed', '-'))}   "
            f"RC {scores['score_route']:.3f} ± {_fmt_std(std.get('score_route', '-'))}   "
            f"IP {scores['score_penalty']:.3f} ± {_fmt_std(std.get('score_penalty', '-'))}"
        )
        per_km = ", ".join(f"{_SHORT[k]} {float(g['infractions'][k]):.3f}" for k in INFRACTION_KEYS)
        lines.append(f"Infractions per km: {per_km}")
    lines.append(f"Entry status: {data.get('entry_status', '')} (eligible: {str(bool(data.get('eligible'))).lower()})")
    return "\n".join(lines)
