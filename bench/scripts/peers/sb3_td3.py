"""Stable-Baselines3's TD3 with BM_Td3Update's shapes and settings, its replay buffer filled with
100k random transitions (as BM_Td3Update's), for timing its train step
`model.train(gradient_steps, batch_size)`: sampling, targets with smoothing noise, the twin
critics' Adam step and, every second step, the actor's step and the targets' Polyak update."""

import gymnasium as gym
import numpy as np
from stable_baselines3 import TD3
from stable_baselines3.common.logger import configure

OBS_DIM, ACT_DIM = 17, 6
BATCH, BUFFER = 256, 100_000


class RandomObservationEnv(gym.Env):
    """An env with HalfCheetah's shapes (observation 17, action 6 in [−1, 1]): uniform random
    observations, reward 0, episodes of 1000 steps. Only its spaces matter to the train step."""

    observation_space = gym.spaces.Box(-np.inf, np.inf, (OBS_DIM,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (ACT_DIM,), np.float32)

    def __init__(self):
        self.t = 0

    def _observation(self) -> np.ndarray:
        return self.np_random.uniform(-1, 1, OBS_DIM).astype(np.float32)

    def reset(self, *, seed=None, options=None):
        """Starts an episode at a random observation."""
        super().reset(seed=seed)
        self.t = 0
        return self._observation(), {}

    def step(self, action):
        """A random next observation, reward 0; truncated after 1000 steps."""
        self.t += 1
        return self._observation(), 0.0, False, self.t >= 1000, {}


def make_model(seed: int = 0) -> TD3:
    """SB3's TD3 with 256-256 actor and twin critics, batch 256, Adam 3e-4, γ 0.99, τ 0.005,
    target smoothing 0.2 clipped at 0.5, policy delay 2, on the CPU, its 100k-transition replay
    buffer full of random transitions (observations and actions uniform in [−1, 1], rewards
    N(0, 1), nothing terminated)."""
    model = TD3("MlpPolicy", RandomObservationEnv(), learning_rate=3e-4, buffer_size=BUFFER, learning_starts=0,
                batch_size=BATCH, tau=0.005, gamma=0.99, policy_delay=2, target_policy_noise=0.2,
                target_noise_clip=0.5, policy_kwargs={"net_arch": [256, 256]}, device="cpu", seed=seed)
    fill_with_random_transitions(model, seed)
    return model


def fill_with_random_transitions(model, seed: int) -> None:
    """Fills an off-policy model's replay buffer with random transitions (observations and actions
    uniform in [−1, 1], rewards N(0, 1), nothing terminated) and gives it its logger."""
    model.set_logger(configure(folder=None, format_strings=[]))
    rng = np.random.default_rng(seed)
    rb = model.replay_buffer
    rb.observations[:] = rng.uniform(-1, 1, rb.observations.shape)
    rb.actions[:] = rng.uniform(-1, 1, rb.actions.shape)
    rb.rewards[:] = rng.standard_normal(rb.rewards.shape)
    rb.next_observations[:] = rng.uniform(-1, 1, rb.next_observations.shape)
    rb.dones[:] = 0
    rb.timeouts[:] = 0
    rb.full, rb.pos = True, 0
