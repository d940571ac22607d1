#pragma once
/// @file Reading runs for a report and grouping them: by environment, algorithm variant and
/// budget, with the final evaluation by seed and over seeds, what early termination saved and
/// how σ moved; and that table as text cells and as Markdown.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "algos/algorithm.h"
#include "core/stats.h"
#include "experiment/run_dir.h"
#include "report/text_table.h"

namespace aerl {

/// A step count as the tables write it: 30000 → "30k", 2000000 → "2M", 1150 → "1150".
std::string budget_text(long steps);

/// Every run under `paths`: each is a run directory or a directory of run directories (those
/// read in name order; one that has made no evaluation yet is left out, said on stderr). Throws
/// std::runtime_error naming a path that is neither, a run that cannot be read, or a directory
/// none of whose runs has evaluated; std::invalid_argument naming a run reached twice.
std::vector<RunRecord> collect_runs(const std::vector<std::filesystem::path>& paths);

/// σ over one run's generations.
struct SigmaPath {
  double first = 0.0, last = 0.0, min = 0.0,
         max = 0.0;      ///< σ of the first and last generation, and its range.
  long generations = 0;  ///< Generations recorded.
  long increases = 0;    ///< Of them, those adapted with `increase` true.
};

/// One seed of a report row.
struct SeedResult {
  std::uint64_t seed = 0;   ///< The run seed.
  double final_eval = 0.0;  ///< Its last evaluation's mean return.
  /// Steps of that evaluation: the budget, or below it for an unfinished run, or above it for a
  /// run made before runs stopped at their budget.
  long steps = 0;
  std::optional<SigmaPath> sigma;  ///< σ's path (AERL only).
};

/// The mean of a run's evaluations in the last quarter of `budget` (steps > 3/4 of it), or its
/// last evaluation if none is there (an unfinished run). `progress` must not be empty.
double late_evaluation(const std::vector<ProgressRow>& progress, long budget);

/// The runs of one environment, algorithm variant and budget.
struct ReportRow {
  std::string env;  ///< Environment id.
  /// The algorithm and, where runs of one env, algorithm and budget were configured differently,
  /// the keys whose values differ among them, e.g. "aerl-td3 (adaptive_sigma=false)".
  std::string label;
  std::string algo;               ///< The algorithm alone, e.g. "aerl-td3".
  long budget = 0;                ///< Step budget.
  std::vector<SeedResult> seeds;  ///< By seed, ascending.
  MeanStd final_eval;             ///< Over seeds (ddof 0).
  double best_eval_mean = 0.0;    ///< Mean over seeds of each run's best evaluation.
  /// Over seeds (ddof 0) of each run's late_evaluation: steadier than one final evaluation.
  MeanStd late_eval;
  double wall_s_mean = 0.0;  ///< Mean wall-clock seconds.
  /// Share of the population's steps early termination saved, summed over seeds (none for the
  /// RL baselines).
  std::optional<double> saved_fraction;
  /// The row's runs, by seed: they point into the vector given to group_runs, which must outlive
  /// the row.
  std::vector<const RunRecord*> runs;
};

/// The rows of `runs`, ordered by environment, label and budget; each row points to its runs in
/// `runs`. Throws std::invalid_argument naming two runs of one row with the same seed.
std::vector<ReportRow> group_runs(const std::vector<RunRecord>& runs);

/// Keeps, of the runs that are the same seed of the same variant, env and budget, the one whose
/// progress.csv was written last, and names each one dropped on stderr (`aerl report
/// --skip-duplicates`).
void skip_duplicate_seeds(std::vector<RunRecord>& runs);

/// The rows as a table: env, algorithm, budget, each seed's final evaluation (flagged when it is
/// not a number, or its steps are short of or past the budget), mean ± std, the last quarter's
/// mean ± std, best evaluation, wall-clock, population steps saved and each seed's σ path.
TextTable runs_table(const std::vector<ReportRow>& rows);

/// runs_table as Markdown.
std::string markdown_table(const std::vector<ReportRow>& rows);

}  // namespace aerl
