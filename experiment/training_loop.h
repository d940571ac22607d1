#pragma once
/// @file The training loop around any Algorithm: budget, periodic evaluation, logs, checkpoints.

#include <atomic>
#include <cstdint>
#include <string>

#include "algos/algorithm.h"
#include "algos/config_fields.h"
#include "core/env.h"
#include "experiment/run_dir.h"
#include "experiment/snapshot.h"

namespace aerl {

/// Budget and evaluation protocol (Section 4.2: 5 episodes without exploration noise).
struct TrainingLoopConfig {
  long steps = 100'000;     ///< Environment-step budget, every individual's steps counted.
  long eval_every = 5'000;  ///< Evaluate after each multiple of this many steps.
  int eval_episodes = 5;    ///< Episodes per evaluation.
  /// Write a snapshot at the first point between episodes after each multiple of this many steps.
  long snapshot_every = 10'000;
  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
};

/// Where a run's progress goes.
enum class ProgressOutput {
  none,  ///< Nowhere.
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
  int eval_episodes = 0;       ///< Episodes of each evaluation.
  double best_eval_mean = 0;   ///< Best evaluation mean (whose actor is best.ckpt).
  bool interrupted = false;    ///< Stopped by a signal before the budget was spent.
  long resumed_at = -1;        ///< The step its snapshot was taken at, when it resumed (else −1).
  std::uintmax_t resume_bytes = 0;  ///< Bytes of the snapshot it resumed from.
  double resume_seconds = 0;        ///< Seconds reading it took.
  long snapshots = 0;               ///< Snapshots written by this process.
  double snapshot_seconds = 0;      ///< Their wall-clock seconds in all.
  SnapshotCost last_snapshot;       ///< What the last one cost.
  int evaluations = 0;  ///< Rows of progress.csv (an interrupted run may have none yet).
  /// "learner diverged at step N: …" when the learner's parameters stopped being finite (the run
  /// then ends there, its files holding the evaluations before it); empty otherwise.
  std::string diverged;
};

/// Runs an Algorithm for a step budget. Every `eval_every` steps it evaluates the algorithm's
/// evaluation actor for `eval_episodes` episodes on its own env instance with its own seeds,
/// appends a row to progress.csv (the TrainingLoop's columns, then the algorithm's) and writes
/// last.ckpt and, when the mean improved, best.ckpt; the generations the algorithm reports go
/// to sigma.csv when `generations` is set. With a Snapshot, it writes one at the first point
/// between episodes after every `snapshot_every` steps, and a run whose directory holds one
/// resumes from it: the rows, checkpoints and σ path it then writes are those the run would have
/// written uninterrupted (but the wall-clock columns, which go on counting from the snapshot's).
/// A stop request ends the run at the next point between episodes, where a snapshot is written;
/// no row is added there (an uninterrupted run has none), so that the files are complete and the
/// run resumes from there. Without a Snapshot, a stop ends it after the current unit of work.
class TrainingLoop {
 public:
  /// `eval_env` is used for evaluations only; `seed` derives their episode seeds; `dir` receives
  /// every row and checkpoint; `snapshot` (optional) is where the run's state is saved and
  /// resumed from.
  TrainingLoop(TrainingLoopConfig config, Algorithm& algorithm, Env& eval_env, RunDir& dir,
               std::uint64_t seed, bool generations, Snapshot* snapshot = nullptr);

  /// Trains until the budget is spent or `stop` becomes true, reporting progress as `progress`
  /// says (the run id of its lines is the run directory); resumes first when the snapshot exists.
  /// Warnings of the resume (another git revision or build) go to stderr.
  TrainResult train(const std::atomic<bool>& stop, ProgressOutput progress = ProgressOutput::none);

 private:
  TrainingLoopConfig config_;
  Algorithm& algorithm_;
  Env& eval_env_;
  RunDir& dir_;
  std::uint64_t seed_;
  bool generations_;
  Snapshot* snapshot_;
};

}  // namespace aerl
