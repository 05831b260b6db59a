"""Traffic-light controllers: one per signalised junction, queried per lane in O(1).

Each controller cycles its approaches one at a time, as CARLA's traffic-light
groups do: green, yellow, then an all-red clearance before the next approach;
after the last approach comes an exclusive pedestrian phase (walk, then a
clearance during which nobody may start crossing). Offsets between junctions
are drawn from the town's generator so that neighbouring junctions are not in
lock-step.

A *double green* override (used by the adversarial 1WA scenario) gives two
conflicting approaches green at once for a window of simulated time.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from letfuser_bench.envs.world.network import SIGNAL, RoadGraph

__all__ = ["LightState", "WalkState", "SignalTiming", "TrafficLights"]


class LightState(IntEnum):
    """State of the light governing a lane (OFF: the lane ends at no light)."""

    GREEN = 0
    YELLOW = 1
    RED = 2
    OFF = 3


class WalkState(IntEnum):
    """Pedestrian signal of a junction's crosswalks."""

    WALK = 0
    CLEARANCE = 1  # finish crossing, do not start
    DONT_WALK = 2


@dataclass(frozen=True)
class SignalTiming:
    """Phase durations [s]."""

    green: float = 10.0
    yellow: float = 3.0
    all_red: float = 2.0
    walk: float = 7.0
    ped_clearance: float = 9.0


@dataclass
class _Controller:
    junction: int
    approaches: list[list[int]]  # in-lane ids per approach
    bounds: np.ndarray  # (n_phases + 1,) cumulative phase end times [s]
    states: np.ndarray  # (n_phases, n_approaches) LightState
    walk: np.ndarray  # (n_phases,) WalkState
    offset: float

    @property
    def cycle(self) -> float:
        return float(self.bounds[-1])


@dataclass
class _Override:
    junction: int
    approaches: tuple[int, int]
    start: float
    end: float


class TrafficLights:
    """All signal controllers of a town.

    Attributes:
        lane_state: (n_lanes,) int8 :class:`LightState` of the light at each lane's end.
        walk_state: (n_junctions,) int8 :class:`WalkState` (DONT_WALK where no signal).
        time_to_change: (n_lanes,) seconds until the lane's light next changes [s].
    """

    def __init__(self, graph: RoadGraph, rng: np.random.Generator, timing: SignalTiming | None = None) -> None:
        self.timing = timing or SignalTiming()
        self.graph = graph
        n_lanes = graph.lanes.n
        self.lane_state = np.full(n_lanes, LightState.OFF, np.int8)
        self.time_to_change = np.full(n_lanes, np.inf)
        self.walk_state = np.full(len(graph.junctions), WalkState.DONT_WALK, np.int8)
        self.controllers: list[_Controller] = []
        self.controller_of: dict[int, int] = {}
        self._overrides: list[_Override] = []
        self._override_flag: dict[int, bool] = {}
        t = self.timing
        for j in graph.junctions:
            if j.kind != SIGNAL:
                continue
            approaches = [arm.in_lanes for arm in j.arms if arm.in_lanes]
            n = len(approaches)
            durations, states, walk = [], [], []
            for k in range(n):
                for dur, st in ((t.green, LightState.GREEN), (t.yellow, LightState.YELLOW),
                                (t.all_red, LightState.RED)):
                    row = np.full(n, LightState.RED, np.int8)
                    row[k] = st
                    durations.append(dur)
                    states.append(row)
                    walk.append(WalkState.DONT_WALK)
            if j.crosswalks:
                for dur, ws in ((t.walk, WalkState.WALK), (t.ped_clearance, WalkState.CLEARANCE)):
                    durations.append(dur)
                    states.append(np.full(n, LightState.RED, np.int8))
                    walk.append(ws)
            bounds = np.concatenate([[0.0], np.cumsum(durations)])
            ctrl = _Controller(j.id, approaches, bounds, np.array(states), np.array(walk, np.int8),
                               float(rng.uniform(0.0, bounds[-1])))
            self.controller_of[j.id] = len(self.controllers)
            self.controllers.append(ctrl)
        self._phase = np.full(len(self.controllers), -1)
        self.time = 0.0
        self.update(0.0)

    # ----------------------------------------------------------------- stepping
    def update(self, time: float) -> None:
        """Set every light to its state at simulated ``time`` [s]."""
        self.time = time
        for ci, c in enumerate(self.controllers):
            local = (time + c.offset) % c.cycle
            phase = int(np.searchsorted(c.bounds, local, side="right") - 1)
            phase = min(phase, len(c.bounds) - 2)
            remaining = c.bounds[phase + 1] - local
            override = self._active_override(c.junction, time)
            if phase != self._phase[ci] or override is not None or self._had_override(ci):
                self._phase[ci] = phase
                row = c.states[phase].copy()
                if override is not None:
                    row[list(override.approaches)] = LightState.GREEN
                for k, lanes in enumerate(c.approaches):
                    self.lane_state[lanes] = row[k]
                self.walk_state[c.junction] = c.walk[phase] if override is None else WalkState.DONT_WALK
                self._override_flag[ci] = override is not None
            for lanes in c.approaches:
                self.time_to_change[lanes] = remaining

    def _had_override(self, ci: int) -> bool:
        return self._override_flag.get(ci, False)

    def _active_override(self, junction: int, time: float) -> _Override | None:
        for o in self._overrides:
            if o.junction == junction and o.start <= time < o.end:
                return o
        return None

    # ----------------------------------------------------------------- queries
    def state_of_lane(self, lane: int) -> LightState:
        """The light at the end of ``lane`` (O(1))."""
        return LightState(int(self.lane_state[lane]))

    def approaches_of(self, junction: int) -> list[list[int]]:
        """In-lane ids per approach of a signalised junction."""
        return self.controllers[self.controller_of[junction]].approaches

    def phase_times(self, junction: int) -> tuple[np.ndarray, float]:
        """(phase end times [s], offset [s]) of a junction's controller."""
        c = self.controllers[self.controller_of[junction]]
        return c.bounds.copy(), c.offset

    # ----------------------------------------------------------------- overrides
    def double_green(self, junction: int, approach_a: int, approach_b: int, start: float, duration: float) -> None:
        """Give two (conflicting) approaches green together from ``start`` for ``duration`` [s]."""
        if junction not in self.controller_of:
            raise ValueError(f"junction {junction} has no traffic lights")
        n = len(self.approaches_of(junction))
        if not (0 <= approach_a < n and 0 <= approach_b < n) or approach_a == approach_b:
            raise ValueError(f"double green needs two different approaches in 0..{n - 1}")
        self._overrides.append(_Override(junction, (approach_a, approach_b), start, start + duration))
