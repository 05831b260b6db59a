"""Route and global statistics, in the CARLA leaderboard 1.0 results layout.

Pure functions of what the criteria recorded; nothing here looks at the world.

* :class:`InfractionType` — the infraction event types, valued by their
  results-file JSON keys.
* :class:`InfractionEvent` — one event: type, message, and for
  ``outside_route_lanes`` the percentage of the driven route spent out of lane.
* :func:`route_status` — the leaderboard's status string for a finished route.
* :func:`build_route_record` — RC, events, status, length, durations → the
  route record dict (``_checkpoint.records[i]``).
* :func:`build_global_record` — route records → ``_checkpoint.global_record``.
* :func:`global_labels_values` — the top-level ``labels`` / ``values``.
* :func:`final_entry_status` — ``entry_status`` / ``eligible`` at the end of a run.
* ``*_message`` helpers — infraction messages in the leaderboard's wording.

Scores: RC ``score_route`` in 0..100, IP ``score_penalty`` in 0..1, DS
``score_composed = max(RC * IP, 0)`` in 0..100.
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Any

from letfuser_bench.scoring.rules import LB1, RuleSet

__all__ = [
    "InfractionType",
    "InfractionEvent",
    "INFRACTION_KEYS",
    "PENALISED_TYPES",
    "Failure",
    "STATUS_COMPLETED",
    "STATUS_FAILED",
    "STATUS_PERFECT",
    "ROUTE_STATUSES",
    "ENTRY_STARTED",
    "ENTRY_FINISHED",
    "ENTRY_FINISHED_AGENT_ERRORS",
    "ENTRY_FINISHED_MISSING_DATA",
    "ENTRY_REJECTED",
    "ENTRY_CRASHED",
    "ENTRY_STATUSES",
    "GLOBAL_LABELS",
    "route_id_for",
    "infraction_penalty",
    "route_status",
    "build_route_record",
    "build_global_record",
    "global_labels_values",
    "final_entry_status",
    "km_driven",
    "collision_message",
    "red_light_message",
    "stop_sign_message",
    "outside_lanes_message",
    "route_deviation_message",
    "blocked_message",
    "ROUTE_TIMEOUT_MESSAGE",
]


class InfractionType(str, Enum):
    """Infraction event types; the value is the results-file JSON key."""

    COLLISION_LAYOUT = "collisions_layout"
    COLLISION_PEDESTRIAN = "collisions_pedestrian"
    COLLISION_VEHICLE = "collisions_vehicle"
    RED_LIGHT = "red_light"
    STOP_SIGN = "stop_infraction"
    OUTSIDE_ROUTE_LANES = "outside_route_lanes"
    ROUTE_DEVIATION = "route_dev"
    ROUTE_TIMEOUT = "route_timeout"
    VEHICLE_BLOCKED = "vehicle_blocked"


INFRACTION_KEYS: tuple[str, ...] = tuple(t.value for t in InfractionType)
"""The ``infractions`` keys of every route and global record, in the spec's order."""

PENALISED_TYPES: frozenset[InfractionType] = frozenset(
    {
        InfractionType.COLLISION_LAYOUT,
        InfractionType.COLLISION_PEDESTRIAN,
        InfractionType.COLLISION_VEHICLE,
        InfractionType.RED_LIGHT,
        InfractionType.STOP_SIGN,
        InfractionType.OUTSIDE_ROUTE_LANES,
    }
)
"""Types that lower IP. Route deviation, timeout and blocked end the route instead."""


@dataclass(frozen=True)
class InfractionEvent:
    """One infraction recorded by a criterion.

    ``percentage`` (0..100) is required for ``outside_route_lanes`` (the share
    of the route progress made outside the route lanes) and must be
    None for every other type. ``time_s`` [s] and ``location`` ([m], world
    frame) are optional context, not used by the scores.
    """

    type: InfractionType
    message: str
    percentage: float | None = None
    time_s: float | None = None
    location: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        try:
            kind = InfractionType(self.type)
        except ValueError:
            valid = ", ".join(INFRACTION_KEYS)
            raise ValueError(f"unknown infraction type {self.type!r}; valid types: {valid}") from None
        object.__setattr__(self, "type", kind)
        if not isinstance(self.message, str) or not self.message:
            raise ValueError(f"{kind.value} event needs a non-empty message, got {self.message!r}")
        if kind is InfractionType.OUTSIDE_ROUTE_LANES:
            if self.percentage is None:
                raise ValueError("outside_route_lanes event needs its percentage (0..100)")
            p = float(self.percentage)
            if math.isnan(p) or not 0.0 <= p <= 100.0:
                raise ValueError(f"outside_route_lanes percentage must lie in [0, 100], got {self.percentage!r}")
        elif self.percentage is not None:
            raise ValueError(f"{kind.value} event takes no percentage (only outside_route_lanes does)")


