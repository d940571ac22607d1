defaults:
  batch_size: 64
  actor_hidden: [32, 32]
  actor_activation: tanh
  early_termination: true
envs:
  Pendulum-v1:
    actor_lr: 1e-3
  HopperBulletEnv-v0:
    steps: 1000
