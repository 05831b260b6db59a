"""Penalty rule sets: every factor and threshold of the scoring, in one table.

A :class:`RuleSet` is a frozen record of the numbers that the infraction
criteria, the route statistics and the results file use. ``RULESETS`` maps a
rule-set name to its table; :func:`get_ruleset` looks one up by name.

``"lb1"`` is the CARLA leaderboard 1.0 (the rules of the LeTFuser paper), as
the leaderboard-1.0 branch of ``carla-simulator/leaderboard``
(``leaderboard/utils/statistics_manager.py``) and ``scenario_runner``
(``srunner/scenariomanager/scenarioatomics/atomic_criteria.py``) have them. Fields that
exist only for leaderboard 2.0 (scenario timeout, yield to emergency vehicle,
minimum speed, the "Perfect" status, collisions ignored while standing still)
are present with the value that disables them, so a later ``"lb2"`` is one
more entry in ``RULESETS``, not new code paths in the criteria.

The numbers the environment also needs to end an episode (route timeout,
collision dedup time, route deviation, blocked ego, completion distance) have
their one home in :mod:`letfuser_bench.envs.episode`; ``LB1`` takes them from
``LB1_EPISODE`` and :meth:`RuleSet.episode_thresholds` hands them back to
``DrivingEnv``.

Units: distances in metres [m], speeds in metres per second [m/s], times in
simulated seconds [s], angles in degrees [deg], percentages in 0..100.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, fields

from letfuser_bench.envs.episode import LB1_EPISODE, EpisodeThresholds

__all__ = ["RuleSet", "LB1", "RULESETS", "get_ruleset", "DEFAULT_RULESET"]


@dataclass(frozen=True)
class RuleSet:
    """One named scoring rule set. Every field is required, so each table
    entry states every number explicitly.

    Penalty factors multiply the infraction penalty (IP, 0..1) once per event.
    ``None`` for an optional (leaderboard 2.0) factor means the rule is off.
    """

    name: str
    """Short name used on the command line and stored in the results file."""
    description: str
    """One line saying where the numbers come from."""

    # --- penalty factors (dimensionless, per event) -------------------------
    penalty_collision_pedestrian: float
    """``collisions_pedestrian``: factor per pedestrian hit (lb1: 0.50)."""
    penalty_collision_vehicle: float
    """``collisions_vehicle``: factor per vehicle hit, bicycles included (lb1: 0.60)."""
    penalty_collision_layout: float
    """``collisions_layout``: factor per hit of static layout (lb1: 0.65)."""
    penalty_red_light: float
    """``red_light``: factor per red light run (lb1: 0.70)."""
    penalty_stop_sign: float
    """``stop_infraction``: factor per stop sign run (lb1: 0.80)."""
    outside_lanes_penalised: bool
    """``outside_route_lanes``: if True the factor is ``1 - p/100``, p = % of the route progress
    made (route length between the route points passed) that was made outside the route lanes."""
    penalty_scenario_timeout: float | None
    """lb2 ``scenario_timeouts`` factor (0.7); None (off) in lb1."""
    penalty_yield_emergency_vehicle: float | None
    """lb2 ``yield_emergency_vehicle_infractions`` factor (0.7); None in lb1."""
    min_speed_penalty_weight: float | None
    """lb2 minimum-speed rule: factor ``1 - w*(1 - p/100)`` per checkpoint
    (w = 0.3, p = ego speed as % of surrounding traffic); None in lb1."""
    min_speed_checkpoints: int
    """lb2: number of minimum-speed checkpoints per route (4); 0 in lb1."""

    # --- collisions ---------------------------------------------------------
    collision_dedup_time_s: float
    """The same other actor hit again within this time [s] is not counted again."""
    collision_dedup_distance_m: float
    """A hit while the ego is within this distance [m] of a registered collision spot (the ego's
    position at a counted hit) is not counted (``CollisionTest.MIN_AREA_OF_COLLISION``, lb1: 3)."""
    collision_forget_distance_m: float
    """A registered collision spot is forgotten once the ego is farther than this [m] from it
    (``CollisionTest.MAX_AREA_OF_COLLISION``, lb1: 5)."""
    collision_min_ego_speed_mps: float
    """Collisions while the ego is slower than this [m/s] are ignored (lb2: 0.1; lb1: 0 = never)."""

    # --- red light / stop sign ----------------------------------------------
    red_light_distance_m: float
    """The ego must be within this distance [m] of the governing light (the middle of its
    approach's stop lines; ``RunningRedLightTest.DISTANCE_LIGHT``, lb1: 15)."""
    red_light_tail_near_fraction: float
    """The ego's tail segment starts this fraction of the half length behind its centre (lb1: 0.8)."""
    red_light_tail_far_extra_m: float
    """... and ends this far [m] behind the rear of the ego (lb1: 1; the tail segment is
    ``-0.8 * extent.x .. -extent.x - 1`` in ``RunningRedLightTest.update``)."""
    red_light_line_half_width_fraction: float
    """Half-length of a red light's stop line as a fraction of the lane width (lb1: 0.4)."""
    stop_speed_mps: float
    """A stop counts as made when the ego drops below this speed [m/s] while a stop sign
    affects it (``RunningStopTest.SPEED_THRESHOLD``, lb1: 0.1)."""
    stop_proximity_m: float
    """Stop signs farther than this [m] from the ego are not considered
    (``RunningStopTest.PROXIMITY_THRESHOLD``, lb1: 50)."""
    stop_waypoint_step_m: float
    """Spacing [m] of the lane points ahead of the ego tested against a stop's box
    (``RunningStopTest.WAYPOINT_STEP``, lb1: 1)."""
    stop_lookahead_points: int
    """How many lane points ahead of the ego are tested (``is_actor_affected_by_stop``'s
    ``multi_step``, lb1: 20), so a stop counts up to about 20 m before the box."""
    stop_box_lane_width_fraction: float
    """Side of a stop sign's trigger box as a fraction of the lane width; the box ends at the
    stop line and reaches this times the lane width up the approach lane (lb1: 0.9, the cube
    of CARLA 0.9.10's ``UStopSignComponent::InitializeSign``, half-size ``0.9 * width / 2``:
    3.15 m for a 3.5 m lane)."""

    # --- outside route lanes ------------------------------------------------
    outside_lane_margin_m: float
    """Outside when farther than ``lane_width/2 + margin`` [m] from the nearest driving-lane centre
    (``OutsideRouteLanesTest.ALLOWED_OUT_DISTANCE``, lb1: 1.3), junction lanes included."""
    wrong_way_heading_deg: float
    """Wrong lane, outside junctions: when the ego's nearest lane changes and the new lane's
    direction differs from the previous one's by at least this [deg], the wrong-lane state flips
    (``MAX_ALLOWED_WAYPOINT_ANGLE``, lb1: 150)."""
    wrong_way_heading_after_junction_deg: float
    """Wrong lane on the first lane after a junction: the ego's heading differs from that lane's
    by more than this [deg] (``MAX_ALLOWED_VEHICLE_ANGLE``, lb1: 120)."""
    outside_lanes_window_points: int
    """Dense route points tested per tick for being passed by the outside-lanes progress count
    (``OutsideRouteLanesTest.WINDOWS_SIZE``, lb1: 3)."""

    # --- route deviation ----------------------------------------------------
    route_deviation_max_m: float
    """Distance [m] to the nearest of the next route points that ends the route."""
    route_deviation_min_m: float
    """Progress made while farther than this [m] from the route is accumulated."""
    route_deviation_max_fraction: float
    """Accumulated off-route progress above this fraction of the route (0..1) ends it."""
    route_deviation_window_points: int
    """How many next dense route points the deviation test looks at."""

    # --- agent blocked ------------------------------------------------------
    blocked_time_s: float
    """Simulated time [s] below ``blocked_speed_mps`` that ends the route."""
    blocked_speed_mps: float
    """Speed [m/s] under which the ego counts as standing still."""

    # --- route timeout ------------------------------------------------------
    timeout_seconds_per_metre: float
    """Route timeout slope [s/m] (lb1: 0.8)."""
    timeout_initial_s: float
    """Route timeout offset [s] (lb1: 5)."""

    # --- route completion ---------------------------------------------------
    completion_window_points: int
    """Dense route points tested per tick for being passed."""
    completion_min_percentage: float
    """RC [%] that must be exceeded for the route to count as completed."""
    completion_distance_m: float
    """... and the ego must be within this distance [m] of the last route point."""
    densify_resolution_m: float
    """Spacing [m] of the dense route points."""

    # --- statistics ---------------------------------------------------------
    per_km_floor_km: float
    """Floor [km] on the total distance driven when computing infractions per km."""
    std_dev_single_route: float | str
    """Value written for every standard deviation when only one route was asked
    for (n = 1, the sample deviation is undefined). leaderboard 1.0 writes the
    string ``"NaN"``; leaderboard 2.0 writes ``0``."""
    perfect_status: bool
    """lb2: a completed route without infractions is ``"Perfect"`` and one with
    infractions ``"Completed"``. lb1 (False): every completed route is ``"Completed"``."""

    def __post_init__(self) -> None:
        for name in (
            "penalty_collision_pedestrian",
            "penalty_collision_vehicle",
            "penalty_collision_layout",
            "penalty_red_light",
            "penalty_stop_sign",
            "penalty_scenario_timeout",
            "penalty_yield_emergency_vehicle",
            "min_speed_penalty_weight",
        ):
            value = getattr(self, name)
            if value is not None and not (0.0 <= float(value) <= 1.0):
                raise ValueError(f"rule set {self.name!r}: {name}={value!r} must lie in [0, 1]")
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name.endswith(("_m", "_s", "_mps", "_km", "_deg", "_points", "_metre", "_fraction")) and value < 0:
                raise ValueError(f"rule set {self.name!r}: {f.name}={value!r} must not be negative")
        if not 0.0 <= self.route_deviation_max_fraction <= 1.0:
            raise ValueError(
                f"rule set {self.name!r}: route_deviation_max_fraction="
                f"{self.route_deviation_max_fraction!r} must lie in [0, 1]"
            )
        if self.per_km_floor_km <= 0:
            raise ValueError(f"rule set {self.name!r}: per_km_floor_km must be positive")
        if self.densify_resolution_m <= 0:
            raise ValueError(f"rule set {self.name!r}: densify_resolution_m must be positive")

    def episode_thresholds(self) -> EpisodeThresholds:
        """The environment's episode thresholds under this rule set (what ``DrivingEnv(episode=...)`` takes)."""
        return EpisodeThresholds(**{f.name: getattr(self, f.name) for f in fields(EpisodeThresholds)})

    def route_timeout_s(self, route_length_m: float) -> int:
        """Route timeout [s] for a route of ``route_length_m`` [m] (dense length):
        ``int(0.8 * L + 5)`` in lb1, as leaderboard 1.0's ``_estimate_route_timeout``
        (the formula lives in :meth:`EpisodeThresholds.route_timeout_s`)."""
        return self.episode_thresholds().route_timeout_s(route_length_m)

    def penalty_factors(self) -> dict[str, float]:
        """Fixed per-event factors by results-file infraction key (lb2 extras
        included only when enabled). ``outside_route_lanes`` is not here: its
        factor depends on the percentage, see :meth:`outside_lanes_factor`."""
        table = {
            "collisions_pedestrian": self.penalty_collision_pedestrian,
            "collisions_vehicle": self.penalty_collision_vehicle,
            "collisions_layout": self.penalty_collision_layout,
            "red_light": self.penalty_red_light,
            "stop_infraction": self.penalty_stop_sign,
        }
        if self.penalty_scenario_timeout is not None:
            table["scenario_timeouts"] = self.penalty_scenario_timeout
        if self.penalty_yield_emergency_vehicle is not None:
            table["yield_emergency_vehicle_infractions"] = self.penalty_yield_emergency_vehicle
        return table

    def outside_lanes_factor(self, percentage: float) -> float:
        """Factor for making ``percentage`` % (0..100) of the route progress outside the route
        lanes: ``1 - p/100`` (1.0 if the rule is off)."""
        if not self.outside_lanes_penalised:
            return 1.0
        p = min(max(float(percentage), 0.0), 100.0)
        return 1.0 - p / 100.0

    def min_speed_factor(self, percentage: float) -> float:
        """lb2 minimum-speed factor for a checkpoint where the ego drove at
        ``percentage`` % of the surrounding traffic speed (1.0 when off)."""
        if self.min_speed_penalty_weight is None:
            return 1.0
        p = min(max(float(percentage), 0.0), 100.0)
        return 1.0 - self.min_speed_penalty_weight * (1.0 - p / 100.0)


LB1 = RuleSet(
    name="lb1",
    description="CARLA leaderboard 1.0 (leaderboard-1.0 branch), as used by the LeTFuser paper",
    penalty_collision_pedestrian=0.50,
    penalty_collision_vehicle=0.60,
    penalty_collision_layout=0.65,
    penalty_red_light=0.70,
    penalty_stop_sign=0.80,
    outside_lanes_penalised=True,
    penalty_scenario_timeout=None,
    penalty_yield_emergency_vehicle=None,
    min_speed_penalty_weight=None,
    min_speed_checkpoints=0,
    collision_dedup_distance_m=3.0,
    collision_forget_distance_m=5.0,
    collision_min_ego_speed_mps=0.0,
    red_light_distance_m=15.0,
    red_light_tail_near_fraction=0.8,
    red_light_tail_far_extra_m=1.0,
    red_light_line_half_width_fraction=0.4,
    stop_speed_mps=0.1,
    stop_proximity_m=50.0,
    stop_waypoint_step_m=1.0,
    stop_lookahead_points=20,
    stop_box_lane_width_fraction=0.9,
    outside_lane_margin_m=1.3,
    wrong_way_heading_deg=150.0,
    wrong_way_heading_after_junction_deg=120.0,
    outside_lanes_window_points=3,
    route_deviation_min_m=15.0,
    route_deviation_max_fraction=0.30,
    completion_window_points=2,
    completion_min_percentage=99.0,
    densify_resolution_m=1.0,
    per_km_floor_km=0.001,
    std_dev_single_route="NaN",
    perfect_status=False,
    # route timeout, collision dedup time, route deviation, blocked ego, completion distance:
    # the environment's episode thresholds, whose one home is envs.episode
    **asdict(LB1_EPISODE),
)

RULESETS: dict[str, RuleSet] = {LB1.name: LB1}
"""Every known rule set by name. Add ``"lb2"`` here (e.g. with
``dataclasses.replace(LB1, name="lb2", ...)``) when it is implemented."""

DEFAULT_RULESET = LB1.name


def get_ruleset(name: str) -> RuleSet:
    """The rule set called ``name``; ValueError naming the valid names otherwise."""
    try:
        return RULESETS[name]
    except (KeyError, TypeError):
        valid = ", ".join(sorted(RULESETS))
        raise ValueError(f"unknown rule set {name!r}; valid rule sets: {valid}") from None