class Failure(str, Enum):
    """Why a route failed: the suffix after ``"Failed - "`` in its status."""

    DEVIATED = "Agent deviated from the route"
    BLOCKED = "Agent got blocked"
    TIMED_OUT = "Agent timed out"
    AGENT_CRASHED = "Agent crashed"
    AGENT_SETUP = "Agent couldn't be set up"
    SENSORS_INVALID = "Agent's sensors were invalid"
    SIMULATION_CRASHED = "Simulation crashed"

    @property
    def status(self) -> str:
        """The full route status string, e.g. ``"Failed - Agent got blocked"``."""
        return f"{STATUS_FAILED} - {self.value}"


STATUS_COMPLETED = "Completed"
STATUS_FAILED = "Failed"
STATUS_PERFECT = "Perfect"  # lb2 only (RuleSet.perfect_status)

ROUTE_STATUSES: tuple[str, ...] = (STATUS_COMPLETED, STATUS_FAILED) + tuple(f.status for f in Failure)
"""Every route status leaderboard 1.0 can write (lb2 adds ``"Perfect"``)."""

ENTRY_STARTED = "Started"
ENTRY_FINISHED = "Finished"
ENTRY_FINISHED_AGENT_ERRORS = "Finished with agent errors"
ENTRY_FINISHED_MISSING_DATA = "Finished with missing data"
ENTRY_REJECTED = "Rejected"
ENTRY_CRASHED = "Crashed"
ENTRY_STATUSES: tuple[str, ...] = (
    ENTRY_STARTED,
    ENTRY_FINISHED,
    ENTRY_FINISHED_AGENT_ERRORS,
    ENTRY_FINISHED_MISSING_DATA,
    ENTRY_REJECTED,
    ENTRY_CRASHED,
)

GLOBAL_LABELS: tuple[str, ...] = (
    "Avg. driving score",
    "Avg. route completion",
    "Avg. infraction penalty",
    "Collisions with pedestrians",
    "Collisions with vehicles",
    "Collisions with layout",
    "Red lights infractions",
    "Stop sign infractions",
    "Off-road infractions",
    "Route deviations",
    "Route timeouts",
    "Agent blocked",
)
"""Top-level ``labels`` of the results file, in the leaderboard's order."""

_VALUE_KEYS: tuple[tuple[str, str], ...] = (
    ("scores", "score_composed"),
    ("scores", "score_route"),
    ("scores", "score_penalty"),
    ("infractions", "collisions_pedestrian"),
    ("infractions", "collisions_vehicle"),
    ("infractions", "collisions_layout"),
    ("infractions", "red_light"),
    ("infractions", "stop_infraction"),
    ("infractions", "outside_route_lanes"),
    ("infractions", "route_dev"),
    ("infractions", "route_timeout"),
    ("infractions", "vehicle_blocked"),
)


# --------------------------------------------------------------------------- messages

def _xyz(location: Sequence[float]) -> str:
    x, y, z = (float(v) for v in (tuple(location) + (0.0, 0.0, 0.0))[:3])
    return f"(x={round(x, 3)}, y={round(y, 3)}, z={round(z, 3)})"


def collision_message(other_type: str, other_id: int | str, location: Sequence[float]) -> str:
    """``collisions_*`` message: what was hit (type id such as ``walker.pedestrian``,
    ``vehicle.car``, ``static.pole``), its id, and where [m]."""
    return f"Agent collided against object with type={other_type} and id={other_id} at {_xyz(location)}"


def red_light_message(light_id: int | str, location: Sequence[float]) -> str:
    """``red_light`` message: the light's id and where the ego crossed the stop line [m]."""
    return f"Agent ran a red light {light_id} at {_xyz(location)}"


