#include "algos/td3.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace aerl {

void Td3Config::validate() const {
  base.validate();
  require_field(policy_noise >= 0, "policy_noise", policy_noise, "≥ 0");
  require_field(noise_clip >= 0, "noise_clip", noise_clip, "≥ 0");
  require_field(policy_delay >= 1, "policy_delay", policy_delay, "≥ 1");
  require_field(exploration_noise >= 0, "exploration_noise", exploration_noise, "≥ 0");
}

ConfigFields Td3Config::fields() {
  return concat(base.fields(), {config_field("policy_noise", policy_noise),
                                 config_field("noise_clip", noise_clip),
                                 config_field("policy_delay", policy_delay),
                                 config_field("exploration_noise", exploration_noise)});
}

Td3::Td3(int obs_dim, int act_dim, const Td3Config& config, Rng rng)
    : ActorCritic(obs_dim, act_dim, config.base, 2, rng), td3_(config) {
  td3_.validate();
}

void Td3::explore(std::span<const float> obs, std::span<float> action) {
  act(obs, action);
  for (float& a : action) {
    a = std::clamp(a + td3_.exploration_noise * static_cast<float>(rng_.normal()), -1.0f, 1.0f);
  }
}

void Td3::update(const ReplayBuffer& buffer) {
  last_flops_ = 0.0;
  sample(buffer, batch_);
  const int n = config_.batch_size;
  // Target policy smoothing: a' = clip(π'(s') + clip(ε, ±c), -1, 1), ε ~ N(0, policy_noise).
  next_action_ = target_actor_.forward(ConstMatrixMap(batch_.next_obs.data(), obs_dim_, n));
  last_flops_ += target_actor_.forward_flops(n);
  for (float& a : next_action_.reshaped()) {
    const float eps = std::clamp(td3_.policy_noise * static_cast<float>(rng_.normal()), -td3_.noise_clip,
                                 td3_.noise_clip);
    a = std::clamp(a + eps, -1.0f, 1.0f);
  }
  // Clipped double-Q targets, then both critics regress on them.
  const Eigen::RowVectorXf& y = targets(batch_, next_action_);
  critic_step(0, batch_, y);
  critic_step(1, batch_, y);
  ++updates_;
  // Delayed actor and target updates.
  if (updates_ % td3_.policy_delay == 0) {
    actor_step(batch_);
    soft_update_targets();
  }
}

}  // namespace aerl
