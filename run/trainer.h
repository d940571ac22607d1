#pragma once
/// @file The training loop around any Algorithm: budget, periodic evaluation, logs, checkpoints.

#include <atomic>
#include <cstdint>
#include <string>

#include "algos/algorithm.h"
#include "algos/config_fields.h"
#include "core/env.h"
#include "run/run_dir.h"

namespace aerl {

/// Budget and evaluation protocol (Section 4.2: 5 episodes without exploration noise).
struct TrainerConfig {
  long steps = 100'000;   ///< Environment-step budget, every individual's steps counted.
  long eval_every = 5'000;  ///< Evaluate after each multiple of this many steps.
  int eval_episodes = 5;  ///< Episodes per evaluation.
  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
};

/// Where a run's progress goes.
enum class ProgressOutput {
  none,      ///< Nowhere.
  /// One line on stderr rewritten in place (for a terminal): steps, steps/s, the last evaluation
  /// ("no evaluation yet" before the first) and the time left.
  terminal,
  /// One line on stderr per evaluation (for a log file or a pipe): run id, steps, steps/s, the
  /// evaluation's mean return and the time left; and one line when the run starts.
  lines,
};

/// How a run ended.
struct TrainResult {
  long steps = 0;              ///< Environment steps taken.
  long episodes = 0;           ///< Training episodes finished.
  double wall_s = 0.0;         ///< Wall-clock seconds.
  double final_eval_mean = 0;  ///< Mean return of the last evaluation.
  double final_eval_std = 0;   ///< Its standard deviation.
  double best_eval_mean = 0;   ///< Best evaluation mean (whose actor is best.ckpt).
  bool interrupted = false;    ///< Stopped by a signal before the budget was spent.
  int evaluations = 0;         ///< Evaluations made (rows of progress.csv).
  /// "learner diverged at step N: …" when the learner's parameters stopped being finite (the run
  /// then ends there, its files holding the evaluations before it); empty otherwise.
  std::string diverged;
};

/// Runs an Algorithm for a step budget. Every `eval_every` steps it evaluates the algorithm's
/// evaluation actor for `eval_episodes` episodes on its own env instance with its own seeds,
/// appends a row to progress.csv (the Trainer's columns, then the algorithm's) and writes
/// last.ckpt and, when the mean improved, best.ckpt; the generations the algorithm reports go
/// to sigma.csv when `generations` is set. A stop request ends the run after the current unit
/// of work with a final evaluation, so that all files are complete.
class Trainer {
 public:
  /// `eval_env` is used for evaluations only; `seed` derives their episode seeds; `dir` receives
  /// every row and checkpoint.
  Trainer(TrainerConfig config, Algorithm& algorithm, Env& eval_env, RunDir& dir, std::uint64_t seed,
          bool generations);

  /// Trains until the budget is spent or `stop` becomes true, reporting progress as `progress`
  /// says (the run id of its lines is the run directory).
  TrainResult run(const std::atomic<bool>& stop, ProgressOutput progress = ProgressOutput::none);

 private:
  TrainerConfig config_;
  Algorithm& algorithm_;
  Env& eval_env_;
  RunDir& dir_;
  std::uint64_t seed_;
  bool generations_;
};

}  // namespace aerl
