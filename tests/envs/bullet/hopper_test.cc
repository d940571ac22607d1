// HopperBulletEnv-v0: masses from its capsules, PyBullet's torque scales, and a hopper left
// without torque falls and terminates.

#include "envs/bullet/hopper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/envs/bullet/robot_test_util.h"

namespace aerl {
namespace {

TEST(HopperTest, LinkMassesAreWhatTheCapsulesImply) {
  Hopper env;
  const auto& bodies = env.world().bodies();
  ASSERT_EQ(bodies.size(), 4u);
  EXPECT_NEAR(bodies[0].mass, test::capsule_mass(0.05, 0.4),
              test::single_precision(bodies[0].mass));  // torso
  EXPECT_NEAR(bodies[1].mass, test::capsule_mass(0.05, 0.45),
              test::single_precision(bodies[1].mass));  // thigh
  EXPECT_NEAR(bodies[2].mass, test::capsule_mass(0.04, 0.5),
              test::single_precision(bodies[2].mass));  // leg
  EXPECT_NEAR(bodies[3].mass, test::capsule_mass(0.06, 0.39),
              test::single_precision(bodies[3].mass));  // foot
  EXPECT_NEAR(env.world().model().total_mass(), 15.82, 0.005);
}

TEST(HopperTest, TorqueScalesArePowerTimesCoefficient) {
  Hopper env;
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(env.torque_scale(k), 0.75 * 100.0);
}

TEST(HopperTest, WithoutTorqueItFallsAndTerminates) {
  Hopper env;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const auto [length, last] = test::zero_action_episode(env, seed);
    EXPECT_TRUE(last.terminated) << "seed " << seed;
    EXPECT_LT(length, 1000);
    EXPECT_EQ(env.reward_terms()[0], -1.0);  // the alive bonus that ended it
    const btTransform torso = env.world().com_transform(0);
    const double pitch = std::asin(std::clamp(-torso.getBasis()[2][0], -1.0, 1.0));
    EXPECT_TRUE(torso.getOrigin().z() <= 0.8 || std::abs(pitch) >= 1.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace aerl
