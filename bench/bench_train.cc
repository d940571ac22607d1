// bench_train: end-to-end training steps per second of TD3 with its reference settings
// (256-256, batch 256, one update per environment step), against the bare TD3 update of the
// same shapes measured in the same run: the ratio is what acting, stepping and storing add; both
// on 1 and 2 threads. And the wall-clock time of one AERL generation (10 individuals, early
// termination as the preset has it) on 1 and 2 threads. And PPO's environment steps per second,
// rollout and training together, with 4 envs on 1 and 2 threads.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "algos/aerl.h"
#include "algos/off_policy.h"
#include "algos/td3.h"
#include "bench/context.h"
#include "bench/ratio_reporter.h"
#include "core/compute.h"
#include "envs/registry.h"
#include "experiment/experiment.h"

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
  aerl::set_threads(static_cast<int>(state.range(0)));
  auto env = entry->make();
  const int obs = static_cast<int>(env->spec().observation_space.size());
  const int act = static_cast<int>(env->spec().action_space.size());
  const aerl::Td3Config config = reference_config();
  aerl::OffPolicyAlgorithm algorithm(std::make_unique<aerl::Td3>(obs, act, config, aerl::Rng(1)),
                                     *env, aerl::Rng(2));
  for (int i = 0; i < config.base.batch_size; ++i) algorithm.iterate();
  for (auto _ : state) algorithm.iterate();
  state.SetItemsProcessed(state.iterations());
}

// The update alone, on a buffer the env filled with random actions.
void td3_update(benchmark::State& state, const aerl::EnvEntry* entry) {
  aerl::set_threads(static_cast<int>(state.range(0)));
  auto env = entry->make();
  const int obs = static_cast<int>(env->spec().observation_space.size());
  const int act = static_cast<int>(env->spec().action_space.size());
  aerl::Td3Config config = reference_config();
  config.base.learning_starts = 1'000'000'000;  // the loop below makes the updates
  aerl::OffPolicyAlgorithm filler(std::make_unique<aerl::Td3>(obs, act, config, aerl::Rng(1)), *env,
                                  aerl::Rng(2));
  for (int i = 0; i < 4 * config.base.batch_size; ++i) filler.iterate();
  for (auto _ : state) filler.learner().update(filler.buffer());
  state.SetItemsProcessed(state.iterations());
}

// AERL(TD3)'s generations on range(0) threads, from the preset's configuration without gradient
// updates: every repetition runs the same generations (after three of warm-up), whatever the
// thread count, so the wall-clock ratio compares equal work.
void aerl_generation(benchmark::State& state, const aerl::EnvEntry* entry) {
  aerl::set_threads(static_cast<int>(state.range(0)));
  aerl::Experiment e = aerl::make_experiment({.algo = "aerl-td3",
                                              .env = entry->id,
                                              .seed = 1,
                                              .overrides = {"learning_starts=1000000000"}});
  auto& algorithm = dynamic_cast<aerl::AerlAlgorithm&>(*e.algorithm);
  for (int g = 0; g < 3; ++g) algorithm.run_generation(aerl::Algorithm::kUnlimited);
  long steps = 0;
  for (auto _ : state) steps += algorithm.run_generation(aerl::Algorithm::kUnlimited);
  state.SetItemsProcessed(steps);
  state.counters["steps_per_generation"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
}

// PPO's iterations (a rollout of 4 envs × 256 steps, then 10 epochs of minibatches of 64) on
// range(0) threads, with the preset's networks: env steps per second of the whole loop.
void ppo_iteration(benchmark::State& state, const aerl::EnvEntry* entry) {
  aerl::set_threads(static_cast<int>(state.range(0)));
  aerl::Experiment e = aerl::make_experiment(
      {.algo = "ppo", .env = entry->id, .seed = 1, .overrides = {"n_envs=4", "n_steps=256"}});
  e.algorithm->iterate();
  long steps = 0;
  for (auto _ : state) steps += e.algorithm->iterate();
  state.SetItemsProcessed(steps);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  aerl::bench::add_machine_context();
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  aerl::bench::RatioReporter reporter;
  for (const auto& entry : aerl::env_entries()) {
    for (const char* task : kTasks) {
      if (entry.id != task) continue;
      for (auto [name, fn] :
           {std::pair{"BM_TrainTd3/", &train_td3}, std::pair{"BM_Td3UpdateOnly/", &td3_update}}) {
        benchmark::RegisterBenchmark((name + entry.id).c_str(), fn, &entry)
            ->ArgName("threads")
            ->Arg(1)
            ->Arg(2)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
      for (const std::string t : {"1", "2"}) {
        const std::string suffix = entry.id + "/threads:" + t + "/real_time";
        reporter.add_ratio(entry.id + " training step / bare update, " + t + " thr",
                           "BM_TrainTd3/" + suffix, "BM_Td3UpdateOnly/" + suffix);
      }
      const std::string name = "BM_TrainTd3/" + entry.id + "/threads:";
      reporter.add_ratio(entry.id + " training, 2 threads / 1", name + "2/real_time",
                         name + "1/real_time", aerl::bench::RatioReporter::Kind::speedup);
    }
    if (entry.id == "Pendulum-v1" || entry.id == "HalfCheetahBulletEnv-v0") {
      benchmark::RegisterBenchmark(("BM_PpoIteration/" + entry.id).c_str(), ppo_iteration, &entry)
          ->ArgName("threads")
          ->Arg(1)
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      const std::string name = "BM_PpoIteration/" + entry.id + "/threads:";
      reporter.add_ratio("PPO " + entry.id + " (4 envs), 2 threads / 1", name + "2/real_time",
                         name + "1/real_time", aerl::bench::RatioReporter::Kind::speedup);
    }
    if (entry.id == "HalfCheetahBulletEnv-v0") {
      benchmark::RegisterBenchmark(("BM_AerlGeneration/" + entry.id).c_str(), aerl_generation,
                                   &entry)
          ->ArgName("threads")
          ->Arg(1)
          ->Arg(2)
          ->Iterations(4)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      const std::string name = "BM_AerlGeneration/" + entry.id + "/threads:";
      reporter.add_ratio("AERL generation " + entry.id + ", 2 threads / 1 (median)",
                         name + "2/iterations:4/repeats:5/real_time",
                         name + "1/iterations:4/repeats:5/real_time",
                         aerl::bench::RatioReporter::Kind::wall);
    }
  }
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
