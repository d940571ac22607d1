// Time to a score: the targets' sources in order of precedence, each seed's first evaluation at
// or above the target, medians that count a seed which never got there as never, and the
// population steps saved by then.

#include "report/time_to_score.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/data_dir.h"
#include "tests/report/fake_runs.h"

namespace aerl {
namespace {

using testing::fake_run;

PublishedScores published() { return PublishedScores::read(data_path("reference")); }

TEST(TimeToScoreTest, TargetsComeFromTheOverrideTheThresholdOrThePapersTd3) {
  RunRecord pendulum = fake_run("td3", 0, 1000, 1000, {{1000, 1, -500}});
  RunRecord car = fake_run("td3", 0, 1000, 1000, {{1000, 1, 0}});
  car.env = "MountainCarContinuous-v0";
  RunRecord unknown = fake_run("td3", 0, 1000, 1000, {{1000, 1, 0}});
  unknown.env = "NoSuchEnv-v0";
  const std::vector<ReportRow> rows = group_runs({pendulum, car, unknown});

  auto targets = score_targets(rows, published());
  ASSERT_EQ(targets.size(), 2u) << "an env with no threshold and no paper entry has no target";
  EXPECT_DOUBLE_EQ(targets["MountainCarContinuous-v0"].score, 90.0);
  EXPECT_EQ(targets["MountainCarContinuous-v0"].source, "the env's reward threshold");
  EXPECT_DOUBLE_EQ(targets["Pendulum-v1"].score, -153.0 - 2 * 24.0) << "Pendulum has no threshold";
  EXPECT_EQ(targets["Pendulum-v1"].source, "the paper's TD3 -153 − 2 × 24");

  targets = score_targets(rows, published(), {{"MountainCarContinuous-v0", 50.5}});
  EXPECT_DOUBLE_EQ(targets["MountainCarContinuous-v0"].score, 50.5);
  EXPECT_EQ(targets["MountainCarContinuous-v0"].source, "--target");
  EXPECT_THROW(score_targets(rows, published(), {{"Hopper-v5", 1.0}}), std::invalid_argument);
}

TEST(TimeToScoreTest, FirstReachIsTheFirstEvaluationAtOrAboveTheScore) {
  RunRecord r = fake_run(
      "aerl-td3", 0, 4000, 1000,
      {{1000, 2, -300, 500}, {2000, 4, -200, 900}, {3000, 6, -150, 1200}, {4000, 8, -100, 1500}});
  for (std::size_t i = 0; i < r.accounts.size(); ++i)
    r.accounts[i].pop_steps_saved = 100 * static_cast<long>(i + 1);
  const std::optional<ScoreReach> at = first_reach(r, -200);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->steps, 2000) << "equal to the score counts as reaching it";
  EXPECT_DOUBLE_EQ(at->wall_s, 4.0);
  EXPECT_EQ(at->pop_steps_saved, 200);
  EXPECT_FALSE(first_reach(r, -99.9).has_value());
}

TEST(TimeToScoreTest, MedianCountsASeedThatNeverReachedItAsNever) {
  const double never = INFINITY;
  EXPECT_DOUBLE_EQ(median_with_never({3, 1, never}), 3.0);
  EXPECT_TRUE(std::isinf(median_with_never({1, never, never})));
  EXPECT_DOUBLE_EQ(median_with_never({4, 1, 2, never}), 3.0) << "three of four: (2 + 4) / 2";
  EXPECT_TRUE(std::isinf(median_with_never({1, 2, never, never})));
  EXPECT_TRUE(std::isinf(median_with_never({})));
}

TEST(TimeToScoreTest, TableGivesEachSeedTheMediansAndThePopulationStepsSaved) {
  std::vector<RunRecord> runs;
  // Target -201 (the paper's TD3 on Pendulum): seed 0 reaches it at 2k, seed 1 at 3k, seed 2 never.
  const double scores[3][3] = {{-500, -150, -100}, {-500, -300, -201}, {-900, -800, -700}};
  for (std::uint64_t s = 0; s < 3; ++s) {
    RunRecord r = fake_run("aerl-td3", s, 3000, 1000,
                           {{1000, 10.0 * (s + 1), scores[s][0], 500},
                            {2000, 20.0 * (s + 1), scores[s][1], 900},
                            {3000, 30.0 * (s + 1), scores[s][2], 1200}});
    for (std::size_t i = 0; i < r.accounts.size(); ++i)
      r.accounts[i].pop_steps_saved = 1000 * static_cast<long>(i + 1) * static_cast<long>(s + 1);
    runs.push_back(r);
  }
  runs.push_back(fake_run("td3", 0, 3000, 1000, {{1000, 1, -900}, {3000, 2, -800}}));
  const std::vector<ReportRow> rows = group_runs(runs);
  const TextTable t = time_to_score(rows, score_targets(rows, published()));
  ASSERT_EQ(t.rows.size(), 2u);
  ASSERT_EQ(t.columns.size(), t.rows[0].size());
  const std::vector<std::string>& aerl = t.rows[0];
  EXPECT_EQ(aerl[1], "-201 (the paper's TD3 -153 − 2 × 24)");
  EXPECT_EQ(aerl[2], "aerl-td3");
  EXPECT_EQ(aerl[4], "2 of 3");
  EXPECT_EQ(aerl[5], "s0 2k in 20.0 s, s1 3k in 60.0 s, s2 not by 3k");
  EXPECT_EQ(aerl[6], "3k") << "median of 2k, 3k and never";
  EXPECT_EQ(aerl[7], "60.0");
  EXPECT_EQ(aerl[8], "4k") << "mean of 2k (seed 0 at its 2nd row) and 6k (seed 1 at its 3rd)";
  const std::vector<std::string>& td3 = t.rows[1];
  EXPECT_EQ(td3[4], "0 of 1");
  EXPECT_EQ(td3[6], "not reached");
  EXPECT_EQ(td3[7], "not reached");
  EXPECT_EQ(td3[8], "–") << "no population";
}

}  // namespace
}  // namespace aerl
