#include "core/policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace aerl {
namespace {

TEST(PolicyTest, ZeroPolicyWritesZeros) {
  ZeroPolicy policy;
  std::vector<float> action(3, 7.0f);
  policy.act({}, action);
  EXPECT_EQ(action, std::vector<float>(3, 0.0f));
}

TEST(PolicyTest, RandomPolicyStaysInTheBoxAndRepeatsPerEpisodeSeed) {
  RandomPolicy policy(Box{{-2.0f, 0.0f}, {2.0f, 0.5f}});
  std::vector<float> first(2), action(2);
  policy.reset(5);
  policy.act({}, first);
  for (int i = 0; i < 1000; ++i) {
    policy.act({}, action);
    EXPECT_GE(action[0], -2.0f);
    EXPECT_LE(action[0], 2.0f);
    EXPECT_GE(action[1], 0.0f);
    EXPECT_LE(action[1], 0.5f);
  }
  policy.reset(5);
  policy.act({}, action);
  EXPECT_EQ(action, first);
  policy.reset(6);
  policy.act({}, action);
  EXPECT_NE(action, first);
}

TEST(PolicyTest, RandomPolicyRefusesUnboundedBoxes) {
  EXPECT_THROW(RandomPolicy(Box::uniform(1, -INFINITY, 1.0f)), std::invalid_argument);
}

}  // namespace
}  // namespace aerl
