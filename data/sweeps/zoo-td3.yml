# The reproduction's Part 1: our TD3 with rl-baselines3-zoo's tuned settings
# (data/presets/zoo/td3.yml), beside Stable-Baselines3's TD3 with the same settings on our env and
# on Gymnasium's (data/scripts/sb3_run.py writes those runs into this root as sb3-td3-*), so that
# a difference can be put on the learner and its loop (ours vs SB3 on our env) or on the env (SB3
# on ours vs on Gymnasium's). Pendulum-v1 at the zoo's 20k steps, 5 seeds a side;
# LunarLanderContinuous-v3 at its 300k, 3 seeds a side, is the next campaign.
# Run: aerl sweep data/sweeps/zoo-td3.yml --jobs 2, the SB3 runs (results/zoo-td3/README of the
#      note), then aerl report results/zoo-td3 --out results/zoo-td3/report and
#      data/scripts/seed_differences.py results/zoo-td3 > results/zoo-td3/report/differences.md
root: results/zoo-td3
presets: zoo
envs: [Pendulum-v1]
algos: [td3]
seeds: 5
steps:
  Pendulum-v1: 20000
