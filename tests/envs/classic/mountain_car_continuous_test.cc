// MountainCarContinuous-v0 against its reference equations, computed independently here.

#include "envs/classic/mountain_car_continuous.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"

namespace aerl {
namespace {

// Gymnasium's step in its own if-statement form, with NumPy 2's types written out: the state is
// float32 (double before the first step), the action float32, and an operation of a float32
// with a Python number rounds the number to float32 first; the clipped force is Python's ±1.0.
template <typename Real>
struct Reference {
  Real x, v;
  double step(float a, bool* done) {
    Real position = x, velocity = v;
    const double cos_term = 0.0025 * std::cos(static_cast<double>(Real(3) * position));
    if (a < -1.0f || a > 1.0f) {
      const double force = a < -1.0f ? -1.0 : 1.0;
      velocity += static_cast<Real>(force * 0.0015 - cos_term);
    } else {
      velocity += static_cast<Real>(a * 0.0015f - static_cast<float>(cos_term));
    }
    if (velocity > Real(0.07)) velocity = Real(0.07);
    if (velocity < Real(-0.07)) velocity = Real(-0.07);
    position += velocity;
    if (position > Real(0.6)) position = Real(0.6);
    if (position < Real(-1.2)) position = Real(-1.2);
    if (position == Real(-1.2) && velocity < 0) velocity = 0;
    *done = position >= Real(0.45) && velocity >= 0;
    x = position;
    v = velocity;
    return (*done ? 100.0 : 0.0) - std::pow(double{a}, 2) * 0.1;
  }
};

TEST(MountainCarContinuousTest, SpecMatchesGymnasium) {
  const auto spec = MountainCarContinuous::make_spec();
  EXPECT_EQ(spec->max_episode_steps, 999);
  EXPECT_EQ(spec->reward_threshold, 90.0);
  EXPECT_EQ(spec->observation_space.low, (std::vector<float>{-1.2f, -0.07f}));
  EXPECT_EQ(spec->observation_space.high, (std::vector<float>{0.6f, 0.07f}));
}

TEST(MountainCarContinuousTest, StepsFollowTheReferenceEquationsAsNumPy2RoundsThem) {
  MountainCarContinuous env;
  std::vector<float> obs(2);
  env.reset(3, obs);
  // The first step starts from the unrounded float64 draw, the next ones from float32 states.
  ASSERT_EQ(env.reset_draws().size(), 1u);
  Reference<double> first{env.reset_draws()[0], 0.0};
  EXPECT_EQ(obs[0], static_cast<float>(first.x));
  Reference<float> ref{};
  Rng actions(4);
  for (int t = 0; t < 999; ++t) {
    // Mostly pushing right with noise, some actions outside the box.
    const float a = static_cast<float>(actions.uniform(-1.2, 1.6));
    const std::vector<float> action{a};
    bool done = false;
    double expected = 0.0;
    if (t == 0) {
      expected = first.step(a, &done);
      ref = {static_cast<float>(first.x), static_cast<float>(first.v)};
    } else {
      expected = ref.step(a, &done);
    }
    const StepResult r = env.step(action, obs);
    ASSERT_EQ(obs[0], ref.x) << "t=" << t;
    ASSERT_EQ(obs[1], ref.v) << "t=" << t;
    ASSERT_EQ(r.reward, expected) << "t=" << t;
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
