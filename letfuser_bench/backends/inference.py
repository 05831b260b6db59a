"""One inference process for the networks of many route workers (``run --shared-model``).

With the local backend every route worker otherwise builds its own copy of the agent's
network. With a shared model the run starts one *inference server* before the workers; an
agent that supports it (the LeTFuser agent) then sends each ``run_step``'s input tensors to
the server instead of holding a network, and the server runs them:

``exact``
    one request at a time, in arrival order, with :data:`SERVER_TORCH_THREADS` torch thread(s),
    as a route worker runs its own network: every output, hence every record, equals the
    unshared run's bit for bit (tested). N routes hold one network instead of N.
``batched``
    the requests waiting at the same moment (at most :data:`BATCH_WINDOW_S` apart) that ask for
    the same network are concatenated and run as one batch. A batch's outputs differ from
    batch-1 outputs in the last bits (measured on the shipped network: ≤ 8e-6 m on waypoints,
    ≤ 2e-6 on the control heads), and which requests share a batch depends on timing, so such a
    run is not reproducible bit for bit; it is for throughput, not for results to report
    (docs/cluster.md).

Protocol, over one :mod:`multiprocessing.connection` per route-worker process (a Unix socket
with an authentication key, both in the environment variable :data:`SERVER_ENV`, which the
forked workers inherit):

client → server
    ``("load", key, factory)``            build ``factory()`` (a picklable callable returning an
                                           ``nn.Module``) unless network ``key`` is built; answer
                                           ``("ok",)`` or ``("error", text)``
    ``("infer", key, arrays, keep)``      run network ``key`` on ``arrays`` (batch-1 tensors as
                                           :data:`Packed`, their memory layout kept);
                                           answer ``("ok", {name: array})`` with the outputs
                                           named in ``keep`` or ``("error", text)``
"""
from __future__ import annotations

import multiprocessing as mp
import multiprocessing.connection
import os
import secrets
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["SHARE_MODES", "SERVER_ENV", "BATCH_WINDOW_S", "SERVER_TORCH_THREADS", "InferenceServer",
           "RemoteModel", "shared_model_available", "InferenceError"]

SHARE_MODES: tuple[str, ...] = ("off", "exact", "batched")
"""``--shared-model`` values (module docstring)."""
SERVER_ENV = "LETFUSER_BENCH_INFERENCE"
"""Environment variable holding ``"<socket path>|<authkey hex>"`` of the run's inference server."""
BATCH_WINDOW_S = 0.004
"""``batched``: after the first waiting request, how long to wait for others to join its batch [s]."""
SERVER_TORCH_THREADS = 1
"""Torch threads of the server: the route workers' count (``evaluator.AGENT_TORCH_THREADS``),
so that ``exact`` equals an unshared run."""
_AUTHKEY_ENV = "LETFUSER_BENCH_INFERENCE_KEY"
"""How the server process gets its authentication key (hex) from the run."""


class InferenceError(RuntimeError):
    """The inference server failed a request (its traceback text) or is gone."""


# --------------------------------------------------------------------------- server side


def _serve(path: str, authkey: bytes, mode: str, ready: Callable[[], None]) -> None:
    """The server process: accept route workers, answer their requests until stopped (killed)."""
    import torch

    torch.set_num_threads(SERVER_TORCH_THREADS)
    listener = multiprocessing.connection.Listener(path, family="AF_UNIX", authkey=authkey)
    conns: list[Any] = []
    lock = threading.Lock()

    def accept() -> None:
        while True:
            try:
                conn = listener.accept()
            except (OSError, EOFError, mp.AuthenticationError):
                continue
            with lock:
                conns.append(conn)

    threading.Thread(target=accept, daemon=True, name="inference-accept").start()
    ready()
    networks: dict[str, Any] = {}
    while True:
        with lock:
            live = list(conns)
        if not live:
            time.sleep(0.01)
            continue
        waiting = multiprocessing.connection.wait(live, timeout=0.05)
        if not waiting:
            continue
        if mode == "batched":
            time.sleep(BATCH_WINDOW_S)
            with lock:
                live = list(conns)
            waiting = multiprocessing.connection.wait(live, timeout=0)
        requests: list[tuple[Any, tuple]] = []
        for conn in waiting:
            try:
                requests.append((conn, conn.recv()))
            except (EOFError, OSError):
                _drop(conn, conns, lock)
            except Exception:  # noqa: BLE001 - a message that does not unpickle here (a factory not importable)
                _answer(conn, conns, lock, ("error", traceback.format_exc(limit=4)))
        loads = [(c, m) for c, m in requests if m[0] == "load"]
        infers = [(c, m) for c, m in requests if m[0] == "infer"]
        for conn, (_, key, factory) in loads:
            _answer(conn, conns, lock, _load(networks, key, factory))
        if mode == "batched":
            for key in dict.fromkeys(m[1] for _, m in infers):
                group = [(c, m) for c, m in infers if m[1] == key]
                for (conn, _), answer in zip(group, _run_batch(networks, key, [m for _, m in group])):
                    _answer(conn, conns, lock, answer)
        else:
            for conn, msg in infers:
                _answer(conn, conns, lock, _run_batch(networks, msg[1], [msg])[0])


