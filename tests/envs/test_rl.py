"""stable-baselines3 on DrivingEnv: its check_env is clean for the small config, and PPO trains.

Skipped without the ``rl`` extra (``pip install -e '.[rl]'``).
"""
from __future__ import annotations

import time
import warnings

import numpy as np
import pytest

sb3 = pytest.importorskip("stable_baselines3")

import letfuser_bench.envs as envs  # noqa: E402
from letfuser_bench.envs.driving_env import DrivingEnv  # noqa: E402

#: the documented small-observation config: a 9-vector, the symmetric [-1, 1]² action, short routes
SMALL = {"observation": "state", "action": {"type": "ContinuousAction", "normalised": True},
         "route_length": (30.0, 60.0), "density": "none"}
#: PPO's training steps: 12 rollouts of 256, in which seed 0 sees 3 episodes end (at about
#: 940, 1960 and 2720 steps)
PPO_STEPS = 3072


def test_sb3_check_env_is_clean_for_the_small_config() -> None:
    from stable_baselines3.common.env_checker import check_env

    env = DrivingEnv(config=SMALL)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, warn=True)
    assert not caught, [str(w.message) for w in caught]


def test_sb3_check_env_warns_on_the_default_observation() -> None:
    """The default (harness) observation keeps its (160, 768) float depth [m]: SB3 says so, once."""
    from stable_baselines3.common.env_checker import check_env

    env = DrivingEnv(density="none", config={"action": {"normalised": True}})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, warn=True)
    messages = [str(w.message) for w in caught]
    assert len(messages) == 1 and "depth" in messages[0], messages


def test_ppo_trains_through_make_vec_env_and_sees_episodes_end() -> None:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        vec = make_vec_env(f"letfuser_bench.envs:{envs.ENV_ID}", n_envs=1, seed=0, env_kwargs={"config": SMALL})
        model = PPO("MlpPolicy", vec, n_steps=256, batch_size=64, n_epochs=4, seed=0, device="cpu", verbose=0)
        t0 = time.perf_counter()
        model.learn(total_timesteps=PPO_STEPS)
        elapsed = time.perf_counter() - t0
        episodes = list(model.ep_info_buffer)
        assert model.num_timesteps == PPO_STEPS
        assert len(episodes) >= 2, f"PPO saw {len(episodes)} episodes end in {PPO_STEPS} steps"
        assert all(np.isfinite(e["r"]) and 0 < e["l"] <= PPO_STEPS for e in episodes)
        action, _ = model.predict(vec.reset(), deterministic=True)
        assert action.shape == (1, 2) and np.all(np.abs(action) <= 1.0)
        print(f"PPO {PPO_STEPS} steps: {elapsed:.1f} s ({PPO_STEPS / elapsed:.0f} env steps/s), "
              f"{len(episodes)} episodes")
        vec.close()
    finally:
        torch.set_num_threads(threads)
