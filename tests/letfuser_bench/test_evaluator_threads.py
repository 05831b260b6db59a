"""run_route pins a torch agent's threads for the route and gives the caller its own count back."""
from __future__ import annotations

import torch

from letfuser_bench.agents.base import AutonomousAgent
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


class _Counted(AutonomousAgent):
    """Drives straight at 0.5 steer for 6 ticks, then raises (ends the route)."""

    def setup(self, path_to_conf_file):
        self.calls = 0

    def run_step(self, input_data, timestamp):
        from letfuser_bench.agents.base import VehicleControl

        self.calls += 1
        if self.calls > 6:
            raise RuntimeError("enough")
        return VehicleControl(steer=0.5, throttle=0.3, brake=0.0)


def test_callbacks_see_each_tick_before_and_after_the_step_and_hooks_change_what_the_car_gets(tmp_path) -> None:
    from letfuser_bench.agents.base import VehicleControl
    from letfuser_bench.callbacks import DriveCallback

    class Log(DriveCallback):
        def __init__(self):
            self.events = []

        def on_route_start(self, start):
            self.events.append(("start", start.env.world.frame, len(start.world_plan) > 0))

        def on_control(self, tick):
            self.events.append(("control", tick.index, tick.env.world.frame, tick.control.steer, tick.executed.steer))

        def on_tick(self, tick):
            self.events.append(("tick", tick.index, tick.env.world.frame, float(tick.env.world.ego.state.speed) >= 0))

        def on_route_end(self, end):
            self.events.append(("end", end.record["meta"]["agent_error"], end.completed))

    class Halve:
        def executed(self, tick, control):
            return VehicleControl(control.steer / 2, control.throttle, control.brake)

    _, planned = load_route_set("smoke")
    job = RouteJob(index=0, route=planned[0], agent_spec="test", agent_config="", scenario="1WN", seed=0,
                   repetition=0, record_dir=str(tmp_path / "video"))
    log = Log()
    outcome = run_route(job, _Counted, callbacks=[log], hooks=[Halve()])
    ev = log.events
    assert ev[0][0] == "start" and ev[0][2] and ev[-1] == ("end", "RuntimeError: enough", False)
    controls = [e for e in ev if e[0] == "control"]
    ticks = [e for e in ev if e[0] == "tick"]
    assert [e[1] for e in controls] == [e[1] for e in ticks] == list(range(6))
    assert all(c[3] == 0.5 and c[4] == 0.25 for c in controls)  # the agent's control, and the car's
    assert all(t[2] == c[2] + 1 for c, t in zip(controls, ticks))  # on_control before the step, on_tick after
    assert outcome.record["meta"]["agent_error"] == "RuntimeError: enough"
    (video,) = (tmp_path / "video").iterdir()  # the --record MP4: a callback too, closed at the route's end
    assert video.name == f"route_000_{planned[0].id}.mp4" and video.stat().st_size > 0
