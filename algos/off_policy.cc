#include "algos/off_policy.h"

#include <stdexcept>

#include "core/mlp_policy.h"

namespace aerl {

OffPolicyAlgorithm::OffPolicyAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, Rng rng)
    : learner_(std::move(learner)),
      env_(env),
      rng_(rng),
      buffer_(static_cast<std::size_t>(learner_->base_config().buffer_size),
              static_cast<int>(env.spec().observation_space.size()),
              static_cast<int>(env.spec().action_space.size())),
      obs_(env.spec().observation_space.size()),
      next_obs_(obs_.size()),
      action_(env.spec().action_space.size()),
      env_action_(action_.size()) {}

long OffPolicyAlgorithm::run_iteration(long /*max_steps: one step is always within it*/) {
  if (!running_) {
    env_.reset(rng_.next_u64(), obs_);
    learner_->start_episode();
    episode_return_ = 0.0;
    running_ = true;
  }
  if (random_actions_.value_or(steps_ < learner_->base_config().random_steps)) {
    for (float& a : action_) a = static_cast<float>(rng_.uniform(-1.0, 1.0));
  } else {
    learner_->explore(obs_, action_);
  }
  env_action_ = action_;
  scale_to_box(env_.spec().action_space, env_action_);
  const StepResult r = env_.step(env_action_, next_obs_);
  ++steps_;
  episode_return_ += r.reward;
  if (bad_state(r.truncation)) {
    ++unstable_;
  } else {
    buffer_.add(obs_, action_, static_cast<float>(r.reward), next_obs_, r.terminated);
  }
  if (steps_ >= learner_->base_config().learning_starts) learner_->update(buffer_);
  if (r.terminated || r.truncated) {
    running_ = false;
    ++episodes_;
    last_return_ = episode_return_;
  } else {
    obs_.swap(next_obs_);
  }
  return 1;
}

std::vector<std::string> OffPolicyAlgorithm::log_columns() const {
  std::vector<std::string> columns{"updates", "train_return", "unstable_episodes"};
  for (std::string& c : learner_->log_columns()) columns.push_back(std::move(c));
  return columns;
}

std::vector<double> OffPolicyAlgorithm::log_values() const {
  std::vector<double> values{static_cast<double>(learner_->updates()), last_return_,
                             static_cast<double>(unstable_)};
  for (double v : learner_->log_values()) values.push_back(v);
  return values;
}

void OffPolicyAlgorithm::save(StateWriter& out) const {
  if (running_) throw std::logic_error("OffPolicyAlgorithm::save during an episode");
  out.section("off_policy");
  learner_->save(out);
  rng_.save(out);
  for (long v : {steps_, episodes_, unstable_}) out.put(v);
  out.put(last_return_);
}

void OffPolicyAlgorithm::load(StateReader& in) {
  in.section("off_policy");
  learner_->load(in);
  rng_.load(in);
  for (long* v : {&steps_, &episodes_, &unstable_}) in.get(*v);
  in.get(last_return_);
  running_ = false;
}

}  // namespace aerl
