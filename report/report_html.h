#pragma once
/// @file The report as one self-contained HTML page (index.html): styles inline, images by
/// relative file name, no script and no network.

#include <string>
#include <vector>

#include "report/bootstrap.h"
#include "report/report_figures.h"
#include "report/text_table.h"

namespace aerl {

/// What the page shows.
struct HtmlReport {
  std::vector<std::string> sources;   ///< The run directories or roots the report read.
  std::size_t run_count = 0;          ///< Runs read.
  TextTable table1;                   ///< Table 1 (table1()).
  TextTable time_to_score;            ///< Steps and wall-clock to a target (time_to_score()).
  TextTable runs;                     ///< Every row's seeds and σ paths (runs_table()).
  std::vector<ReportFigure> figures;  ///< The figures, by environment.
  bool figures_drawn = false;         ///< Whether their PNGs exist (false with --no-plots).
  BootstrapSettings bootstrap;        ///< How the intervals were computed (stated on the page).
};

/// The page: Table 1 with its notes, the time to a score with its note, the figures of each
/// environment (an <img> per PNG when drawn, else a note that they were not), then the runs table.
/// Text is HTML-escaped.
std::string report_html(const HtmlReport& report);

/// `text` with &, <, > and " escaped for HTML.
std::string html_escape(const std::string& text);

}  // namespace aerl
