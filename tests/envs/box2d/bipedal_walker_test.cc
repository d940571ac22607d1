// BipedalWalker-v3 and BipedalWalkerHardcore-v3: spec, observation, reward, ends and
// determinism against Gymnasium's definitions, recomputed here from the simulator's state.

#include "envs/box2d/bipedal_walker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/policy.h"

namespace aerl {
namespace {

using Sim = box2d::BipedalWalkerSim;

TEST(BipedalWalkerTest, SpecsMatchGymnasium) {
  const auto normal = BipedalWalker::make_spec();
  const auto hardcore = BipedalWalker::make_hardcore_spec();
  EXPECT_EQ(normal->id, "BipedalWalker-v3");
  EXPECT_EQ(hardcore->id, "BipedalWalkerHardcore-v3");
  EXPECT_EQ(normal->max_episode_steps, 1600);
  EXPECT_EQ(hardcore->max_episode_steps, 2000);
  EXPECT_EQ(normal->reward_threshold, 300.0);
  EXPECT_EQ(hardcore->reward_threshold, 300.0);
  const Box& box = normal->observation_space;
  ASSERT_EQ(box.size(), 24u);
  EXPECT_FLOAT_EQ(box.high[0], std::numbers::pi_v<float>);
  EXPECT_EQ(box.high[8], 5.0f);
  EXPECT_EQ(box.low[13], 0.0f);
  EXPECT_EQ(box.low[14], -1.0f);
  EXPECT_EQ(box.high[23], 1.0f);
  EXPECT_EQ(normal->action_space.size(), 4u);
  EXPECT_EQ(BipedalWalker(true).spec().id, "BipedalWalkerHardcore-v3");
}

TEST(BipedalWalkerTest, ObservationIsGymnasiumsScaledState) {
  BipedalWalker env;
  std::vector<float> obs(24);
  env.reset(3, obs);
  const Sim& sim = env.sim();
  const b2Body& hull = sim.hull();
  EXPECT_FLOAT_EQ(obs[0], hull.GetAngle());
  EXPECT_FLOAT_EQ(obs[1], static_cast<float>(2.0 * hull.GetAngularVelocity() / 50));
  EXPECT_FLOAT_EQ(obs[2], static_cast<float>(0.3 * hull.GetLinearVelocity().x * 20 / 50));
  EXPECT_FLOAT_EQ(obs[3], static_cast<float>(0.3 * hull.GetLinearVelocity().y * (40.0 / 3) / 50));
  for (int leg = 0; leg < 2; ++leg) {
    EXPECT_FLOAT_EQ(obs[4 + 5 * leg], sim.joint(2 * leg).GetJointAngle());
    EXPECT_FLOAT_EQ(obs[5 + 5 * leg], static_cast<float>(sim.joint(2 * leg).GetJointSpeed() / 4.0));
    EXPECT_FLOAT_EQ(obs[6 + 5 * leg],
                    static_cast<float>(sim.joint(2 * leg + 1).GetJointAngle() + 1.0));
    EXPECT_FLOAT_EQ(obs[7 + 5 * leg],
                    static_cast<float>(sim.joint(2 * leg + 1).GetJointSpeed() / 6.0));
    EXPECT_EQ(obs[8 + 5 * leg], sim.ground_contact(leg) ? 1.0f : 0.0f);
  }
  std::vector<float> lidar(10);
  sim.lidar(lidar);
  EXPECT_EQ(std::vector<float>(obs.begin() + 14, obs.end()), lidar);
  EXPECT_EQ(env.elapsed_steps(), 0);
}

TEST(BipedalWalkerTest, ObservationsAndLidarStayInBoundsUnderRandomActions) {
  for (const bool hardcore : {false, true}) {
    BipedalWalker env(hardcore);
    std::vector<float> obs(24), action(4);
    RandomPolicy policy(env.spec().action_space);
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      env.reset(seed, obs);
      policy.reset(seed);
      StepResult r;
      int hits = 0;
      do {
        policy.act(obs, action);
        r = env.step(action, obs);
        ASSERT_TRUE(env.spec().observation_space.contains(obs)) << "seed " << seed;
        for (int i = 14; i < 24; ++i) {
          ASSERT_GE(obs[i], 0.0f);
          ASSERT_LE(obs[i], 1.0f);
          hits += obs[i] < 1.0f;
        }
      } while (!r.terminated && !r.truncated && env.elapsed_steps() < 400);
      EXPECT_GT(hits, 0);
    }
  }
}

TEST(BipedalWalkerTest, RewardIsProgressMinusTiltMinusTorque) {
  BipedalWalker env;
  std::vector<float> obs(24), action(4);
  RandomPolicy policy(env.spec().action_space);
  env.reset(1, obs);
  policy.reset(1);
  double x = env.sim().hull().GetPosition().x, angle = env.sim().hull().GetAngle();
  for (int t = 0; t < 300; ++t) {
    policy.act(obs, action);
    action[0] *= 3.0f;  // outside the box: the cost saturates at 1
    const StepResult r = env.step(action, obs);
    if (r.terminated) {
      EXPECT_EQ(r.reward, -100.0);
      break;
    }
    const double nx = env.sim().hull().GetPosition().x, nangle = env.sim().hull().GetAngle();
    double cost = 0.0;
    for (float a : action) cost += 0.00035 * 80 * std::min(1.0, std::abs(double{a}));
    ASSERT_NEAR(r.reward, 130 * (nx - x) / 30 - 5 * (std::abs(nangle) - std::abs(angle)) - cost,
                1e-9)
        << t;
    x = nx, angle = nangle;
  }
}

TEST(BipedalWalkerTest, ZeroTorqueCollapsesAndTheHullHitEndsWithMinus100) {
  BipedalWalker env;
  std::vector<float> obs(24);
  const std::vector<float> zero(4, 0.0f);
  env.reset(0, obs);
  StepResult r;
  do r = env.step(zero, obs);
  while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, -100.0);
  EXPECT_TRUE(env.sim().game_over());
}

std::vector<float> trajectory(BipedalWalker& env, std::uint64_t seed, int steps) {
  std::vector<float> obs(24), action(4), out;
  RandomPolicy policy(env.spec().action_space);
  policy.reset(seed + 100);
  env.reset(seed, obs);
  out = obs;
  for (int t = 0; t < steps; ++t) {
    policy.act(obs, action);
    const StepResult r = env.step(action, obs);
    out.insert(out.end(), obs.begin(), obs.end());
    out.push_back(static_cast<float>(r.reward));
    if (r.terminated || r.truncated) break;
  }
  return out;
}

TEST(BipedalWalkerTest, SameSeedSameEpisodeAfterAnyHistory) {
  for (const bool hardcore : {false, true}) {
    BipedalWalker a(hardcore), b(hardcore);
    const auto first = trajectory(a, 4, 200);
    trajectory(a, 5, 100);
    EXPECT_EQ(trajectory(a, 4, 200), first);
    EXPECT_EQ(trajectory(b, 4, 200), first);
    EXPECT_NE(trajectory(b, 6, 200), first);
  }
}

}  // namespace
}  // namespace aerl
