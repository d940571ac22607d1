"""The reference result behind the PPO learning test (tests/algos/learning_test.cc): Stable-Baselines3's
PPO on Gymnasium's Pendulum-v1 with the settings of data/presets/ppo.yml's Pendulum section (the
rl-baselines3-zoo's, without gSDE), 100k steps, seeds 0-2, each scored as our final evaluation is:
the mean return of deterministic episodes (20 here, for a steadier reference). Writes JSON to stdout.

    build/torch-venv/bin/python tests/algos/reference/sb3_ppo_pendulum.py > tests/algos/reference/sb3_ppo_pendulum.json
"""

import json
import sys

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy

torch.set_num_threads(1)
results = []
for seed in range(3):
    env = make_vec_env("Pendulum-v1", n_envs=4, seed=seed)
    model = PPO("MlpPolicy", env, n_steps=1024, gae_lambda=0.95, gamma=0.9, n_epochs=10, ent_coef=0.0,
                learning_rate=1e-3, clip_range=0.2, seed=seed, device="cpu")
    model.learn(total_timesteps=100_000)
    mean, std = evaluate_policy(model, gym.make("Pendulum-v1"), n_eval_episodes=20, deterministic=True)
    results.append({"seed": seed, "mean": float(mean), "std": float(std)})
    print(results[-1], file=sys.stderr)
means = [r["mean"] for r in results]
json.dump({"env": "Pendulum-v1", "algo": "Stable-Baselines3 PPO", "steps": 100_000, "runs": results,
           "mean_of_means": float(np.mean(means)), "std_of_means": float(np.std(means))}, sys.stdout, indent=1)
print()
