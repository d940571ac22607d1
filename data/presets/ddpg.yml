# DDPG as ERL (Khadka & Tumer 2018) runs it: actor 128-128 tanh with layer norm (lr 5e-5),
# critic 400-300 ELU with layer norm on its second layer only, as ERL's core/ddpg.py Critic (lr
# 5e-4, gradient-norm clip 10), output layers initialised x0.1, gamma 0.99, tau 0.001, batch 128,
# 1M buffer, learning after 5 x batch transitions, Ornstein-Uhlenbeck exploration (theta 0.15,
# sigma 0.2, scale 0.3), one update per step.
defaults:
  actor_hidden: [128, 128]
  critic_hidden: [400, 300]
  actor_activation: tanh
  critic_activation: elu
  actor_layer_norm: true
  critic_layer_norm: [false, true]
  final_layer_scale: 0.1
  actor_lr: 5.0e-5
  critic_lr: 5.0e-4
  critic_max_grad_norm: 10.0
  gamma: 0.99
  tau: 0.001
  batch_size: 128
  buffer_size: 1000000
  random_steps: 0
  learning_starts: 640
  ou_theta: 0.15
  ou_sigma: 0.2
  ou_scale: 0.3
  eval_every: 5000
  eval_episodes: 5

envs:
  # Short task: faster learning rates and targets so that 20k steps suffice, 64-64 networks.
  Pendulum-v1:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    actor_lr: 1.0e-3
    critic_lr: 1.0e-3
    tau: 0.005
    gamma: 0.98
    eval_every: 1000
