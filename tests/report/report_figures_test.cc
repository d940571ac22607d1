// The report's figures — which exist for which runs, what they hold — and the page that shows
// them, which references only the figures it was given.

#include "report/report_figures.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>

#include "report/report_html.h"
#include "tests/report/fake_runs.h"

namespace aerl {
namespace {

using testing::fake_run;

// Two TD3 seeds, two AERL seeds with σ rows, and a fixed-σ AERL variant.
std::vector<RunRecord> fixture() {
  std::vector<RunRecord> runs;
  for (std::uint64_t s = 0; s < 2; ++s) {
    runs.push_back(fake_run("td3", s, 4000, 2000, {{2000, 1, -900.0 + s}, {4000, 2, -300.0 - s}}));
    RunRecord a = fake_run("aerl-td3", s, 4000, 2000, {{2200, 1, -800}, {4000, 2, -200.0 + s}});
    a.accounts = {{.rl_steps = 200, .pop_steps = 2000, .pop_steps_saved = 100},
                  {.rl_steps = 400, .pop_steps = 3600}};
    a.steps = a.accounts.back();
    a.population = true;
    a.config["adaptive_sigma"] = true;
    a.generations = {{0, 2200, {0.1, 1.0, 0.0}, std::nullopt}, {1, 4000, {0.55, 1.0, 0.1}, true}};
    runs.push_back(a);
  }
  RunRecord fixed = runs[1];
  fixed.config["adaptive_sigma"] = false;
  fixed.seed = 7;
  runs.push_back(fixed);
  return runs;
}

TEST(ReportFiguresTest, EveryFigureOfTheFixtureAndWhatItDraws) {
  const std::vector<RunRecord> runs = fixture();
  const std::vector<ReportRow> rows = group_runs(runs);
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<ReportFigure> figures = report_figures(rows);
  std::vector<std::string> files;
  for (const ReportFigure& f : figures) files.push_back(f.file);
  EXPECT_EQ(files,
            (std::vector<std::string>{"curves-steps-Pendulum-v1.png", "curves-wall-Pendulum-v1.png",
                                      "ablation-sigma-Pendulum-v1-aerl-td3-4k.png",
                                      "sigma-Pendulum-v1-aerl-td3-adaptive-sigma-false.png",
                                      "sigma-Pendulum-v1-aerl-td3-adaptive-sigma-true.png",
                                      "steps-Pendulum-v1.png"}))
      << "no early-termination ablation: no variant differs in it";

  const nlohmann::ordered_json& steps = figures[0].drawing;
  EXPECT_EQ(steps["kind"], "curves");
  ASSERT_EQ(steps["series"].size(), 3u);
  const auto& td3 = steps["series"][2];
  EXPECT_EQ(td3["name"], "td3");
  EXPECT_EQ(td3["colour"], 2);
  // Grid 2000, 4000: TD3's means (-899.5, -300.5); AERL's first evaluation is at 2200, so its
  // curve starts at 4000.
  EXPECT_EQ(td3["x"], nlohmann::json::array({2000.0, 4000.0}));
  EXPECT_DOUBLE_EQ(td3["mean"][0].get<double>(), -899.5);
  EXPECT_DOUBLE_EQ(td3["lo"][1].get<double>(), -301.0);
  EXPECT_DOUBLE_EQ(td3["hi"][1].get<double>(), -300.0);
  EXPECT_EQ(steps["series"][1]["x"], nlohmann::json::array({4000.0}));

  const nlohmann::ordered_json& sigma = figures[4].drawing;
  ASSERT_EQ(sigma["panels"].size(), 2u);
  EXPECT_EQ(sigma["panels"][1]["name"], "seed 1");
  EXPECT_EQ(sigma["panels"][1]["sigma"], nlohmann::json::array({0.1, 0.55}));
  EXPECT_EQ(sigma["panels"][1]["lower"], nlohmann::json::array({0.0, 0.1}));

  const nlohmann::ordered_json& shares = figures[5].drawing;
  ASSERT_EQ(shares["totals"].size(), 2u) << "the two AERL variants, not TD3";
  EXPECT_DOUBLE_EQ(shares["totals"][1]["rl_steps"].get<double>(), 400.0);
  EXPECT_DOUBLE_EQ(shares["totals"][1]["pop_steps"].get<double>(), 3600.0);
  EXPECT_DOUBLE_EQ(shares["shares"][1]["mean"][0].get<double>(), 0.1);

  const nlohmann::ordered_json all = figures_json(figures);
  ASSERT_EQ(all["figures"].size(), figures.size());
  EXPECT_EQ(all["figures"][0]["file"], figures[0].file);
  EXPECT_EQ(all["figures"][0]["kind"], "curves");
  EXPECT_FALSE(steps.contains("target")) << "no target given";
}

TEST(ReportFiguresTest, LearningCurvesDrawTheEnvsTarget) {
  const std::vector<RunRecord> runs = fixture();
  const std::vector<ReportRow> rows = group_runs(runs);
  const std::vector<ReportFigure> figures =
      report_figures(rows, {}, {{"Pendulum-v1", {-201.0, "the paper's TD3 -153 − 2 × 24"}}});
  for (int i : {0, 1}) {
    EXPECT_DOUBLE_EQ(figures[i].drawing["target"]["score"].get<double>(), -201.0)
        << figures[i].file;
    EXPECT_EQ(figures[i].drawing["target"]["source"], "the paper's TD3 -153 − 2 × 24");
    EXPECT_NE(figures[i].caption.find("dashed: the time-to-score table's target"),
              std::string::npos);
  }
  EXPECT_FALSE(figures[2].drawing.contains("target")) << "an ablation's curves have none";
}

TEST(ReportFiguresTest, AblationsSetSideBySideOnlyVariantsThatDifferInTheAblatedKeys) {
  std::vector<RunRecord> runs;
  auto variant = [&](bool adaptive, double sigma_init, bool early_termination) {
    RunRecord r = fake_run("aerl-td3", 0, 2000, 1000, {{1000, 1, -900, 200}, {2000, 2, -500, 400}});
    r.config["adaptive_sigma"] = adaptive;
    r.config["sigma_init"] = sigma_init;
    r.config["early_termination"] = early_termination;
    runs.push_back(r);
  };
  variant(true, 0.1, false);   // AERL as on Pendulum
  variant(true, 0.1, true);    // with early termination
  variant(false, 0.2, false);  // fixed σ = 0.2
  variant(false, 0.2, true);   // fixed σ with early termination: in both ablations' other groups
  const std::vector<ReportRow> rows = group_runs(runs);
  std::map<std::string, std::vector<std::string>> series;
  for (const ReportFigure& f : report_figures(rows)) {
    if (!f.file.starts_with("ablation")) continue;
    for (const auto& s : f.drawing["series"]) series[f.file].push_back(s["name"]);
  }
  const std::string a = "aerl-td3 (adaptive_sigma=", fixed = "false, early_termination=",
                    adaptive = "true, early_termination=";
  const std::string tail = ", sigma_init=";
  EXPECT_EQ(
      series,
      (std::map<std::string, std::vector<std::string>>{
          {"ablation-sigma-Pendulum-v1-aerl-td3-2k.png",
           {a + fixed + "false" + tail + "0.2)", a + adaptive + "false" + tail + "0.1)"}},
          {"ablation-sigma-Pendulum-v1-aerl-td3-2k-2.png",
           {a + fixed + "true" + tail + "0.2)", a + adaptive + "true" + tail + "0.1)"}},
          {"ablation-early-termination-Pendulum-v1-aerl-td3-2k.png",
           {a + fixed + "false" + tail + "0.2)", a + fixed + "true" + tail + "0.2)"}},
          {"ablation-early-termination-Pendulum-v1-aerl-td3-2k-2.png",
           {a + adaptive + "false" + tail + "0.1)", a + adaptive + "true" + tail + "0.1)"}}}));
}

std::set<std::string> image_sources(const std::string& html) {
  std::set<std::string> sources;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it) {
    sources.insert((*it)[1]);
  }
  return sources;
}

TEST(ReportFiguresTest, PageShowsTheFiguresOnlyWhenDrawn) {
  const std::vector<RunRecord> runs = fixture();
  const std::vector<ReportRow> rows = group_runs(runs);
  HtmlReport page{.sources = {"runs/<x>"},
                  .run_count = runs.size(),
                  .table1 = {{"a"}, {{"1 < 2"}}},
                  .runs = runs_table(rows),
                  .figures = report_figures(rows),
                  .figures_drawn = true};
  std::set<std::string> expected;
  for (const ReportFigure& f : page.figures) expected.insert(f.file);
  const std::string drawn = report_html(page);
  EXPECT_EQ(image_sources(drawn), expected);
  EXPECT_NE(drawn.find("<td>1 &lt; 2</td>"), std::string::npos);
  EXPECT_NE(drawn.find("<code>runs/&lt;x&gt;</code>"), std::string::npos);
  EXPECT_EQ(drawn.find("http"), std::string::npos) << "nothing from the network";
  page.figures_drawn = false;
  const std::string undrawn = report_html(page);
  EXPECT_TRUE(image_sources(undrawn).empty());
  EXPECT_NE(undrawn.find("--no-plots"), std::string::npos);
}

}  // namespace
}  // namespace aerl
