#include "core/rollout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aerl {
namespace {

// Reward = the action's first element; terminates after `end_at` steps; limit 10.
class EchoEnv final : public Env {
 public:
  explicit EchoEnv(int end_at)
      : Env(std::make_shared<const EnvSpec>(EnvSpec{.id = "Echo-v0",
                                                    .engine = "test",
                                                    .observation_space = Box::uniform(1, 0, 100),
                                                    .action_space = Box::uniform(1, -1, 1),
                                                    .max_episode_steps = 10})),
        end_at_(end_at) {}

 protected:
  void do_reset(std::uint64_t seed, std::span<float> obs) override {
    t_ = 0;
    obs[0] = static_cast<float>(seed);
  }
  TaskStep do_step(std::span<const float> action, std::span<float> obs) override {
    obs[0] = static_cast<float>(++t_);
    return {action[0], t_ == end_at_};
  }

 private:
  int end_at_, t_ = 0;
};

class ConstantPolicy final : public Policy {
 public:
  void act(std::span<const float>, std::span<float> action) override { action[0] = 0.5f; }
};

TEST(RolloutTest, RunsToTerminationAndObservesEveryStep) {
  EchoEnv env(4);
  ConstantPolicy policy;
  std::vector<float> seen;
  const Episode e = run_episode(env, policy, 9, [&](int t, auto obs, auto, const StepResult& r) {
    seen.push_back(obs[0]);
    EXPECT_EQ(r.terminated, t == 3);
  });
  EXPECT_EQ(e.seed, 9u);
  EXPECT_EQ(e.length, 4);
  EXPECT_DOUBLE_EQ(e.total_reward, 2.0);
  EXPECT_TRUE(e.terminated);
  EXPECT_FALSE(e.truncated);
  // The observer sees the observation *before* each action: the reset one first.
  EXPECT_EQ(seen, (std::vector<float>{9, 1, 2, 3}));
}

TEST(RolloutTest, RunsToTheTimeLimit) {
  EchoEnv env(-1);
  ConstantPolicy policy;
  const Episode e = run_episode(env, policy, 0);
  EXPECT_EQ(e.length, 10);
  EXPECT_TRUE(e.truncated);
  EXPECT_EQ(e.truncation, Truncation::time_limit);
}

TEST(RolloutTest, ReturnStatsUsePopulationStd) {
  std::vector<Episode> episodes(2);
  episodes[0].total_reward = 1.0;
  episodes[1].total_reward = 3.0;
  const MeanStd s = return_stats(episodes);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std, 1.0);
  EXPECT_DOUBLE_EQ(return_stats({}).mean, 0.0);
}

}  // namespace
}  // namespace aerl
