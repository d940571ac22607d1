// SwimmerBulletEnv-v0: MuJoCo's swimmer in a viscous medium: a travelling wave swims, the same
// strokes without phase lag hardly do; reward, spaces, no termination, determinism.

#include "envs/bullet/swimmer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace aerl {
namespace {

// Forward distance of the root slider after `steps` steps of a_k = sin(2πt/T - k·lag).
double stroke_distance(Swimmer& env, std::uint64_t seed, double lag, int steps) {
  std::vector<float> obs(8), action(2);
  env.reset(seed, obs);
  const double start = env.x();
  for (int t = 0; t < steps; ++t) {
    for (int k = 0; k < 2; ++k)
      action[k] = static_cast<float>(std::sin(2 * std::numbers::pi * t / 40.0 - k * lag));
    env.step(action, obs);
  }
  return env.x() - start;
}

TEST(SwimmerTest, ATravellingWaveSwimsAndTheSameStrokesWithoutLagHardlyDo) {
  Swimmer env;
  double wave = 0.0, in_phase = 0.0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    wave += stroke_distance(env, seed, std::numbers::pi / 2, 500) / 3;
    in_phase += stroke_distance(env, seed, 0.0, 500) / 3;
  }
  EXPECT_GT(wave, 1.5);  // metres in 20 s
  EXPECT_LT(std::abs(in_phase), wave / 3);
}

TEST(SwimmerTest, ModelIsMuJoCosAndItsInertiaBoxesAreLongAndThin) {
  Swimmer env;
  const auto& bodies = env.world().bodies();
  ASSERT_EQ(bodies.size(), 3u);
  const FluidDrag drag(env.world(), Swimmer::kMedium);
  for (std::size_t b = 0; b < 3; ++b) {
    EXPECT_NEAR(bodies[b].mass, 1000 * std::numbers::pi * 0.01 * (4.0 / 3.0 * 0.1 + 1.0), 1e-6);
    const btVector3 box = drag.boxes()[b];
    EXPECT_NEAR(box.y(), box.z(), 1e-12);
    EXPECT_NEAR(box.x() / box.y(), 6.64, 0.01);  // sideways against lengthwise quadratic drag
  }
  for (int k = 0; k < 2; ++k) EXPECT_DOUBLE_EQ(env.torque_scale(k), 150.0);
}

TEST(SwimmerTest, RewardIsTheSlidersSpeedMinusATinyControlCostAndItNeverEnds) {
  Swimmer env;
  const EnvSpec& spec = env.spec();
  EXPECT_EQ(spec.observation_space.size(), 8u);
  EXPECT_EQ(spec.action_space.size(), 2u);
  EXPECT_EQ(spec.max_episode_steps, 1000);
  EXPECT_EQ(spec.reward_threshold, 360.0);
  std::vector<float> obs(8), action{0.8f, -2.0f};
  env.reset(1, obs);
  for (int t = 0; t < 1000; ++t) {
    const double before = env.x();
    const StepResult r = env.step(action, obs);
    const double expected = (env.x() - before) / 0.04 - 1e-4 * (0.64 + 4.0);
    ASSERT_NEAR(r.reward, expected, 1e-9) << "step " << t;
    ASSERT_FALSE(r.terminated);
    ASSERT_EQ(r.truncated, t == 999);
    action[0] = -action[0];
  }
  // The observation is the root angle and joint angles, then every velocity.
  EXPECT_FLOAT_EQ(obs[0], static_cast<float>(env.world().joint_position(2)));
  EXPECT_FLOAT_EQ(obs[3], static_cast<float>(env.world().joint_velocity(0)));
}

TEST(SwimmerTest, SameSeedSameEpisode) {
  Swimmer a, b;
  std::vector<float> oa(8), ob(8), action{0.5f, -0.5f};
  a.reset(9, oa);
  b.reset(9, ob);
  EXPECT_EQ(oa, ob);
  for (int t = 0; t < 100; ++t) {
    EXPECT_EQ(a.step(action, oa).reward, b.step(action, ob).reward);
    EXPECT_EQ(oa, ob);
  }
  b.reset(10, ob);
  a.reset(9, oa);
  EXPECT_NE(oa, ob);
}

}  // namespace
}  // namespace aerl
