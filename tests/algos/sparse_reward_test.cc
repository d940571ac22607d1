// The paper's sparse-reward claim as a learning regression (ctest labels `learning` and `slow`:
// about two runs of 300k steps): on MountainCarContinuous-v0, where TD3 with the same seed and
// budget stays at the do-nothing return near 0, AERL reaches the goal (≥ 90).
//
// AERL is the shipped preset: Algorithm 1 from σ0 = 1, u = 2, l = 0.5 on this env. From the
// defaults (σ0 = 0.1, u = 1, l = 0) it stays at 0: perturbations of the 64-64 actor reach the
// goal about once in 50–100 children at σ ≥ 0.55 and never at σ ≤ 0.3, and Algorithm 1 halves σ
// toward l whenever every child is poor, as every child is beside elites that do nothing.
// The README's "Learning results" gives the runs behind this.

#include <gtest/gtest.h>

#include <cmath>

#include "tests/algos/learning_run.h"

namespace aerl {
namespace {

using learning::train;

constexpr long kBudget = 300'000;

TEST(SparseRewardTest, Td3StaysNearZeroOnMountainCar) {
  EXPECT_LT(std::abs(train("td3", "MountainCarContinuous-v0", kBudget)), 1.0);
}

TEST(SparseRewardTest, AerlReachesTheGoalOnMountainCar) {
  EXPECT_GE(train("aerl-td3", "MountainCarContinuous-v0", kBudget), 90.0);
}

}  // namespace
}  // namespace aerl
