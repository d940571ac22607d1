# AERL(TD3)'s open readings on two early-terminating tasks, 3 seeds, one budget for every variant:
# how a stopped individual ranks (stopped_last) and how a stopped child counts in Algorithm 1's
# `increase` (against the elites' whole fitness, or with same_step_poor against the best elite's
# return at the step it stopped). The shipped preset is `aerl-td3`.
# The second task is AntBulletEnv-v0: BipedalWalker-v3, first chosen, learned nothing in 130-140k
# steps of seed 0 under either reading tried (every evaluation in [-173, -65], a walker that falls
# at once: data/results/readings-bipedalwalker/), so 200k steps of it could not tell readings apart.
# 24 runs of 200k steps; 49–55 minutes each with two jobs on the 2-core Intel AVX-512 machine
# (measured on LunarLander seed 0: 2920–3321 s; the first 25k steps without updates take under a
# minute, then 61–75 steps/s a run), so about 10 hours in all. Sessions may share it: finished
# runs are skipped, interrupted ones resume from their snapshots.
# Decided, by a rule written before the runs were in: per task, each variant's mean over seeds of
# its runs' last-quarter evaluations (aerl report's column; one final evaluation swings by ±100 on
# LunarLander); a variant replaces the shipped readings only if it beats them on both tasks, and of
# several such the one with the largest summed margin wins; σ's path (its range) and the
# population steps saved are reported beside it.
# Run: aerl sweep data/sweeps/readings.yml (or one shard per machine: --shard i/n, i from 0).
root: data/results/readings
envs: [LunarLanderContinuous-v3, AntBulletEnv-v0]
algos:
  - aerl-td3
  - {name: aerl-td3-rank-by-return, algo: aerl-td3, set: [stopped_last=false]}
  - {name: aerl-td3-same-step-poor, algo: aerl-td3, set: [same_step_poor=true]}
  - {name: aerl-td3-rank-by-return-same-step-poor, algo: aerl-td3, set: [stopped_last=false, same_step_poor=true]}
seeds: 3
steps: 200000
eval_every: 10000
