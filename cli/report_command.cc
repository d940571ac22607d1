// `aerl report`: tabulates finished runs — the final evaluation per seed and over seeds, what
// early termination saved and how σ moved — grouped by environment, algorithm and budget, as a
// Markdown table.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "cli/commands.h"
#include "core/rollout.h"
#include "core/run_log.h"

namespace aerl::cli {
namespace {

namespace fs = std::filesystem;

/// σ over one run's generations (sigma.csv of AERL).
struct SigmaPath {
  double first = 0.0, last = 0.0, min = 0.0, max = 0.0;
  long generations = 0, increases = 0;
};

/// What the report needs of one run directory.
struct RunRecord {
  std::string env, algo;
  std::string label;       ///< The algorithm and what tells its configuration from the others'.
  nlohmann::json config;   ///< The resolved configuration.
  long budget = 0;
  long seed = 0;
  long steps = 0;  ///< Steps of the last row: below the budget for a run still going or stopped.
  double final_mean = 0.0, best_mean = 0.0, wall_s = 0.0;
  long pop_steps = 0, pop_steps_saved = 0;
  bool evolutionary = false;
  std::optional<SigmaPath> sigma;
};

// The last row's value of `column`, or NaN when the table has no such column.
double last_value(const CsvTable& t, const std::string& column) {
  const int c = t.column(column);
  return c < 0 ? std::nan("") : t.rows.back()[c];
}

std::optional<SigmaPath> read_sigma(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  const CsvTable t = read_csv_table(path);
  const int s = t.column("sigma"), inc = t.column("increase");
  if (s < 0 || t.rows.empty() || std::isnan(t.rows.front()[s])) return std::nullopt;  // ERL logs no σ
  SigmaPath p{t.rows.front()[s], t.rows.back()[s], std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(), static_cast<long>(t.rows.size()), 0};
  for (const auto& row : t.rows) {
    p.min = std::min(p.min, row[s]);
    p.max = std::max(p.max, row[s]);
    if (inc >= 0 && row[inc] == 1.0) ++p.increases;
  }
  return p;
}

RunRecord read_run(const fs::path& dir) {
  std::ifstream in(dir / "config.json");
  if (!in) throw std::runtime_error("cannot read '" + (dir / "config.json").string() + "'");
  nlohmann::json config;
  try {
    config = nlohmann::json::parse(in);
    RunRecord r;
    r.env = config.at("env").get<std::string>();
    r.algo = config.at("algo").get<std::string>();
    r.config = config.at("config");
    r.seed = config.at("seed").get<long>();
    r.budget = config.at("config").at("steps").get<long>();
    const CsvTable progress = read_csv_table(dir / "progress.csv");
    if (progress.rows.empty()) throw std::runtime_error("'" + (dir / "progress.csv").string() + "' has no evaluation yet");
    const int e = progress.column("eval_mean");
    if (e < 0) throw std::runtime_error("'" + (dir / "progress.csv").string() + "' has no eval_mean column");
    r.steps = static_cast<long>(last_value(progress, "steps"));
    r.final_mean = last_value(progress, "eval_mean");
    r.wall_s = last_value(progress, "wall_s");
    r.best_mean = -std::numeric_limits<double>::infinity();
    for (const auto& row : progress.rows) r.best_mean = std::max(r.best_mean, row[e]);
    r.evolutionary = progress.column("pop_steps") >= 0;
    if (r.evolutionary) {
      r.pop_steps = static_cast<long>(last_value(progress, "pop_steps"));
      r.pop_steps_saved = static_cast<long>(last_value(progress, "pop_steps_saved"));
    }
    r.sigma = read_sigma(dir / "sigma.csv");
    return r;
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error("'" + (dir / "config.json").string() + "': " + error.what());
  }
}

// Each argument is a run directory or a directory of run directories.
std::vector<RunRecord> collect(const std::vector<std::string>& paths) {
  std::vector<RunRecord> runs;
  for (const std::string& p : paths) {
    if (fs::exists(fs::path(p) / "progress.csv")) {
      runs.push_back(read_run(p));
      continue;
    }
    if (!fs::is_directory(p)) throw std::runtime_error("'" + p + "' is neither a run directory nor a directory of runs");
    std::vector<fs::path> dirs;
    for (const auto& entry : fs::directory_iterator(p)) {
      if (entry.is_directory() && fs::exists(entry.path() / "progress.csv")) dirs.push_back(entry.path());
    }
    if (dirs.empty()) throw std::runtime_error("'" + p + "' holds no run (no */progress.csv)");
    std::sort(dirs.begin(), dirs.end());
    for (const fs::path& d : dirs) runs.push_back(read_run(d));
  }
  return runs;
}

std::string budget_text(long steps) {
  if (steps == 0) return "0";
  if (steps % 1'000'000 == 0) return std::to_string(steps / 1'000'000) + "M";
  if (steps % 1000 == 0) return std::to_string(steps / 1000) + "k";
  return std::to_string(steps);
}

std::string format(const char* pattern, auto... values) {
  char text[128];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

// Labels each run with its algorithm and, where runs of one env, algorithm and budget were
// configured differently, the keys whose values differ among them (e.g. "aerl-td3
// (adaptive_sigma=false, sigma_init=0.5)"): the configuration tells variants apart, however
// they were asked for.
void label_variants(std::vector<RunRecord>& runs) {
  std::map<std::tuple<std::string, std::string, long>, std::vector<RunRecord*>> same_task;
  for (RunRecord& r : runs) same_task[{r.env, r.algo, r.budget}].push_back(&r);
  for (auto& [key, members] : same_task) {
    std::vector<std::string> differing;
    for (const RunRecord* a : members) {
      for (const auto& [name, value] : a->config.items()) {
        if (std::find(differing.begin(), differing.end(), name) != differing.end()) continue;
        for (const RunRecord* b : members) {
          if (b->config.value(name, nlohmann::json()) != value) {
            differing.push_back(name);
            break;
          }
        }
      }
    }
    for (RunRecord* r : members) {
      r->label = r->algo;
      std::string diff;
      for (const std::string& name : differing) {
        const nlohmann::json v = r->config.value(name, nlohmann::json());
        const std::string text = v.is_null() ? "unrecorded" : v.is_number_float() ? format("%g", v.get<double>()) : v.dump();
        diff += (diff.empty() ? "" : ", ") + name + "=" + text;
      }
      if (!diff.empty()) r->label += " (" + diff + ")";
    }
  }
}

void print_report(std::vector<RunRecord> runs) {
  label_variants(runs);
  std::map<std::tuple<std::string, std::string, long>, std::vector<const RunRecord*>> groups;
  for (const RunRecord& r : runs) groups[{r.env, r.label, r.budget}].push_back(&r);
  std::printf("| env | algorithm | budget | final evaluation by seed | mean ± std over seeds | best evaluation, mean | "
              "wall s, mean | population steps saved | σ by seed: first → last [min, max], generations (increases) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (auto& [key, members] : groups) {
    std::sort(members.begin(), members.end(), [](auto* a, auto* b) { return a->seed < b->seed; });
    std::vector<double> finals, bests, walls;
    std::string by_seed, sigma;
    double pop = 0, saved = 0;
    for (const RunRecord* r : members) {
      finals.push_back(r->final_mean);
      bests.push_back(r->best_mean);
      walls.push_back(r->wall_s);
      by_seed += format("%ss%ld %.1f", by_seed.empty() ? "" : ", ", r->seed, r->final_mean);
      if (r->steps < r->budget) by_seed += " (at " + budget_text(r->steps) + ", unfinished)";
      pop += static_cast<double>(r->pop_steps);
      saved += static_cast<double>(r->pop_steps_saved);
      if (r->sigma) {
        const SigmaPath& s = *r->sigma;
        sigma += format("%ss%ld %.3g → %.3g [%.3g, %.3g], %ld (%ld)", sigma.empty() ? "" : "; ", r->seed, s.first, s.last,
                        s.min, s.max, s.generations, s.increases);
      }
    }
    const MeanStd f = mean_std(finals);
    const std::string saved_text =
        members.front()->evolutionary ? format("%.1f%%", pop + saved > 0 ? 100.0 * saved / (pop + saved) : 0.0) : "–";
    std::printf("| %s | %s | %s | %s | %.1f ± %.1f | %.1f | %.0f | %s | %s |\n", std::get<0>(key).c_str(),
                std::get<1>(key).c_str(), budget_text(std::get<2>(key)).c_str(), by_seed.c_str(), f.mean, f.std,
                mean_std(bests).mean, mean_std(walls).mean, saved_text.c_str(), sigma.empty() ? "–" : sigma.c_str());
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand(
      "report", "Tabulate runs (Markdown): final evaluation by seed and over seeds, steps saved, σ's path");
  cmd->add_option("runs", *paths, "Run directories, or directories holding run directories")->required();
  cmd->footer(
      "Runs are grouped by environment, algorithm, configuration and budget; runs of one algorithm configured\n"
      "differently are labelled with the keys whose values differ among them. The final evaluation is\n"
      "progress.csv's last row (5 episodes without noise), marked when that row is short of the budget;\n"
      "± is the population std over seeds; population steps saved is the share early termination saved\n"
      "of what the population's evaluations would have taken.");
  cmd->callback([paths] { print_report(collect(*paths)); });
}

}  // namespace aerl::cli
