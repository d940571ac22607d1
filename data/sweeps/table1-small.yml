# Table 1 in small: the five algorithms on two classic tasks, 3 seeds, at small budgets
# (`aerl sweep data/sweeps/table1-small.yml --list` prints the runs).
# Run: aerl sweep data/sweeps/table1-small.yml
root: runs/table1-small
envs: [Pendulum-v1, LunarLanderContinuous-v3]
algos: [aerl-ddpg, aerl-td3, erl, td3, ddpg]
seeds: 3
steps:
  Pendulum-v1: 30000
  LunarLanderContinuous-v3: 50000
