# Table 1's classic rows at the paper's protocol, the long tasks: LunarLanderContinuous-v3 (1M)
# and BipedalWalker-v3 (2M) × AERL(DDPG), AERL(TD3), ERL, PDERL, ESAC, TD3 and PPO × 5 seeds, into
# the root of table1-classic.yml (whose comment gives the protocol). Run it after that one and
# table1-classic-lunarlander.yml, whose runs it skips once they are finished.
# Run: aerl sweep data/sweeps/table1-classic-long.yml --jobs 2
root: results/table1-classic
envs: [LunarLanderContinuous-v3, BipedalWalker-v3]
algos: [aerl-ddpg, aerl-td3, erl, pderl, esac, td3, ppo]
seeds: 5
steps:
  LunarLanderContinuous-v3: 1000000
  BipedalWalker-v3: 2000000
