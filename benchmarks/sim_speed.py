"""Simulation speed: LeTFuser bench's town05 traffic beside stock highway-env, in one process.

Prints simulated seconds per wall-clock second and microseconds per actor-frame for

* ours: town05 at 20 Hz with 1WN traffic (40 vehicles, 10 cyclists, 40 pedestrians near the ego);
* stock highway-env ``intersection-v1`` and ``highway-v0`` (ContinuousAction, random actions);
* ours with 20, 80 and 160 NPC vehicles (no pedestrians), to show cost per actor stays flat;

then the ratios the project targets (ours ≤ 1/8 of highway-v0's cost per
actor-frame; ≥ intersection-v1's simulated seconds per wall second with about
10× its actors; 160 NPCs cost ≤ 9× what 20 cost).

    python benchmarks/sim_speed.py [--seconds 60]
"""
from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import numpy as np

from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.actors.traffic import TrafficDensity
from letfuser_bench.envs.simulation import World


def ours(seconds: float, density: TrafficDensity, seed: int = 0) -> tuple[float, float, float]:
    """(sim s per wall s, µs per actor-frame, mean actors) for a parked ego at a busy junction."""
    w = World("town05", density, seed=seed)
    j = next(j for j in w.town.graph.junctions if j.name == "J2_2")
    w.reset(EgoState(float(j.pos[0]) + 20.0, float(j.pos[1]) + 20.0, 0.0, 0.0))
    frames = int(seconds / 0.05)
    for _ in range(40):  # warm-up
        w.step(0.0, 0.0, 1.0)
    actors = 0
    t0 = time.perf_counter()
    for _ in range(frames):
        w.step(0.0, 0.0, 1.0)
        actors += w.traffic.vehicles.active.size + w.traffic.pedestrians.active.size
    wall = time.perf_counter() - t0
    return frames * 0.05 / wall, wall / actors * 1e6, actors / frames


def stock(env_id: str, seconds: float, seed: int = 0) -> tuple[float, float, float]:
    """(sim s per wall s, µs per vehicle-frame, mean vehicles) for a stock highway-env env."""
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers the envs)

    env = gym.make(env_id, config={"action": {"type": "ContinuousAction"}})
    env.reset(seed=seed)
    cfg = env.unwrapped.config
    sim_hz, policy_hz = cfg["simulation_frequency"], cfg["policy_frequency"]
    rng = np.random.default_rng(seed)
    steps = max(int(seconds * policy_hz), 1)
    vehicle_frames = 0
    t0 = time.perf_counter()
    for _ in range(steps):
        n = len(env.unwrapped.road.vehicles)
        _, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        vehicle_frames += n * (sim_hz // policy_hz)
        if term or trunc:
            env.reset(seed=int(rng.integers(1 << 30)))
    wall = time.perf_counter() - t0
    env.close()
    frames = steps * (sim_hz // policy_hz)
    return steps / policy_hz / wall, wall / vehicle_frames * 1e6, vehicle_frames / frames


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=60.0, help="simulated seconds per measurement")
    args = ap.parse_args()
    s = args.seconds
    rows = []
    o = ours(s, TrafficDensity(40, 10, 40))
    rows.append(("ours town05 1WN (40 veh, 10 cyc, 40 ped)", o))
    inter = stock("intersection-v1", s)
    rows.append(("stock intersection-v1", inter))
    hw = stock("highway-v0", s / 3)
    rows.append(("stock highway-v0", hw))
    scale = {}
    for n in (20, 80, 160):
        scale[n] = ours(s / 2, TrafficDensity(n, 0, 0, radius=200.0))
        rows.append((f"ours town05, {n} NPC vehicles", scale[n]))
    print(f"{'run':46s} {'sim s/wall s':>12s} {'us/actor-frame':>15s} {'actors':>7s}")
    for name, (rate, us, n) in rows:
        print(f"{name:46s} {rate:12.1f} {us:15.1f} {n:7.1f}")
    print()
    print(f"cost per actor-frame, ours / highway-v0: {o[1] / hw[1]:.3f}  (target <= 0.125)")
    print(f"sim s per wall s, ours / intersection-v1: {o[0] / inter[0]:.2f}  with {o[2] / inter[2]:.1f}x its actors "
          f"(target >= 1 with ~10x)")
    cost = {n: scale[n][2] * scale[n][1] for n in scale}  # us per frame
    print(f"cost per frame, 160 NPCs / 20 NPCs: {cost[160] / cost[20]:.2f}  (target <= 9); "
          f"per actor: {scale[160][1] / scale[20][1]:.2f}")


if __name__ == "__main__":
    main()