def _drop(conn: Any, conns: list[Any], lock: threading.Lock) -> None:
    with lock:
        if conn in conns:
            conns.remove(conn)
    try:
        conn.close()
    except OSError:
        pass


def _answer(conn: Any, conns: list[Any], lock: threading.Lock, answer: tuple) -> None:
    try:
        conn.send(answer)
    except (OSError, ValueError):  # the worker died while it waited (killed by its supervisor)
        _drop(conn, conns, lock)


def _load(networks: dict[str, Any], key: str, factory: Callable[[], Any]) -> tuple:
    if key in networks:
        return ("ok",)
    try:
        net = factory()
        net.eval()
    except BaseException:  # noqa: BLE001 - the agent's factory failed: its setup fails with the text
        return ("error", traceback.format_exc(limit=8))
    networks[key] = net
    return ("ok",)


def _run_batch(networks: dict[str, Any], key: str, msgs: Sequence[tuple]) -> list[tuple]:
    """Answers to ``("infer", key, arrays, keep)`` messages, run as one batch."""
    import torch

    net = networks.get(key)
    if net is None:
        return [("error", f"network {key} was never loaded on the inference server")] * len(msgs)
    try:
        columns = list(zip(*(m[2] for m in msgs)))
        inputs = [_unpack(col) for col in columns]
        with torch.inference_mode():
            out = net(*inputs)
        answers = []
        for i, m in enumerate(msgs):
            answers.append(("ok", {k: out[k][i:i + 1].numpy().copy() for k in m[3]}))
        return answers
    except BaseException:  # noqa: BLE001 - the request's agent records the fault
        return [("error", traceback.format_exc(limit=8))] * len(msgs)


Packed = tuple[np.ndarray, tuple[int, ...]]
"""A tensor on the wire: its elements in memory order (a C-contiguous array) and the permutation
that turns that array back into the tensor's shape and strides."""


def _pack(tensor: Any) -> Packed:
    """``tensor`` as :data:`Packed`. A tensor keeps its memory layout across the socket: the
    agent's RGB strip is a channels-last view of its HWC image, and a convolution over a
    channels-last input rounds otherwise than over the same values laid out contiguously (up to
    4e-6 m on the shipped network's waypoints), so sending a plain copy would break ``exact``."""
    order = tuple(sorted(range(tensor.dim()), key=lambda d: (-tensor.stride(d), d)))
    physical = tensor.permute(order)
    if not physical.is_contiguous():  # not dense in any order (a slice): its values, contiguously
        order, physical = tuple(range(tensor.dim())), tensor.contiguous()
    inverse = tuple(order.index(d) for d in range(len(order)))
    return physical.numpy(), inverse


def _unpack(column: Sequence[Packed]) -> Any:
    """One input of a batch: the requests' :data:`Packed` tensors joined along the batch dimension
    (dimension 0 of the logical shape), in the first request's layout."""
    import torch

    arrays = [a for a, _ in column]
    inverse = column[0][1]
    if len(arrays) == 1:
        return torch.from_numpy(arrays[0]).permute(inverse)
    if any(p != inverse for _, p in column[1:]):  # mixed layouts: join the logical tensors
        return torch.cat([torch.from_numpy(a).permute(p) for a, p in column])
    return torch.from_numpy(np.concatenate(arrays, axis=inverse[0])).permute(inverse)


