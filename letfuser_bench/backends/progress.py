"""Progress you can plan by: simulated seconds done against the routes' timeouts, and an ETA.

A route ends at its completion or at its timeout (the rule set's ``route_timeout_s`` of its
length), so the sum of the unfinished routes' timeouts, less the simulated time they have
already driven, bounds the simulated time left. :class:`SimBudget` keeps that arithmetic
(pure, tested); :class:`ProgressBoard` shows it with tqdm: ``done/total`` in simulated
seconds (the total shrinks as routes finish early), the measured simulated-per-wall rate
(tqdm's average, ``smoothing=0``) and the ETA it gives for the bound (an upper bound), the
routes done, and each running route's id and route completion so far.
"""
from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from letfuser_bench.evaluator import RouteJob
from letfuser_bench.scoring.rules import get_ruleset

__all__ = ["SimBudget", "ProgressBoard", "route_budget_s", "REFRESH_S"]

REFRESH_S = 0.5
"""Least wall time between two redraws of the bar [s]."""


def route_budget_s(job: RouteJob) -> float:
    """The most simulated time ``job`` can take: its route timeout under its rule set [s]."""
    return float(get_ruleset(job.ruleset).route_timeout_s(job.route.dense.length))


@dataclass
class SimBudget:
    """Simulated time done and the bound on what is left, over a set of route jobs [s].

    ``budgets``: each job's timeout by record index; ``running``: simulated time driven so far
    by each running job; ``finished``: the simulated time each finished job took.
    """

    budgets: dict[int, float]
    running: dict[int, float] = field(default_factory=dict)
    finished: dict[int, float] = field(default_factory=dict)

    def advance(self, index: int, sim_s: float) -> None:
        """Job ``index`` has driven ``sim_s`` simulated seconds (capped at its timeout)."""
        if index not in self.finished:
            self.running[index] = min(max(float(sim_s), 0.0), self.budgets[index])

    def finish(self, index: int, sim_s: float) -> None:
        """Job ``index`` ended after ``sim_s`` simulated seconds."""
        self.running.pop(index, None)
        self.finished[index] = min(max(float(sim_s), 0.0), self.budgets[index])

    @property
    def done_s(self) -> float:
        """Simulated seconds driven, finished and running jobs together [s]."""
        return sum(self.finished.values()) + sum(self.running.values())

    @property
    def left_s(self) -> float:
        """Upper bound on the simulated seconds still to drive [s]."""
        return sum(b for i, b in self.budgets.items() if i not in self.finished) - sum(self.running.values())

    @property
    def total_s(self) -> float:
        """Done plus the bound on what is left [s] (shrinks as routes end before their timeout)."""
        return self.done_s + self.left_s


class ProgressBoard:
    """The tqdm bar of a run (see the module docstring); disabled by ``quiet``."""

    def __init__(self, jobs: Sequence[RouteJob], quiet: bool = False) -> None:
        from tqdm import tqdm

        self.jobs = {j.index: j for j in jobs}
        self.budget = SimBudget({j.index: route_budget_s(j) for j in jobs})
        self.rc: dict[int, float] = {}
        self.routes_done = 0
        self._drawn = 0.0
        self.bar: Any = tqdm(total=round(self.budget.total_s, 1), unit="sim s", disable=quiet, file=sys.stderr,
                             dynamic_ncols=True, smoothing=0, desc="simulated",
                             bar_format="{desc} {n:.0f}/{total:.0f} s |{bar}| [{elapsed}<{remaining}, "
                                        "{rate_fmt}{postfix}]")

    def progress(self, index: int, rc: float, sim_s: float) -> None:
        """A progress message: job ``index`` at route completion ``rc`` [%] after ``sim_s`` [s]."""
        self.rc[index] = float(rc)
        self.budget.advance(index, sim_s)
        self._draw()

    def finished(self, index: int, record: dict[str, Any], sim_s: float) -> None:
        """Job ``index`` ended with ``record`` after ``sim_s`` simulated seconds."""
        self.rc.pop(index, None)
        self.budget.finish(index, sim_s)
        self.routes_done += 1
        self._draw(force=True, last=f"route {record['route_id']}: {record['status']}, "
                                    f"RC {record['scores']['score_route']:.1f}")

    def _draw(self, force: bool = False, last: str = "") -> None:
        now = time.monotonic()
        if not force and now - self._drawn < REFRESH_S:
            return
        self._drawn = now
        running = " ".join(f"[route {self.jobs[i].route.id} RC {rc:.0f}%]" for i, rc in sorted(self.rc.items()))
        self.bar.total = round(self.budget.total_s, 1)
        self.bar.set_postfix_str(" ".join(s for s in (f"{self.routes_done}/{len(self.jobs)} routes", running, last)
                                          if s), refresh=False)
        self.bar.update(round(self.budget.done_s, 1) - self.bar.n)

    def close(self) -> None:
        """Close the bar."""
        self.bar.close()
