# The reproduction's Part 1: our TD3 with rl-baselines3-zoo's tuned settings
# (data/presets/zoo/td3.yml), beside Stable-Baselines3's TD3 with the same settings on our env and
# on Gymnasium's (data/scripts/sb3_run.py writes those runs into this root as sb3-td3-*), so that
# a difference can be put on the learner and its loop (ours vs SB3 on our env) or on the env (SB3
# on ours vs on Gymnasium's). Pendulum-v1 at the zoo's 20k steps, 5 seeds a side;
# LunarLanderContinuous-v3 at its 300k, 3 seeds a side, is the next campaign.
# Run: aerl sweep data/sweeps/zoo-td3.yml --jobs 2; for each seed S and IMPL in aerl, gymnasium:
#        PYTHONPATH=build/python build/torch-venv/bin/python data/scripts/sb3_run.py \
#          --aerl build/cli/aerl --env Pendulum-v1 --seed S --steps 20000 --env-impl IMPL \
#          --out results/zoo-td3/sb3-td3-Pendulum-v1-sS-IMPL
#      then aerl report results/zoo-td3 --out results/zoo-td3/report and
#      build/torch-venv/bin/python data/scripts/seed_differences.py results/zoo-td3 \
#        > results/zoo-td3/report/differences.md
root: results/zoo-td3
presets: zoo
envs: [Pendulum-v1]
algos: [td3]
seeds: 5
steps:
  Pendulum-v1: 20000
