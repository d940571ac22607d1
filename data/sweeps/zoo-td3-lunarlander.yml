# The reproduction's Part 1 on LunarLanderContinuous-v3: our TD3 with rl-baselines3-zoo's settings
# at the zoo's 300k steps, 3 seeds, into the root of data/sweeps/zoo-td3.yml (whose comment gives
# the Stable-Baselines3 side's loop: --env LunarLanderContinuous-v3 --steps 300000, seeds 0-2).
# Run: aerl sweep data/sweeps/zoo-td3-lunarlander.yml --jobs 2
root: results/zoo-td3
presets: zoo
envs: [LunarLanderContinuous-v3]
algos: [td3]
seeds: 3
steps:
  LunarLanderContinuous-v3: 300000
