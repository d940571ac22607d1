#include "algos/actor_critic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/compute.h"

namespace aerl {

void ActorCriticConfig::validate() const {
  for (int w : actor_hidden) require_field(w >= 1, "actor_hidden[]", w, "≥ 1");
  for (int w : critic_hidden) require_field(w >= 1, "critic_hidden[]", w, "≥ 1");
  require_field(final_layer_scale > 0, "final_layer_scale", final_layer_scale, "> 0");
  require_field(actor_lr > 0, "actor_lr", actor_lr, "> 0");
  require_field(critic_lr > 0, "critic_lr", critic_lr, "> 0");
  require_field(critic_max_grad_norm >= 0, "critic_max_grad_norm", critic_max_grad_norm,
                "≥ 0 (0 = no clip)");
  require_field(gamma >= 0 && gamma <= 1, "gamma", gamma, "in [0, 1]");
  require_field(tau > 0 && tau <= 1, "tau", tau, "in (0, 1]");
  require_field(batch_size >= 1, "batch_size", batch_size, "≥ 1");
  require_field(buffer_size >= batch_size, "buffer_size", buffer_size, "≥ batch_size");
  require_field(random_steps >= 0, "random_steps", random_steps, "≥ 0");
  require_field(learning_starts >= 1, "learning_starts", learning_starts, "≥ 1");
}

ConfigFields ActorCriticConfig::fields() {
  return {config_field("actor_hidden", actor_hidden),
          config_field("critic_hidden", critic_hidden),
          config_field("actor_activation", actor_activation),
          config_field("critic_activation", critic_activation),
          config_field("actor_layer_norm", actor_layer_norm),
          config_field("critic_layer_norm", critic_layer_norm),
          config_field("final_layer_scale", final_layer_scale),
          config_field("actor_lr", actor_lr),
          config_field("critic_lr", critic_lr),
          config_field("critic_max_grad_norm", critic_max_grad_norm),
          config_field("gamma", gamma),
          config_field("tau", tau),
          config_field("batch_size", batch_size),
          config_field("buffer_size", buffer_size),
          config_field("random_steps", random_steps),
          config_field("learning_starts", learning_starts)};
}

ActorCritic::ActorCritic(int obs_dim, int act_dim, const ActorCriticConfig& config,
                         int critic_count, Rng rng, ActorOutput output)
    : obs_dim_(obs_dim),
      act_dim_(act_dim),
      has_target_actor_(output.target),
      rng_(rng),
      actor_(MlpSpec::of(obs_dim, config.actor_hidden, output.rows > 0 ? output.rows : act_dim,
                         config.actor_activation, output.activation,
                         config.actor_layer_norm.flags(config.actor_hidden.size()))),
      target_actor_(output.target ? actor_.spec() : MlpSpec{{1, 1}}),
      actor_opt_(actor_.parameter_count(), AdamConfig{.learning_rate = config.actor_lr}) {
  config.validate();
  actor_.init(rng_, config.final_layer_scale);
  if (has_target_actor_) hard_copy(target_actor_, actor_);
  const MlpSpec critic_spec = MlpSpec::of(
      obs_dim + act_dim, config.critic_hidden, 1, config.critic_activation,
      OutputActivation::linear, config.critic_layer_norm.flags(config.critic_hidden.size()));
  for (int i = 0; i < critic_count; ++i) {
    critics_.emplace_back(critic_spec);
    critics_.back().init(rng_, config.final_layer_scale);
    target_critics_.push_back(critics_.back());
    critic_opts_.emplace_back(critics_.back().parameter_count(),
                              AdamConfig{.learning_rate = config.critic_lr,
                                         .max_grad_norm = config.critic_max_grad_norm});
  }
  grads_.resize(actor_.parameter_count());
  target_q_.resize(critic_count);
  critic_q_.resize(critic_count);
  critic_dq_.resize(critic_count);
  critic_grads_.assign(critic_count, AlignedVector<float>(critics_.front().parameter_count()));
}

void ActorCritic::act(std::span<const float> obs, std::span<float> action) {
  actor_.forward(obs, action);
}

void ActorCritic::update(const ReplayBuffer& buffer) {
  const int n = base_config().batch_size;
  buffer.sample(n, rng_, batch_);
  update(batch_);
}

void ActorCritic::update(const TransitionBatch& batch) {
  ++updates_;
  improve(batch);
  // A step that left a parameter infinite or NaN: every later action and loss would be so too.
  auto finite = [](const Mlp& net) {
    return Eigen::Map<const Eigen::ArrayXf>(net.parameters().data(),
                                            static_cast<Eigen::Index>(net.parameter_count()))
        .allFinite();
  };
  const bool actor_finite = finite(actor_);
  if (!actor_finite || !std::all_of(critics_.begin(), critics_.end(), finite)) {
    throw LearnerDiverged(std::string("the ") + (actor_finite ? "critic" : "actor") +
                          "'s parameters are no longer finite after update " +
                          std::to_string(updates_) + "; lower actor_lr or critic_lr");
  }
}

Matrix& ActorCritic::next_actions(const TransitionBatch& batch) {
  next_action_ =
      target_actor_.forward(ConstMatrixMap(batch.next_obs.data(), obs_dim_, batch.obs.cols()));
  return next_action_;
}

const Matrix& ActorCritic::critic_input(const Matrix& obs, const Matrix& action,
                                        Matrix& into) const {
  into.resize(obs_dim_ + act_dim_, obs.cols());
  into.topRows(obs_dim_) = obs;
  into.bottomRows(act_dim_) = action;
  return into;
}

bool ActorCritic::worth_a_thread(long batch) const {
  return threads() > 1 && batch * static_cast<long>(critics_[0].parameter_count()) >= kParallelWork;
}

bool ActorCritic::parallel_critics(long batch) const {
  return critic_count() > 1 && worth_a_thread(batch);
}

const Eigen::RowVectorXf& ActorCritic::targets(const TransitionBatch& batch,
                                               const Matrix& next_action,
                                               const Eigen::RowVectorXf* bonus) {
  const Matrix& input = critic_input(batch.next_obs, next_action, target_input_);
  const ConstMatrixMap in(input.data(), input.rows(), input.cols());
  const int count = critic_count();
#pragma omp parallel for num_threads(std::min(threads(), count)) if (parallel_critics(input.cols()))
  for (int i = 0; i < count; ++i) target_q_[i] = target_critics_[i].forward(in);
  y_ = target_q_[0];
  for (int i = 1; i < count; ++i) y_ = y_.cwiseMin(target_q_[i]);
  if (bonus != nullptr) y_ += *bonus;
  y_ = batch.reward + base_config().gamma * batch.not_done.cwiseProduct(y_);
  return y_;
}

void ActorCritic::critic_forwards(const TransitionBatch& batch) {
  const Matrix& input = critic_input(batch.obs, batch.action, critic_input_);
  const int n = static_cast<int>(input.cols());
  const int count = critic_count();
#pragma omp parallel for num_threads(std::min(threads(), count)) if (parallel_critics(n))
  for (int i = 0; i < count; ++i) {
    critic_q_[i] = critics_[i].forward(ConstMatrixMap(input.data(), input.rows(), n));
  }
}

void ActorCritic::critic_regressions(const Eigen::RowVectorXf& y, float scale) {
  const int n = static_cast<int>(y.size());
  const int count = critic_count();
#pragma omp parallel for num_threads(std::min(threads(), count)) if (parallel_critics(n))
  for (int i = 0; i < count; ++i) {
    Mlp& critic = critics_[i];
    // d/dq of scale·mean((q − y)²).
    critic_dq_[i] = (2.0f * scale / static_cast<float>(n)) * (critic_q_[i] - y);
    std::span<float> grads(critic_grads_[i].data(), critic.parameter_count());
    critic.backward(ConstMatrixMap(critic_dq_[i].data(), 1, n), grads);
    critic_opts_[i].step(critic.parameters(), grads);
  }
}

void ActorCritic::critic_steps(const TransitionBatch& batch, const Eigen::RowVectorXf& y,
                               float scale) {
  critic_forwards(batch);
  critic_regressions(y, scale);
}

void ActorCritic::actor_step(const TransitionBatch& batch) {
  const int n = static_cast<int>(batch.obs.cols());
  const ConstMatrixMap pi = actor_.forward(ConstMatrixMap(batch.obs.data(), obs_dim_, n));
  const Matrix& input = critic_input(batch.obs, pi, critic_input_);
  Mlp& critic = critics_[0];
  critic.forward(ConstMatrixMap(input.data(), input.rows(), n));
  // d/dq of −mean(q), back through the critic to its action inputs, then through the actor.
  dq_.setConstant(n, -1.0f / static_cast<float>(n));
  critic_grad_input_.resize(obs_dim_ + act_dim_, n);
  MatrixMap grad_input(critic_grad_input_.data(), obs_dim_ + act_dim_, n);
  critic.backward(ConstMatrixMap(dq_.data(), 1, n), {}, &grad_input);
  action_grad_ = critic_grad_input_.bottomRows(act_dim_);
  std::span<float> grads(grads_.data(), actor_.parameter_count());
  actor_.backward(ConstMatrixMap(action_grad_.data(), act_dim_, n), grads);
  actor_opt_.step(actor_.parameters(), grads);
}

void ActorCritic::soft_update_targets() {
  const float tau = base_config().tau;
  if (has_target_actor_) soft_update(target_actor_, actor_, tau);
  for (std::size_t i = 0; i < critics_.size(); ++i)
    soft_update(target_critics_[i], critics_[i], tau);
}

void ActorCritic::save(StateWriter& out) const {
  out.section("learner");
  rng_.save(out);
  out.put(actor_.parameters());
  if (has_target_actor_) out.put(target_actor_.parameters());
  for (std::size_t i = 0; i < critics_.size(); ++i) {
    out.put(critics_[i].parameters());
    out.put(target_critics_[i].parameters());
  }
  actor_opt_.save(out);
  for (const Adam& opt : critic_opts_) opt.save(out);
  out.put(updates_);
  save_own(out);
}

void ActorCritic::load(StateReader& in) {
  in.section("learner");
  rng_.load(in);
  in.get(actor_.parameters());
  if (has_target_actor_) in.get(target_actor_.parameters());
  for (std::size_t i = 0; i < critics_.size(); ++i) {
    in.get(critics_[i].parameters());
    in.get(target_critics_[i].parameters());
  }
  actor_opt_.load(in);
  for (Adam& opt : critic_opts_) opt.load(in);
  in.get(updates_);
  load_own(in);
}

}  // namespace aerl
