"""Resolve ``--agent SPEC`` to an agent class, and set an agent up for a route.

Accepted forms of SPEC, tried in this order:

1. a registered name: :data:`AGENT_REGISTRY` (``expert``, ``letfuser``,
   ``still``, ``constant``, ``blind``);
2. the name of an installed plug-in: an entry point in the group
   ``letfuser_bench.agents`` (``[project.entry-points."letfuser_bench.agents"]
   myagent = "mypkg.agent:MyAgent"``); a registered name wins over a plug-in
   of the same name;
3. ``package.module:Class``;
4. ``path/to/file.py:Class``;
5. ``path/to/file.py`` or ``package.module`` whose module defines
   ``get_entry_point()`` returning the class name (leaderboard style).

A file may live anywhere: it is imported under a unique module name, and its
directory is put on ``sys.path`` so that it can import its siblings. A file
written for the CARLA leaderboard (``import carla``,
``from leaderboard.autoagents.autonomous_agent import AutonomousAgent``) runs
unchanged: :mod:`letfuser_bench.compat` provides those names.

A bad SPEC raises :class:`AgentSpecError` with one line naming the problem and
the valid forms. :func:`instantiate_agent` makes the per-route instance and
turns a failure into the leaderboard's route status.
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.metadata
import importlib.util
import inspect
import keyword
import os
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

from letfuser_bench import compat
from letfuser_bench.agents.base import AutonomousAgent
from letfuser_bench.scoring.statistics import Failure
from letfuser_bench.sensor_limits import InvalidSensorsError, SensorLimits, validate_sensors

__all__ = [
    "AGENT_REGISTRY",
    "ENTRY_POINT_GROUP",
    "AgentSpecError",
    "ResolvedAgent",
    "AgentSetupOutcome",
    "available_agents",
    "resolve_agent",
    "instantiate_agent",
]

AGENT_REGISTRY: dict[str, str] = {
    "expert": "letfuser_bench.agents.expert:ExpertAgent",
    "letfuser": "letfuser_bench.agents.letfuser:LeTFuserAgent",
    "still": "letfuser_bench.agents.baselines:StillAgent",
    "constant": "letfuser_bench.agents.baselines:ConstantAgent",
    "blind": "letfuser_bench.agents.baselines:BlindAgent",
}
"""Built-in agents: name → ``module:Class``."""

ENTRY_POINT_GROUP = "letfuser_bench.agents"
"""Entry-point group of installed agent plug-ins."""

_FORMS = (
    "valid forms: a registered name, an installed plug-in name, package.module:Class, "
    "path/to/file.py:Class, or path/to/file.py defining get_entry_point()"
)


class AgentSpecError(ValueError):
    """The ``--agent`` spec cannot be resolved; the message is one line."""


@dataclass(frozen=True)
class ResolvedAgent:
    """An agent class and where it came from.

    ``spec`` is canonical: ``module:Class`` for a module or registered name
    or plug-in, ``/absolute/path/file.py:Class`` for a file. Two specs naming
    the same class give the same ``spec`` (store it in the run identity).
    """

    cls: type
    spec: str
    source: str
    """``"registry"``, ``"plugin"``, ``"module"`` or ``"file"``."""


def _entry_points() -> list[importlib.metadata.EntryPoint]:
    try:
        found = importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)
    except TypeError:  # very old importlib.metadata API
        found = importlib.metadata.entry_points().get(ENTRY_POINT_GROUP, [])  # type: ignore[attr-defined]
    return list(found)


def available_agents() -> dict[str, str]:
    """Every name that can be given as SPEC: registered names and installed
    plug-ins (name → ``module:Class``); registered names win."""
    names = {ep.name: ep.value for ep in _entry_points()}
    names.update(AGENT_REGISTRY)
    return dict(sorted(names.items()))


def _names_hint() -> str:
    return "known names: " + ", ".join(available_agents())


def _check_class(obj: Any, where: str) -> type:
    if not inspect.isclass(obj):
        raise AgentSpecError(f"{where} is not a class but {type(obj).__name__}")
    if not issubclass(obj, AutonomousAgent):
        missing = [m for m in ("setup", "sensors", "run_step", "destroy", "set_global_plan")
                   if not callable(getattr(obj, m, None))]
        if missing:
            raise AgentSpecError(
                f"{where} is not an agent: it does not subclass agents.base.AutonomousAgent "
                f"and lacks {', '.join(missing)}"
            )
    return obj


def _class_from_module(module: ModuleType, class_name: str | None, where: str, spec: str) -> tuple[type, str]:
    if class_name is None:
        entry = getattr(module, "get_entry_point", None)
        if not callable(entry):
            raise AgentSpecError(
                f"agent {spec!r}: {where} defines no get_entry_point(); name the class as {where}:ClassName"
            )
        try:
            class_name = entry()
        except (Exception, SystemExit) as exc:  # noqa: BLE001 - user code (sys.exit() there too)
            raise AgentSpecError(
                f"agent {spec!r}: {where}: get_entry_point() raised {type(exc).__name__}: {exc}"
            ) from None
        if not isinstance(class_name, str) or not class_name:
            raise AgentSpecError(
                f"agent {spec!r}: {where}: get_entry_point() must return a class name, got {class_name!r}"
            )
    obj = getattr(module, class_name, None)
    if obj is None:
        raise AgentSpecError(f"agent {spec!r}: {where} has no class {class_name!r}")
    return _check_class(obj, f"agent {spec!r}: {where}:{class_name}"), class_name


def _import_module(name: str, spec: str) -> ModuleType:
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as exc:
        if exc.name and (name == exc.name or name.startswith(exc.name + ".")):
            raise AgentSpecError(f"agent {spec!r}: no module named {exc.name!r}; {_FORMS}; {_names_hint()}") from None
        raise AgentSpecError(f"agent {spec!r}: importing {name} failed: {type(exc).__name__}: {exc}") from None
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - user code at import (sys.exit() there too)
        raise AgentSpecError(f"agent {spec!r}: importing {name} failed: {type(exc).__name__}: {exc}") from None


def _import_file(path: Path, spec: str) -> ModuleType:
    path = path.expanduser().resolve()
    if not path.is_file():
        raise AgentSpecError(f"agent {spec!r}: no file {path}; {_FORMS}")
    digest = hashlib.sha1(str(path).encode("utf-8")).hexdigest()[:12]
    stem = "".join(ch if ch.isalnum() or ch == "_" else "_" for ch in path.stem)
    module_name = f"_letfuser_agent_{digest}_{stem}"
    if module_name in sys.modules:
        return sys.modules[module_name]
    directory = str(path.parent)
    if directory not in sys.path:
        sys.path.insert(0, directory)
    module_spec = importlib.util.spec_from_file_location(module_name, path)
    if module_spec is None or module_spec.loader is None:
        raise AgentSpecError(f"agent {spec!r}: {path} cannot be imported as a Python module")
    module = importlib.util.module_from_spec(module_spec)
    sys.modules[module_name] = module
    try:
        module_spec.loader.exec_module(module)
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - user code at import (sys.exit() there too)
        del sys.modules[module_name]
        raise AgentSpecError(f"agent {spec!r}: importing {path} failed: {type(exc).__name__}: {exc}") from None
    return module


def _split_class(spec: str) -> tuple[str, str | None]:
    """``"target:Class"`` → (target, Class); ``"target"`` → (target, None).
    A Windows drive letter (``C:\\...``) is not a class separator."""
    head, sep, tail = spec.rpartition(":")
    if not sep or (len(head) == 1 and head.isalpha() and tail[:1] in ("\\", "/")):
        return spec, None
    return head, tail


def _looks_like_path(target: str) -> bool:
    return target.endswith(".py") or "/" in target or os.sep in target


def _is_module_name(target: str) -> bool:
    parts = target.split(".")
    return all(p.isidentifier() and not keyword.iskeyword(p) for p in parts)


def resolve_agent(spec: str) -> ResolvedAgent:
    """Resolve an ``--agent`` SPEC (see the module docstring) to its class.

    Raises :class:`AgentSpecError` naming the problem and the valid forms.
    Importing the agent's module runs its top-level code; an exception there
    is an AgentSpecError too (a bad spec, not a route failure). The CARLA-side
    names (``carla``, ``leaderboard.autoagents``, ...) are made importable first
    where no real package provides them (:mod:`letfuser_bench.compat`), so a
    leaderboard agent file loads unchanged.
    """
    compat.install()
    if not isinstance(spec, str) or not spec.strip():
        raise AgentSpecError(f"empty agent spec; {_FORMS}; {_names_hint()}")
    spec = spec.strip()

    if spec in AGENT_REGISTRY:
        target = AGENT_REGISTRY[spec]
        module_name, class_name = target.split(":")
        try:
            module = importlib.import_module(module_name)
        except (Exception, SystemExit) as exc:  # noqa: BLE001 - agent code at import (sys.exit() there too)
            raise AgentSpecError(
                f"registered agent {spec!r} ({target}) cannot be imported: {type(exc).__name__}: {exc}"
            ) from None
        cls, _ = _class_from_module(module, class_name, module_name, spec)
        return ResolvedAgent(cls=cls, spec=target, source="registry")

    for ep in _entry_points():
        if ep.name == spec:
            try:
                obj = ep.load()
            except (Exception, SystemExit) as exc:  # noqa: BLE001 - plug-in code (sys.exit() there too)
                raise AgentSpecError(
                    f"agent plug-in {spec!r} ({ep.value}) failed to load: {type(exc).__name__}: {exc}"
                ) from None
            cls = _check_class(obj, f"plug-in {spec!r} ({ep.value})")
            return ResolvedAgent(cls=cls, spec=f"{cls.__module__}:{cls.__qualname__}", source="plugin")

    target, class_name = _split_class(spec)
    if class_name is not None and not class_name.isidentifier():
        raise AgentSpecError(f"agent {spec!r}: {class_name!r} is not a class name; {_FORMS}")
    if not target:
        raise AgentSpecError(f"agent {spec!r}: nothing before ':'; {_FORMS}")

    if _looks_like_path(target):
        if not target.endswith(".py"):
            raise AgentSpecError(f"agent {spec!r}: {target!r} is not a .py file; {_FORMS}")
        path = Path(target).expanduser().resolve()
        module = _import_file(path, spec)
        cls, name = _class_from_module(module, class_name, str(path), spec)
        return ResolvedAgent(cls=cls, spec=f"{path}:{name}", source="file")

    if not _is_module_name(target):
        raise AgentSpecError(f"agent {spec!r}: {target!r} is neither a module name nor a .py path; {_FORMS}")
    if class_name is None and "." not in target and importlib.util.find_spec(target) is None:
        raise AgentSpecError(
            f"unknown agent {spec!r}; {_names_hint()}; other forms: package.module:Class, "
            "path/to/file.py:Class, path/to/file.py defining get_entry_point()"
        )
    module = _import_module(target, spec)
    cls, name = _class_from_module(module, class_name, target, spec)
    return ResolvedAgent(cls=cls, spec=f"{target}:{name}", source="module")


@dataclass
class AgentSetupOutcome:
    """What came of making an agent for a route.

    ``status`` is None when the agent is ready, otherwise the route status to
    record: ``"Failed - Agent couldn't be set up"`` (constructor / ``setup``
    / ``sensors()`` raised; the harness records DS 0 and runs the next route)
    or ``"Failed - Agent's sensors were invalid"`` (the harness records it,
    sets the entry status ``"Rejected"`` and stops).
    """

    agent: Any | None
    status: str | None = None
    error: str = ""
    """One line: the exception type and message."""
    traceback: str = ""
    """The formatted traceback, for the log."""
    sensors: list[dict[str, Any]] = field(default_factory=list)
    """The validated sensor list (when validation was asked for)."""

    @property
    def ok(self) -> bool:
        """True when the agent is set up and can drive."""
        return self.status is None


def instantiate_agent(
    cls: type,
    path_to_conf_file: str = "",
    *,
    sensor_track: str | SensorLimits | None = None,
) -> AgentSetupOutcome:
    """Make a fresh agent for one route: ``cls(path_to_conf_file)`` (whose
    constructor calls ``setup``), then, if ``sensor_track`` is given, ask for
    ``sensors()`` and validate them against that track's limits.

    Exceptions (not KeyboardInterrupt / SystemExit) become an outcome with the
    leaderboard status; on a sensor failure the instance's ``destroy()`` is
    called. Never raises for agent faults.
    """
    try:
        agent = cls(path_to_conf_file)
    except Exception as exc:  # noqa: BLE001 - agent code
        return AgentSetupOutcome(
            agent=None,
            status=Failure.AGENT_SETUP.status,
            error=f"{type(exc).__name__}: {exc}",
            traceback=traceback.format_exc(),
        )
    if sensor_track is None:
        return AgentSetupOutcome(agent=agent)
    try:
        sensors = agent.sensors()
        validated = validate_sensors(sensors, sensor_track, agent_track=getattr(agent, "track", None))
    except InvalidSensorsError as exc:
        _destroy_quietly(agent)
        return AgentSetupOutcome(
            agent=None, status=Failure.SENSORS_INVALID.status, error=str(exc), traceback=traceback.format_exc()
        )
    except Exception as exc:  # noqa: BLE001 - agent code in sensors()
        _destroy_quietly(agent)
        return AgentSetupOutcome(
            agent=None,
            status=Failure.AGENT_SETUP.status,
            error=f"{type(exc).__name__}: {exc}",
            traceback=traceback.format_exc(),
        )
    return AgentSetupOutcome(agent=agent, sensors=validated)


def _destroy_quietly(agent: Any) -> None:
    try:
        agent.destroy()
    except Exception:  # noqa: BLE001 - cleanup of a failed agent
        pass
