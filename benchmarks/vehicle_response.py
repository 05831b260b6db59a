"""The ego car's response to its controls, beside what CARLA users report for the leaderboard car.

Prints the steady speed against throttle (0.1 … 1.0, with the CARLA reference range where
one is reported), the time from rest to 20 and 40 km/h at full throttle, the stopping
distance against speed at full brake, the turning radius at full steer and the steering
rate. ``docs/vehicle.md`` holds the table this prints and the sources.

    python benchmarks/vehicle_response.py
"""
from __future__ import annotations

import argparse
import sys

from letfuser_bench.envs.actors.ego import EgoParams
from letfuser_bench.envs.actors.ego_response import (
    CARLA_REFERENCE,
    steady_speed,
    steering_rate,
    stopping_distance,
    time_to_speed,
    turning_radius,
)

KMH = 3.6  #: (km/h) per (m/s)
THROTTLES = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.67, 0.7, 0.75, 0.8, 0.9, 1.0)
BRAKE_SPEEDS_KMH = (10.0, 20.0, 30.0, 40.0, 50.0, 60.0)


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(description=__doc__.split("\n")[0]).parse_args(argv)
    p = EgoParams()
    print("steady speed against throttle (held 120 s from rest)")
    print("| throttle | speed [m/s] | speed [km/h] | CARLA reported [km/h] |")
    print("|---|---|---|---|")
    for t in THROTTLES:
        v = steady_speed(t)
        ref = CARLA_REFERENCE.get(t)
        print(f"| {t:.2f} | {v:.2f} | {v * KMH:.1f} | {f'{ref[0]:.0f}–{ref[1]:.0f}' if ref else ''} |")
    print("\nfull throttle from rest")
    for kmh in (20.0, 40.0, 60.0, 100.0):
        print(f"  to {kmh:.0f} km/h: {time_to_speed(kmh / KMH):.2f} s")
    print("\nfull brake (throttle released)")
    print("| from [km/h] | stopping distance [m] | mean deceleration [m/s²] |")
    print("|---|---|---|")
    for kmh in BRAKE_SPEEDS_KMH:
        v = kmh / KMH
        d = stopping_distance(v)
        print(f"| {kmh:.0f} | {d:.2f} | {v * v / (2 * d):.2f} |")
    print("\nlateral")
    for v in (1.0, 5.0, 10.0):
        print(f"  turning radius at full steer, {v:.0f} m/s (rear axle): {turning_radius(v):.2f} m")
    t90, rate = steering_rate()
    print(f"  full-lock step at standstill: 90 % of {p.max_steer_deg:.0f}° after {t90:.2f} s, "
          f"peak rate {rate:.0f} °/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
