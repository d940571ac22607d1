// Steps per second of every registered environment under random actions, and of the bare
// reference equations of the classic tasks measured in the same run, so that the framework's
// cost (checks, time limit, observation) reads as a ratio.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/ratio_reporter.h"
#include "core/policy.h"
#include "envs/classic/mountain_car_continuous.h"
#include "envs/classic/pendulum.h"
#include "envs/registry.h"

namespace {

using aerl::EnvEntry;

// Actions are drawn before timing and cycled, so the loop times the environment alone.
constexpr std::size_t kActionBank = 4096;

std::vector<float> random_actions(const aerl::Box& box) {
  aerl::RandomPolicy policy(box);
  policy.reset(12345);
  std::vector<float> actions(kActionBank * box.size());
  for (std::size_t k = 0; k < kActionBank; ++k) {
    policy.act({}, std::span(actions).subspan(k * box.size(), box.size()));
  }
  return actions;
}

void env_random_actions(benchmark::State& state, const EnvEntry* entry) {
  auto env = entry->make();
  const std::size_t n = env->spec().action_space.size();
  const std::vector<float> actions = random_actions(env->spec().action_space);
  std::vector<float> observation(env->spec().observation_space.size());
  std::uint64_t seed = 0;
  std::int64_t episodes = 1;
  env->reset(seed++, observation);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto result = env->step(std::span(actions).subspan(k * n, n), observation);
    benchmark::DoNotOptimize(observation.data());
    k = (k + 1) % kActionBank;
    if (result.terminated || result.truncated) {
      env->reset(seed++, observation);
      ++episodes;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(episodes);
}

// The reference equations alone: `advance(state, action)`, restarted at the env's time limit.
template <class State, class Advance>
void bare_equations(benchmark::State& state, const aerl::EnvSpec& spec, State initial,
                    Advance advance) {
  const std::vector<float> actions = random_actions(spec.action_space);
  const int horizon = spec.max_episode_steps;
  State s = initial;
  std::size_t k = 0;
  int t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(advance(s, actions[k]));
    k = (k + 1) % kActionBank;
    if (++t == horizon) {
      s = initial;
      t = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  aerl::bench::RatioReporter reporter;

  for (const EnvEntry& entry : aerl::env_entries()) {
    benchmark::RegisterBenchmark(("BM_Env/" + entry.id + "/random").c_str(), env_random_actions,
                                 &entry);
  }
  benchmark::RegisterBenchmark("BM_BareEquations/Pendulum-v1", [](benchmark::State& state) {
    bare_equations(state, *aerl::Pendulum::make_spec(), aerl::Pendulum::State{2.0, 0.5},
                   [](auto& s, float u) {
      return aerl::Pendulum::advance(s, u, 10.0);
    });
  });
  benchmark::RegisterBenchmark("BM_BareEquations/MountainCarContinuous-v0",
                               [](benchmark::State& state) {
    bare_equations(state, *aerl::MountainCarContinuous::make_spec(),
                   aerl::MountainCarContinuous::State{-0.5f, 0.0f},
                   [](auto& s, float a) { return aerl::MountainCarContinuous::advance(s, a).reward; });
  });
  for (const char* id : {"Pendulum-v1", "MountainCarContinuous-v0"}) {
    reporter.add_ratio(std::string(id) + " env / bare equations",
                       "BM_Env/" + std::string(id) + "/random", "BM_BareEquations/" + std::string(id));
  }

  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
