# Table 1's LunarLanderContinuous-v3 row for the four systems the reproduction takes first after
# Pendulum and MountainCar: AERL(DDPG), AERL(TD3), ERL and TD3 × 5 seeds at table1.yml's 1M, into
# the root of table1-classic.yml (whose comment gives the protocol). A file of its own because a
# sweep runs seed by seed: table1-classic-long.yml would run BipedalWalker's seed 0 before
# LunarLander's seed 1. Run it after table1-classic.yml and before table1-classic-long.yml, which
# skips its finished runs.
# Run: aerl sweep data/sweeps/table1-classic-lunarlander.yml --jobs 2
root: results/table1-classic
envs: [LunarLanderContinuous-v3]
algos: [aerl-ddpg, aerl-td3, erl, td3]
seeds: 5
steps:
  LunarLanderContinuous-v3: 1000000
