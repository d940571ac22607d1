# PDERL (Bodnar, Day & Lio 2020), its authors' code's settings (crisbodnar/pderl: parameters.py,
# run_pderl.py run with -distil -proximal_mut), around the DDPG learner of ddpg.yml, which is ERL's
# as PDERL's code is ERL's, but with its exploring actions clipped to [-1, 1] before they are sent
# and stored (core/agent.py's evaluate; ERL's run_erl.py does not): population 10, elite fraction
# 0.1 (Hopper, Walker2d, Ant 0.2), tournament of 3, no crossover of winners, mutation probability
# 0.9; Q-filtered distillation crossover (8000-state genetic memories, 12 epochs of batches of 128,
# Adam 1e-3); proximal mutation of magnitude 0.05 (run_pderl.py's -mut_mag default) over 256 states
# of the own memory; the RL actor injected every 10 generations (Hopper, Walker2d, Ant: 1); one
# episode per individual (Hopper 3, Walker2d 5); one gradient update per frame of each generation.
base: ddpg

defaults:
  population_size: 10
  elite_fraction: 0.1
  tournament_size: 3
  crossover_prob: 0.0
  mutation_prob: 0.9
  distillation: true
  proximal_mutation: true
  mutation_magnitude: 0.05
  mutation_batch: 256
  memory_size: 8000
  distillation_epochs: 12
  distillation_batch: 128
  distillation_lr: 0.001
  sync_period: 10
  episodes_per_individual: 1
  clip_exploration: true

envs:
  HopperBulletEnv-v0: &hopper
    elite_fraction: 0.2
    sync_period: 1
    episodes_per_individual: 3
  Walker2DBulletEnv-v0: &walker2d
    elite_fraction: 0.2
    sync_period: 1
    episodes_per_individual: 5
  AntBulletEnv-v0: &ant
    elite_fraction: 0.2
    sync_period: 1
  # Gymnasium's MuJoCo tasks: the settings of the same robot on Bullet.
  Hopper-v5: *hopper
  Walker2d-v5: *walker2d
  Ant-v5: *ant
