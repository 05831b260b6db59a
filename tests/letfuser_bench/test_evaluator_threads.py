"""run_route pins a torch agent's threads for the route and gives the caller its own count back."""
from __future__ import annotations

import torch

from agents.base import AutonomousAgent
from letfuser_bench.evaluator import AGENT_TORCH_THREADS, RouteJob, run_route
from letfuser_bench.routes import load_route_set


class ThreadsAgent(AutonomousAgent):
    def run_step(self, input_data, timestamp):
        raise RuntimeError(f"torch threads {torch.get_num_threads()}")  # ends the route at once


def test_the_route_runs_pinned_and_the_callers_thread_count_is_restored() -> None:
    _, planned = load_route_set("smoke")
    job = RouteJob(index=0, route=planned[0], agent_spec="test", agent_config="", scenario="1WN", seed=0,
                   repetition=0)
    before = torch.get_num_threads()
    torch.set_num_threads(AGENT_TORCH_THREADS + 1)
    try:
        rec = run_route(job, ThreadsAgent).record
        assert rec["meta"]["agent_error"] == f"RuntimeError: torch threads {AGENT_TORCH_THREADS}"
        assert torch.get_num_threads() == AGENT_TORCH_THREADS + 1, "a training or test process keeps its threads"
    finally:
        torch.set_num_threads(before)
