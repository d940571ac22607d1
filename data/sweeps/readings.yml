# AERL(TD3)'s open readings on two early-terminating tasks, 3 seeds, one budget for every variant:
# how a stopped individual ranks (stopped_last) and how a stopped child counts in Algorithm 1's
# `increase` (against the elites' whole fitness, or with same_step_poor against the best elite's
# return at the step it stopped). The shipped preset is `aerl-td3`.
# The second task is AntBulletEnv-v0: BipedalWalker-v3, first chosen, learned nothing in 130-140k
# steps of seed 0 under either reading tried (every evaluation in [-173, -65], a walker that falls
# at once: data/results/readings-bipedalwalker/), so 200k steps of it could not tell readings apart.
# 24 runs of 200k steps; 49–55 minutes each with two jobs on the 2-core Intel AVX-512 machine
# (measured on LunarLander seed 0: 2920–3321 s; the first 25k steps without updates take under a
# minute, then 61–75 steps/s a run), 19–22 minutes on the 2-core AMD EPYC one (1118–1327 s).
# Seeds 0 and 1 of LunarLander and seed 0 of Ant were made on the first, the rest on the second
# (config.json's compute.kernels: SkylakeX or Zen; a seed's run differs between them). Sessions
# may share it: finished runs are skipped, interrupted ones resume from their snapshots (which
# git does not keep: on another machine an unfinished run starts again).
# Decided, by a rule written before the runs were in: per task, each variant's mean over seeds of
# its runs' last-quarter evaluations (aerl report's column; one final evaluation swings by ±100 on
# LunarLander); a variant replaces the shipped readings only if it beats them on both tasks, and of
# several such the one with the largest summed margin wins; σ's path (its range) and the
# population steps saved are reported beside it.
# Decided (README, "The readings, decided"): same_step_poor, by +38.1 on LunarLander and +23.5
# on Ant; stopped_last=false alone beat the old readings by +1.0 and +12.6; both together lost
# on both.
# Run: aerl sweep data/sweeps/readings.yml (or one shard per machine: --shard i/n, i from 0).
root: data/results/readings
envs: [LunarLanderContinuous-v3, AntBulletEnv-v0]
# Each entry pins both readings and the σ schedule the runs were made with (σ0 = 0.1, u = 1, l = 0,
# the preset's until data/sweeps/sigma.yml decided): `aerl-td3` is the preset as it was before.
algos:
  - {name: aerl-td3, algo: aerl-td3, set: [same_step_poor=false, sigma_init=0.1, sigma_upper_init=1, sigma_lower_init=0]}
  - {name: aerl-td3-rank-by-return, algo: aerl-td3, set: [stopped_last=false, same_step_poor=false, sigma_init=0.1, sigma_upper_init=1, sigma_lower_init=0]}
  - {name: aerl-td3-same-step-poor, algo: aerl-td3, set: [same_step_poor=true, sigma_init=0.1, sigma_upper_init=1, sigma_lower_init=0]}
  - {name: aerl-td3-rank-by-return-same-step-poor, algo: aerl-td3, set: [stopped_last=false, same_step_poor=true, sigma_init=0.1, sigma_upper_init=1, sigma_lower_init=0]}
seeds: 3
steps: 200000
eval_every: 10000
