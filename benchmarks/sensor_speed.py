"""Sensor speed: LeTFuser rig renders per second on one core.

    python benchmarks/sensor_speed.py                 # busy synthetic town
    python benchmarks/sensor_speed.py --town town05   # a real town (see load_town_scene)

Prints, for an ego driving 0.5 m per frame along a street with moving traffic:

* rig renders/s in today's flat look and in the detailed look (shaped actors,
  textures, shadows; ``--appearance`` picks one) under ``--weather``;

* rig renders/s — the three LeTFuser cameras (yaw −60/0/+60, 320×160, fov 60),
  each producing rgb + planar depth + semantics in one pass (one njit call);
* suite reads/s — ``SensorSuite.read`` of the agent's full sensor list
  (3 rgb + 3 depth in CARLA BGRA encoding, imu, gps, speed), and of the
  data-collection list with 3 semantic cameras added;
* strip builds/s — the 160×768 rgb/depth strips from ``input_data``;
* rig renders/s of the strip's columns only (what the environment's default
  observation draws: the side cameras' 224 kept columns, bit for bit those of
  the whole images);
* full environment steps/s (real towns), per wall-clock second and per CPU
  second of this process.

Runs on one core: numba threads are set to 1 before numba is imported and
the process is pinned to one CPU (``--no-pin`` to skip). The first frame
(compilation, or cache load) is excluded; each figure is the best of
``--repeat`` passes over the route: per wall-clock second (best pass) and per
CPU second of this process (each frame's fastest repeat; robust when the
core is shared with other work).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from letfuser_bench.envs.sensors import (  # noqa: E402
    LETFUSER_RIG,
    LETFUSER_RIG_WITH_SEMANTICS,
    CameraRenderer,
    EgoKinematics,
    PreparedScene,
    SensorSuite,
    random_lighting,
    strips_from_input_data,
)
from letfuser_bench.envs.sensors import renderer as renderer_module  # noqa: E402
from letfuser_bench.envs.sensors.letfuser_rig import DEFAULT_RIG, strip_columns  # noqa: E402
from letfuser_bench.envs.sensors.transforms import Mount  # noqa: E402
from letfuser_bench.envs.sensors.weather import UnknownWeatherError, weather_lighting  # noqa: E402
from letfuser_bench.envs.world.geometry import BoxSet, Mesh  # noqa: E402

STRIP_WINDOWS = [strip_columns()[f"rgb_{side}"] for side, _ in DEFAULT_RIG.sides()]  #: columns a strip keeps
RIG_MOUNTS = [Mount(DEFAULT_RIG.x, DEFAULT_RIG.y, DEFAULT_RIG.z, 0.0, 0.0, yaw) for _, yaw in DEFAULT_RIG.sides()]


@dataclass
class BenchScene:
    """What the benchmark drives through.

    Attributes:
        name: printed label.
        mesh: the static world.
        egos: ego states along the route, one per frame.
        boxes: callable frame index → this frame's dynamic boxes (ego excluded).
    """

    name: str
    mesh: Mesh
    egos: list[EgoKinematics]
    boxes: Callable[[int], BoxSet]


def synthetic_scene(frames: int, seed: int) -> BenchScene:
    """The busy synthetic town of :mod:`letfuser_bench.envs.sensors.testing_scene`, traffic moving at 5–10 m/s."""
    from letfuser_bench.envs.sensors.testing_scene import make_test_town

    town = make_test_town(seed)
    step = 0.5  # m per frame: 10 m/s at 20 Hz
    egos = [EgoKinematics(town.ego.x + k * step, town.ego.y, 0.0, town.ego.yaw, speed=10.0) for k in range(frames)]
    base = town.boxes
    moving = base.semantic == 10
    speed = np.where(moving, np.random.default_rng(seed).uniform(5.0, 10.0, len(base)), 0.0) * 0.05
    heading = np.stack([np.cos(base.yaw), np.sin(base.yaw)], 1)

    def boxes(k: int) -> BoxSet:
        return BoxSet(base.center + heading * (speed * k)[:, None], base.z0, base.length, base.width,
                      base.height, base.yaw, base.semantic, base.color)

    return BenchScene(f"synthetic town (seed {seed})", town.mesh, egos, boxes)


def load_town_scene(name: str, frames: int, seed: int) -> BenchScene:
    """A real town with 1WN traffic: the expert drives the first ``frames`` ticks of a route
    that crosses a busy signalised junction; egos and dynamic boxes of each tick are recorded."""
    from letfuser_bench.agents.expert import ExpertAgent
    from letfuser_bench.envs.driving_env import DrivingEnv
    from letfuser_bench.envs.world.routing import plan_route

    env = DrivingEnv(town=name, scenario="1WN", sensors=[{"type": "sensor.speedometer", "id": "speed"}],
                     observation="sensors", route=_busy_route(name, plan_route))
    env.reset(seed=seed)
    agent = ExpertAgent("")
    agent.set_privileged(env.world, env.route)
    egos, boxes = [], []
    for _ in range(frames):
        egos.append(env.kinematics())
        boxes.append(env.world.boxes())
        c = agent.run_step({}, env.world.time)
        env.step(np.array([c.steer, c.throttle, c.brake]))
    return BenchScene(f"{name} (1WN traffic, junction J2_2)", env.town.mesh, egos, lambda k: boxes[k])


def _busy_route(name: str, plan_route) -> np.ndarray:
    from letfuser_bench.envs.world.routing import RoutingError
    from letfuser_bench.envs.world.town import make_town

    town = make_town(name)
    j = next((j for j in town.graph.junctions if j.name == "J2_2"), town.graph.junctions[0])
    # northbound through it; where no street leaves it southwards (an edge junction), the next way that exists
    ways = (([-1.75, 60.0], [-1.75, -60.0]), ([1.75, -60.0], [1.75, 60.0]), ([-60.0, 1.75], [60.0, 1.75]),
            ([60.0, -1.75], [-60.0, -1.75]))
    for k, (a, b) in enumerate(ways):
        try:
            return plan_route(town, np.array([j.pos + a, j.pos + b]))
        except RoutingError:
            if k == len(ways) - 1:
                raise


def full_env_rates(town: str, steps: int, seed: int) -> tuple[float, float, float]:
    """(our env steps/s with the LeTFuser rig and 1WN traffic per wall second, the same per CPU
    second of this process, stock intersection-v1 steps/s)."""
    import gymnasium as gym
    import highway_env  # noqa: F401

    from letfuser_bench.envs.driving_env import DrivingEnv

    env = DrivingEnv(town=town, scenario="1WN",
                     route=_busy_route(town, __import__("letfuser_bench.envs.world.routing",
                                                        fromlist=["plan_route"]).plan_route))
    env.reset(seed=seed)
    a = np.array([0.0, 0.3, 0.0], np.float32)
    for _ in range(5):
        env.step(a)
    t = time.perf_counter()
    c = time.process_time()
    for k in range(steps):
        _, _, term, trunc, _ = env.step(a if k % 40 < 30 else np.array([0.0, 0.0, 1.0], np.float32))
        if term or trunc:
            env.reset(seed=seed)
    ours = steps / (time.perf_counter() - t)
    ours_cpu = steps / max(time.process_time() - c, 1e-9)
    stock = gym.make("intersection-v1", config={"action": {"type": "ContinuousAction"}})
    stock.reset(seed=seed)
    rng = np.random.default_rng(seed)
    n = max(steps // 10, 20)
    t = time.perf_counter()
    for _ in range(n):
        _, _, term, trunc, _ = stock.step(rng.uniform(-1, 1, 2).astype(np.float32))
        if term or trunc:
            stock.reset(seed=int(rng.integers(1 << 30)))
    return ours, ours_cpu, n / (time.perf_counter() - t)


def _best_rate(fn: Callable[[int], object], frames: int, repeat: int) -> tuple[float, float]:
    """(frames per wall second, frames per CPU second) over frames 1..frames-1, run ``repeat`` times.

    Wall: the best whole pass. CPU: every frame is timed on its own and its
    fastest repeat kept, which filters out slowdowns from other work sharing
    the core (this machine is shared); the sum of those minima gives the rate.
    """
    fn(0)  # compile / warm caches
    best_wall = 0.0
    per_frame = np.full((repeat, frames - 1), np.inf)
    for r in range(repeat):
        t = time.perf_counter()
        for k in range(1, frames):
            c = time.process_time()
            fn(k)
            per_frame[r, k - 1] = time.process_time() - c
        best_wall = max(best_wall, (frames - 1) / (time.perf_counter() - t))
    return best_wall, (frames - 1) / max(float(per_frame.min(axis=0).sum()), 1e-9)


def _line(label: str, wall: float, cpu: float) -> str:
    return f"{label}: {wall:7.1f}/s wall, {cpu:7.1f}/s CPU ({1e3 / cpu:.2f} ms CPU each)"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--town", default="synthetic", help="'synthetic' (default) or a town name, e.g. town05")
    ap.add_argument("--frames", type=int, default=200, help="route length in frames (0.5 m apart)")
    ap.add_argument("--repeat", type=int, default=5, help="passes over the route; the best is printed")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--view-range", type=float, default=150.0, help="camera culling radius [m]")
    ap.add_argument("--no-pin", action="store_true", help="do not pin the process to one CPU")
    ap.add_argument("--env-steps", type=int, default=400, help="full-env steps measured (real towns)")
    ap.add_argument("--appearance", choices=("both", "detailed", "flat"), default="both",
                    help="camera look timed: the detailed look, today's flat look, or both side by side (default)")
    ap.add_argument("--antialias", action="store_true", help="time the detailed look with anti-aliasing on")
    ap.add_argument("--weather", default="ClearNoon",
                    help="CARLA weather preset rendered (e.g. HardRainNoon, ClearSunset), or 'random' (seeded)")
    args = ap.parse_args(argv)
    if args.weather == "random":
        lighting = random_lighting(np.random.default_rng(args.seed))
    else:
        try:
            lighting = weather_lighting(args.weather)
        except UnknownWeatherError as e:
            print(f"sensor_speed: --weather: {e}", file=sys.stderr)
            return 2

    import numba

    numba.set_num_threads(1)
    if not args.no_pin and hasattr(os, "sched_setaffinity"):
        cpu = sorted(os.sched_getaffinity(0))[-1]
        os.sched_setaffinity(0, {cpu})
    t0 = time.perf_counter()
    bench = synthetic_scene(args.frames, args.seed) if args.town == "synthetic" \
        else load_town_scene(args.town, args.frames, args.seed)
    t1 = time.perf_counter()
    scene = PreparedScene(bench.mesh)
    t2 = time.perf_counter()
    print(f"scene: {bench.name}: {bench.mesh.n_faces} faces, {len(bench.boxes(0))} boxes; "
          f"built in {t1 - t0:.2f} s, prepared (grid {scene.nx}x{scene.ny} of {scene.cell_size:.0f} m) "
          f"in {t2 - t1:.2f} s")
    print(f"one core: numba threads = {numba.get_num_threads()}, "
          f"affinity = {sorted(os.sched_getaffinity(0)) if hasattr(os, 'sched_getaffinity') else 'n/a'}")

    egos, boxes = bench.egos, bench.boxes
    n = len(egos)
    box_cache = [boxes(k) for k in range(n)]  # traffic is not part of the sensor cost

    looks = ("flat", "detailed") if args.appearance == "both" else (args.appearance,)
    for look in looks:
        rig = CameraRenderer(scene, 320, 160, 60.0, view_range=args.view_range, appearance=look,
                             antialias=args.antialias and look == "detailed")
        wall, cpu = _best_rate(lambda k, rig=rig: rig.render_mounts(egos[k], RIG_MOUNTS, box_cache[k], lighting),
                               n, args.repeat)
        label = "today's flat look" if look == "flat" else "detailed look" + (", antialiased" if args.antialias else "")
        print(_line(f"rig renders, {label} (3 cameras x rgb+depth+semantic, 320x160, one pass each)", wall, cpu))
        wall, cpu = _best_rate(lambda k, rig=rig: rig.render_mounts(egos[k], RIG_MOUNTS, box_cache[k], lighting,
                                                                    STRIP_WINDOWS), n, args.repeat)
        print(_line(f"rig renders, {label}, strip columns only (as the env's observation)", wall, cpu))

    for label, specs in (("LETFUSER_RIG", LETFUSER_RIG), ("LETFUSER_RIG_WITH_SEMANTICS", LETFUSER_RIG_WITH_SEMANTICS)):
        suite = SensorSuite(specs, scene, view_range=args.view_range)
        wall, cpu = _best_rate(lambda k, suite=suite: suite.read(egos[k], box_cache[k], k, lighting), n, args.repeat)
        print(_line(f"suite reads, {label} ({len(specs)} sensors, {suite.n_render_passes} passes, CARLA BGRA)",
                    wall, cpu))

    suite = SensorSuite(LETFUSER_RIG, scene, view_range=args.view_range)
    data = suite.read(egos[0], box_cache[0], 0, lighting)
    wall, cpu = _best_rate(lambda k: strips_from_input_data(data), min(n, 100), args.repeat)
    print(_line("strip builds (rgb + depth 160x768 from input_data)", wall, cpu))
    if args.town != "synthetic":
        stock = 0.0
        for look in looks:
            renderer_module.DEFAULT_APPEARANCE = look
            ours, ours_cpu, stock = full_env_rates(args.town, args.env_steps, args.seed)
            print(f"full env steps, {look} look (LeTFuser rig + 1WN traffic, {args.town}): {ours:7.1f}/s wall, "
                  f"{ours_cpu:7.1f}/s CPU ({ours / 20.0:.1f}x real time at 20 Hz)")
        renderer_module.DEFAULT_APPEARANCE = "detailed"
        print(f"stock highway-env intersection-v1 steps (ContinuousAction, random): {stock:7.1f}/s wall; "
              f"ours / stock = {ours / stock:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
