#pragma once
/// @file The one owner of a run directory's files: their names, columns, writers and readers.
///
/// A run directory holds config.json (what was run, on what build), progress.csv (one row per
/// evaluation: the Trainer's columns, then the algorithm's), sigma.csv (one row per EA
/// generation, for algorithms with a population), last.ckpt and best.ckpt (the evaluated actor).
/// Every file is written atomically, so an interrupted run leaves only complete files.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algos/algorithm.h"
#include "core/mlp.h"
#include "core/run_log.h"

namespace aerl {

/// The Trainer's columns of a progress.csv row, before the algorithm's own.
struct ProgressRow {
  long steps = 0;          ///< Environment steps taken.
  long episodes = 0;       ///< Training episodes finished.
  double wall_s = 0.0;     ///< Wall-clock seconds since the run started.
  double fps = 0.0;        ///< steps / wall_s.
  double eval_mean = 0.0;  ///< Mean return of the evaluation.
  double eval_std = 0.0;   ///< Its population standard deviation.
};

/// A run directory being written.
class RunDir {
 public:
  /// Opens `dir` (created if needed) for a new run. Throws std::invalid_argument when it already
  /// holds a run (a progress.csv) unless `force`, std::runtime_error when it cannot be created.
  RunDir(std::filesystem::path dir, bool force);

  /// The directory.
  [[nodiscard]] const std::filesystem::path& path() const { return log_.dir(); }
  /// Writes config.json.
  void write_config(const nlohmann::ordered_json& config) const;
  /// Starts progress.csv with the Trainer's columns followed by `algorithm_columns`.
  void start_progress(const std::vector<std::string>& algorithm_columns);
  /// Appends one evaluation row: the Trainer's values, then the algorithm's.
  void append_progress(const ProgressRow& row, const std::vector<double>& algorithm_values);
  /// Starts sigma.csv (header only until generations come).
  void start_generations();
  /// Appends one row of sigma.csv per generation.
  void append_generations(const std::vector<GenerationRecord>& generations);
  /// Writes last.ckpt, and best.ckpt too when `best`, recording `env_id`.
  void save_checkpoints(const Mlp& actor, const std::string& env_id, bool best) const;

 private:
  RunLog log_;
  std::optional<RunLog::Table> progress_, generations_;
};

/// True when `dir` holds a run (its progress.csv).
bool holds_run(const std::filesystem::path& dir);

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
  bool population = false;                   ///< Whether the algorithm has a population.
  std::vector<GenerationRecord> generations;  ///< sigma.csv's rows that carry a σ (none for ERL).
};

/// Reads the run in `dir`. Throws std::runtime_error naming the file (and line) when a file is
/// missing, malformed or holds no evaluation yet.
RunRecord read_run(const std::filesystem::path& dir);

}  // namespace aerl
