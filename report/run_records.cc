#include "report/run_records.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "report/number_text.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;

std::string format(const char* pattern, auto... values) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

std::optional<SigmaPath> sigma_path(const std::vector<GenerationRecord>& generations) {
  if (generations.empty()) return std::nullopt;
  SigmaPath p{generations.front().strength.sigma,      generations.back().strength.sigma,
              std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
              static_cast<long>(generations.size()),   0};
  for (const GenerationRecord& g : generations) {
    p.min = std::min(p.min, g.strength.sigma);
    p.max = std::max(p.max, g.strength.sigma);
    if (g.increase == true) ++p.increases;
  }
  return p;
}

// The label of every run: its algorithm and the config keys whose values differ among the runs
// of its env, algorithm and budget — the configuration tells variants apart, however they were
// asked for.
std::vector<std::string> variant_labels(const std::vector<RunRecord>& runs) {
  std::map<std::tuple<std::string, std::string, long>, std::vector<std::size_t>> same_task;
  for (std::size_t i = 0; i < runs.size(); ++i)
    same_task[{runs[i].env, runs[i].algo, runs[i].budget}].push_back(i);
  std::vector<std::string> labels(runs.size());
  for (const auto& [key, members] : same_task) {
    std::vector<std::string> differing;
    for (std::size_t a : members) {
      for (const auto& [name, value] : runs[a].config.items()) {
        if (std::find(differing.begin(), differing.end(), name) != differing.end()) continue;
        for (std::size_t b : members) {
          if (runs[b].config.value(name, nlohmann::json()) != value) {
            differing.push_back(name);
            break;
          }
        }
      }
    }
    for (std::size_t i : members) {
      std::string diff;
      for (const std::string& name : differing) {
        const nlohmann::json v = runs[i].config.value(name, nlohmann::json());
        const std::string text = v.is_null()           ? "unrecorded"
                                 : v.is_number_float() ? format("%g", v.get<double>())
                                                       : v.dump();
        diff += (diff.empty() ? "" : ", ") + name + "=" + text;
      }
      labels[i] = runs[i].algo + (diff.empty() ? "" : " (" + diff + ")");
    }
  }
  return labels;
}

ReportRow make_row(const std::vector<const RunRecord*>& members) {
  const RunRecord& first = *members.front();
  ReportRow row{.env = first.env, .algo = first.algo, .budget = first.budget, .runs = members};
  std::vector<double> finals, lates, bests, walls;
  StepAccount steps;
  for (const RunRecord* r : members) {
    double best = -std::numeric_limits<double>::infinity();
    for (const ProgressRow& p : r->progress) best = std::max(best, p.eval_mean);
    const ProgressRow& last = r->progress.back();
    row.seeds.push_back({r->seed, last.eval_mean, last.steps, sigma_path(r->generations)});
    finals.push_back(last.eval_mean);
    lates.push_back(late_evaluation(r->progress, first.budget));
    bests.push_back(best);
    walls.push_back(last.wall_s);
    steps += r->steps;
  }
  row.final_eval = mean_std(finals);
  row.late_eval = mean_std(lates);
  row.best_eval_mean = mean_std(bests).mean;
  row.wall_s_mean = mean_std(walls).mean;
  if (first.population) row.saved_fraction = steps.saved_fraction();
  return row;
}

}  // namespace

double late_evaluation(const std::vector<ProgressRow>& progress, long budget) {
  double sum = 0.0;
  long count = 0;
  for (const ProgressRow& p : progress) {
    if (4 * p.steps > 3 * budget) {
      sum += p.eval_mean;
      ++count;
    }
  }
  return count == 0 ? progress.back().eval_mean : sum / static_cast<double>(count);
}

std::string budget_text(long steps) {
  if (steps == 0) return "0";
  if (steps % 1'000'000 == 0) return std::to_string(steps / 1'000'000) + "M";
  if (steps % 1000 == 0) return std::to_string(steps / 1000) + "k";
  return std::to_string(steps);
}

std::vector<RunRecord> collect_runs(const std::vector<fs::path>& paths) {
  std::vector<RunRecord> runs;
  std::vector<fs::path> seen;  // the canonical path of each run read
  auto add = [&](const fs::path& dir) {
    const fs::path canonical = fs::weakly_canonical(dir);
    const auto same = std::find(seen.begin(), seen.end(), canonical);
    if (same != seen.end()) {
      throw std::invalid_argument("run '" + dir.string() + "' is given twice (also as '" +
                                  runs[same - seen.begin()].dir.string() +
                                  "'); a report counts each run once");
    }
    seen.push_back(canonical);
    runs.push_back(read_run(dir));
  };
  for (const fs::path& p : paths) {
    if (holds_run(p)) {
      add(p);
      continue;
    }
    if (!fs::is_directory(p))
      throw std::runtime_error("'" + p.string() +
                               "' is neither a run directory nor a directory of runs");
    std::vector<fs::path> dirs;
    long unevaluated = 0;
    // Runs directly inside, and one level further inside a directory that is no run (the
    // entries of an `aerl compare`, runs/compare-*/<entry>/).
    std::vector<fs::path> candidates;
    for (const auto& entry : fs::directory_iterator(p)) {
      if (!entry.is_directory()) continue;
      if (holds_run(entry.path())) {
        candidates.push_back(entry.path());
        continue;
      }
      for (const auto& inner : fs::directory_iterator(entry.path())) {
        if (inner.is_directory() && holds_run(inner.path())) candidates.push_back(inner.path());
      }
    }
    for (const fs::path& dir : candidates) {
      if (has_evaluation(dir)) {
        dirs.push_back(dir);
      } else {
        std::fprintf(stderr, "report: '%s' left out: no evaluation yet\n", dir.c_str());
        ++unevaluated;
      }
    }
    if (dirs.empty() && unevaluated > 0) {
      throw std::runtime_error("'" + p.string() + "' holds no run with an evaluation yet (" +
                               std::to_string(unevaluated) + " without)");
    }
    if (dirs.empty())
      throw std::runtime_error("'" + p.string() + "' holds no run (no */progress.csv)");
    std::sort(dirs.begin(), dirs.end());
    for (const fs::path& d : dirs) add(d);
  }
  return runs;
}

