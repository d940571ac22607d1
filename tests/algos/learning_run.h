#pragma once
/// @file The training run of the learning regressions: fixed seed, shipped presets, final score.

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "algos/aerl.h"
#include "algos/ddpg.h"
#include "algos/off_policy.h"
#include "algos/presets.h"
#include "algos/td3.h"
#include "run/trainer.h"
#include "envs/registry.h"

namespace aerl::learning {

namespace fs = std::filesystem;

/// Trains `algo` on `env_id` for `steps` with the shipped preset, then each `key=value` of
/// `overrides`, and seed 0 — a TD3 or DDPG learner alone, or inside AERL when `AlgorithmConfig`
/// is AerlConfig — and returns the mean return of the final 5-episode evaluation.
template <class Config, class Learner, class AlgorithmConfig = std::monostate>
double train(const std::string& algo, const std::string& env_id, long steps,
             const std::vector<std::string>& overrides = {}) {
  Config config;
  AlgorithmConfig algorithm_config;
  TrainerConfig trainer_config;
  ConfigFields fields = config.fields();
  if constexpr (std::is_same_v<AlgorithmConfig, AerlConfig>) {
    fields = concat(std::move(fields), algorithm_config.fields());
  }
  fields = concat(std::move(fields), trainer_config.fields());
  apply_preset(fs::path(AERL_DATA_DIR) / "presets" / (algo + ".yml"), env_id, fields);
  trainer_config.steps = steps;
  for (const std::string& assignment : overrides) apply_override(fields, assignment);
  auto env = make_env(env_id), eval_env = make_env(env_id);
  const int obs = static_cast<int>(env->spec().observation_space.size());
  const int act = static_cast<int>(env->spec().action_space.size());
  auto learner = std::make_unique<Learner>(obs, act, config, Rng(0, 1));
  std::unique_ptr<Algorithm> algorithm;
  if constexpr (std::is_same_v<AlgorithmConfig, AerlConfig>) {
    algorithm = std::make_unique<AerlAlgorithm>(std::move(learner), *env, algorithm_config, Rng(0, 2));
  } else {
    algorithm = std::make_unique<OffPolicyAlgorithm>(std::move(learner), *env, Rng(0, 2));
  }
  const fs::path dir = fs::temp_directory_path() / ("aerl_learning_" + algo + "_" + env_id);
  const RunLog log(dir);
  Trainer trainer(trainer_config, *algorithm, *eval_env, log, 0);
  std::atomic<bool> stop{false};
  const TrainResult r = trainer.run(stop, false);
  fs::remove_all(dir);
  std::printf("%s on %s: final evaluation %.1f ± %.1f after %ld steps (%.1f s)\n", algo.c_str(), env_id.c_str(),
              r.final_eval_mean, r.final_eval_std, r.steps, r.wall_s);
  return r.final_eval_mean;
}

}  // namespace aerl::learning
