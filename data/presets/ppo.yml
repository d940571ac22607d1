# PPO (Schulman et al. 2017), clipped objective. Defaults are Stable-Baselines3's, which are the
# paper's MuJoCo settings (Table 3: horizon 2048, Adam 3e-4, 10 epochs, minibatch 64, gamma 0.99,
# lambda 0.95, clip 0.2) with its 64-64 tanh networks, orthogonal initialisation, Adam eps 1e-5,
# value coefficient 0.5, gradient-norm clip 0.5, advantages standardised per minibatch, one env,
# no observation or reward normalisation (VecNormalize's clips 10 when switched on).
# Per env, rl-baselines3-zoo's tuned PPO values (hyperparams/ppo.yml) where our loop can express
# them (its `normalize: true` is normalize_observations and normalize_rewards); not reproduced:
# gSDE exploration (use_sde), linear schedules.
defaults:
  actor_hidden: [64, 64]
  critic_hidden: [64, 64]
  activation: tanh
  ortho_init: true
  log_std_init: 0.0
  learning_rate: 3.0e-4
  adam_epsilon: 1.0e-5
  n_envs: 1
  n_steps: 2048
  batch_size: 64
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  normalize_advantage: true
  normalize_observations: false
  normalize_rewards: false
  clip_observations: 10.0
  clip_rewards: 10.0
  eval_every: 10240
  eval_episodes: 5

envs:
  # Zoo (100k steps): 4 envs, n_steps 1024, gamma 0.9, lambda 0.95, 10 epochs, lr 1e-3, clip 0.2;
  # its gSDE (sample frequency 4) is replaced by the default Gaussian exploration.
  Pendulum-v1:
    n_envs: 4
    n_steps: 1024
    gamma: 0.9
    gae_lambda: 0.95
    n_epochs: 10
    learning_rate: 1.0e-3
    clip_range: 0.2
    eval_every: 4096
  # Zoo (1M steps): 16 envs, n_steps 1024, batch 64, gamma 0.999, lambda 0.98, 4 epochs, ent 0.01.
  LunarLanderContinuous-v3:
    n_envs: 16
    n_steps: 1024
    batch_size: 64
    gamma: 0.999
    gae_lambda: 0.98
    n_epochs: 4
    ent_coef: 0.01
    eval_every: 16384
  # Zoo (5M steps): normalize (observations and rewards), 32 envs, n_steps 2048, batch 64,
  # gamma 0.999, lambda 0.95, 10 epochs, lr 3e-4, clip 0.18.
  BipedalWalker-v3:
    normalize_observations: true
    normalize_rewards: true
    n_envs: 32
    n_steps: 2048
    batch_size: 64
    gamma: 0.999
    gae_lambda: 0.95
    n_epochs: 10
    clip_range: 0.18
    eval_every: 65536
