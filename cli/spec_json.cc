#include "cli/spec_json.h"

namespace aerl::cli {

nlohmann::ordered_json spec_json(const EnvSpec& spec) {
  nlohmann::ordered_json j;
  j["id"] = spec.id;
  j["engine"] = spec.engine;
  j["observation_size"] = spec.observation_space.size();
  j["action_size"] = spec.action_space.size();
  j["action_low"] = spec.action_space.low;
  j["action_high"] = spec.action_space.high;
  j["max_episode_steps"] = spec.max_episode_steps;
  j["reward_threshold"] = spec.reward_threshold ? nlohmann::ordered_json(*spec.reward_threshold)
                                                : nlohmann::ordered_json(nullptr);
  j["out_of_box_actions"] = spec.out_of_box_actions;
  return j;
}

}  // namespace aerl::cli
