"""CARLA-side module names for agents written for the CARLA leaderboard 1.0.

A leaderboard agent file starts with ``import carla`` and
``from leaderboard.autoagents.autonomous_agent import AutonomousAgent, Track``;
some also import ``leaderboard.envs.sensor_interface``,
``srunner.scenariomanager.carla_data_provider`` / ``.timer`` or CARLA's own
``agents.navigation.local_planner.RoadOption``. :func:`install` makes those
names importable from this project's classes, so such a file runs here
unchanged:

==================================================  =========================================
name                                                what it is here
==================================================  =========================================
``carla``                                           ``VehicleControl``, ``Location``, ``Rotation``,
                                                    ``Transform``, ``Vector3D``, ``TrafficLightState``
``leaderboard.autoagents.autonomous_agent``         ``AutonomousAgent`` (1.0 signature), ``Track``
``leaderboard.envs.sensor_interface``               ``SensorInterface``, its two exceptions
``srunner.scenariomanager.timer``                   ``GameTime`` (the simulated clock of the route)
``srunner.scenariomanager.carla_data_provider``     ``CarlaDataProvider``: privileged world access
                                                    refused, as the SENSORS track forbids it
``agents.navigation.local_planner``                 ``RoadOption``
==================================================  =========================================

Each top-level name is shimmed only when no real package of that name is
installed: with the CARLA PythonAPI, the leaderboard and scenario_runner on the
path, their own modules are imported instead. This project's ``agents`` folder
(installed as ``letfuser_bench.agents``) does not count as a real ``agents``:
a checkout's root on ``sys.path`` would otherwise hide CARLA's name.

The shim modules live in ``shims/`` and are loaded under their CARLA names by a
finder at the front of ``sys.meta_path``; nothing is copied into
``sys.modules`` under a second name.
"""
from __future__ import annotations

import importlib.abc
import importlib.machinery
import importlib.util
import sys
from pathlib import Path

__all__ = ["SHIMMED_PACKAGES", "SHIMS_DIR", "install", "installed_shims"]

SHIMS_DIR: Path = Path(__file__).resolve().parent / "shims"
"""Folder of the shim packages, one sub-folder per top-level name."""

SHIMMED_PACKAGES: tuple[str, ...] = ("carla", "leaderboard", "srunner", "agents")
"""Top-level names this layer can provide."""

_OWN_AGENTS_DIR: Path = Path(__file__).resolve().parent.parent.parent / "agents"


class _ShimFinder(importlib.abc.MetaPathFinder):
    """Finds ``name`` and ``name.sub...`` in :data:`SHIMS_DIR` for the shimmed top-level names."""

    def __init__(self, names: frozenset[str]) -> None:
        self.names = names

    def find_spec(self, fullname: str, path=None, target=None):  # noqa: ANN001 - the finder protocol
        if fullname.partition(".")[0] not in self.names:
            return None
        base = SHIMS_DIR.joinpath(*fullname.split("."))
        if (base / "__init__.py").is_file():
            return importlib.util.spec_from_file_location(fullname, base / "__init__.py",
                                                          submodule_search_locations=[str(base)])
        if base.with_suffix(".py").is_file():
            return importlib.util.spec_from_file_location(fullname, base.with_suffix(".py"))
        return None  # a module CARLA has and this layer does not: the usual ModuleNotFoundError


def _real_package_exists(name: str) -> bool:
    """True when ``name`` is importable from ``sys.path`` as something other than this project."""
    spec = importlib.machinery.PathFinder.find_spec(name)
    if spec is None:
        return False
    locations = [Path(p).resolve() for p in (spec.submodule_search_locations or [])]
    origin = Path(spec.origin).resolve().parent if spec.origin not in (None, "namespace") else None
    return not (name == "agents" and (_OWN_AGENTS_DIR in locations or origin == _OWN_AGENTS_DIR))


def installed_shims() -> frozenset[str]:
    """The top-level names the installed finder provides (empty before :func:`install`)."""
    for finder in sys.meta_path:
        if isinstance(finder, _ShimFinder):
            return finder.names
    return frozenset()


def install() -> frozenset[str]:
    """Make the CARLA-side names importable where no real package provides them.

    Idempotent; returns the names shimmed. A name already imported (``sys.modules``)
    is left as it is.
    """
    current = installed_shims()
    if current:
        return current
    names = frozenset(n for n in SHIMMED_PACKAGES
                      if n not in sys.modules and not _real_package_exists(n))
    sys.meta_path.insert(0, _ShimFinder(names))
    return names
