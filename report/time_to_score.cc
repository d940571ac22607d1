#include "report/time_to_score.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/stats.h"
#include "envs/registry.h"
#include "report/number_text.h"

namespace aerl {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// A target score as the table prints it: whole numbers without decimals.
std::string score_text(double score) {
  return score == std::round(score) ? fixed(score, 0) : fixed(score, 1);
}

// Seconds with a decimal below 100, whole above.
std::string seconds_text(double s) { return fixed(s, s < 100.0 ? 1 : 0); }

}  // namespace

std::map<std::string, ScoreTarget> score_targets(const std::vector<ReportRow>& rows,
                                                 const PublishedScores& published,
                                                 const TargetOverrides& overrides) {
  std::map<std::string, ScoreTarget> targets;
  for (const auto& [env, score] : overrides) {
    const bool has_row =
        std::any_of(rows.begin(), rows.end(), [&](const ReportRow& r) { return r.env == env; });
    if (!has_row)
      throw std::invalid_argument("--target names '" + env + "', which no run of the report ran");
    targets[env] = {score, "--target"};
  }
  for (const ReportRow& row : rows) {
    if (targets.contains(row.env)) continue;
    if (const auto spec = registered_spec(row.env); spec && spec->reward_threshold) {
      targets[row.env] = {*spec->reward_threshold, "the env's reward threshold"};
    } else if (const auto td3 = published.paper(row.env, "td3")) {
      targets[row.env] = {td3->mean - 2.0 * td3->std, "the paper's TD3 " + score_text(td3->mean) +
                                                          " − 2 × " + score_text(td3->std)};
    }
  }
  return targets;
}

std::optional<ScoreReach> first_reach(const RunRecord& run, double score) {
  for (std::size_t i = 0; i < run.progress.size(); ++i) {
    if (run.progress[i].eval_mean >= score) {
      return ScoreReach{.steps = run.progress[i].steps,
                        .wall_s = run.progress[i].wall_s,
                        .pop_steps_saved = run.accounts[i].pop_steps_saved};
    }
  }
  return std::nullopt;
}

double median_with_never(std::vector<double> values) {
  if (values.empty()) return kNever;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  // +∞ plus a finite value is +∞: an even count needs both middle values reached.
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}

TextTable time_to_score(const std::vector<ReportRow>& rows,
                        const std::map<std::string, ScoreTarget>& targets) {
  TextTable table{{"env", "target", "algorithm", "budget", "seeds reaching it",
                   "steps and wall-clock to it, by seed", "steps, median", "wall-clock s, median",
                   "population steps saved by then, mean"}};
  for (const ReportRow& row : rows) {
    const auto target = targets.find(row.env);
    if (target == targets.end()) continue;
    std::string by_seed;
    std::vector<double> steps, walls, saved;  // saved: of the seeds that reached it
    for (const RunRecord* run : row.runs) {
      const std::optional<ScoreReach> reach = first_reach(*run, target->second.score);
      by_seed += (by_seed.empty() ? "s" : ", s") + std::to_string(run->seed) + " ";
      by_seed += reach ? budget_text(reach->steps) + " in " + seconds_text(reach->wall_s) + " s"
                       : "not by " + budget_text(run->progress.back().steps);
      steps.push_back(reach ? static_cast<double>(reach->steps) : kNever);
      walls.push_back(reach ? reach->wall_s : kNever);
      if (reach) saved.push_back(static_cast<double>(reach->pop_steps_saved));
    }
    const auto median = [](const std::vector<double>& v, auto text) -> std::string {
      const double m = median_with_never(v);
      return std::isinf(m) ? "not reached" : text(m);
    };
    std::string saved_text = "–";
    if (row.saved_fraction && !saved.empty())
      saved_text = budget_text(std::lround(mean_std(saved).mean));
    table.rows.push_back(
        {row.env, score_text(target->second.score) + " (" + target->second.source + ")", row.label,
         budget_text(row.budget),
         std::to_string(saved.size()) + " of " + std::to_string(row.runs.size()), by_seed,
         median(steps, [](double m) { return budget_text(std::lround(m)); }),
         median(walls, seconds_text), saved_text});
  }
  return table;
}

std::string time_to_score_note() {
  return "Each seed's first evaluation at or above the target: its environment steps (every "
         "individual's counted) and wall-clock seconds. A median counts a seed that never reached "
         "the target as never, so it is \"not reached\" unless more than half of the seeds "
         "reached it. Population steps saved: what early termination had saved by that "
         "evaluation, mean over the seeds that reached it.";
}

}  // namespace aerl
