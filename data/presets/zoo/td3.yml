# TD3 with rl-baselines3-zoo's settings (hyperparams/td3.yml of the zoo, on Stable-Baselines3's TD3
# defaults), for `--presets data/presets/zoo`: what the zoo's benchmark table was made with.
# SB3's defaults: 400-300 ReLU actor and twin critics, Adam 1e-3, batch 256, gamma 0.99, tau 0.005,
# 1M buffer, 100 uniform-random start steps, target smoothing 0.2 clipped at 0.5, delay 2, one
# update per step; the zoo's default exploration is Gaussian 0.1 (in normalised units, as SB3 adds
# it to the scaled action). Our evaluation protocol (every 5000 steps, 5 episodes) is kept.
defaults:
  actor_hidden: [400, 300]
  critic_hidden: [400, 300]
  actor_lr: 1.0e-3
  critic_lr: 1.0e-3
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  random_steps: 100
  learning_starts: 100
  policy_noise: 0.2
  noise_clip: 0.5
  policy_delay: 2
  exploration_noise: 0.1
  eval_every: 5000
  eval_episodes: 5

envs:
  # Zoo: 20k steps, gamma 0.98, buffer 200k, 10k start steps, Gaussian noise 0.1, lr 1e-3.
  Pendulum-v1:
    gamma: 0.98
    buffer_size: 200000
    random_steps: 10000
    learning_starts: 10000
    eval_every: 1000
  # Zoo: 300k steps, gamma 0.98, buffer 200k, 10k start steps, Gaussian noise 0.1, lr 1e-3.
  LunarLanderContinuous-v3:
    gamma: 0.98
    buffer_size: 200000
    random_steps: 10000
    learning_starts: 10000
  # Zoo: 1M steps, gamma 0.98, buffer 200k, 10k start steps, Gaussian noise 0.1, lr 1e-3.
  BipedalWalker-v3:
    gamma: 0.98
    buffer_size: 200000
    random_steps: 10000
    learning_starts: 10000
