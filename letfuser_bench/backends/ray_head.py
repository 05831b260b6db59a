"""The one-machine Ray instance a ``--backend ray`` run without ``--address`` starts for itself.

``ray.init(address="local")`` starts, beside the GCS and the raylet, a log monitor (it reads
every Ray log file of the node ten times a second and publishes new lines) and the
autoscaler's monitor, and offers no option to leave them out; measured on an 8-route run of
two cores they used 3.5 and 1.3 CPU s, of about 36 CPU s that Ray spent beside the routes
(docs/cluster.md). ``ray start`` has the options (``--include-log-monitor false``,
``--no-monitor``), so a local instance is a ``ray start --head --block`` child process:

* on the loopback address, at a free port, with this machine's cores as its CPUs;
* its own ``--temp-dir`` (removed at the end), so it never becomes the cluster another
  command's ``--address auto`` finds;
* in a session of its own (a Ctrl-C at the terminal is the driver's to handle), and sent
  SIGTERM if the driver dies (``PR_SET_PDEATHSIG``): ``ray start --block`` then stops every
  process of the node, so no Ray process outlives the run.

Without a log monitor, what route tasks print goes to the instance's log files only, not
to the driver's terminal (routes run in child processes of the tasks; agents that print
are rare and their faults are recorded in the results file either way).
"""
from __future__ import annotations

import contextlib
import ctypes
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

__all__ = ["LocalHead", "HEAD_FLAGS", "HEAD_START_TIMEOUT_S", "HEAD_STOP_TIMEOUT_S", "WORKER_NICENESS_ENV"]

HEAD_FLAGS: tuple[str, ...] = ("--include-dashboard", "false", "--include-log-monitor", "false", "--no-monitor",
                               "--disable-usage-stats")
"""What a local instance leaves out: the dashboard, the log monitor, the autoscaler's monitor
and the usage-stats report (``ray start`` options, ray 2.61)."""
HEAD_START_TIMEOUT_S = 120.0
"""How long ``ray start`` may take to report the node started [s] (about 5-10 s on an idle
two-core machine; much more when the machine is busy)."""
HEAD_STOP_TIMEOUT_S = 30.0
"""How long the node may take to stop after SIGTERM before ``ray start`` is killed [s]."""
STARTED_LINE = "Ray runtime started"
"""What ``ray start`` prints once the node runs."""
WORKER_NICENESS_ENV = "RAY_worker_niceness"
"""Ray's setting of its workers' niceness (Ray's default: 15); a local instance gets 0, as the
local backend's workers have, unless the environment sets it."""


class HeadStartError(RuntimeError):
    """``ray start`` failed or did not report the node started in time (its output's tail)."""


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _term_with_parent() -> None:
    """In the child, before exec: SIGTERM when the parent thread dies (Linux)."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM), 0, 0, 0)  # 1 = PR_SET_PDEATHSIG


class LocalHead:
    """A ``ray start --head --block`` child process (module docstring); :attr:`address` is its
    GCS address (``127.0.0.1:PORT``). :meth:`start` waits until it runs; :meth:`stop` stops it."""

    def __init__(self, num_cpus: int) -> None:
        self.num_cpus = max(1, int(num_cpus))
        self.address = ""
        self._dir = Path(tempfile.mkdtemp(prefix="ray-"))
        self._log = self._dir / "start.log"
        self._proc: subprocess.Popen[bytes] | None = None

    def start(self) -> str:
        """Start the node and wait (at most :data:`HEAD_START_TIMEOUT_S`) until it runs; its
        address. HeadStartError (the node stopped again) if it does not start."""
        port = _free_port()
        cmd = [sys.executable, "-m", "ray.scripts.scripts", "start", "--head", "--block", "--node-ip-address",
               "127.0.0.1", "--port", str(port), "--num-cpus", str(self.num_cpus), "--temp-dir", str(self._dir),
               *HEAD_FLAGS]
        env = dict(os.environ)
        # Ray runs its workers at niceness 15 by default: on a shared machine the routes would then
        # yield to every other process, which the local backend's workers do not (docs/cluster.md)
        env.setdefault(WORKER_NICENESS_ENV, "0")
        with self._log.open("wb") as sink:
            self._proc = subprocess.Popen(cmd, stdout=sink, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                          env=env, start_new_session=True, preexec_fn=_term_with_parent)
        deadline = time.monotonic() + HEAD_START_TIMEOUT_S
        while STARTED_LINE not in self._output():
            if self._proc.poll() is not None or time.monotonic() > deadline:
                tail = " ".join(self._output().split())[-300:]
                self.stop()
                raise HeadStartError(f"ray start did not start a node ({tail or 'no output'})")
            time.sleep(0.2)
        self.address = f"127.0.0.1:{port}"
        return self.address

    def _output(self) -> str:
        try:
            return self._log.read_text(errors="replace")
        except OSError:
            return ""

    def stop(self) -> None:
        """SIGTERM ``ray start`` (it stops the node's processes), wait :data:`HEAD_STOP_TIMEOUT_S`,
        then SIGKILL its session; remove the temp dir."""
        proc, self._proc = self._proc, None
        if proc is not None and proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(HEAD_STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        shutil.rmtree(self._dir, ignore_errors=True)
