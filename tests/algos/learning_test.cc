// Learning regressions (ctest label `learning`): fixed seeds, the shipped presets, a score to reach.

#include <gtest/gtest.h>

#include "tests/algos/learning_run.h"

namespace aerl {
namespace {

using learning::train;

TEST(LearningTest, Td3SolvesPendulumIn20kSteps) {
  EXPECT_GE(train("td3", "Pendulum-v1", 20'000), -250.0);
}

TEST(LearningTest, DdpgLearnsPendulumIn20kSteps) {
  EXPECT_GE(train("ddpg", "Pendulum-v1", 20'000), -400.0);
}

TEST(LearningTest, AerlTd3SolvesPendulumIn30kSteps) {
  EXPECT_GE(train("aerl-td3", "Pendulum-v1", 30'000), -250.0);
}

}  // namespace
}  // namespace aerl