def stop_sign_message(stop_id: int | str, location: Sequence[float]) -> str:
    """``stop_infraction`` message: the stop sign's id and its position [m]."""
    return f"Agent ran a stop with id={stop_id} at {_xyz(location)}"


def outside_lanes_message(distance_m: float, percentage: float) -> str:
    """``outside_route_lanes`` message: metres of route progress made out of lane and their share [%]
    of the route progress made (the leaderboard's "completed route")."""
    return (
        f"Agent went outside its route lanes for about {round(float(distance_m), 3)} meters "
        f"({round(float(percentage), 2)}% of the completed route)"
    )


def route_deviation_message(location: Sequence[float]) -> str:
    """``route_dev`` message: where [m] the ego left the route."""
    return f"Agent deviated from the route at {_xyz(location)}"


def blocked_message(location: Sequence[float]) -> str:
    """``vehicle_blocked`` message: where [m] the ego got stuck."""
    return f"Agent got blocked at {_xyz(location)}"


ROUTE_TIMEOUT_MESSAGE = "Route timeout."
"""``route_timeout`` message, as the leaderboard writes it."""


# --------------------------------------------------------------------------- route

def route_id_for(route_id: int | str) -> str:
    """Leaderboard 1.0 route id: ``"RouteScenario_<id>"`` (repetitions share it;
    they differ by record index)."""
    text = str(route_id)
    return text if text.startswith("RouteScenario_") else f"RouteScenario_{text}"


def infraction_penalty(events: Iterable[InfractionEvent], ruleset: RuleSet = LB1) -> float:
    """IP (0..1): the product of one factor per penalised event; 1.0 with none.

    Collisions, red lights and stop signs use the rule set's fixed factors;
    ``outside_route_lanes`` contributes ``1 - p/100``. Route deviation,
    timeout and blocked events contribute nothing (they end the route).
    """
    factors = ruleset.penalty_factors()
    penalty = 1.0
    for event in events:
        kind = InfractionType(event.type)
        if kind is InfractionType.OUTSIDE_ROUTE_LANES:
            penalty *= ruleset.outside_lanes_factor(float(event.percentage or 0.0))
        elif kind.value in factors:
            penalty *= factors[kind.value]
    return penalty


def route_status(
    completed: bool,
    events: Iterable[InfractionEvent] = (),
    failure: Failure | str | None = None,
    ruleset: RuleSet = LB1,
) -> str:
    """The route status, decided as leaderboard 1.0's ``compute_route_statistics``.

    * ``completed`` (the completion criterion fired) → ``"Completed"``, with or
      without infractions (lb2 rule sets: ``"Perfect"`` when there are none).
    * otherwise ``"Failed"``, with a suffix: the harness's ``failure`` (agent
      crashed, couldn't be set up, invalid sensors, simulation crashed) unless a
      criterion ended the route, which wins in the leaderboard's evaluation
      order: timeout, then route deviation, then blocked.
    """
    events = list(events)
    if completed:
        if ruleset.perfect_status and not events:
            return STATUS_PERFECT
        return STATUS_COMPLETED
    reason: str | None = Failure(failure).value if failure is not None else None
    kinds = {InfractionType(e.type) for e in events}
    if InfractionType.ROUTE_TIMEOUT in kinds:
        reason = Failure.TIMED_OUT.value
    if InfractionType.ROUTE_DEVIATION in kinds:
        reason = Failure.DEVIATED.value
    if InfractionType.VEHICLE_BLOCKED in kinds:
        reason = Failure.BLOCKED.value
    return f"{STATUS_FAILED} - {reason}" if reason else STATUS_FAILED


