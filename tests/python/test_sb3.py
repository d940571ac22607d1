"""Stable-Baselines3's TD3 trains on aerl/Pendulum-v1 (a smoke test: SB3's checker accepts the env,
a few thousand steps run through SB3's own wrappers, the trained policy acts inside the box)."""

import gymnasium
import numpy as np
import torch
from stable_baselines3 import TD3
from stable_baselines3.common.env_checker import check_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor

import aerl  # noqa: F401  (registers the aerl/ ids)


def test_td3_trains_on_pendulum():
    torch.set_num_threads(1)  # 64-64 networks gain nothing from more, and the machine is shared
    check_env(gymnasium.make("aerl/Pendulum-v1").unwrapped)
    env = Monitor(gymnasium.make("aerl/Pendulum-v1"))
    model = TD3("MlpPolicy", env, learning_starts=1000, batch_size=64, seed=0, device="cpu",
                policy_kwargs={"net_arch": [64, 64]})
    model.learn(total_timesteps=3000)
    assert model.num_timesteps == 3000
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert action.shape == (1,) and -2.0 <= action[0] <= 2.0
    mean, _ = evaluate_policy(model, env, n_eval_episodes=2)
    assert np.isfinite(mean) and -2000.0 < mean <= 0.0
