# TD3 (Fujimoto et al. 2018). Defaults are the reference code's: actor and twin critics 256-256
# ReLU, Adam 3e-4, batch 256, gamma 0.99, tau 0.005, policy noise 0.2 clipped at 0.5, delay 2,
# Gaussian exploration 0.1, 25k uniform-random start steps, 1M buffer, one update per step.
# Actions are in normalised units ([-1, 1] maps onto the env's box), so the noises are fractions
# of the half-range, as the reference's noise * max_action.
defaults:
  actor_hidden: [256, 256]
  critic_hidden: [256, 256]
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  random_steps: 25000
  learning_starts: 25000
  policy_noise: 0.2
  noise_clip: 0.5
  policy_delay: 2
  exploration_noise: 0.1
  eval_every: 5000
  eval_episodes: 5

envs:
  # Short task: rl-baselines3-zoo's Pendulum settings (gamma 0.98, lr 1e-3) with fewer random
  # start steps, so that a 20k-step budget learns, and 64-64 networks: with seed 0 they reach
  # -95 at 20k steps as 400-300 does (-94), 16x faster.
  Pendulum-v1:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    actor_lr: 1.0e-3
    critic_lr: 1.0e-3
    gamma: 0.98
    random_steps: 1000
    learning_starts: 1000
    eval_every: 1000
  # Sparse reward, two inputs: small networks for speed; exploration as the reference's, so that
  # this is the TD3 the paper's sparse-reward comparison is about.
  MountainCarContinuous-v0:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