void skip_duplicate_seeds(std::vector<RunRecord>& runs) {
  const std::vector<std::string> labels = variant_labels(runs);
  const auto written = [](const RunRecord& r) {
    return fs::last_write_time(r.dir / "progress.csv");
  };
  // For each (env, label, budget, seed): the newest run's index.
  std::map<std::tuple<std::string, std::string, long, std::uint64_t>, std::size_t> newest;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto key = std::make_tuple(runs[i].env, labels[i], runs[i].budget, runs[i].seed);
    const auto [at, inserted] = newest.emplace(key, i);
    if (!inserted && written(runs[i]) > written(runs[at->second])) at->second = i;
  }
  std::vector<RunRecord> kept;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto key = std::make_tuple(runs[i].env, labels[i], runs[i].budget, runs[i].seed);
    const std::size_t keeper = newest.at(key);
    if (keeper == i) {
      kept.push_back(std::move(runs[i]));
    } else {
      std::fprintf(stderr, "report: '%s' skipped: seed %llu of %s on %s, as the newer '%s'\n",
                   runs[i].dir.c_str(), static_cast<unsigned long long>(runs[i].seed),
                   labels[i].c_str(), runs[i].env.c_str(), runs[keeper].dir.c_str());
    }
  }
  runs = std::move(kept);
}

std::vector<ReportRow> group_runs(const std::vector<RunRecord>& runs) {
  const std::vector<std::string> labels = variant_labels(runs);
  std::map<std::tuple<std::string, std::string, long>, std::vector<const RunRecord*>> groups;
  for (std::size_t i = 0; i < runs.size(); ++i)
    groups[{runs[i].env, labels[i], runs[i].budget}].push_back(&runs[i]);
  std::vector<ReportRow> rows;
  for (auto& [key, members] : groups) {
    std::stable_sort(members.begin(), members.end(),
                     [](auto* a, auto* b) { return a->seed < b->seed; });
    const auto twin = std::adjacent_find(members.begin(), members.end(),
                                         [](auto* a, auto* b) { return a->seed == b->seed; });
    if (twin != members.end()) {
      throw std::invalid_argument(
          "runs '" + (*twin)->dir.string() + "' and '" + (*(twin + 1))->dir.string() +
          "' are both seed " + std::to_string((*twin)->seed) + " of " + std::get<1>(key) + " on " +
          std::get<0>(key) + " at " + budget_text(std::get<2>(key)) +
          "; a report counts each seed once (pass --skip-duplicates to keep the newer of each)");
    }
    rows.push_back(make_row(members));
    rows.back().label = std::get<1>(key);
  }
  return rows;
}

TextTable runs_table(const std::vector<ReportRow>& rows) {
  TextTable table{{"env", "algorithm", "budget", "final evaluation by seed",
                   "mean ± std over seeds", "last quarter's evaluations, mean ± std over seeds",
                   "best evaluation, mean", "wall s, mean", "population steps saved",
                   "σ by seed: first → last [min, max], generations (increases)"}};
  for (const ReportRow& row : rows) {
    std::string by_seed, sigma;
    for (const SeedResult& s : row.seeds) {
      by_seed +=
          format("%ss%llu ", by_seed.empty() ? "" : ", ", static_cast<unsigned long long>(s.seed)) +
          fixed(s.final_eval);
      if (!std::isfinite(s.final_eval)) by_seed += " (not a number: the run's score is unusable)";
      if (s.steps < row.budget) by_seed += " (at " + budget_text(s.steps) + ", unfinished)";
      if (s.steps > row.budget) by_seed += " (at " + budget_text(s.steps) + ", past the budget)";
      if (s.sigma) {
        const SigmaPath& p = *s.sigma;
        sigma += format("%ss%llu %.3g → %.3g [%.3g, %.3g], %ld (%ld)", sigma.empty() ? "" : "; ",
                        static_cast<unsigned long long>(s.seed), p.first, p.last, p.min, p.max,
                        p.generations, p.increases);
      }
    }
    table.rows.push_back({row.env, row.label, budget_text(row.budget), by_seed,
                          mean_spread(row.final_eval.mean, row.final_eval.std, row.seeds.size()),
                          mean_spread(row.late_eval.mean, row.late_eval.std, row.seeds.size()),
                          fixed(row.best_eval_mean), fixed(row.wall_s_mean, 0),
                          row.saved_fraction ? format("%.1f%%", 100.0 * *row.saved_fraction) : "–",
                          sigma.empty() ? "–" : sigma});
  }
  return table;
}

std::string markdown_table(const std::vector<ReportRow>& rows) {
  return markdown(runs_table(rows));
}

}  // namespace aerl
