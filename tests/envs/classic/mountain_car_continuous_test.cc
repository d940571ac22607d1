// MountainCarContinuous-v0 against its reference equations, computed independently here.

#include "envs/classic/mountain_car_continuous.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"

namespace aerl {
namespace {

// Gymnasium's step in its own if-statement form, on float32 state.
struct Reference {
  float x, v;
  double step(double a, bool* done) {
    double position = x, velocity = v;
    double force = a < -1.0 ? -1.0 : (a > 1.0 ? 1.0 : a);
    velocity += force * 0.0015 - 0.0025 * std::cos(3 * position);
    if (velocity > 0.07) velocity = 0.07;
    if (velocity < -0.07) velocity = -0.07;
    position += velocity;
    if (position > 0.6) position = 0.6;
    if (position < -1.2) position = -1.2;
    if (position == -1.2 && velocity < 0) velocity = 0;
    *done = position >= 0.45 && velocity >= 0;
    x = static_cast<float>(position);
    v = static_cast<float>(velocity);
    return (*done ? 100.0 : 0.0) - std::pow(a, 2) * 0.1;
  }
};

TEST(MountainCarContinuousTest, SpecMatchesGymnasium) {
  const auto spec = MountainCarContinuous::make_spec();
  EXPECT_EQ(spec->max_episode_steps, 999);
  EXPECT_EQ(spec->reward_threshold, 90.0);
  EXPECT_EQ(spec->observation_space.low, (std::vector<float>{-1.2f, -0.07f}));
  EXPECT_EQ(spec->observation_space.high, (std::vector<float>{0.6f, 0.07f}));
}

TEST(MountainCarContinuousTest, StepsFollowTheReferenceEquationsInFloat32) {
  MountainCarContinuous env;
  std::vector<float> obs(2);
  env.reset(3, obs);
  Reference ref{obs[0], obs[1]};
  Rng actions(4);
  for (int t = 0; t < 999; ++t) {
    // Mostly pushing right with noise, some actions outside the box.
    const float a = static_cast<float>(actions.uniform(-1.2, 1.6));
    const std::vector<float> action{a};
    bool done = false;
    const double expected = ref.step(a, &done);
    const StepResult r = env.step(action, obs);
    ASSERT_EQ(obs[0], ref.x) << "t=" << t;
    ASSERT_EQ(obs[1], ref.v) << "t=" << t;
    ASSERT_DOUBLE_EQ(r.reward, expected) << "t=" << t;
    ASSERT_EQ(r.terminated, done);
    if (done) break;
  }
}

TEST(MountainCarContinuousTest, LeftWallStopsTheCar) {
  MountainCarContinuous::State s{-1.19f, -0.05f};
  MountainCarContinuous::advance(s, -1.0);
  EXPECT_EQ(s.position, -1.2f);
  EXPECT_EQ(s.velocity, 0.0f);
}

TEST(MountainCarContinuousTest, GoalGivesHundredMinusCostOfTheUnclippedAction) {
  MountainCarContinuous::State s{0.44f, 0.05f};
  const auto outcome = MountainCarContinuous::advance(s, 3.0);
  EXPECT_TRUE(outcome.terminated);
  EXPECT_DOUBLE_EQ(outcome.reward, 100.0 - 0.9);
  // Clipped force: the same state as with a = 1.
  MountainCarContinuous::State t{0.44f, 0.05f};
  MountainCarContinuous::advance(t, 1.0);
  EXPECT_EQ(s.position, t.position);
  EXPECT_EQ(s.velocity, t.velocity);
}

TEST(MountainCarContinuousTest, ZeroActionTruncatesAt999) {
  MountainCarContinuous env;
  std::vector<float> obs(2), action{0.0f};
  env.reset(0, obs);
  EXPECT_GE(obs[0], -0.6f);
  EXPECT_LE(obs[0], -0.4f);
  EXPECT_EQ(obs[1], 0.0f);
  StepResult r;
  int steps = 0;
  do {
    r = env.step(action, obs);
    ++steps;
    ASSERT_EQ(r.reward, 0.0);
  } while (!r.terminated && !r.truncated);
  EXPECT_EQ(steps, 999);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

}  // namespace
}  // namespace aerl
