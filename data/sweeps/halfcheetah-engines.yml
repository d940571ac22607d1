# HalfCheetah on both engines at a reduced budget: TD3 and AERL(TD3) (their presets: Fujimoto's
# TD3 settings, the paper's AERL) for 1M steps, 3 seeds, on Gymnasium's HalfCheetah-v5 (MuJoCo,
# the paper's engine, beside the zoo's TD3 on HalfCheetah-v3 at its 1M) and on PyBullet's
# HalfCheetahBulletEnv-v0. About 1.7 hours of one core a run (two side by side on this machine).
# Run: aerl sweep data/sweeps/halfcheetah-engines.yml --jobs 2
root: results/halfcheetah-engines
envs: [HalfCheetah-v5, HalfCheetahBulletEnv-v0]
algos: [td3, aerl-td3]
seeds: 3
steps:
  HalfCheetah-v5: 1000000
  HalfCheetahBulletEnv-v0: 1000000
