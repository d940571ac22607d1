#pragma once
/// @file The report's figures, decided and computed here: what each shows and every number it
/// draws. The plotting script (data/scripts/plot_report.py) only draws them.
///
/// Per environment: the learning curves against environment steps and against wall-clock
/// seconds (mean over seeds with a 95% bootstrap band, one colour per algorithm variant, on a
/// common grid: the paper's Fig. 2); per AERL variant, σ, u and l over the steps of each seed's
/// generations (Fig. 3c); per AERL algorithm whose variants differ in `adaptive_sigma` or in
/// `early_termination`, their curves side by side (Fig. 3b, Fig. 4); and where a population ran,
/// the RL actor's share of the steps over the run and each variant's steps of the RL actor and
/// of the population and the population steps early termination saved (Fig. 5).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report/bootstrap.h"
#include "report/run_records.h"
#include "report/time_to_score.h"

namespace aerl {

/// One figure: a PNG file and what the script needs to draw it.
struct ReportFigure {
  std::string
      file;         ///< PNG file name in the report directory, e.g. "curves-steps-Pendulum-v1.png".
  std::string env;  ///< The environment it belongs to.
  std::string title;    ///< Its title.
  std::string caption;  ///< One sentence on what it shows.
  /// What the script draws: {"kind": "curves" | "sigma" | "steps", ...} with every value (see
  /// data/scripts/plot_report.py for the fields of each kind).
  nlohmann::ordered_json drawing;
};

/// The figures of `rows`, by environment in the order of the rows: curves vs steps, curves vs
/// wall-clock (with the env's entry of `targets` as a line, where it has one), ablations, σ per
/// AERL variant, steps where a population ran.
std::vector<ReportFigure> report_figures(const std::vector<ReportRow>& rows,
                                         const BootstrapSettings& settings = {},
                                         const std::map<std::string, ScoreTarget>& targets = {});

/// The figures as the script reads them: {"figures": [{"file", "title", ...drawing}]}.
nlohmann::ordered_json figures_json(const std::vector<ReportFigure>& figures);

}  // namespace aerl
