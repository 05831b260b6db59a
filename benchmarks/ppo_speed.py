"""Env steps per second while stable-baselines3 PPO trains on DrivingEnv (one process, one core).

Prints, for the small config of the Gymnasium docs (``observation="state"``, the normalised
[-1, 1]² action, random routes of 30–60 m, town05, no background traffic unless ``--density``):

* the env alone: steps/s with uniform random actions (resets included);
* PPO (``MlpPolicy``, ``n_steps`` 256, batch 64, 4 epochs) through ``make_vec_env`` with one
  env: env steps/s over ``model.learn`` (rollouts + updates), and the episodes that ended.

One env step is ``--decision-repeat`` physics ticks of 1/20 s (default 1). Each figure is given
per second of wall time and per second of this process's CPU time (``time.process_time``): on a
shared machine the wall figure drops with the load, the CPU figure much less (one torch thread,
single-threaded numba kernels: CPU time ≈ the wall time an idle core would take).

    pip install -e '.[rl]'
    python benchmarks/ppo_speed.py [--steps 4096] [--density none] [--decision-repeat 1] [--threads 1]
"""
from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

import numpy as np

import letfuser_bench.envs as envs
from letfuser_bench.envs.driving_env import DrivingEnv


def small_config(density: str, decision_repeat: int) -> dict:
    """The config the figures are for."""
    return {"observation": "state", "action": {"type": "ContinuousAction", "normalised": True},
            "route_length": (30.0, 60.0), "density": density, "decision_repeat": decision_repeat}


def random_steps_per_s(config: dict, steps: int, seed: int = 0) -> tuple[float, float]:
    """Env steps per wall second and per CPU second with uniform random actions over ``steps``
    steps (resets included)."""
    env = DrivingEnv(config=config)
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-1.0, 1.0, 2).astype(np.float32))
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - t0), steps / (time.process_time() - c0)


def ppo_steps_per_s(config: dict, steps: int, seed: int = 0) -> tuple[float, float, int, float]:
    """(env steps per wall second and per CPU second over ``PPO.learn``, episodes ended, wall time [s])."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    vec = make_vec_env(f"letfuser_bench.envs:{envs.ENV_ID}", n_envs=1, seed=seed, env_kwargs={"config": config})
    model = PPO("MlpPolicy", vec, n_steps=256, batch_size=64, n_epochs=4, seed=seed, device="cpu", verbose=0)
    t0, c0 = time.perf_counter(), time.process_time()
    model.learn(total_timesteps=steps)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    episodes = len(model.ep_info_buffer)
    vec.close()
    return model.num_timesteps / wall, model.num_timesteps / cpu, episodes, wall


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=4096, help="env steps of PPO training (and of the random run)")
    p.add_argument("--density", default="none", help="background traffic preset (none, light, normal, busy)")
    p.add_argument("--decision-repeat", type=int, default=1, help="physics ticks per env step")
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    args = p.parse_args()
    import torch

    torch.set_num_threads(args.threads)
    config = small_config(args.density, args.decision_repeat)
    rand, rand_cpu = random_steps_per_s(config, args.steps)
    ppo, ppo_cpu, episodes, wall = ppo_steps_per_s(config, args.steps)
    print(f"town05, density {args.density}, decision_repeat {args.decision_repeat}, observation 'state', "
          f"torch threads {args.threads}, {args.steps} steps, load average {os.getloadavg()[0]:.1f}")
    print(f"{'':24s}{'env steps/s':>12s}{'ticks/s':>10s}{'steps/CPU-s':>13s}")
    r = args.decision_repeat
    print(f"{'env, random actions':24s}{rand:12.0f}{rand * r:10.0f}{rand_cpu:13.0f}")
    print(f"{'PPO (SB3, MlpPolicy)':24s}{ppo:12.0f}{ppo * r:10.0f}{ppo_cpu:13.0f}"
          f"   ({wall:.1f} s, {episodes} episodes ended)")


if __name__ == "__main__":
    main()
