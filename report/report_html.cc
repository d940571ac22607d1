#include "report/report_html.h"

#include "report/time_to_score.h"

namespace aerl {
namespace {

constexpr const char* kStyle =
    R"(body { font-family: sans-serif; margin: 2em; max-width: 1300px; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }
th { background: #eee; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
.note { font-size: 0.9em; color: #444; })";

std::string html_table(const TextTable& table) {
  std::string out = "<table>\n<tr>";
  for (const std::string& c : table.columns) out += "<th>" + html_escape(c) + "</th>";
  out += "</tr>\n";
  for (const auto& row : table.rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + html_escape(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string report_html(const HtmlReport& r) {
  std::string sources;
  for (const std::string& s : r.sources)
    sources += (sources.empty() ? "" : ", ") + ("<code>" + html_escape(s) + "</code>");
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>AERL "
      "report</title>\n<style>\n";
  out += kStyle;
  out += "\n</style>\n</head>\n<body>\n<h1>AERL report</h1>\n<p>" + std::to_string(r.run_count) +
         " runs read from " + sources + ".</p>\n";
  out += "<h2>Table 1: final evaluation</h2>\n" + html_table(r.table1);
  out +=
      "<p class=\"note\">Final evaluation: each run's last evaluation (5 episodes without noise), "
      "at the budget "
      "unless flagged. ± is the population standard deviation over seeds; the IQM is the mean of "
      "the middle half "
      "of the seeds' scores (the plain mean below 4 seeds), its interval a percentile bootstrap "
      "over seeds with " +
      std::to_string(r.bootstrap.resamples) + " resamples from seed " +
      std::to_string(r.bootstrap.seed) +
      ". The paper's AERL column is AERL(DDPG) (its text gives AERL(TD3) on MuJoCo's HalfCheetah "
      "only: 12426 ± 131). Its robot rows were measured with the MuJoCo engine: beside our Bullet "
      "robots those numbers are not comparable number for number; beside our MuJoCo tasks they "
      "are the same engine, on a task version the paper does not state. The Zoo's scores are "
      "single runs of Stable-Baselines3 agents. The last column sets the mean over seeds of the "
      "final evaluations, unrounded, against the paper's mean ± 2 std.</p>\n";
  if (!r.time_to_score.rows.empty()) {
    out += "<h2>Time to a score</h2>\n" + html_table(r.time_to_score);
    out += "<p class=\"note\">" + html_escape(time_to_score_note()) + "</p>\n";
  }
  std::string env;
  for (const ReportFigure& f : r.figures) {
    if (f.env != env) {
      env = f.env;
      out += "<h2>" + html_escape(env) + "</h2>\n";
      if (!r.figures_drawn) {
        out +=
            "<p class=\"note\">Figures not drawn (<code>--no-plots</code>); their data are in "
            "<code>data/figures.json</code>.</p>\n";
      }
    }
    if (r.figures_drawn) {
      out += "<figure><img src=\"" + html_escape(f.file) + "\" alt=\"" + html_escape(f.title) +
             "\"><figcaption>" + html_escape(f.title) + ". " + html_escape(f.caption) +
             "</figcaption></figure>\n";
    }
  }
  out += "<h2>Runs</h2>\n" + html_table(r.runs);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace aerl