class InferenceServer:
    """The run's inference server process; a context manager that sets :data:`SERVER_ENV`
    for the route workers forked inside it and stops the server (and unsets it) on exit.

    The server is a fresh interpreter (``python -m letfuser_bench.backends.inference``), never
    a fork of the run process, which may hold torch's threads."""

    def __init__(self, mode: str) -> None:
        if mode not in SHARE_MODES or mode == "off":
            raise ValueError(f"shared-model mode must be one of {', '.join(SHARE_MODES[1:])}, not {mode!r}")
        self.mode = mode
        self._dir = tempfile.mkdtemp(prefix="letfuser-inference-")
        self.path = str(Path(self._dir) / "server.sock")
        self.authkey = secrets.token_bytes(16)
        self.process: subprocess.Popen[bytes] | None = None
        self._previous: str | None = None

    def __enter__(self) -> InferenceServer:
        env = {**os.environ, _AUTHKEY_ENV: self.authkey.hex()}
        self.process = subprocess.Popen([sys.executable, "-m", __name__, self.path, self.mode], env=env,
                                        stdin=subprocess.DEVNULL, stdout=subprocess.PIPE)
        assert self.process.stdout is not None
        ready = self.process.stdout.readline()  # the server prints one line once it listens
        if ready.strip() != b"ready":
            self.__exit__(None, None, None)
            raise InferenceError(f"the inference server did not start (exit status {self.process.poll()})")
        self._previous = os.environ.get(SERVER_ENV)
        os.environ[SERVER_ENV] = f"{self.path}|{self.authkey.hex()}"
        return self

    def __exit__(self, *exc: object) -> None:
        if self._previous is None:
            os.environ.pop(SERVER_ENV, None)
        else:
            os.environ[SERVER_ENV] = self._previous
        if self.process is not None:
            if self.process.poll() is None:
                self.process.kill()
            self.process.wait(5.0)
            if self.process.stdout is not None:
                self.process.stdout.close()
        for p in Path(self._dir).glob("*"):
            p.unlink(missing_ok=True)
        Path(self._dir).rmdir()


# --------------------------------------------------------------------------- client side

_client: tuple[int, str, Any] | None = None  # (pid, SERVER_ENV, connection): one per process and server


def shared_model_available() -> bool:
    """True in a route worker of a run with ``--shared-model exact|batched``."""
    return bool(os.environ.get(SERVER_ENV))


def _connection() -> Any:
    global _client
    text = os.environ.get(SERVER_ENV, "")
    if _client is not None and _client[:2] == (os.getpid(), text):
        return _client[2]
    path, _, key = text.partition("|")
    if not path or not key:
        raise InferenceError(f"no inference server: {SERVER_ENV} is not set")
    try:
        conn = multiprocessing.connection.Client(path, family="AF_UNIX", authkey=bytes.fromhex(key))
    except (OSError, ValueError, mp.AuthenticationError) as exc:
        raise InferenceError(f"cannot reach the inference server at {path}: {exc}") from None
    _client = (os.getpid(), text, conn)
    return conn


def _ask(message: tuple) -> tuple:
    conn = _connection()
    try:
        conn.send(message)
        answer = conn.recv()
    except (EOFError, OSError) as exc:
        raise InferenceError(f"the inference server is gone ({type(exc).__name__})") from None
    if answer[0] == "error":
        raise InferenceError(f"the inference server failed:\n{answer[1]}")
    return answer


class RemoteModel:
    """A network that runs on the inference server: called like the module, with batch-1 tensors.

    Args:
        key: the network's identity (two agents with the same key share one network: derive it
            from everything that makes the network, e.g. config and weights digest).
        factory: picklable callable building the network (run once, on the server).
        keep: output names returned (others, e.g. an 11-MB segmentation map, stay on the server).
    """

    def __init__(self, key: str, factory: Callable[[], Any], keep: Sequence[str]) -> None:
        self.key = key
        self.keep = tuple(keep)
        _ask(("load", key, factory))

    def eval(self) -> RemoteModel:
        return self

    def __call__(self, *tensors: Any) -> dict[str, Any]:
        import torch

        arrays = tuple(_pack(t) for t in tensors)
        (_, outputs) = _ask(("infer", self.key, arrays, self.keep))
        return {k: torch.from_numpy(v) for k, v in outputs.items()}


def _main(argv: Sequence[str]) -> None:
    """``python -m letfuser_bench.backends.inference SOCKET MODE``: the server (run by
    :class:`InferenceServer`, not by users)."""
    from letfuser_bench.backends.worker import die_with_parent

    die_with_parent(os.getppid())  # a killed run leaves no server behind
    path, mode = argv
    authkey = bytes.fromhex(os.environ.pop(_AUTHKEY_ENV))

    def ready() -> None:
        sys.stdout.write("ready\n")
        sys.stdout.flush()

    _serve(path, authkey, mode, ready)


if __name__ == "__main__":
    _main(sys.argv[1:])
