#pragma once
/// @file A test environment whose return is known from the action: AERL's and ERL's tests score
/// scripted actors with it.

#include <memory>

#include "core/env.h"

namespace aerl::testing {

/// Reward = the action each step, 10 steps per episode: fitness = 10 · action.
class ActionRewardEnv final : public Env {
 public:
  ActionRewardEnv()
      : Env(std::make_shared<const EnvSpec>(EnvSpec{.id = "ActionReward-v0",
                                                    .engine = "test",
                                                    .observation_space = Box::uniform(1, -1, 1),
                                                    .action_space = Box::uniform(1, -1, 1),
                                                    .max_episode_steps = 10})) {}

 protected:
  void do_reset(std::uint64_t, std::span<float> obs) override { obs[0] = 0.0f; }
  TaskStep do_step(std::span<const float> action, std::span<float> obs) override {
    obs[0] = 0.0f;
    return {action[0], false};
  }
};

}  // namespace aerl::testing
