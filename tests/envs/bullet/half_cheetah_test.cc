// HalfCheetahBulletEnv-v0: PyBullet's masses (10 kg feet), torque scales, a cheetah that never
// terminates early, and its alive rule on the knee contacts of the previous step.

#include "envs/bullet/half_cheetah.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/envs/bullet/robot_test_util.h"

namespace aerl {
namespace {

TEST(HalfCheetahTest, LinkMassesArePyBullets) {
  HalfCheetah env;
  const auto& b = env.world().bodies();
  ASSERT_EQ(b.size(), 7u);
  EXPECT_NEAR(b[0].mass, test::capsule_mass(0.046, 1.0) + test::capsule_mass(0.046, 0.3),
              test::single_precision(b[0].mass));  // torso + head
  EXPECT_NEAR(b[1].mass, test::capsule_mass(0.046, 0.29),
              test::single_precision(b[1].mass));  // bthigh
  EXPECT_NEAR(b[2].mass, test::capsule_mass(0.046, 0.3),
              test::single_precision(b[2].mass));  // bshin
  EXPECT_DOUBLE_EQ(b[3].mass, 10.0);               // bfoot: <inertial mass="10"/>
  EXPECT_NEAR(b[4].mass, test::capsule_mass(0.046, 0.266),
              test::single_precision(b[4].mass));  // fthigh
  EXPECT_NEAR(b[5].mass, test::capsule_mass(0.046, 0.212),
              test::single_precision(b[5].mass));  // fshin
  EXPECT_DOUBLE_EQ(b[6].mass, 10.0);               // ffoot
  // A leg capsule placed by pos: its COM is the body origin (the joint), as PyBullet imports it.
  EXPECT_EQ(env.world().model().bodies[1].com, btVector3(0, 0, 0));
}

TEST(HalfCheetahTest, TorqueScalesArePowerTimesCoefficient) {
  HalfCheetah env;
  const double coef[6] = {120, 90, 60, 140, 60, 30};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(env.torque_scale(k), 0.9 * coef[k], 1e-12);
}

TEST(HalfCheetahTest, NeverTerminatesAndAliveFollowsPitchAndKneeContacts) {
  HalfCheetah env;
  std::vector<float> obs(26), action(6, 0.0f);
  env.reset(2, obs);
  int dead = 0;
  StepResult r;
  for (int t = 0; t < 1000; ++t) {
    r = env.step(action, obs);
    // The step's observation shows the contacts of the previous step, which the alive bonus uses.
    const bool knees = obs[21] > 0 || obs[22] > 0 || obs[24] > 0 || obs[25] > 0;
    const double pitch = env.world().com_transform(0).getBasis()[2][0];  // -sin(pitch)
    const bool upright = std::abs(std::asin(std::clamp(-pitch, -1.0, 1.0))) < 1.0;
    ASSERT_EQ(env.reward_terms()[0], upright && !knees ? 1.0 : -1.0) << "step " << t;
    dead += env.reward_terms()[0] < 0;
    if (t < 999) {
      ASSERT_FALSE(r.terminated || r.truncated) << "step " << t;
    }
  }
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.truncation, Truncation::time_limit);
  EXPECT_GT(dead, 0);  // without torque it ends up on its knees
  // Settled on the ground, at rest, above it.
  const btVector3 torso = env.world().com_transform(0).getOrigin();
  EXPECT_GT(torso.z(), 0.1);
  EXPECT_LT(torso.z(), 0.8);
  EXPECT_LT(env.world().com_velocity(0).length(), 0.05);
}

}  // namespace
}  // namespace aerl
