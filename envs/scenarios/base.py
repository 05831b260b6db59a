"""Scenario layer: what happens around the ego beyond background traffic.

``1WN`` is background traffic only. ``1WA`` adds scripted events placed at
trigger points along the route (see :mod:`letfuser_bench.envs.scenarios.adversarial`). An
event fires once, when the route point nearest the ego comes within
:data:`TRIGGER_DISTANCE` of its trigger, and activates when its actor starts the
hazardous action, timed on the ego so that keeping speed and route would collide.
Every type of :data:`EVENT_TYPES` has a handler in
:data:`letfuser_bench.envs.scenarios.adversarial.EVENT_HANDLERS` (checked at import); a
route file naming another type is refused with the list of valid ones.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["SCENARIOS", "EVENT_TYPES", "ScenarioEvent", "TRIGGER_DISTANCE", "canonical_event_type", "check_scenario"]

SCENARIOS: tuple[str, ...] = ("1WN", "1WA")
TRIGGER_DISTANCE = 2.0  #: [m]

#: event type → what it does (leaderboard 1.0 scenario numbers where they exist)
EVENT_TYPES: dict[str, str] = {
    "S2": "a leading vehicle brakes hard",
    "S3": "a pedestrian dashes out from behind a parked vehicle or a building corner",
    "S4": "a cyclist crosses after the ego turns",
    "S5": "a static obstacle blocks the ego's lane (change lane to pass)",
    "S6": "a static obstacle partly blocks the lane (pass it within the lane or wait)",
    "S7": "a cross-traffic vehicle runs its red light through the junction",
    "S8": "unprotected left turn against oncoming traffic",
    "S9": "right turn across crossing traffic",
    "DoubleGreen": "the light manager gives a conflicting approach green together with the ego's",
    "Jaywalker": "a pedestrian crosses the street away from any crosswalk",
}
_ALIASES = {f"Scenario{n}": f"S{n}" for n in range(1, 11)}


def canonical_event_type(name: str) -> str:
    """'Scenario3' → 'S3'; raises ValueError (listing valid types) for unknown names."""
    t = _ALIASES.get(name, name)
    if t not in EVENT_TYPES:
        raise ValueError(f"unknown scenario type {name!r}; valid types: {', '.join(EVENT_TYPES)}")
    return t


def check_scenario(name: str) -> str:
    """Validate a scenario name ('1WN' or '1WA')."""
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; valid scenarios: {', '.join(SCENARIOS)}")
    return name


@dataclass(frozen=True)
class ScenarioEvent:
    """An event placed on a route.

    Attributes:
        type: one of :data:`EVENT_TYPES`.
        trigger: index of the dense route point that triggers it.
        name: label from the route file.
        params: optional per-event parameters.
    """

    type: str
    trigger: int
    name: str = ""
    params: dict[str, Any] = field(default_factory=dict)
