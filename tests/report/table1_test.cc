// Table 1: mean ± std and the IQM with its bootstrap interval recomputed by hand, the published
// scores beside them, and the flags of runs short of their budget.

#include "report/table1.h"

#include <gtest/gtest.h>

#include "core/data_dir.h"
#include "tests/report/fake_runs.h"

namespace aerl {
namespace {

using testing::fake_run;

TEST(Table1Test, FinalScoresIqmAndPublishedScores) {
  std::vector<RunRecord> runs;
  const double finals[] = {-100, -200, -300, -1000};
  for (std::uint64_t s = 0; s < 4; ++s)
    runs.push_back(fake_run("td3", s, 20000, 10000, {{10000, 5, -900}, {20000, 10, finals[s]}}));
  runs.push_back(
      fake_run("erl", 0, 30000, 10000, {{10000, 5, -900}, {20000, 10, -400}}));  // stopped at 20k
  const std::vector<ReportRow> rows = group_runs(runs);
  ASSERT_EQ(rows.size(), 2u);
  const IqmEstimate e = final_iqm(rows[1]);
  EXPECT_DOUBLE_EQ(e.iqm, -250.0) << "mean of the middle two of four";
  EXPECT_LE(e.interval.lo, e.iqm);
  EXPECT_GE(e.interval.hi, e.iqm);
  EXPECT_GE(e.interval.lo, -1000.0);
  EXPECT_LE(e.interval.hi, -100.0);

  const TextTable t = table1(rows, PublishedScores::read(data_path("reference")));
  ASSERT_EQ(t.rows.size(), 2u);
  ASSERT_EQ(t.columns.size(), t.rows[1].size());
  const std::vector<std::string>& td3 = t.rows[1];
  EXPECT_EQ(td3[0], "Pendulum-v1");
  EXPECT_EQ(td3[1], "td3");
  EXPECT_EQ(td3[2], "20k");
  EXPECT_EQ(td3[3], "4");
  EXPECT_EQ(td3[4], "20k");
  // mean -400, deviations 300, 200, 100, -600: std √(500000/4) = 353.55.
  EXPECT_EQ(td3[5], "-400.0 ± 353.6");
  char iqm[64];
  std::snprintf(iqm, sizeof iqm, "-250.0 [%.1f, %.1f]", e.interval.lo, e.interval.hi);
  EXPECT_EQ(td3[6], iqm);
  EXPECT_EQ(td3[7], "TD3 -153 ± 24, budget not stated");
  EXPECT_EQ(td3[8], "TD3 -151.9 ± 90.2 at 20k");
  EXPECT_EQ(td3[9], "below [-201, -105]: -400") << "-400 against -153 ± 2 × 24";
  const std::vector<std::string>& erl = t.rows[0];
  EXPECT_EQ(erl[4], "s0 20k (unfinished)");
  EXPECT_EQ(erl[7], "ERL -581 ± 178, budget not stated");
  EXPECT_EQ(erl[8], "–");
  EXPECT_EQ(erl[9], "within [-937, -225]: -400") << "-400 against -581 ± 2 × 178";
}

TEST(Table1Test, RobotRowsSayTheyAreMujocoResults) {
  RunRecord r = fake_run("aerl-ddpg", 0, 1000, 1000, {{1000, 1, 5.0}});
  r.env = "HopperBulletEnv-v0";
  const TextTable t = table1(group_runs({r}), PublishedScores::read(data_path("reference")));
  EXPECT_EQ(t.rows[0][7], "AERL(DDPG) 3643 ± 68 at 4M, MuJoCo engine");
  EXPECT_EQ(t.rows[0][8], "–");
  EXPECT_EQ(t.rows[0][9], "– (another engine)");
}

TEST(Table1Test, MujocoRowsStandBesideThePapersAndTheZoosWithoutTheEngineCaveat) {
  RunRecord r = fake_run("td3", 0, 1000, 1000, {{1000, 1, 5.0}});
  r.env = "Hopper-v5";
  const TextTable t = table1(group_runs({r}), PublishedScores::read(data_path("reference")));
  EXPECT_EQ(t.rows[0][7], "TD3 2900 ± 650 at 4M, task version not stated");
  EXPECT_EQ(t.rows[0][8], "TD3 3606.39 ± 4.027 at 1M (Hopper-v3)");
  EXPECT_EQ(t.rows[0][9], "below [1600, 4200]: 5");
}

}  // namespace
}  // namespace aerl
