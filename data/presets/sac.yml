# SAC (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and Applications"). Defaults are the
# paper's (Appendix D, Table 1): actor and twin critics 256-256 ReLU, Adam 3e-4 for the actor, the
# critics and log alpha, batch 256, gamma 0.99, tau 0.005, 1M buffer, one update per step, target
# entropy -dim(A); alpha starts at 1 and learning after 100 uniform-random steps, as
# Stable-Baselines3's defaults do (the paper states neither).
# Per env, rl-baselines3-zoo's tuned SAC values (hyperparams/sac.yml) where our loop can express
# them; what it cannot is named: gSDE exploration (use_sde), train_freq/gradient_steps other than
# 1, linear learning-rate schedules (taken at their initial value).
defaults:
  actor_hidden: [256, 256]
  critic_hidden: [256, 256]
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 3.0e-4
  initial_alpha: 1.0
  target_entropy_per_action: -1.0
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  random_steps: 100
  learning_starts: 100
  eval_every: 5000
  eval_episodes: 5

envs:
  # Zoo: learning_rate 1e-3 (20k steps).
  Pendulum-v1:
    actor_lr: 1.0e-3
    critic_lr: 1.0e-3
    alpha_lr: 1.0e-3
    eval_every: 1000
  # Zoo: lr lin_7.3e-4 (constant here), 400-300, batch 256, tau 0.01, 10k start steps (500k).
  LunarLanderContinuous-v3:
    actor_hidden: [400, 300]
    critic_hidden: [400, 300]
    actor_lr: 7.3e-4
    critic_lr: 7.3e-4
    alpha_lr: 7.3e-4
    tau: 0.01
    random_steps: 10000
    learning_starts: 10000
  # Zoo: lr 7.3e-4, 400-300, buffer 300k, gamma 0.98, tau 0.02, 10k start steps (500k); its gSDE
  # and 64 updates every 64 steps are not reproduced (one update a step).
  BipedalWalker-v3:
    actor_hidden: [400, 300]
    critic_hidden: [400, 300]
    actor_lr: 7.3e-4
    critic_lr: 7.3e-4
    alpha_lr: 7.3e-4
    buffer_size: 300000
    gamma: 0.98
    tau: 0.02
    random_steps: 10000
    learning_starts: 10000
