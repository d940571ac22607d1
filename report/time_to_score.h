#pragma once
/// @file Time to a score: for each environment a target score, and for each row the environment
/// steps and wall-clock seconds its seeds needed to first reach it, with the population steps
/// early termination had saved by then (the reproduction's headline: who gets there first).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "report/published_scores.h"
#include "report/run_records.h"
#include "report/text_table.h"

namespace aerl {

/// The score an environment's runs are timed to, and where it comes from.
struct ScoreTarget {
  double score = 0.0;  ///< The evaluation return to reach.
  std::string source;  ///< Its origin as the table states it, e.g. "the env's reward threshold".
};

/// Targets given by hand (`aerl report --target ENV=SCORE`), by environment id.
using TargetOverrides = std::map<std::string, double>;

/// The target of each environment of `rows`: its override, else the env's reward threshold
/// (Gymnasium's `reward_threshold`), else the paper's TD3 mean − 2 std, else none (the env is
/// left out). Throws std::invalid_argument naming an override whose env has no row.
std::map<std::string, ScoreTarget> score_targets(const std::vector<ReportRow>& rows,
                                                 const PublishedScores& published,
                                                 const TargetOverrides& overrides = {});

/// Where a run first reached a score.
struct ScoreReach {
  long steps = 0;            ///< Environment steps at that evaluation (every individual's).
  double wall_s = 0.0;       ///< Wall-clock seconds at it.
  long pop_steps_saved = 0;  ///< Population steps early termination had saved by then.
};

/// The first evaluation of `run` whose mean return is at least `score`; none if none is.
std::optional<ScoreReach> first_reach(const RunRecord& run, double score);

/// The median over a row's seeds of a value, a seed that never reached the score counting as
/// never (+∞): +∞ unless more than half of the seeds reached it.
double median_with_never(std::vector<double> values);

/// The table: per row of an environment with a target, the target and its source, how many
/// seeds reached it, each seed's steps and wall-clock seconds to it, their medians over seeds
/// (median_with_never; "not reached" when +∞), and the mean over the seeds that reached it of
/// the population steps saved by then ("–" without a population).
TextTable time_to_score(const std::vector<ReportRow>& rows,
                        const std::map<std::string, ScoreTarget>& targets);

/// The sentences that go under the table on a report's pages: how its cells are read.
std::string time_to_score_note();

}  // namespace aerl
