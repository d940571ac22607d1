// Pendulum-v1 against its reference equations, computed independently here.

#include "envs/classic/pendulum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.h"

namespace aerl {
namespace {

// Gymnasium's Pendulum-v1 step written out again: the cost on the state before the step,
// the angle wrapped with atan2 instead of a modulo, and the torque terms in float32, as NumPy 2
// evaluates a float32 action times a Python number.
struct Reference {
  double th, thdot;
  double step(float u) {
    u = std::fmin(std::fmax(u, -2.0f), 2.0f);
    const double wrapped = std::atan2(std::sin(th), std::cos(th));
    const float torque_cost = 0.001f * (u * u);
    const double reward = -(wrapped * wrapped + 0.1 * (thdot * thdot) + torque_cost);
    double v = thdot + (3.0 * 10.0 / 2.0 * std::sin(th) + 3.0f * u) * 0.05;
    v = std::fmin(std::fmax(v, -8.0), 8.0);
    th += v * 0.05;
    thdot = v;
    return reward;
  }
};

TEST(PendulumTest, SpecMatchesGymnasium) {
  const auto spec = Pendulum::make_spec();
  EXPECT_EQ(spec->id, "Pendulum-v1");
  EXPECT_EQ(spec->max_episode_steps, 200);
  EXPECT_FALSE(spec->reward_threshold.has_value());
  EXPECT_EQ(spec->observation_space.high, (std::vector<float>{1, 1, 8}));
  EXPECT_EQ(spec->action_space.low, std::vector<float>{-2});
  EXPECT_EQ(spec->action_space.high, std::vector<float>{2});
}

TEST(PendulumTest, StepsFollowTheReferenceEquations) {
  Pendulum env;
  std::vector<float> obs(3);
  env.reset(11, obs);
  Reference ref{env.state().theta, env.state().theta_dot};
  Rng actions(99);
  for (int t = 0; t < 200; ++t) {
    const float u = static_cast<float>(actions.uniform(-3.0, 3.0));  // some outside the box
    const std::vector<float> action{u};
    const StepResult r = env.step(action, obs);
    const double expected = ref.step(u);
    ASSERT_NEAR(r.reward, expected, 1e-9) << "t=" << t;
    ASSERT_NEAR(obs[0], std::cos(ref.th), 1e-6) << "t=" << t;
    ASSERT_NEAR(obs[1], std::sin(ref.th), 1e-6) << "t=" << t;
    ASSERT_NEAR(obs[2], ref.thdot, 1e-5) << "t=" << t;
    ASSERT_FALSE(r.terminated);
    ASSERT_EQ(r.truncated, t == 199);
  }
}

TEST(PendulumTest, CostUsesTheWrappedAngleOfTheStateBeforeTheStep) {
  // Upright after two full turns, at rest: zero cost, whatever the torque does next.
  Pendulum::State s{4.0 * std::numbers::pi, 0.0};
  EXPECT_NEAR(Pendulum::advance(s, 0.0, 10.0), 0.0, 1e-12);
  // Hanging down, spinning at 2 rad/s, full torque: π² + 0.1·4 + 0.001·4.
  s = {std::numbers::pi - 1e-12, 2.0};
  EXPECT_NEAR(Pendulum::advance(s, 2.0, 10.0), -(std::numbers::pi * std::numbers::pi + 0.4 + 0.004),
              1e-9);
}

TEST(PendulumTest, ClipsTorqueAndSpeed) {
  Pendulum::State a{1.0, 7.9}, b{1.0, 7.9};
  EXPECT_EQ(Pendulum::advance(a, 50.0, 10.0), Pendulum::advance(b, 2.0, 10.0));
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.theta_dot, 8.0);  // 7.9 + (15 sin 1 + 6)·0.05 > 8
  EXPECT_DOUBLE_EQ(a.theta, 1.0 + 8.0 * 0.05);
}

TEST(PendulumTest, ResetDrawsAngleAndSpeedUniformly) {
  Pendulum env;
  std::vector<float> obs(3);
  double min_th = 10, max_th = -10, min_v = 10, max_v = -10;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    env.reset(seed, obs);
    const auto& s = env.state();
    min_th = std::min(min_th, s.theta), max_th = std::max(max_th, s.theta);
    min_v = std::min(min_v, s.theta_dot), max_v = std::max(max_v, s.theta_dot);
    ASSERT_FLOAT_EQ(obs[0], static_cast<float>(std::cos(s.theta)));
    // Recorded as Gymnasium draws them: one uniform(-high, high) call for [θ, θ̇].
    ASSERT_EQ(env.reset_draws(), (std::vector<double>{s.theta, s.theta_dot}));
  }
  EXPECT_GE(min_th, -std::numbers::pi);
  EXPECT_LT(max_th, std::numbers::pi);
  EXPECT_LT(min_th, -3.0);
  EXPECT_GT(max_th, 3.0);
  EXPECT_GE(min_v, -1.0);
  EXPECT_LT(max_v, 1.0);
  EXPECT_LT(min_v, -0.99);
  EXPECT_GT(max_v, 0.99);
}

TEST(PendulumTest, SameSeedSameTrajectory) {
  Pendulum a, b;
  std::vector<float> oa(3), ob(3), action{0.7f};
  a.reset(5, oa);
  b.reset(5, ob);
  EXPECT_EQ(oa, ob);
  for (int t = 0; t < 50; ++t) {
    EXPECT_EQ(a.step(action, oa).reward, b.step(action, ob).reward);
    EXPECT_EQ(oa, ob);
  }
  b.reset(6, ob);
  a.reset(5, oa);
  EXPECT_NE(oa, ob);
}

TEST(PendulumTest, GravityIsConfigurable) {
  Pendulum::State a{1.0, 0.0}, b{1.0, 0.0};
  Pendulum::advance(a, 0.0, 10.0);
  Pendulum::advance(b, 0.0, 9.81);
  EXPECT_NEAR(a.theta_dot, 15.0 * std::sin(1.0) * 0.05, 1e-12);
  EXPECT_NEAR(b.theta_dot, 1.5 * 9.81 * std::sin(1.0) * 0.05, 1e-12);
}

}  // namespace
}  // namespace aerl