def _check_number(name: str, value: float, lo: float | None = None, hi: float | None = None) -> float:
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if math.isnan(v) or math.isinf(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        raise ValueError(f"{name}={v} must lie in [{lo}, {hi}]")
    return v


def build_route_record(
    *,
    index: int,
    route_id: int | str,
    status: str,
    route_completion: float,
    events: Iterable[InfractionEvent],
    route_length_m: float,
    duration_game_s: float,
    duration_system_s: float,
    ruleset: RuleSet = LB1,
    lane_length_m: float | None = None,
) -> dict[str, Any]:
    """One route's record, exactly in the leaderboard 1.0 layout::

        {"index": i, "route_id": "RouteScenario_<id>", "status": ...,
         "infractions": {<key>: [message, ...] for every key},
         "scores": {"score_composed": DS, "score_route": RC, "score_penalty": IP},
         "meta": {"route_length": m, "duration_game": s, "duration_system": s[, "lane_length": m]}}

    ``route_length_m`` is the leaderboard's ``route_length``: straight lines between the route
    file's keypoints (``compute_route_length``; see
    :func:`letfuser_bench.envs.world.routing.keypoint_route_length`); ``lane_length_m``, when
    given, the length of the dense route along the lanes, kept as the extra ``meta.lane_length``.
    ``index`` is the record's position in the run (route × repetition),
    ``route_completion`` RC in 0..100, ``status`` one of :data:`ROUTE_STATUSES`
    (see :func:`route_status`). A ``"Completed"`` route gets RC = 100, as the
    leaderboard sets it; RC must then exceed the completion threshold (99).
    IP is the product of the event factors; DS = max(RC × IP, 0).
    """
    if isinstance(index, bool) or not isinstance(index, int) or index < 0:
        raise ValueError(f"index must be a non-negative int, got {index!r}")
    valid = ROUTE_STATUSES + ((STATUS_PERFECT,) if ruleset.perfect_status else ())
    if status not in valid:
        raise ValueError(f"unknown route status {status!r}; valid statuses: {', '.join(valid)}")
    rc = _check_number("route_completion", route_completion, 0.0, 100.0)
    if status in (STATUS_COMPLETED, STATUS_PERFECT):
        if rc <= ruleset.completion_min_percentage:
            raise ValueError(
                f"status {status!r} needs route_completion > {ruleset.completion_min_percentage:g}, got {rc}"
            )
        rc = 100.0
    length = _check_number("route_length_m", route_length_m, 0.0)
    game = _check_number("duration_game_s", duration_game_s, 0.0)
    system = _check_number("duration_system_s", duration_system_s, 0.0)
    lane_length = None if lane_length_m is None else _check_number("lane_length_m", lane_length_m, 0.0)

    events = list(events)
    infractions: dict[str, list[str]] = {key: [] for key in INFRACTION_KEYS}
    for event in events:
        if not isinstance(event, InfractionEvent):
            raise TypeError(f"events must be InfractionEvent, got {type(event).__name__}")
        infractions[InfractionType(event.type).value].append(event.message)
    ip = infraction_penalty(events, ruleset)
    meta: dict[str, float] = {"route_length": length, "duration_game": game, "duration_system": system}
    if lane_length is not None:
        meta["lane_length"] = lane_length
    return {
        "index": index,
        "route_id": route_id_for(route_id),
        "status": status,
        "infractions": infractions,
        "scores": {
            "score_composed": max(rc * ip, 0.0),
            "score_route": rc,
            "score_penalty": ip,
        },
        "meta": meta,
    }


# --------------------------------------------------------------------------- global

def km_driven(records: Iterable[Mapping[str, Any]], ruleset: RuleSet = LB1) -> float:
    """Kilometres driven over ``records``: Σ RC_r/100 × length_r/1000, floored
    at the rule set's ``per_km_floor_km`` (0.001 km)."""
    total = 0.0
    for record in records:
        total += float(record["scores"]["score_route"]) / 100.0 * float(record["meta"]["route_length"]) / 1000.0
    return max(total, ruleset.per_km_floor_km)


def _sample_std(values: Sequence[float], mean: float, total_routes: int) -> float:
    """Leaderboard 1.0's deviation: squared differences of the routes that ran (``values``) from
    the mean over every route asked for, divided by ``total_routes - 1``."""
    return math.sqrt(sum((v - mean) ** 2 for v in values) / (total_routes - 1))


def build_global_record(
    records: Iterable[Mapping[str, Any]],
    total_routes: int,
    ruleset: RuleSet = LB1,
) -> dict[str, Any]:
    """The ``_checkpoint.global_record`` over the route records so far.

    ``total_routes`` is every route × repetition asked for; a route with no
    record (never ran) counts as 0 in the DS/RC/IP means and is left out of the
    standard deviations, as leaderboard 1.0's ``compute_global_statistics`` does:
    the squared differences of the records from those means, over
    ``total_routes - 1``; with ``total_routes == 1`` each is the rule set's
    ``std_dev_single_route`` (lb1: ``"NaN"``, as leaderboard 1.0 writes).
    ``infractions`` are counts per km: total count of each type ÷
    :func:`km_driven` (not leaderboard 1.0's sum of per-route rates).
    ``status`` is ``"Completed"`` unless a record is not, and
    ``meta.exceptions`` lists ``[route_id, index, status]`` of those records.
    """
    if isinstance(total_routes, bool) or not isinstance(total_routes, int) or total_routes < 1:
        raise ValueError(f"total_routes must be a positive int, got {total_routes!r}")
    by_index: dict[int, Mapping[str, Any]] = {}
    for record in records:
        index = int(record["index"])
        if index < 0 or index >= total_routes:
            raise ValueError(f"record index {index} outside 0..{total_routes - 1}")
        if index in by_index:
            raise ValueError(f"two records with index {index}")
        by_index[index] = record
    ordered = [by_index[i] for i in sorted(by_index)]

    score_keys = ("score_composed", "score_route", "score_penalty")
    columns = {key: [0.0] * total_routes for key in score_keys}
    for index, record in by_index.items():
        for key in score_keys:
            columns[key][index] = float(record["scores"][key])
    means = {key: sum(columns[key]) / total_routes for key in score_keys}
    if total_routes == 1:
        std: dict[str, float | str] = {key: ruleset.std_dev_single_route for key in score_keys}
    else:
        std = {key: _sample_std([float(r["scores"][key]) for r in ordered], means[key], total_routes)
               for key in score_keys}

    km = km_driven(ordered, ruleset)
    infractions = {
        key: sum(len(r["infractions"].get(key, [])) for r in ordered) / km for key in INFRACTION_KEYS
    }

    completed = (STATUS_COMPLETED, STATUS_PERFECT)
    exceptions = [[r["route_id"], int(r["index"]), r["status"]] for r in ordered if r["status"] not in completed]
    if exceptions:
        status = STATUS_FAILED
    elif ruleset.perfect_status and any(r["status"] != STATUS_PERFECT for r in ordered):
        status = STATUS_COMPLETED
    else:
        status = STATUS_PERFECT if ruleset.perfect_status else STATUS_COMPLETED
    return {
        "index": -1,
        "route_id": -1,
        "status": status,
        "infractions": infractions,
        "scores": means,
        "scores_std_dev": std,
        "meta": {
            "total_length": sum(float(r["meta"]["route_length"]) for r in ordered),
            "duration_game": sum(float(r["meta"]["duration_game"]) for r in ordered),
            "duration_system": sum(float(r["meta"]["duration_system"]) for r in ordered),
            "exceptions": exceptions,
        },
    }


def global_labels_values(global_record: Mapping[str, Any]) -> tuple[list[str], list[str]]:
    """Top-level ``labels`` and ``values`` (``"%.3f"`` strings, same order)."""
    values = []
    for group, key in _VALUE_KEYS:
        values.append("%.3f" % float(global_record[group][key]))
    return list(GLOBAL_LABELS), values


def final_entry_status(
    records: Sequence[Mapping[str, Any]], progress: Sequence[int], total_routes: int
) -> tuple[str, bool]:
    """``(entry_status, eligible)`` at the end of a run, as leaderboard 1.0's
    ``save_global_record`` decides them:

    * records missing (fewer than ``total_routes``) or ``progress[0] !=
      progress[1]`` → ``"Finished with missing data"``, not eligible;
    * else any route status containing ``"Agent"`` (deviated, blocked, timed
      out, crashed, couldn't be set up) → ``"Finished with agent errors"``,
      still eligible;
    * else ``"Finished"``, eligible.

    While a run is going, the entry status is ``"Started"`` (or ``"Rejected"``
    / ``"Crashed"`` when it stops), always with ``eligible`` False.
    """
    if len(progress) != 2 or int(progress[1]) != total_routes:
        raise ValueError(f"progress {list(progress)!r} does not match total_routes={total_routes}")
    if len(records) != total_routes or int(progress[0]) != int(progress[1]):
        return ENTRY_FINISHED_MISSING_DATA, False
    if any("Agent" in str(r["status"]) for r in records):
        return ENTRY_FINISHED_AGENT_ERRORS, True
    return ENTRY_FINISHED, True
