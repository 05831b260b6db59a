"""Long drives of module fixtures run side by side in forked processes.

The suite runs in one process, so on CI's two cores the second one is otherwise idle. A test
module marks a no-argument drive function by setting its attribute ``background_for_fixture``
to the name of the module fixture that returns its result; the fixture asks the session's
``background_drives`` (:class:`BackgroundDrives`) for it. The first time any
such result is asked for, every marked drive whose fixture a selected test uses starts in a
forked process of its own; each fixture then waits for its own result. A drive returns the
same value there as it would here (the drives are seeded and share no state with the tests).
"""
from __future__ import annotations

import multiprocessing as mp
import traceback
from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import Any

import pytest

_MARK = "background_for_fixture"  #: the drive function's attribute naming its fixture
_DRIVES: dict[str, Callable[[], Any]] = {}  #: fixture name -> drive, for the selected tests


def pytest_collection_finish(session: pytest.Session) -> None:
    _DRIVES.clear()
    for item in session.items:
        module = getattr(item, "module", None)
        for obj in vars(module).values() if module is not None else ():
            fixture = getattr(obj, _MARK, None)
            if fixture is not None and fixture in getattr(item, "fixturenames", ()):
                _DRIVES[fixture] = obj


def _child(fn: Callable[[], Any], conn: Connection) -> None:
    try:
        result = ("ok", fn())
    except BaseException:  # noqa: BLE001 - reported to the fixture that waits for it
        result = ("error", traceback.format_exc())
    conn.send(result)
    conn.close()


class BackgroundDrives:
    """The marked drives of this run, started together on the first request."""

    def __init__(self) -> None:
        self._running: dict[str, tuple[mp.process.BaseProcess, Connection]] = {}
        self._started = False

    def result(self, fixture: str, fn: Callable[[], Any]) -> Any:
        """What ``fn`` (the drive of ``fixture``) returns, driven in the background where it is marked."""
        if getattr(fn, _MARK, None) != fixture:
            raise ValueError(f"{fn.__name__} is not marked as the drive of fixture {fixture!r}: "
                             f"set {fn.__name__}.{_MARK} = {fixture!r}")
        if not self._started:
            self._started = True
            ctx = mp.get_context("fork")
            for name, drive in _DRIVES.items():
                recv, send = ctx.Pipe(duplex=False)
                proc = ctx.Process(target=_child, args=(drive, send), name=f"drive-{name}", daemon=True)
                proc.start()
                send.close()
                self._running[name] = (proc, recv)
        if fixture not in self._running:
            return fn()  # not among the selected tests' fixtures at collection: drive it here
        proc, recv = self._running.pop(fixture)
        try:
            status, value = recv.recv()
        except EOFError:
            proc.join()
            raise RuntimeError(f"the background drive of {fixture!r} died (exit status {proc.exitcode})") from None
        finally:
            recv.close()
        proc.join()
        if status != "ok":
            raise RuntimeError(f"the background drive of {fixture!r} failed:\n{value}")
        return value

    def close(self) -> None:
        """Stop the drives nobody asked for (a run stopped early)."""
        for proc, recv in self._running.values():
            proc.terminate()
            proc.join()
            recv.close()
        self._running.clear()


@pytest.fixture(scope="session")
def background_drives() -> BackgroundDrives:
    drives = BackgroundDrives()
    yield drives
    drives.close()
