# ESAC (Suri, Shi, Plataniotis & Lawryshyn 2020), its authors' code's defaults (karush17/esac:
# parser.py, main.py): 10 antithetic pairs a generation, 4 of them perturbed around the SAC actor
# (grad_models), sigma 0.005 tuned by AMT (clipped at 1e-4 every 20000 clock steps), ES Adam
# 0.005; SAC plays 5 episodes every fifth generation while a draw is below
# epsilon = 0.1 + 0.9 exp(-clock/1.2e6). SAC as parser.py sets it: 256-256, Adam 3e-4, batch 256,
# gamma 0.99, tau 0.005, alpha fixed at 0.2 (automatic tuning off), updates once its buffer holds
# more than a batch, uniform-random actions while the clock is below 10000 (start_steps).
# Per env, the README's commands: Hopper and Walker2d 10 SAC episodes, Ant 10 and ES Adam 0.001,
# Swimmer 1 SAC episode and 1 gradient model.
defaults:
  actor_hidden: [256, 256]
  critic_hidden: [256, 256]
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 0.0
  initial_alpha: 0.2
  target_entropy_per_action: -1.0
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  buffer_size: 1000000
  random_steps: 10000
  learning_starts: 257
  population_size: 10
  grad_models: 4
  sigma_init: 0.005
  es_lr: 0.005
  amt_clip: 1.0e-4
  amt_interval: 20000
  sac_every: 5
  sac_episodes: 5
  epsilon_start: 1.0
  epsilon_final: 0.1
  epsilon_decay: 1200000.0
  eval_every: 5000
  eval_episodes: 5

envs:
  HopperBulletEnv-v0: &hopper
    sac_episodes: 10
  Walker2DBulletEnv-v0: &walker2d
    sac_episodes: 10
  AntBulletEnv-v0: &ant
    sac_episodes: 10
    es_lr: 0.001
  SwimmerBulletEnv-v0: &swimmer
    sac_episodes: 1
    grad_models: 1
  # Gymnasium's MuJoCo tasks: the settings of the same robot on Bullet.
  Hopper-v5: *hopper
  Walker2d-v5: *walker2d
  Ant-v5: *ant
  Swimmer-v5: *swimmer
