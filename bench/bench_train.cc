// bench_train: end-to-end training steps per second of TD3 with its reference settings
// (256-256, batch 256, one update per environment step), against the bare TD3 update of the
// same shapes measured in the same run: the ratio is what acting, stepping and storing add.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "algos/off_policy.h"
#include "algos/td3.h"
#include "bench/ratio_reporter.h"
#include "envs/registry.h"

namespace {

// Tasks measured when registered (the others are engines still to come).
const char* const kTasks[] = {"Pendulum-v1", "LunarLanderContinuous-v3", "HalfCheetahBulletEnv-v0"};

aerl::Td3Config reference_config() {
  aerl::Td3Config config;
  config.base.buffer_size = 200'000;
  // Updates from the first batch on: every timed step is an env step plus one update.
  config.base.random_steps = config.base.learning_starts = config.base.batch_size;
  return config;
}

void train_td3(benchmark::State& state, const aerl::EnvEntry* entry) {
  auto env = entry->make();
  const int obs = static_cast<int>(env->spec().observation_space.size());
  const int act = static_cast<int>(env->spec().action_space.size());
  const aerl::Td3Config config = reference_config();
  aerl::OffPolicyAlgorithm algorithm(std::make_unique<aerl::Td3>(obs, act, config, aerl::Rng(1)), *env, aerl::Rng(2));
  for (int i = 0; i < config.base.batch_size; ++i) algorithm.iterate();
  for (auto _ : state) algorithm.iterate();
  state.SetItemsProcessed(state.iterations());
}

// The update alone, on a buffer the env filled with random actions.
void td3_update(benchmark::State& state, const aerl::EnvEntry* entry) {
  auto env = entry->make();
  const int obs = static_cast<int>(env->spec().observation_space.size());
  const int act = static_cast<int>(env->spec().action_space.size());
  aerl::Td3Config config = reference_config();
  config.base.learning_starts = 1'000'000'000;  // the loop below makes the updates
  aerl::OffPolicyAlgorithm filler(std::make_unique<aerl::Td3>(obs, act, config, aerl::Rng(1)), *env, aerl::Rng(2));
  for (int i = 0; i < 4 * config.base.batch_size; ++i) filler.iterate();
  for (auto _ : state) filler.learner().update(filler.buffer());
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  aerl::bench::RatioReporter reporter;
  for (const auto& entry : aerl::env_entries()) {
    for (const char* task : kTasks) {
      if (entry.id != task) continue;
      benchmark::RegisterBenchmark(("BM_TrainTd3/" + entry.id).c_str(), train_td3, &entry)->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_Td3UpdateOnly/" + entry.id).c_str(), td3_update, &entry)->Unit(benchmark::kMillisecond);
      reporter.add_ratio(entry.id + " training step / bare update", "BM_TrainTd3/" + entry.id,
                         "BM_Td3UpdateOnly/" + entry.id);
    }
  }
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
