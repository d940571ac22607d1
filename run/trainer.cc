#include "run/trainer.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/mlp_policy.h"
#include "core/rollout.h"

namespace aerl {
namespace {
// Stream of the evaluation episodes' seeds, apart from every training stream.
constexpr std::uint64_t kEvalStream = 0xE7A1;
}  // namespace

void TrainerConfig::validate() const {
  require_field(steps >= 1, "steps", steps, "≥ 1");
  require_field(eval_every >= 1, "eval_every", eval_every, "≥ 1");
  require_field(eval_episodes >= 1, "eval_episodes", eval_episodes, "≥ 1");
}

ConfigFields TrainerConfig::fields() {
  return {config_field("steps", steps), config_field("eval_every", eval_every),
          config_field("eval_episodes", eval_episodes)};
}

Trainer::Trainer(TrainerConfig config, Algorithm& algorithm, Env& eval_env, RunDir& dir, std::uint64_t seed,
                 bool generations)
    : config_(config), algorithm_(algorithm), eval_env_(eval_env), dir_(dir), seed_(seed), generations_(generations) {
  config_.validate();
}

TrainResult Trainer::run(const std::atomic<bool>& stop, bool show_progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  dir_.start_progress(algorithm_.log_columns());
  if (generations_) dir_.start_generations();
  Rng eval_seeds(seed_, kEvalStream);
  const EnvSpec& spec = eval_env_.spec();

  TrainResult result;
  bool has_best = false;
  auto evaluate = [&] {
    MlpPolicy policy(std::make_shared<Mlp>(algorithm_.evaluation_actor()), spec.observation_space.size(),
                     spec.action_space);
    std::vector<Episode> episodes;
    for (int k = 0; k < config_.eval_episodes; ++k) episodes.push_back(run_episode(eval_env_, policy, eval_seeds.next_u64()));
    const MeanStd stats = return_stats(episodes);
    result.final_eval_mean = stats.mean;
    result.final_eval_std = stats.std;
    const double wall = elapsed();
    dir_.append_progress({result.steps, algorithm_.episodes(), wall, result.steps / std::max(wall, 1e-9), stats.mean,
                          stats.std},
                         algorithm_.log_values());
    const bool best = !has_best || stats.mean > result.best_eval_mean;
    if (best) {
      has_best = true;
      result.best_eval_mean = stats.mean;
    }
    dir_.save_checkpoints(algorithm_.evaluation_actor(), best);
  };

  long next_eval = config_.eval_every;
  double last_print = -1.0;
  long evaluated_at = -1;
  while (result.steps < config_.steps && !stop.load()) {
    result.steps += algorithm_.iterate(config_.steps - result.steps);
    if (generations_) dir_.append_generations(algorithm_.take_generations());
    if (result.steps >= next_eval) {
      evaluate();
      evaluated_at = result.steps;
      while (next_eval <= result.steps) next_eval += config_.eval_every;
    }
    if (show_progress && elapsed() - last_print >= 0.5) {
      last_print = elapsed();
      const double fps = result.steps / std::max(last_print, 1e-9);
      std::fprintf(stderr, "\r%ld/%ld steps  %.0f steps/s  last eval %.1f  %.0fs left   ", result.steps,
                   config_.steps, fps, result.final_eval_mean, (config_.steps - result.steps) / std::max(fps, 1e-9));
    }
  }
  result.interrupted = result.steps < config_.steps;
  if (evaluated_at != result.steps) evaluate();
  if (show_progress) std::fprintf(stderr, "\n");
  result.episodes = algorithm_.episodes();
  result.wall_s = elapsed();
  return result;
}

}  // namespace aerl
