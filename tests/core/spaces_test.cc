#include "core/spaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aerl {
namespace {

TEST(BoxTest, ContainsChecksSizeAndBounds) {
  const Box box{{-1.0f, 0.0f}, {1.0f, 2.0f}};
  EXPECT_TRUE(box.contains(std::vector<float>{-1.0f, 2.0f}));
  EXPECT_FALSE(box.contains(std::vector<float>{-1.1f, 1.0f}));
  EXPECT_FALSE(box.contains(std::vector<float>{0.0f}));
  EXPECT_FALSE(box.contains(std::vector<float>{NAN, 1.0f}));
}

TEST(BoxTest, DescribesUniformAndMixedBounds) {
  EXPECT_EQ(Box::uniform(3, -2.0f, 2.0f).describe(), "[-2, 2]^3");
  EXPECT_EQ((Box{{-1.0f, 0.0f}, {1.0f, 2.0f}}).describe(), "[[-1, 1], [0, 2]]");
}

}  // namespace
}  // namespace aerl
