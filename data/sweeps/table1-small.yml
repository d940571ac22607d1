# Table 1 in small: the five algorithms on two classic tasks, 3 seeds, budgets a 2-core machine
# finishes in a few hours (two runs at a time, one thread each: about 3.5 h measured budget-wise
# at ~50 gradient updates/s per core with 256-256 networks).
# Run: aerl sweep data/sweeps/table1-small.yml
root: runs/table1-small
envs: [Pendulum-v1, LunarLanderContinuous-v3]
algos: [aerl-ddpg, aerl-td3, erl, td3, ddpg]
seeds: 3
steps:
  Pendulum-v1: 30000
  LunarLanderContinuous-v3: 50000
