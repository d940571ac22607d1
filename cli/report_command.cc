// `aerl report`: tabulates runs — the final evaluation per seed and over seeds, what early
// termination saved and how σ moved — grouped by environment, algorithm and budget, as a
// Markdown table.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "cli/commands.h"
#include "run/report.h"

namespace aerl::cli {

void add_report_command(CLI::App& app) {
  auto paths = std::make_shared<std::vector<std::filesystem::path>>();
  auto* cmd = app.add_subcommand(
      "report", "Tabulate runs (Markdown): final evaluation by seed and over seeds, steps saved, σ's path");
  cmd->add_option("runs", *paths, "Run directories, or directories holding run directories")->required();
  cmd->footer(
      "Runs are grouped by environment, algorithm, configuration and budget; runs of one algorithm configured\n"
      "differently are labelled with the keys whose values differ among them. The final evaluation is\n"
      "progress.csv's last row (5 episodes without noise), marked when that row is short of the budget;\n"
      "± is the population std over seeds; population steps saved is the share early termination saved\n"
      "of what the population's evaluations would have taken.");
  cmd->callback([paths] { std::fputs(markdown_table(group_runs(collect_runs(*paths))).c_str(), stdout); });
}

}  // namespace aerl::cli
