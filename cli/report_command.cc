// `aerl report`: tabulates runs — the final evaluation per seed and over seeds, what early
// termination saved and how σ moved — grouped by environment, algorithm and budget, as a
// Markdown table; with --out, writes the whole report (Table 1 beside the paper, figures, HTML).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/data_dir.h"
#include "report/bootstrap.h"
#include "report/report_dir.h"
#include "report/run_records.h"

namespace aerl::cli {
namespace {

/// The options of one `aerl report` call.
struct ReportCommand {
  std::vector<std::filesystem::path> paths;
  std::filesystem::path out;
  std::vector<std::string> targets;  // ENV=SCORE
  bool no_plots = false;
  bool skip_duplicates = false;
};

// The --target values by env; throws std::invalid_argument for one that is not ENV=SCORE with a
// finite SCORE, or an env given twice.
TargetOverrides parse_targets(const std::vector<std::string>& values) {
  TargetOverrides targets;
  for (const std::string& v : values) {
    const std::size_t eq = v.rfind('=');
    double score = 0.0;
    const char* end = v.data() + v.size();
    const bool ok = eq != std::string::npos && eq > 0 && eq + 1 < v.size() &&
                    std::from_chars(v.data() + eq + 1, end, score).ptr == end &&
                    std::isfinite(score);
    if (!ok)
      throw std::invalid_argument("--target wants ENV=SCORE (e.g. Pendulum-v1=-200), got '" + v +
                                  "'");
    if (!targets.emplace(v.substr(0, eq), score).second)
      throw std::invalid_argument("--target gives '" + v.substr(0, eq) + "' twice");
  }
  return targets;
}

void run(const ReportCommand& c) {
  std::vector<RunRecord> runs = collect_runs(c.paths);
  if (c.skip_duplicates) skip_duplicate_seeds(runs);
  if (c.out.empty()) {
    std::fputs(markdown_table(group_runs(runs)).c_str(), stdout);
    return;
  }
  std::vector<std::string> sources;
  for (const auto& p : c.paths) sources.push_back(p.string());
  const ReportFiles files = write_report(runs, sources, c.out,
                                         {.plots = !c.no_plots,
                                          .bootstrap = {},
                                          .reference_dir = data_path("reference"),
                                          .targets = parse_targets(c.targets)});
  std::fputs(files.tables.c_str(), stdout);
  const std::string figures = c.no_plots ? "figures not drawn: --no-plots"
                                         : std::to_string(files.images.size()) + " figures";
  std::printf("\nreport: %s (%s; tables also in %s)\n", files.index.string().c_str(),
              figures.c_str(), files.markdown.string().c_str());
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto c = std::make_shared<ReportCommand>();
  auto* cmd = app.add_subcommand("report",
                                 "Tabulate runs (Markdown); with --out, write a report: Table 1 "
                                 "beside the paper, learning curves, σ, steps");
  cmd->add_option("runs", c->paths,
                  "Run directories, or directories holding run directories (or, one level down, "
                  "directories of them, as `aerl compare` writes)")
      ->required();
  cmd->add_option(
      "--out", c->out,
      "Write the report into this directory: index.html, report.md, data/figures.json, PNGs");
  cmd->add_flag("--skip-duplicates", c->skip_duplicates,
                "Of several runs of the same seed, variant, env and budget, keep the newest (each "
                "skipped one is named); without it such runs are refused");
  cmd->add_option("--target", c->targets,
                  "With --out: time each run to this score on ENV (ENV=SCORE, repeatable) instead "
                  "of the env's reward threshold or the paper's TD3 mean − 2 std");
  cmd->add_flag("--no-plots", c->no_plots,
                "With --out: write the tables and the figures' data, draw no PNG");
  const BootstrapSettings bootstrap;
  cmd->footer(
      "Runs are grouped by environment, algorithm, configuration and budget; runs of one algorithm "
      "configured\n"
      "differently are labelled with the keys whose values differ among them. The final evaluation "
      "is\n"
      "progress.csv's last row (5 episodes without noise), marked when that row is short of or "
      "past the\n"
      "budget; the last quarter's evaluations are each run's mean over its rows past 3/4 of the "
      "budget\n"
      "(steadier than one evaluation); ± is the population std over seeds; population steps saved "
      "is the\n"
      "share early termination saved of what the population's evaluations would have taken.\n"
      "With --out: Table 1 adds the interquartile mean with a 95% percentile bootstrap interval (" +
      std::to_string(bootstrap.resamples) + "\nresamples, seed " + std::to_string(bootstrap.seed) +
      ") and the paper's and the RL Baselines3 Zoo's scores (data/reference/), and where the mean "
      "lies\nagainst the paper's mean ± 2 std; the time to a score gives each seed's steps and "
      "wall-clock to its first\nevaluation at or above the env's target (--target, else its reward "
      "threshold, else the paper's TD3\nmean − 2 std) and the population steps saved by then; "
      "the figures\n"
      "(learning curves against steps and wall-clock with 95% bootstrap bands on a common step "
      "grid, σ,\n"
      "ablations, the RL actor's and the population's steps) are drawn by "
      "data/scripts/plot_report.py with\n"
      "matplotlib, run by $AERL_PYTHON or else /usr/bin/python3 (Debian's python3-matplotlib).");
  cmd->callback([c] {
    if (c->no_plots && c->out.empty()) throw std::invalid_argument("--no-plots needs --out DIR");
    if (!c->targets.empty() && c->out.empty())
      throw std::invalid_argument("--target needs --out DIR");
    run(*c);
  });
}

}  // namespace aerl::cli
