#include "report/table1.h"

#include <cstdio>
#include <string>

#include "envs/registry.h"
#include "report/number_text.h"
#include "report/order_stats.h"

namespace aerl {
namespace {

std::string format(const char* pattern, auto... values) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

// "30k", or every seed's steps with the flags of runs_table.
std::string final_steps(const ReportRow& row) {
  bool all_at_budget = true;
  for (const SeedResult& s : row.seeds) all_at_budget = all_at_budget && s.steps == row.budget;
  if (all_at_budget) return budget_text(row.budget);
  std::string text;
  for (const SeedResult& s : row.seeds) {
    text += (text.empty() ? "" : ", ") + format("s%llu ", static_cast<unsigned long long>(s.seed)) +
            budget_text(s.steps);
    if (s.steps < row.budget) text += " (unfinished)";
    if (s.steps > row.budget) text += " (past the budget)";
  }
  return text;
}

// The engine of a registered env id ("" for an id no longer registered).
std::string engine_of(const std::string& env_id) {
  const auto spec = registered_spec(env_id);
  return spec ? spec->engine : "";
}

std::string published_cell(const std::optional<PublishedScore>& s, const std::string& env_id,
                           const std::string& engine, const std::string& algo) {
  if (!s) return "–";
  std::string text = s->algo + format(" %g ± %g", s->mean, s->std);
  // The paper's AERL is AERL(DDPG); it gives AERL(TD3) for no classic task.
  if (algo == "aerl-td3" && s->algo == "AERL(DDPG)") text += " (the paper's AERL: AERL(DDPG))";
  text += s->budget ? " at " + budget_text(*s->budget) : ", budget not stated";
  // Beside a Bullet robot the paper's MuJoCo figure is another engine's; beside ours on MuJoCo it
  // is the same engine, on a task version the paper does not state.
  if (s->mujoco) text += engine == "mujoco" ? ", task version not stated" : ", MuJoCo engine";
  if (!s->mujoco && s->env != env_id && s->env.find("-v") != std::string::npos)
    text += " (" + s->env + ")";
  return text;
}

// Where the row's mean final evaluation falls against the paper's mean ± 2 std, compared
// unrounded: "within", "below" or "above" the interval, and the mean.
std::string paper_verdict(const ReportRow& row, const std::optional<PublishedScore>& s,
                          const std::string& engine) {
  if (!s) return "–";
  if (s->mujoco && engine != "mujoco") return "– (another engine)";
  const double lo = s->mean - 2.0 * s->std, hi = s->mean + 2.0 * s->std;
  const double m = row.final_eval.mean;
  const char* where = m < lo ? "below" : m > hi ? "above" : "within";
  // The mean to four figures, so that a verdict on a value that rounds into the interval shows why.
  return format("%s [%g, %g]: %.4g", where, lo, hi, m);
}

}  // namespace

IqmEstimate final_iqm(const ReportRow& row, const BootstrapSettings& settings) {
  std::vector<double> finals;
  for (const SeedResult& s : row.seeds) finals.push_back(s.final_eval);
  const SampleStatistic iqm = [](std::span<const double> v) { return interquartile_mean(v); };
  return {iqm(finals), bootstrap_interval(finals, iqm, settings)};
}

TextTable table1(const std::vector<ReportRow>& rows, const PublishedScores& published,
                 const BootstrapSettings& settings) {
  TextTable table{{"env", "algorithm", "budget", "seeds", "final evaluation at",
                   "final, mean ± std", format("final, IQM [%g%% CI]", 100.0 * settings.level),
                   "paper (Table 1)", "RL Baselines3 Zoo", "mean vs the paper's mean ± 2 std"}};
  for (const ReportRow& row : rows) {
    const IqmEstimate e = final_iqm(row, settings);
    const std::optional<PublishedScore> paper = published.paper(row.env, row.algo);
    const std::string engine = engine_of(row.env);
    table.rows.push_back(
        {row.env, row.label, budget_text(row.budget), std::to_string(row.seeds.size()),
         final_steps(row), mean_spread(row.final_eval.mean, row.final_eval.std, row.seeds.size()),
         row.seeds.size() < 2
             ? fixed(e.iqm) + " (one seed: no interval)"
             : fixed(e.iqm) + " [" + fixed(e.interval.lo) + ", " + fixed(e.interval.hi) + "]",
         published_cell(paper, row.env, engine, row.algo),
         published_cell(published.zoo(row.env, row.algo), row.env, engine, row.algo),
         paper_verdict(row, paper, engine)});
  }
  return table;
}

}  // namespace aerl
