"""highway-env observations on town05: step cost beside the default observation, and town build time.

Prints, in one process and on the same drive (town05, 1WN traffic, same seed,
same actions):

* the wall time of one ``DrivingEnv.step`` [ms] with the default LeTFuser
  observation (three RGB + three depth + three semantic cameras rendered), with
  ``observation="sensors"`` and an empty sensor list (the simulation alone), and
  with each highway-env observation type (``Kinematics``, ``OccupancyGrid``,
  ``TimeToCollision``, ``LidarObservation``, default configs); the column
  "obs" is the step time minus the simulation-alone step time, i.e. what the
  observation (mirroring + highway-env's type) costs, and "mirror" the part of
  it spent copying the fleet onto the highway-env road (the rest is the
  highway-env type's own ``observe``: pandas frames, Python loops);
* for reference, the same types' ``observe()`` in stock highway-env ``highway-v0``;
* the time to build town05's road graph [s], and within it the time to register
  its lanes as highway-env lanes: today's ``SampledLane`` network beside the
  ``StraightLane``/``PolyLaneFixedWidth`` lanes in a ``PartitionedRoadNetwork``
  that the builder registered before (and nothing read).

    python benchmarks/highway_obs_speed.py [--steps 60] [--repeats 3]
"""
from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import numpy as np

from letfuser_bench.envs.driving_env import DrivingEnv
from letfuser_bench.envs.highway_observations import HIGHWAY_OBSERVATION_TYPES
from letfuser_bench.envs.world.lanes import SampledLane
from letfuser_bench.envs.world.network import TownRoadNetwork, build_road_graph
from letfuser_bench.envs.world.town_specs import TOWN_SPECS, town_plan


def step_ms(observation: str | dict | None, steps: int, seed: int = 0) -> tuple[float, float]:
    """Median wall time [ms] of one env step, and of the mirroring alone (``HighwayObservation.sync``,
    timed again after each step; 0 for the other observations), over ``steps`` steps after a warm-up."""
    kwargs = {"sensors": []} if observation == "sensors" else {}
    env = DrivingEnv(town="town05", scenario="1WN", density="normal", observation=observation, **kwargs)
    env.reset(seed=seed)
    action = np.array([0.0, 0.45, 0.0], np.float32)
    for _ in range(5):
        env.step(action)
    times, syncs = [], []
    hw = env.highway_observation
    for _ in range(steps):
        t0 = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        times.append(time.perf_counter() - t0)
        if hw is not None:
            t0 = time.perf_counter()
            hw.sync(env.world, env._route_lanes_ahead())
            syncs.append(time.perf_counter() - t0)
        if terminated or truncated:
            env.reset(seed=seed)
    env.close()
    return 1e3 * float(np.median(times)), 1e3 * float(np.median(syncs)) if syncs else 0.0


def stock_observe_ms(kind: str, calls: int, seed: int = 0) -> tuple[float, int]:
    """Median wall time [ms] of ``observe()`` of the same type in stock highway-env ``highway-v0``
    (its 50 vehicles, default config), and the vehicles on its road: what highway-env users pay."""
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers the envs)

    env = gym.make("highway-v0", config={"observation": {"type": kind}})
    env.reset(seed=seed)
    obs_type = env.unwrapped.observation_type
    times = []
    for _ in range(calls):
        env.step(env.action_space.sample())
        t0 = time.perf_counter()
        obs_type.observe()
        times.append(time.perf_counter() - t0)
    n = len(env.unwrapped.road.vehicles)
    env.close()
    return 1e3 * float(np.median(times)), n


def legacy_network(graph) -> float:
    """Seconds to register the town's lanes the way the builder did before (unused since)."""
    from highway_env.road.lane import LineType, PolyLaneFixedWidth, StraightLane
    from highway_env.road.partitioned_road import PartitionedRoadNetwork

    t0 = time.perf_counter()
    network = PartitionedRoadNetwork(partition_gridsize=50)
    L = graph.lanes
    for lane_id in range(L.n):
        poly, info = L.polyline(lane_id), L.infos[lane_id]
        d = poly[-1] - poly[0]
        normal = np.array([-d[1], d[0]]) / max(float(np.linalg.norm(d)), 1e-9)
        if float(np.abs((poly - poly[0]) @ normal).max()) <= 0.02:
            lane = StraightLane(poly[0], poly[-1], width=info.width, line_types=(LineType.NONE, LineType.NONE),
                                speed_limit=info.speed_limit)
        else:
            lane = PolyLaneFixedWidth([tuple(p) for p in poly[:: max(1, int(2.0 / L.ds))]] + [tuple(poly[-1])],
                                      width=info.width, line_types=(LineType.NONE, LineType.NONE),
                                      speed_limit=info.speed_limit)
        network.add_lane(f"L{lane_id}", f"L{lane_id}:end", lane)
    return time.perf_counter() - t0


def sampled_network(graph) -> float:
    """Seconds to register the town's lanes as today's ``SampledLane`` network."""
    t0 = time.perf_counter()
    network = TownRoadNetwork()
    L = graph.lanes
    for lane_id in range(L.n):
        info = L.infos[lane_id]
        network.add_lane(info.index[0], info.index[1], SampledLane(L.polyline(lane_id), L.ds, width=info.width,
                                                                   speed_limit=info.speed_limit))
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=60, help="timed steps per observation type")
    parser.add_argument("--repeats", type=int, default=3, help="town builds timed (best is printed)")
    args = parser.parse_args()

    nodes, streets = town_plan(TOWN_SPECS["town05"])
    builds, graph = [], None
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        graph = build_road_graph(nodes, streets)
        builds.append(time.perf_counter() - t0)
    new_net = min(sampled_network(graph) for _ in range(args.repeats))
    old_net = min(legacy_network(graph) for _ in range(args.repeats))
    best = min(builds)
    print(f"town05 road graph: {graph.lanes.n} lanes")
    print(f"  build_road_graph today                  {best:7.3f} s  (network part {new_net:.3f} s)")
    before = best - new_net + old_net
    print(f"  with the previous highway-env network   {before:7.3f} s  (network part {old_net:.3f} s)")

    print(f"\nstep cost, town05 1WN (median of {args.steps} steps) [ms]")
    base, _ = step_ms("sensors", args.steps)
    rows = [("simulation alone (sensors=[])", base, 0.0), ("default LeTFuser observation", *step_ms(None, args.steps))]
    rows += [(f"highway-env {t}", *step_ms({"type": t}, args.steps)) for t in HIGHWAY_OBSERVATION_TYPES]
    print(f"  {'observation':<38}{'step':>9}{'obs':>9}{'mirror':>9}")
    for name, ms, mirror in rows:
        print(f"  {name:<38}{ms:9.2f}{ms - base:9.2f}{mirror:9.2f}")

    print(f"\nthe same types in stock highway-env highway-v0 (median observe() of {args.steps // 4} steps) [ms]")
    for t in HIGHWAY_OBSERVATION_TYPES:
        ms, n = stock_observe_ms(t, max(args.steps // 4, 3))
        print(f"  highway-v0 {t:<27}{ms:9.2f}   ({n} vehicles)")

if __name__ == "__main__":
    main()
