// Walker2DBulletEnv-v0: masses from its capsules, PyBullet's torque scales (feet 30 %), and a
// walker left without torque falls and terminates.

#include "envs/bullet/walker2d.h"

#include <gtest/gtest.h>

#include "tests/envs/bullet/robot_test_util.h"

namespace aerl {
namespace {

TEST(Walker2DTest, LinkMassesAreWhatTheCapsulesImply) {
  Walker2D env;
  const auto& bodies = env.world().bodies();
  ASSERT_EQ(bodies.size(), 7u);
  EXPECT_NEAR(bodies[0].mass, test::capsule_mass(0.05, 0.4),
              test::single_precision(bodies[0].mass));
  for (const int leg : {1, 4}) {
    EXPECT_NEAR(bodies[leg].mass, test::capsule_mass(0.05, 0.45),
                test::single_precision(bodies[leg].mass));
    EXPECT_NEAR(bodies[leg + 1].mass, test::capsule_mass(0.04, 0.5),
                test::single_precision(bodies[leg + 1].mass));
    EXPECT_NEAR(bodies[leg + 2].mass, test::capsule_mass(0.06, 0.2),
                test::single_precision(bodies[leg + 2].mass));
  }
  EXPECT_EQ(bodies[6].name, "foot_left");
}

TEST(Walker2DTest, TorqueScalesArePowerTimesCoefficient) {
  Walker2D env;
  const double expected[6] = {40, 40, 12, 40, 40, 12};
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(env.torque_scale(k), expected[k]);
}

TEST(Walker2DTest, WithoutTorqueItFallsAndTerminates) {
  Walker2D env;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const auto [length, last] = test::zero_action_episode(env, seed);
    EXPECT_TRUE(last.terminated) << "seed " << seed;
    EXPECT_LT(length, 1000);
    EXPECT_EQ(env.reward_terms()[0], -1.0);
  }
}

}  // namespace
}  // namespace aerl
