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
// What the loop goes on from, besides the algorithm: saved in every snapshot.
struct LoopState {
  long steps = 0, next_eval = 0, next_snapshot = 0, evaluated_at = -1;
  bool has_best = false;
  double best_mean = 0.0, last_mean = 0.0, last_std = 0.0, wall_s = 0.0;
  Rng eval_seeds;
  std::uint64_t progress_rows = 0, generation_rows = 0;

  void save(StateWriter& out) const {
    out.section("trainer");
    for (long v : {steps, next_eval, next_snapshot, evaluated_at}) out.put(v);
    out.put(has_best);
    for (double v : {best_mean, last_mean, last_std, wall_s}) out.put(v);
    eval_seeds.save(out);
    out.put(progress_rows);
    out.put(generation_rows);
  }
  void load(StateReader& in) {
    in.section("trainer");
    for (long* v : {&steps, &next_eval, &next_snapshot, &evaluated_at}) in.get(*v);
    in.get(has_best);
    for (double* v : {&best_mean, &last_mean, &last_std, &wall_s}) in.get(*v);
    eval_seeds.load(in);
    in.get(progress_rows);
    in.get(generation_rows);
  }
};

}  // namespace

void TrainerConfig::validate() const {
  require_field(steps >= 1, "steps", steps, "≥ 1");
  require_field(eval_every >= 1, "eval_every", eval_every, "≥ 1");
  require_field(eval_episodes >= 1, "eval_episodes", eval_episodes, "≥ 1");
  require_field(snapshot_every >= 1, "snapshot_every", snapshot_every, "≥ 1");
}

ConfigFields TrainerConfig::fields() {
  return {config_field("steps", steps), config_field("eval_every", eval_every),
          config_field("eval_episodes", eval_episodes), config_field("snapshot_every", snapshot_every)};
}

Trainer::Trainer(TrainerConfig config, Algorithm& algorithm, Env& eval_env, RunDir& dir, std::uint64_t seed,
                 bool generations, Snapshot* snapshot)
    : config_(config),
      algorithm_(algorithm),
      eval_env_(eval_env),
      dir_(dir),
      seed_(seed),
      generations_(generations),
      snapshot_(snapshot) {
  config_.validate();
}

