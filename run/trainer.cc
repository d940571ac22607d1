#include "run/trainer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "algos/actor_critic.h"
#include "core/mlp_policy.h"
#include "core/rollout.h"

namespace aerl {
namespace {
// Stream of the evaluation episodes' seeds, apart from every training stream.
constexpr std::uint64_t kEvalStream = 0xE7A1;

// A duration as a progress line shows it: "42s", "3m05s", "1h02m".
std::string duration_text(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char text[32];
  if (s < 60) std::snprintf(text, sizeof text, "%lds", s);
  else if (s < 3600) std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  return text;
}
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

TrainResult Trainer::run(const std::atomic<bool>& stop, ProgressOutput progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  dir_.start_progress(algorithm_.log_columns());
  if (generations_) dir_.start_generations();
  Rng eval_seeds(seed_, kEvalStream);
  const EnvSpec& spec = eval_env_.spec();

  TrainResult result;
  bool has_best = false;
  const std::string run_id = dir_.path().string();
  auto eta = [&](double fps) { return duration_text((config_.steps - result.steps) / std::max(fps, 1e-9)); };
  if (progress == ProgressOutput::lines) {
    std::fprintf(stderr, "%s: 0/%ld steps, no evaluation yet (the first at %ld steps)\n", run_id.c_str(), config_.steps,
                 std::min(config_.eval_every, config_.steps));
  }
  auto evaluate = [&] {
    MlpPolicy policy(std::make_shared<Mlp>(algorithm_.evaluation_actor()), spec.observation_space.size(),
                     spec.action_space);
    std::vector<Episode> episodes;
    for (int k = 0; k < config_.eval_episodes; ++k) episodes.push_back(run_episode(eval_env_, policy, eval_seeds.next_u64()));
    const MeanStd stats = return_stats(episodes);
    result.final_eval_mean = stats.mean;
    result.final_eval_std = stats.std;
    ++result.evaluations;
    const double wall = elapsed();
    dir_.append_progress({result.steps, algorithm_.episodes(), wall, result.steps / std::max(wall, 1e-9), stats.mean,
                          stats.std},
                         algorithm_.log_values());
    const bool best = !has_best || stats.mean > result.best_eval_mean;
    if (best) {
      has_best = true;
      result.best_eval_mean = stats.mean;
    }
    dir_.save_checkpoints(algorithm_.evaluation_actor(), spec.id, best);
    if (progress == ProgressOutput::lines) {
      const double fps = result.steps / std::max(wall, 1e-9);
      std::fprintf(stderr, "%s: %ld/%ld steps, %.0f steps/s, eval %.1f, ETA %s\n", run_id.c_str(), result.steps,
                   config_.steps, fps, stats.mean, eta(fps).c_str());
    }
  };

  long next_eval = config_.eval_every;
  double last_print = -1.0;
  long evaluated_at = -1;
  while (result.steps < config_.steps && !stop.load()) {
    try {
      result.steps += algorithm_.iterate(config_.steps - result.steps);
    } catch (const LearnerDiverged& e) {
      const StepAccount taken = algorithm_.step_account();
      result.diverged = "learner diverged at step " + std::to_string(taken.rl_steps + taken.pop_steps) + ": " + e.what();
      break;
    }
    if (generations_) dir_.append_generations(algorithm_.take_generations());
    if (result.steps >= next_eval) {
      evaluate();
      evaluated_at = result.steps;
      while (next_eval <= result.steps) next_eval += config_.eval_every;
    }
    if (progress == ProgressOutput::terminal && elapsed() - last_print >= 0.5) {
      last_print = elapsed();
      const double fps = result.steps / std::max(last_print, 1e-9);
      char eval[48];
      if (has_best) std::snprintf(eval, sizeof eval, "last eval %.1f", result.final_eval_mean);
      else std::snprintf(eval, sizeof eval, "no evaluation yet");
      std::fprintf(stderr, "\r%ld/%ld steps  %.0f steps/s  %s  %s left   ", result.steps, config_.steps, fps, eval,
                   eta(fps).c_str());
    }
  }
  result.interrupted = result.steps < config_.steps && result.diverged.empty();
  if (evaluated_at != result.steps && result.diverged.empty()) evaluate();
  if (progress == ProgressOutput::terminal) std::fprintf(stderr, "\n");
  result.episodes = algorithm_.episodes();
  result.wall_s = elapsed();
  return result;
}

}  // namespace aerl
