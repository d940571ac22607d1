// AntBulletEnv-v0: masses from its geometry, a floating base with a 3-D orientation in the
// observation, legs that carry it, and the terminations of a flipped or sunken ant.

#include "envs/bullet/ant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/envs/bullet/robot_test_util.h"

namespace aerl {
namespace {

constexpr double kPi = std::numbers::pi;

// Puts every ankle in the middle of its range, at rest.
void ankles_to_mid_range(Ant& env) {
  MultibodyWorld& w = env.world();
  for (int k = 1; k < 8; k += 2) {
    const JointInfo& j = w.joints()[env.actuated_joint(k)];
    w.set_joint_state(env.actuated_joint(k), 0.5 * (j.lower + j.upper), 0.0);
  }
}

TEST(AntTest, LinkMassesAreWhatTheGeometryImplies) {
  Ant env;
  const auto& b = env.world().bodies();
  ASSERT_EQ(b.size(), 13u);
  EXPECT_NEAR(b[0].mass, 1000.0 * 4.0 / 3.0 * kPi * 0.25 * 0.25 * 0.25, 1e-9);  // torso sphere
  EXPECT_EQ(b[0].link, -1);                                                     // the floating base
  EXPECT_FALSE(env.world().multibody()->hasFixedBase());
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(b[1 + 3 * leg].mass, test::capsule_mass(0.08, 0.2 * std::sqrt(2.0)),
                test::single_precision(b[1 + 3 * leg].mass));
    EXPECT_NEAR(b[2 + 3 * leg].mass, test::capsule_mass(0.08, 0.2 * std::sqrt(2.0)),
                test::single_precision(b[2 + 3 * leg].mass));
    EXPECT_NEAR(b[3 + 3 * leg].mass, test::capsule_mass(0.08, 0.4 * std::sqrt(2.0)),
                test::single_precision(b[3 + 3 * leg].mass));
  }
  for (int k = 0; k < 8; ++k) EXPECT_DOUBLE_EQ(env.torque_scale(k), 250.0);
}

TEST(AntTest, AnklesKeepTheirUnnormalisedAxesAsInPyBullet) {
  // The file's ankle axes are (±1, 1, 0): PyBullet's importer keeps their length √2, which gives
  // each ankle twice the generalised inertia of a unit axis.
  Ant env;
  const btMultiBody& mb = *env.world().multibody();
  for (int k = 0; k < 8; ++k) {
    const double length =
        mb.getLink(env.world().joints()[env.actuated_joint(k)].link).getAxisTop(0).length();
    EXPECT_NEAR(length, k % 2 ? std::sqrt(2.0) : 1.0, 1e-6) << "actuated joint " << k;
  }
}

TEST(AntTest, WithAnklesInRangeItStandsOnItsLegsWithoutTorque) {
  Ant env;
  std::vector<float> obs(28), action(8, 0.0f);
  env.reset(3, obs);
  ankles_to_mid_range(env);
  for (int t = 0; t < 300; ++t) {
    const StepResult r = env.step(action, obs);
    ASSERT_FALSE(r.terminated) << "step " << t;
    ASSERT_EQ(env.reward_terms()[0], 1.0);
  }
  const double z = env.world().com_transform(0).getOrigin().z();
  EXPECT_GT(z, 0.3);
  EXPECT_LT(z, 0.75);
  EXPECT_LT(env.world().com_velocity(0).length(), 0.05);
  int feet_down = 0;
  for (int f = 24; f < 28; ++f) feet_down += obs[f] > 0.0f;
  EXPECT_EQ(feet_down, 4);
}

TEST(AntTest, ResetLeavesAnklesOutsideTheirRangeAndWithoutTorqueItSinksOntoItsTorso) {
  // q ~ U(-0.1, 0.1) puts every ankle 0.42 to 0.62 rad outside [30°, 100°] (or its mirror).
  // Bullet's limit constraint stops further violation but corrects one deeper than 0.04 rad
  // only through split impulses, which btMultiBody constraints do not have: as in PyBullet,
  // the legs stay flat and the torso sphere lands on the ground.
  Ant env;
  const auto [length, last] = test::zero_action_episode(env, 0);
  EXPECT_TRUE(last.terminated);
  EXPECT_LT(length, 40);
  EXPECT_LT(env.world().com_transform(0).getOrigin().z(), 0.26);
}

TEST(AntTest, FlippedOverItTerminates) {
  Ant env;
  std::vector<float> obs(28), action(8, 0.0f);
  env.reset(4, obs);
  ankles_to_mid_range(env);
  env.world().set_base_transform(
      btTransform(btQuaternion(btVector3(1, 0, 0), kPi), btVector3(0, 0, 0.6)));
  int t = 0;
  StepResult r;
  do {
    r = env.step(action, obs);
  } while (!r.terminated && ++t < 200);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(env.reward_terms()[0], -1.0);
}

TEST(AntTest, ObservationCarriesRollPitchAndTheHeadingRelativeToYaw) {
  Ant env;
  std::vector<float> obs(28), action(8, 0.0f);
  env.reset(5, obs);
  ankles_to_mid_range(env);
  // Turned 90° left and rolled by 0.3 rad: the target at +x lies 90° to the right.
  const btQuaternion turn =
      btQuaternion(btVector3(0, 0, 1), kPi / 2) * btQuaternion(btVector3(1, 0, 0), 0.3);
  env.world().set_base_transform(btTransform(turn, btVector3(0, 0, 1.0)));
  env.step(action, obs);
  EXPECT_NEAR(obs[1], -1.0, 0.01);  // sin(angle to target - yaw)
  EXPECT_NEAR(obs[2], 0.0, 0.05);   // cos
  EXPECT_NEAR(obs[6], 0.3, 0.02);   // roll
  EXPECT_NEAR(obs[7], 0.0, 0.02);   // pitch
}

}  // namespace
}  // namespace aerl