TrainResult Trainer::run(const std::atomic<bool>& stop, ProgressOutput progress) {
  using Clock = std::chrono::steady_clock;
  LoopState loop{.next_eval = config_.eval_every, .next_snapshot = config_.snapshot_every, .eval_seeds = Rng(seed_, kEvalStream)};
  TrainResult result;
  const std::string run_id = dir_.path().string();
  if (snapshot_ != nullptr && snapshot_->exists()) {
    const LoadedSnapshot loaded = snapshot_->load(algorithm_);
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "%s: warning: %s\n", run_id.c_str(), warning.c_str());
    StateReader in(loaded.trainer_state);
    loop.load(in);
    dir_.resume_progress(algorithm_.log_columns(), loop.progress_rows);
    if (generations_) dir_.resume_generations(loop.generation_rows);
    result.resumed_at = loop.steps;
    result.resume_bytes = loaded.bytes;
    result.resume_seconds = loaded.seconds;
  } else {
    dir_.start_progress(algorithm_.log_columns());
    if (generations_) dir_.start_generations();
  }
  dir_.set_state(RunState::running);
  // The wall clock goes on from the snapshot's.
  const auto start = Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(loop.wall_s));
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const EnvSpec& spec = eval_env_.spec();

  auto eta = [&](double fps) {
    return duration_text((config_.steps - loop.steps) / std::max(fps, 1e-9));
  };
  if (progress == ProgressOutput::lines) {
    if (result.resumed_at >= 0) {
      std::fprintf(stderr, "%s: resumed at %ld/%ld steps from its snapshot (%.1f MB read in %.2f s)\n", run_id.c_str(),
                   loop.steps, config_.steps, result.resume_bytes / 1e6, result.resume_seconds);
    } else {
      std::fprintf(stderr, "%s: 0/%ld steps, no evaluation yet (the first at %ld steps)\n", run_id.c_str(),
                   config_.steps, std::min(config_.eval_every, config_.steps));
    }
  }
  auto evaluate = [&] {
    MlpPolicy policy(std::make_shared<Mlp>(algorithm_.evaluation_actor()), spec.observation_space.size(),
                     spec.action_space);
    std::vector<Episode> episodes;
    for (int k = 0; k < config_.eval_episodes; ++k) {
      episodes.push_back(run_episode(eval_env_, policy, loop.eval_seeds.next_u64()));
    }
    const MeanStd stats = return_stats(episodes);
    loop.last_mean = stats.mean;
    loop.last_std = stats.std;
    const double wall = elapsed();
    dir_.append_progress({loop.steps, algorithm_.episodes(), wall, loop.steps / std::max(wall, 1e-9), stats.mean,
                          stats.std},
                         algorithm_.log_values());
    const bool best = !loop.has_best || stats.mean > loop.best_mean;
    if (best) {
      loop.has_best = true;
      loop.best_mean = stats.mean;
    }
    dir_.save_checkpoints(algorithm_.evaluation_actor(), spec.id, best);
    loop.evaluated_at = loop.steps;
    if (progress == ProgressOutput::lines) {
      const double fps = loop.steps / std::max(wall, 1e-9);
      std::fprintf(stderr, "%s: %ld/%ld steps, %.0f steps/s, eval %.1f, ETA %s\n", run_id.c_str(), loop.steps,
                   config_.steps, fps, stats.mean, eta(fps).c_str());
    }
  };
  auto save_snapshot = [&] {
    loop.wall_s = elapsed();
    loop.progress_rows = dir_.progress_rows();
    loop.generation_rows = dir_.generation_rows();
    StateWriter state;
    loop.save(state);
    result.last_snapshot = snapshot_->save(state, algorithm_);
    ++result.snapshots;
    result.snapshot_seconds += result.last_snapshot.seconds;
    while (loop.next_snapshot <= loop.steps) loop.next_snapshot += config_.snapshot_every;
  };

  double last_print = -1.0;
  // A stop request is honoured where the run can resume from: between episodes.
  auto stopping = [&] { return stop.load() && (snapshot_ == nullptr || algorithm_.between_episodes()); };
  while (loop.steps < config_.steps && !stopping()) {
    try {
      loop.steps += algorithm_.iterate(config_.steps - loop.steps);
    } catch (const LearnerDiverged& e) {
      const StepAccount taken = algorithm_.step_account();
      result.diverged = "learner diverged at step " + std::to_string(taken.rl_steps + taken.pop_steps) + ": " + e.what();
      break;
    }
    if (generations_) dir_.append_generations(algorithm_.take_generations());
    if (loop.steps >= loop.next_eval) {
      evaluate();
      while (loop.next_eval <= loop.steps) loop.next_eval += config_.eval_every;
    }
    if (snapshot_ != nullptr && loop.steps < config_.steps && algorithm_.between_episodes() &&
        (loop.steps >= loop.next_snapshot || stop.load())) {
      save_snapshot();
    }
    if (progress == ProgressOutput::terminal && elapsed() - last_print >= 0.5) {
      last_print = elapsed();
      const double fps = loop.steps / std::max(last_print, 1e-9);
      char eval[48];
      if (loop.has_best) std::snprintf(eval, sizeof eval, "last eval %.1f", loop.last_mean);
      else std::snprintf(eval, sizeof eval, "no evaluation yet");
      std::fprintf(stderr, "\r%ld/%ld steps  %.0f steps/s  %s  %s left   ", loop.steps, config_.steps, fps, eval,
                   eta(fps).c_str());
    }
  }
  result.interrupted = loop.steps < config_.steps && result.diverged.empty();
  if (!result.interrupted && result.diverged.empty() && loop.evaluated_at != loop.steps) evaluate();
  if (progress == ProgressOutput::terminal) std::fprintf(stderr, "\n");
  result.steps = loop.steps;
  result.episodes = algorithm_.episodes();
  result.wall_s = elapsed();
  result.final_eval_mean = loop.last_mean;
  result.final_eval_std = loop.last_std;
  result.best_eval_mean = loop.best_mean;
  result.evaluations = static_cast<int>(dir_.progress_rows());
  return result;
}

}  // namespace aerl
