"""Steering-noise injection for expert data collection (recovery demonstrations).

A network trained only on an expert's clean driving never sees the ego off the
lane centre, so in closed loop a small drift compounds into a kerb or lamp
collision (covariate shift). The remedy of Codevilla et al. (CIL, 2018) and
Laskey et al. (DART, 2017): while recording, perturb the *executed* steering
in short bursts; the expert keeps computing its own clean control, which is
what gets recorded, and the frames after a burst show the expert bringing the
car back.

:class:`SteeringNoise` applies a schedule in the drive loop (a control hook of
:func:`letfuser_bench.evaluator.run_route`), so the agent never sees it.

A frame is a usable training sample only when no burst overlaps the time its
labels cover (the frame itself and the ego positions of the next saved frames);
:class:`NoiseSchedule` answers that, and the loader skips flagged frames.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from letfuser_bench.agents.base import VehicleControl
from letfuser_bench.callbacks import DriveCallback, RouteStart
from letfuser_bench.envs.simulation import DT

__all__ = ["Burst", "NoiseSchedule", "SteeringNoise"]

BURST_SECONDS = (0.5, 1.5)
"""Range of one burst's duration [s]."""

BURST_PEAK = (0.25, 0.60)
"""Range of one burst's peak steering offset (normalised steer, ±1 = full lock)."""


@dataclass(frozen=True)
class Burst:
    """One perturbation: a triangular steering offset from ``start`` for ``length`` ticks."""

    start: int
    length: int
    peak: float  #: signed peak offset (normalised steer)

    def offset(self, tick: int) -> float:
        """Steering offset at ``tick`` (0 outside the burst)."""
        k = tick - self.start
        if k < 0 or k >= self.length:
            return 0.0
        half = self.length / 2.0
        return self.peak * (1.0 - abs(k + 0.5 - half) / half)


class NoiseSchedule:
    """Seeded bursts of steering noise over a route, drawn in advance.

    Args:
        share: average share of ticks under a burst, 0 ≤ share < 1 (0: no noise).
        seed: seed of the burst stream (independent of the traffic's).
        max_ticks: ticks to cover (the route's time budget × 20 Hz).
        dt: tick length [s].
        warmup_s: no burst in the first seconds (the start is a standstill) [s].
    """

    def __init__(self, share: float, seed: int, max_ticks: int, dt: float = 0.05, warmup_s: float = 3.0) -> None:
        if not 0.0 <= share < 1.0 or not math.isfinite(share):
            raise ValueError(f"noise share must be in [0, 1), got {share}")
        self.share = share
        self.bursts: list[Burst] = []
        if share == 0.0:
            return
        rng = np.random.default_rng([int(seed), 0x6E6F697365])  # "noise": a stream of its own
        mean_len = 0.5 * sum(BURST_SECONDS) / dt
        mean_gap = mean_len * (1.0 - share) / share
        tick = int(warmup_s / dt)
        while tick < max_ticks:
            tick += int(rng.exponential(mean_gap))
            length = int(round(rng.uniform(*BURST_SECONDS) / dt))
            peak = float(rng.uniform(*BURST_PEAK)) * (1.0 if rng.random() < 0.5 else -1.0)
            if tick >= max_ticks:
                break
            self.bursts.append(Burst(tick, length, peak))
            tick += length

    def offset(self, tick: int) -> float:
        """Steering offset to add to the expert's steer at ``tick``."""
        for b in self.bursts:
            if b.start > tick:
                break
            if tick < b.start + b.length:
                return b.offset(tick)
        return 0.0

    def overlaps(self, first: int, last: int) -> bool:
        """Whether any burst is active in the ticks ``first..last`` (inclusive)."""
        for b in self.bursts:
            if b.start > last:
                break
            if b.start + b.length - 1 >= first:
                return True
        return False


class SteeringNoise(DriveCallback):
    """The drive loop's control hook that adds a :class:`NoiseSchedule`'s offset to the steering
    (held to [-1, 1]); throttle and brake pass unchanged.

    The schedule covers the route's time budget, known once the route starts: give the instance
    to :func:`~letfuser_bench.evaluator.run_route` both as a callback (it draws the schedule in
    ``on_route_start``) and as a hook.

    Args:
        share: average share of ticks under a burst, 0 ≤ share < 1 (0: the control passes unchanged
            but for the clamp).
        seed: seed of the burst stream (the route's seed).
    """

    def __init__(self, share: float, seed: int) -> None:
        if not 0.0 <= share < 1.0 or not math.isfinite(share):
            raise ValueError(f"noise share must be in [0, 1), got {share}")
        self.share = share
        self.seed = seed
        self._schedule: NoiseSchedule | None = None

    @property
    def schedule(self) -> NoiseSchedule:
        """The bursts of the current route (drawn at route start)."""
        if self._schedule is None:
            raise RuntimeError("SteeringNoise.schedule before on_route_start")
        return self._schedule

    def on_route_start(self, start: RouteStart) -> None:
        self._schedule = NoiseSchedule(self.share, self.seed, int(start.monitor.timeout_s / DT) + 1, DT)

    def executed(self, tick: int, control: VehicleControl) -> VehicleControl:
        """``control`` with its steer offset by the schedule at ``tick``, held to [-1, 1]."""
        return replace(control, steer=min(1.0, max(-1.0, control.steer + self.schedule.offset(tick))))
