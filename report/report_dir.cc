#include "report/report_dir.h"

#include "core/atomic_file.h"
#include "report/plot_script.h"
#include "report/published_scores.h"
#include "report/report_figures.h"
#include "report/report_html.h"
#include "report/run_records.h"
#include "report/table1.h"

namespace aerl {

namespace fs = std::filesystem;

ReportFiles write_report(const std::vector<RunRecord>& runs,
                         const std::vector<std::string>& sources, const fs::path& out,
                         const ReportOptions& options) {
  const std::vector<ReportRow> rows = group_runs(runs);
  const PublishedScores published = PublishedScores::read(options.reference_dir);
  const TextTable first = table1(rows, published, options.bootstrap);
  const std::map<std::string, ScoreTarget> targets =
      score_targets(rows, published, options.targets);
  const TextTable reach = time_to_score(rows, targets);
  const TextTable all = runs_table(rows);
  const std::vector<ReportFigure> figures = report_figures(rows, options.bootstrap, targets);

  std::error_code error;
  fs::create_directories(out / "data", error);
  if (error)
    throw std::runtime_error("cannot create the report directory '" + out.string() +
                             "': " + error.message());
  ReportFiles files{.index = out / "index.html",
                    .markdown = out / "report.md",
                    .figures_json = out / "data" / "figures.json"};
  files.tables = "## Table 1: final evaluation\n\n" + markdown(first);
  if (!reach.rows.empty())
    files.tables +=
        "\n## Time to a score\n\n" + markdown(reach) + "\n" + time_to_score_note() + "\n";
  files.tables += "\n## Runs\n\n" + markdown(all);
  std::string md = "# AERL report\n\n" + std::to_string(runs.size()) + " runs read from";
  for (const std::string& s : sources) md += " `" + s + "`";
  md += ".\n\n" + files.tables;
  if (options.plots) {
    md += "\n## Figures\n\n";
    for (const ReportFigure& f : figures)
      md += "![" + f.title + "](" + f.file + ")\n\n" + f.caption + "\n\n";
  }
  write_file_atomically(files.markdown, md);
  write_file_atomically(files.figures_json, figures_json(figures).dump(1) + "\n");

  for (const ReportFigure& f : figures) fs::remove(out / f.file, error);
  if (options.plots) {
    run_plot_script(files.figures_json, out);
    for (const ReportFigure& f : figures) {
      if (!fs::exists(out / f.file))
        throw std::runtime_error("the plotting script did not draw '" + (out / f.file).string() +
                                 "'");
      files.images.push_back(out / f.file);
    }
  }
  write_file_atomically(files.index, report_html({.sources = sources,
                                                  .run_count = runs.size(),
                                                  .table1 = first,
                                                  .time_to_score = reach,
                                                  .runs = all,
                                                  .figures = figures,
                                                  .figures_drawn = options.plots,
                                                  .bootstrap = options.bootstrap}));
  return files;
}

}  // namespace aerl
