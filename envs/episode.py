"""Episode thresholds: when a :class:`~letfuser_bench.envs.driving_env.DrivingEnv` episode ends.

This module is the one home of the numbers the environment needs to end an
episode (route timeout, route deviation, blocked ego, route completion) and to
count a collision once. The harness's rule table
(``letfuser_bench.scoring.rules``) takes its values for the same rules from
here, so the environment and the scoring can never disagree; ``envs`` does not
import the harness.

:data:`LB1_EPISODE` holds the CARLA leaderboard 1.0 values (leaderboard-1.0
branch of ``carla-simulator/leaderboard``):

* route timeout ``int(0.8 · L + 5)`` [s] for a dense route of length L [m]
  (``_estimate_route_timeout``);
* the same other actor hit again within 5 s counts once;
* the route is left when the ego is 30 m or more from the nearest of the next
  5 dense route points;
* the ego is blocked after 180 s below 0.1 m/s;
* the route is completed when the ego is within 10 m of its last point.

Units: distances [m], speeds [m/s], times [s] of simulated time.
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["EpisodeThresholds", "LB1_EPISODE"]


@dataclass(frozen=True)
class EpisodeThresholds:
    """The numbers that end an episode and deduplicate collisions.

    Attributes:
        timeout_seconds_per_metre: route timeout slope [s/m].
        timeout_initial_s: route timeout offset [s].
        collision_dedup_time_s: the same other actor hit again within this time [s] counts once.
        route_deviation_max_m: distance [m] from the nearest of the next
            ``route_deviation_window_points`` dense route points at which the route is left.
        route_deviation_window_points: how many next dense route points the deviation test looks at.
        blocked_time_s: simulated time [s] below ``blocked_speed_mps`` that ends the route.
        blocked_speed_mps: speed [m/s] under which the ego counts as standing still.
        completion_distance_m: the route is completed within this distance [m] of its last point.
    """

    timeout_seconds_per_metre: float
    timeout_initial_s: float
    collision_dedup_time_s: float
    route_deviation_max_m: float
    route_deviation_window_points: int
    blocked_time_s: float
    blocked_speed_mps: float
    completion_distance_m: float

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if value < 0:
                raise ValueError(f"episode threshold {name}={value!r} must not be negative")
        if self.route_deviation_window_points < 1:
            raise ValueError("episode threshold route_deviation_window_points must be at least 1")

    def route_timeout_s(self, route_length_m: float) -> int:
        """Route timeout [s] for a dense route of ``route_length_m`` [m]:
        ``int(slope · L + offset)``, as leaderboard 1.0's ``_estimate_route_timeout``."""
        if route_length_m < 0:
            raise ValueError(f"route length must not be negative, got {route_length_m!r} m")
        return int(self.timeout_seconds_per_metre * route_length_m + self.timeout_initial_s)


LB1_EPISODE = EpisodeThresholds(
    timeout_seconds_per_metre=0.8,
    timeout_initial_s=5.0,
    collision_dedup_time_s=5.0,
    route_deviation_max_m=30.0,
    route_deviation_window_points=5,
    blocked_time_s=180.0,
    blocked_speed_mps=0.1,
    completion_distance_m=10.0,
)
"""CARLA leaderboard 1.0 episode thresholds (the rules of the LeTFuser paper)."""
