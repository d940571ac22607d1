#pragma once
/// @file The one owner of a run directory's files: their names, columns, writers and readers.
///
/// A run directory holds config.json (what was run, on what build), progress.csv (one row per
/// evaluation: the TrainingLoop's columns, then the algorithm's), sigma.csv (one row per EA
/// generation, for algorithms with a population), last.ckpt and best.ckpt (the evaluated actor),
/// state.json (the run's state: running, finished, interrupted or failed), snapshot/ (see
/// run/snapshot.h) and .lock (held by the process running it). Every file is written atomically,
/// so an interrupted run leaves only complete files.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algos/algorithm.h"
#include "core/mlp.h"
#include "core/run_log.h"
#include "experiment/run_lock.h"

namespace aerl {

/// The TrainingLoop's columns of a progress.csv row, before the algorithm's own.
struct ProgressRow {
  long steps = 0;          ///< Environment steps taken.
  long episodes = 0;       ///< Training episodes finished.
  double wall_s = 0.0;     ///< Wall-clock seconds since the run started.
  double fps = 0.0;        ///< steps / wall_s.
  double eval_mean = 0.0;  ///< Mean return of the evaluation.
  double eval_std = 0.0;   ///< Its population standard deviation.
};

/// Where a run is in its life.
enum class RunState {
  running,      ///< A process runs it (or was killed while running it: then no one holds the lock).
  finished,     ///< Its budget is spent; its files are final.
  interrupted,  ///< Stopped by a signal; it resumes from its snapshot.
  failed,       ///< Ended by an error, recorded as the state's reason.
};

/// The name of a state as state.json writes it ("running", ...).
std::string to_string(RunState state);

/// A run directory being written, locked by this process while the object lives.
class RunDir {
 public:
  /// How to open a directory.
  enum class Mode {
    create,  ///< For a new run.
    resume,  ///< For the run it holds, to go on with it.
  };
  /// Opens `dir` (created if needed) for a new run, or for the run it holds. A new run is
  /// refused (std::invalid_argument) where a run or any of a run's files are unless `force`,
  /// which deletes them first (other files are left); resuming is refused where there is no run.
  /// Either is refused when another process holds the directory. Throws std::runtime_error when
  /// it cannot be created.
  RunDir(std::filesystem::path dir, Mode mode, bool force = false);
  /// A new run in `dir`, as RunDir(dir, Mode::create, force).
  RunDir(std::filesystem::path dir, bool force) : RunDir(std::move(dir), Mode::create, force) {}

  /// The directory.
  [[nodiscard]] const std::filesystem::path& path() const { return log_.dir(); }
  /// Writes config.json.
  void write_config(const nlohmann::ordered_json& config) const;
  /// Records the run's state in state.json, with `reason` (why it failed).
  void set_state(RunState state, const std::string& reason = "") const;
  /// Starts progress.csv with the TrainingLoop's columns followed by `algorithm_columns`.
  void start_progress(const std::vector<std::string>& algorithm_columns);
  /// Goes on with progress.csv after its first `rows` rows (dropping any written after them).
  void resume_progress(const std::vector<std::string>& algorithm_columns, std::size_t rows);
  /// Rows of progress.csv.
  [[nodiscard]] std::size_t progress_rows() const { return progress_ ? progress_->rows() : 0; }
  /// Appends one evaluation row: the TrainingLoop's values, then the algorithm's.
  void append_progress(const ProgressRow& row, const std::vector<double>& algorithm_values);
  /// Starts sigma.csv (header only until generations come).
  void start_generations();
  /// Goes on with sigma.csv after its first `rows` rows.
  void resume_generations(std::size_t rows);
  /// Rows of sigma.csv.
  [[nodiscard]] std::size_t generation_rows() const {
    return generations_ ? generations_->rows() : 0;
  }
  /// Appends one row of sigma.csv per generation.
  void append_generations(const std::vector<GenerationRecord>& generations);
  /// Writes last.ckpt, and best.ckpt too when `best`, recording `env_id` and the observation
  /// transform `normalizer` (none: null).
  void save_checkpoints(const Mlp& actor, const std::string& env_id, bool best,
                        const ObservationNormalizer* normalizer = nullptr) const;

 private:
  RunLog log_;
  mutable RunLock lock_;
  std::optional<RunLog::Table> progress_, generations_;
};

/// True when `dir` holds a run (its progress.csv).
bool holds_run(const std::filesystem::path& dir);

/// True when `dir`'s progress.csv has a row: the run has made its first evaluation.
bool has_evaluation(const std::filesystem::path& dir);

/// A run's state as its state.json records it.
struct RunStatus {
  RunState state = RunState::running;  ///< The recorded state.
  std::string reason;                  ///< Why it failed (empty otherwise).
  bool locked = false;                 ///< Whether a process holds the directory now.
};

/// The state of the run in `dir`; none when it holds no state.json (no run, or a run older
/// than state files).
std::optional<RunStatus> read_status(const std::filesystem::path& dir);

/// One run read back.
struct RunRecord {
  std::filesystem::path dir;          ///< Where it is.
  std::string algo, env;              ///< What ran.
  std::uint64_t seed = 0;             ///< With which seed.
  long budget = 0;                    ///< Its step budget (the resolved `steps`).
  nlohmann::json config;              ///< Every resolved config field.
  std::vector<ProgressRow> progress;  ///< One row per evaluation, at least one.
  /// The step account of the last row (RL baselines: only rl_steps is known, the rest 0).
  StepAccount steps;
  /// The step account at each row of `progress`, as `steps` is for the last.
  std::vector<StepAccount> accounts;
  bool population = false;                    ///< Whether the algorithm has a population.
  std::vector<GenerationRecord> generations;  ///< sigma.csv's rows that carry a σ (none for ERL).
};

/// Reads the run in `dir`. Throws std::runtime_error naming the file (and line) when a file is
/// missing, malformed or holds no evaluation yet.
RunRecord read_run(const std::filesystem::path& dir);

}  // namespace aerl
