"""Which backend runs the route jobs, and how to reach it: one frozen options object."""
from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["BACKENDS", "BackendError", "BackendOptions", "AgentRef", "check_address"]

BACKENDS: tuple[str, ...] = ("local", "ray")
"""``local``: supervised worker processes on this machine; ``ray``: one Ray task per route job."""


class BackendError(Exception):
    """A backend cannot be used as asked (not installed, bad address, cluster unreachable):
    one line naming the problem and the fix (the CLI exits with status 2)."""


@dataclass(frozen=True)
class BackendOptions:
    """Where route jobs run.

    Attributes:
        kind: one of :data:`BACKENDS`.
        workers: local backend: worker processes (≥ 1).
        address: Ray backend: None (start a local Ray instance sized to this machine's cores,
            shut down at the end), ``"auto"`` (the cluster this machine belongs to) or
            ``"HOST:PORT"`` (a head node's GCS address).
        shared_model: local backend: ``off`` (every worker builds its agent's network), ``exact``
            or ``batched`` (one inference server runs the networks of all workers,
            :mod:`letfuser_bench.backends.inference`).
    """

    kind: str = "local"
    workers: int = 1
    address: str | None = None
    shared_model: str = "off"


@dataclass(frozen=True)
class AgentRef:
    """The agent a backend runs: its class (forked workers inherit it) and canonical spec
    (spawned workers and Ray tasks resolve it again, ``agent_loader.resolve_agent``)."""

    cls: type
    spec: str


_HOST_PORT = re.compile(r"^(?P<host>[A-Za-z0-9._-]+|\[[0-9A-Fa-f:]+\]):(?P<port>[0-9]{1,5})$")


def check_address(text: str) -> str:
    """``--address``: ``auto`` or ``HOST:PORT`` (port 1-65535); BackendError otherwise."""
    text = text.strip()
    if text == "auto":
        return text
    m = _HOST_PORT.match(text)
    if m is None or not 0 < int(m.group("port")) < 65536:
        raise BackendError(f"--address {text!r}: give auto or HOST:PORT of a Ray head node (e.g. 10.0.0.5:6379)")
    return text
