#include "core/mlp_policy.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace aerl {
namespace {

TEST(MlpPolicyTest, MapsTanhOutputOntoTheBox) {
  auto net = std::make_shared<Mlp>(MlpSpec{{2, 3, 2}, Activation::relu, OutputActivation::tanh});
  // Zero weights, output biases ±∞-ish: outputs tanh(±20) = ±1, tanh(0) = 0.
  net->layer(1).bias << 20.0f, 0.0f;
  MlpPolicy policy(net, 2, Box{{-2.0f, 0.0f}, {2.0f, 1.0f}});
  std::vector<float> action(2);
  policy.act(std::vector<float>{0.5f, 0.5f}, action);
  EXPECT_FLOAT_EQ(action[0], 2.0f);
  EXPECT_FLOAT_EQ(action[1], 0.5f);
}

TEST(MlpPolicyTest, RefusesANetworkOfTheWrongShape) {
  auto net = std::make_shared<Mlp>(MlpSpec{{3, 4, 1}});
  try {
    MlpPolicy(net, 2, Box::uniform(1, -1, 1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("3 → 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 → 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerl
