#pragma once
/// @file The report directory `aerl report --out DIR` writes: index.html, report.md, the
/// figures' data (data/figures.json) and one PNG per figure.

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/run_dir.h"
#include "report/bootstrap.h"
#include "report/time_to_score.h"

namespace aerl {

/// How a report is made.
struct ReportOptions {
  bool plots = true;                    ///< Run the plotting script (false: tables and data only).
  BootstrapSettings bootstrap;          ///< Resamples, seed and level of every interval.
  std::filesystem::path reference_dir;  ///< Where paper-table1.csv and rl-zoo-scores.csv are.
  TargetOverrides targets;              ///< Time-to-score targets given by hand.
};

/// What a report wrote.
struct ReportFiles {
  std::filesystem::path index;  ///< index.html.
  /// report.md: Table 1, the time to a score, the runs table, the figures' list.
  std::filesystem::path markdown;
  std::filesystem::path figures_json;         ///< data/figures.json, the plotting script's input.
  std::vector<std::filesystem::path> images;  ///< The PNGs (none without plots).
  std::string tables;  ///< Table 1, the time to a score and the runs table, as Markdown.
};

/// Writes the report of `runs` (read from `sources`) into `out` (created if needed; files of an
/// earlier report are replaced): report.md and data/figures.json first, then the PNGs through
/// run_plot_script when `options.plots`, then index.html, which references only files that
/// exist. Throws std::runtime_error when the references cannot be read, a file cannot be
/// written, plotting fails or the script left a figure undrawn; std::invalid_argument for a
/// target of an env no run ran.
ReportFiles write_report(const std::vector<RunRecord>& runs,
                         const std::vector<std::string>& sources, const std::filesystem::path& out,
                         const ReportOptions& options);

}  // namespace aerl
