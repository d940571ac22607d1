// The Box2D tasks: steps/s under their reference controllers, and the bare b2World::Step of
// the same scene as the baseline of the random-action benchmarks, so that the env's cost over
// raw physics reads as a ratio.

#include <cmath>
#include <string>

#include "bench/env_benchmarks.h"
#include "envs/box2d/bipedal_walker_sim.h"
#include "envs/box2d/lunar_lander_sim.h"

namespace aerl::bench {
namespace {

using box2d::BipedalWalkerSim;
using box2d::LunarLanderSim;

// Steps `entry`'s env with its heuristic, resetting at each episode's end.
void env_heuristic(benchmark::State& state, const EnvEntry* entry) {
  auto env = entry->make();
  auto policy = entry->heuristic();
  std::vector<float> observation(env->spec().observation_space.size());
  std::vector<float> action(env->spec().action_space.size());
  std::uint64_t seed = 0;
  std::int64_t episodes = 1;
  env->reset(seed, observation);
  policy->reset(seed++);
  for (auto _ : state) {
    policy->act(observation, action);
    const auto result = env->step(action, observation);
    benchmark::DoNotOptimize(observation.data());
    if (result.terminated || result.truncated) {
      env->reset(seed, observation);
      policy->reset(seed++);
      ++episodes;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(episodes);
}

// The physics of BM_Env/<id>/random alone: `apply(sim, rng, action)` feeds the banked random
// actions to the bodies, b2World::Step advances them, `ended(sim)` applies the task's end rule
// and the world is rebuilt as the env does, so that the scene goes through exactly the same
// states; no observation, reward, lidar or framework checks.
template <class Sim, class Reset, class Apply, class Ended>
void bare_step(benchmark::State& state, const EnvSpec& spec, Reset reset, Apply apply,
               Ended ended) {
  const std::size_t n = spec.action_space.size();
  const std::vector<float> actions = random_actions(spec.action_space);
  Sim sim;
  std::uint64_t seed = 0;
  Rng rng(seed);
  reset(sim, rng, seed++);
  std::size_t k = 0;
  int t = 0;
  std::int64_t episodes = 1;
  for (auto _ : state) {
    apply(sim, rng, std::span(actions).subspan(k * n, n));
    k = (k + 1) % kActionBank;
    sim.step();
    if (ended(sim) || ++t == spec.max_episode_steps) {
      reset(sim, rng, seed++);
      t = 0;
      ++episodes;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(episodes);
}

// LunarLander's reset (new world, then one idle step), action → engines and end rule.
void lander_reset(LunarLanderSim& sim, Rng& rng, std::uint64_t seed) {
  rng = Rng(seed);
  sim.reset(rng);
  sim.fire({}, {rng.uniform(-1.0, 1.0) / 30.0, rng.uniform(-1.0, 1.0) / 30.0});
  sim.step();
}

void lander_apply(LunarLanderSim& sim, Rng& rng, std::span<const float> a) {
  LunarLanderSim::Engines engines;
  if (a[0] > 0.0f) engines.main = (a[0] + 1.0) * 0.5;
  if (std::abs(a[1]) > 0.5f) {
    engines.side = std::abs(double{a[1]});
    engines.side_direction = a[1] > 0.0f ? 1.0 : -1.0;
  }
  const double d0 = rng.uniform(-1.0, 1.0) / 30.0;
  const double d1 = rng.uniform(-1.0, 1.0) / 30.0;
  sim.fire(engines, {d0, d1});
}

bool lander_ended(const LunarLanderSim& sim) {
  const b2Body& lander = sim.lander();
  return sim.game_over() || std::abs(lander.GetPosition().x - 10.0f) >= 10.0f || !lander.IsAwake();
}

// BipedalWalker's reset (new world, then one idle step), motors and end rule.
template <bool kHardcore>
void walker_reset(BipedalWalkerSim& sim, Rng& rng, std::uint64_t seed) {
  rng = Rng(seed);
  sim.reset(rng, kHardcore);
  const float idle[4] = {};
  sim.set_motors(idle);
  sim.step();
}

void walker_apply(BipedalWalkerSim& sim, Rng& /*rng*/, std::span<const float> a) {
  sim.set_motors(a);
}

bool walker_ended(const BipedalWalkerSim& sim) {
  constexpr double kEnd = (BipedalWalkerSim::kTerrainLength - BipedalWalkerSim::kTerrainGrass) *
                          BipedalWalkerSim::kTerrainStep;
  const float x = sim.hull().GetPosition().x;
  return sim.game_over() || x < 0.0f || x > kEnd;
}

}  // namespace

void register_box2d_benchmarks(RatioReporter& reporter) {
  for (const EnvEntry& entry : env_entries()) {
    if (entry.spec()->engine != "box2d" || entry.heuristic == nullptr) continue;
    benchmark::RegisterBenchmark(("BM_Env/" + entry.id + "/heuristic").c_str(), env_heuristic,
                                 &entry);
  }
  const auto lander = find_env("LunarLanderContinuous-v3").spec();
  benchmark::RegisterBenchmark(
      "BM_BareStep/LunarLanderContinuous-v3", [lander](benchmark::State& s) {
        bare_step<LunarLanderSim>(s, *lander, lander_reset, lander_apply, lander_ended);
      });
  const auto walker = find_env("BipedalWalker-v3").spec();
  benchmark::RegisterBenchmark("BM_BareStep/BipedalWalker-v3", [walker](benchmark::State& s) {
    bare_step<BipedalWalkerSim>(s, *walker, walker_reset<false>, walker_apply, walker_ended);
  });
  const auto hardcore = find_env("BipedalWalkerHardcore-v3").spec();
  benchmark::RegisterBenchmark(
      "BM_BareStep/BipedalWalkerHardcore-v3", [hardcore](benchmark::State& s) {
        bare_step<BipedalWalkerSim>(s, *hardcore, walker_reset<true>, walker_apply, walker_ended);
      });
  for (const std::string id :
       {"LunarLanderContinuous-v3", "BipedalWalker-v3", "BipedalWalkerHardcore-v3"}) {
    reporter.add_ratio(id + " env / bare b2World::Step", "BM_Env/" + id + "/random",
                       "BM_BareStep/" + id);
  }
}

}  // namespace aerl::bench
