#include "experiment/training_loop.h"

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
  if (s < 60)
    std::snprintf(text, sizeof text, "%lds", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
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

void TrainingLoopConfig::validate() const {
  require_field(steps >= 1, "steps", steps, "≥ 1");
  require_field(eval_every >= 1, "eval_every", eval_every, "≥ 1");
  require_field(eval_episodes >= 1, "eval_episodes", eval_episodes, "≥ 1");
  require_field(snapshot_every >= 1, "snapshot_every", snapshot_every, "≥ 1");
}

ConfigFields TrainingLoopConfig::fields() {
  return {config_field("steps", steps), config_field("eval_every", eval_every),
          config_field("eval_episodes", eval_episodes),
          config_field("snapshot_every", snapshot_every)};
}

TrainingLoop::TrainingLoop(TrainingLoopConfig config, Algorithm& algorithm, Env& eval_env,
                           RunDir& dir, std::uint64_t seed, bool generations, Snapshot* snapshot)
    : config_(config),
      algorithm_(algorithm),
      eval_env_(eval_env),
      dir_(dir),
      seed_(seed),
      generations_(generations),
      snapshot_(snapshot) {
  config_.validate();
}

namespace {

// One call of TrainingLoop::train: the loop's state, its result so far and its clock, and the
// named steps the loop is made of.
class ActiveLoop {
 public:
  ActiveLoop(const TrainingLoopConfig& config, Algorithm& algorithm, Env& eval_env, RunDir& dir,
             std::uint64_t seed, bool generations, Snapshot* snapshot,
             const std::atomic<bool>& stop, ProgressOutput progress)
      : config_(config),
        algorithm_(algorithm),
        eval_env_(eval_env),
        dir_(dir),
        generations_(generations),
        snapshot_(snapshot),
        stop_(stop),
        progress_(progress),
        run_id_(dir.path().string()),
        loop_{.next_eval = config.eval_every,
              .next_snapshot = config.snapshot_every,
              .eval_seeds = Rng(seed, kEvalStream)} {}

  // Resumes from the snapshot when there is one, else starts the run's files; the wall clock goes
  // on from the snapshot's.
  void start() {
    if (snapshot_ != nullptr && snapshot_->exists()) {
      const LoadedSnapshot loaded = snapshot_->load(algorithm_);
      for (const std::string& warning : loaded.warnings) {
        std::fprintf(stderr, "%s: warning: %s\n", run_id_.c_str(), warning.c_str());
      }
      StateReader in(loaded.trainer_state);
      loop_.load(in);
      dir_.resume_progress(algorithm_.log_columns(), loop_.progress_rows);
      if (generations_) dir_.resume_generations(loop_.generation_rows);
      result_.resumed_at = loop_.steps;
      result_.resume_bytes = loaded.bytes;
      result_.resume_seconds = loaded.seconds;
    } else {
      dir_.start_progress(algorithm_.log_columns());
      if (generations_) dir_.start_generations();
    }
    dir_.set_state(RunState::running);
    start_ = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(loop_.wall_s));
    if (progress_ == ProgressOutput::lines) print_start_line();
  }

  // Whether the loop goes on: budget left and no stop request it may honour. A stop request is
  // honoured where the run can resume from: between episodes.
  [[nodiscard]] bool going_on() const {
    const bool stopping = stop_.load() && (snapshot_ == nullptr || algorithm_.between_episodes());
    return loop_.steps < config_.steps && !stopping;
  }

  // One unit of the algorithm's work, then the evaluation, snapshot and progress line that are
  // due. Returns false when the learner diverged (the run ends there).
  bool iterate() {
    try {
      loop_.steps += algorithm_.iterate(config_.steps - loop_.steps);
    } catch (const LearnerDiverged& e) {
      const StepAccount taken = algorithm_.step_account();
      result_.diverged = "learner diverged at step " +
                         std::to_string(taken.rl_steps + taken.pop_steps) + ": " + e.what();
      return false;
    }
    if (generations_) dir_.append_generations(algorithm_.take_generations());
    if (loop_.steps >= loop_.next_eval) {
      evaluate();
      while (loop_.next_eval <= loop_.steps) loop_.next_eval += config_.eval_every;
    }
    if (snapshot_ != nullptr && loop_.steps < config_.steps && algorithm_.between_episodes() &&
        (loop_.steps >= loop_.next_snapshot || stop_.load())) {
      save_snapshot();
    }
    if (progress_ == ProgressOutput::terminal && elapsed() - last_print_ >= 0.5)
      print_terminal_line();
    return true;
  }

  // The final evaluation of a run that spent its budget (unless one was just made), and the result.
  TrainResult finish() {
    result_.interrupted = loop_.steps < config_.steps && result_.diverged.empty();
    if (!result_.interrupted && result_.diverged.empty() && loop_.evaluated_at != loop_.steps)
      evaluate();
    if (progress_ == ProgressOutput::terminal) std::fprintf(stderr, "\n");
    result_.steps = loop_.steps;
    result_.episodes = algorithm_.episodes();
    result_.wall_s = elapsed();
    result_.final_eval_mean = loop_.last_mean;
    result_.final_eval_std = loop_.last_std;
    result_.eval_episodes = config_.eval_episodes;
    result_.best_eval_mean = loop_.best_mean;
    result_.evaluations = static_cast<int>(dir_.progress_rows());
    return result_;
  }

 private:
  using Clock = std::chrono::steady_clock;

  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }
  [[nodiscard]] std::string eta(double fps) const {
    return duration_text((config_.steps - loop_.steps) / std::max(fps, 1e-9));
  }

  // The evaluation protocol: eval_episodes episodes of the evaluation actor, a progress row, the
  // checkpoints.
  void evaluate() {
    const EnvSpec& spec = eval_env_.spec();
    const ObservationNormalizer* normalizer = algorithm_.observation_normalizer();
    MlpPolicy policy(std::make_shared<Mlp>(algorithm_.evaluation_actor()),
                     spec.observation_space.size(), spec.action_space,
                     normalizer ? std::optional(*normalizer) : std::nullopt);
    std::vector<Episode> episodes;
    for (int k = 0; k < config_.eval_episodes; ++k) {
      episodes.push_back(run_episode(eval_env_, policy, loop_.eval_seeds.next_u64()));
    }
    const MeanStd stats = return_stats(episodes);
    loop_.last_mean = stats.mean;
    loop_.last_std = stats.std;
    const double wall = elapsed();
    dir_.append_progress({loop_.steps, algorithm_.episodes(), wall,
                          loop_.steps / std::max(wall, 1e-9), stats.mean, stats.std},
                         algorithm_.log_values());
    const bool best = !loop_.has_best || stats.mean > loop_.best_mean;
    if (best) {
      loop_.has_best = true;
      loop_.best_mean = stats.mean;
    }
    dir_.save_checkpoints(algorithm_.evaluation_actor(), spec.id, best, normalizer);
    loop_.evaluated_at = loop_.steps;
    if (progress_ == ProgressOutput::lines) {
      std::fprintf(stderr, "%s: %ld/%ld steps, %s, eval %.1f\n", run_id_.c_str(), loop_.steps,
                   config_.steps, rate_text(wall).c_str(), stats.mean);
    }
  }

  void save_snapshot() {
    loop_.wall_s = elapsed();
    loop_.progress_rows = dir_.progress_rows();
    loop_.generation_rows = dir_.generation_rows();
    StateWriter state;
    loop_.save(state);
    result_.last_snapshot = snapshot_->save(state, algorithm_);
    ++result_.snapshots;
    result_.snapshot_seconds += result_.last_snapshot.seconds;
    while (loop_.next_snapshot <= loop_.steps) loop_.next_snapshot += config_.snapshot_every;
  }

  void print_start_line() const {
    if (result_.resumed_at >= 0) {
      std::fprintf(stderr,
                   "%s: resumed at %ld/%ld steps from its snapshot (%.1f MB read in %.2f s)\n",
                   run_id_.c_str(), loop_.steps, config_.steps, result_.resume_bytes / 1e6,
                   result_.resume_seconds);
    } else {
      std::fprintf(stderr, "%s: 0/%ld steps, no evaluation yet (the first at %ld steps)\n",
                   run_id_.c_str(), config_.steps, std::min(config_.eval_every, config_.steps));
    }
  }

  // "N steps/s, ETA T" once a second of work is behind the rate, else what it waits for: a
  // rate over the first milliseconds (a batch of random steps before any update) says nothing.
  [[nodiscard]] std::string rate_text(double wall) const {
    if (wall < 1.0) return "rate after 1 s";
    const double fps = loop_.steps / wall;
    return std::to_string(std::lround(fps)) + " steps/s, ETA " + eta(fps);
  }

  void print_terminal_line() {
    last_print_ = elapsed();
    char eval[48];
    if (loop_.has_best)
      std::snprintf(eval, sizeof eval, "last eval %.1f", loop_.last_mean);
    else
      std::snprintf(eval, sizeof eval, "no evaluation yet");
    std::fprintf(stderr, "\r%ld/%ld steps, %s, %s   ", loop_.steps, config_.steps,
                 rate_text(last_print_).c_str(), eval);
  }

  const TrainingLoopConfig& config_;
  Algorithm& algorithm_;
  Env& eval_env_;
  RunDir& dir_;
  bool generations_;
  Snapshot* snapshot_;
  const std::atomic<bool>& stop_;
  ProgressOutput progress_;
  std::string run_id_;
  LoopState loop_;
  TrainResult result_;
  Clock::time_point start_;
  double last_print_ = -1.0;
};

}  // namespace

TrainResult TrainingLoop::train(const std::atomic<bool>& stop, ProgressOutput progress) {
  ActiveLoop loop(config_, algorithm_, eval_env_, dir_, seed_, generations_, snapshot_, stop,
                  progress);
  loop.start();
  while (loop.going_on() && loop.iterate()) {
  }
  return loop.finish();
}

}  // namespace aerl
