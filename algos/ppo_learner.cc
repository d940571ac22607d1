#include "algos/ppo_learner.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "algos/actor_critic.h"
#include "core/gaussian_head.h"

namespace aerl {
namespace {

bool finite(std::span<const float> values) {
  return std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); });
}

}  // namespace

void PpoConfig::validate() const {
  for (int w : actor_hidden) require_field(w >= 1, "actor_hidden[]", w, "≥ 1");
  for (int w : critic_hidden) require_field(w >= 1, "critic_hidden[]", w, "≥ 1");
  require_field(true, "log_std_init", log_std_init, "(0: σ = 1)");
  require_field(learning_rate > 0, "learning_rate", learning_rate, "> 0");
  require_field(adam_epsilon > 0, "adam_epsilon", adam_epsilon, "> 0");
  require_field(n_envs >= 1 && n_envs <= 1024, "n_envs", n_envs, "in [1, 1024]");
  require_field(n_steps >= 1, "n_steps", n_steps, "≥ 1");
  require_field(batch_size >= 1, "batch_size", batch_size, "≥ 1");
  require_field(n_epochs >= 1, "n_epochs", n_epochs, "≥ 1");
  require_field(gamma >= 0 && gamma <= 1, "gamma", gamma, "in [0, 1]");
  require_field(gae_lambda > 0 && gae_lambda <= 1, "gae_lambda", gae_lambda, "in (0, 1]");
  require_field(clip_range > 0, "clip_range", clip_range, "> 0");
  require_field(ent_coef >= 0, "ent_coef", ent_coef, "≥ 0");
  require_field(vf_coef >= 0, "vf_coef", vf_coef, "≥ 0");
  require_field(max_grad_norm > 0, "max_grad_norm", max_grad_norm, "> 0");
  require_field(clip_observations > 0, "clip_observations", clip_observations, "> 0");
  require_field(clip_rewards > 0, "clip_rewards", clip_rewards, "> 0");
  const long rollout = static_cast<long>(n_steps) * n_envs;
  if (rollout % batch_size != 0) {
    throw std::invalid_argument("batch_size is " + std::to_string(batch_size) +
                                ", which does not divide the rollout's " + std::to_string(rollout) +
                                " transitions (n_steps " + std::to_string(n_steps) + " × n_envs " +
                                std::to_string(n_envs) +
                                "); every minibatch must have batch_size transitions");
  }
}

ConfigFields PpoConfig::fields() {
  return {config_field("actor_hidden", actor_hidden),
          config_field("critic_hidden", critic_hidden),
          config_field("activation", activation),
          config_field("ortho_init", ortho_init),
          config_field("log_std_init", log_std_init),
          config_field("learning_rate", learning_rate),
          config_field("adam_epsilon", adam_epsilon),
          config_field("n_envs", n_envs),
          config_field("n_steps", n_steps),
          config_field("batch_size", batch_size),
          config_field("n_epochs", n_epochs),
          config_field("gamma", gamma),
          config_field("gae_lambda", gae_lambda),
          config_field("clip_range", clip_range),
          config_field("ent_coef", ent_coef),
          config_field("vf_coef", vf_coef),
          config_field("max_grad_norm", max_grad_norm),
          config_field("normalize_advantage", normalize_advantage),
          config_field("normalize_observations", normalize_observations),
          config_field("normalize_rewards", normalize_rewards),
          config_field("clip_observations", clip_observations),
          config_field("clip_rewards", clip_rewards)};
}

PpoLearner::PpoLearner(int obs_dim, int act_dim, const PpoConfig& config, Rng& rng)
    : config_((config.validate(), config)),
      actor_(MlpSpec::of(obs_dim, config.actor_hidden, act_dim, config.activation)),
      critic_(MlpSpec::of(obs_dim, config.critic_hidden, 1, config.activation)),
      log_std_(Eigen::VectorXf::Constant(act_dim, config.log_std_init)),
      actor_opt_(actor_.parameter_count(),
                 {.learning_rate = config.learning_rate, .epsilon = config.adam_epsilon}),
      critic_opt_(critic_.parameter_count(),
                  {.learning_rate = config.learning_rate, .epsilon = config.adam_epsilon}),
      log_std_opt_(static_cast<std::size_t>(act_dim),
                   {.learning_rate = config.learning_rate, .epsilon = config.adam_epsilon}),
      grads_(actor_.parameter_count() + critic_.parameter_count() + act_dim) {
  if (config.ortho_init) {
    // Stable-Baselines3's gains: √2 for hidden layers, 0.01 for the mean, 1 for the value.
    actor_.init_orthogonal(rng, std::sqrt(2.0f), 0.01f);
    critic_.init_orthogonal(rng, std::sqrt(2.0f), 1.0f);
  } else {
    actor_.init(rng);
    critic_.init(rng);
  }
}

PpoStats PpoLearner::train(const RolloutBuffer& rollout, Rng& rng) {
  const int n = rollout.size(), b = config_.batch_size;
  PpoStats stats;
  std::vector<int> columns(static_cast<std::size_t>(b));
  for (int epoch = 0; epoch < config_.n_epochs; ++epoch) {
    order_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order_[i] = i;
    for (int i = n - 1; i > 0; --i)  // Fisher–Yates
      std::swap(order_[i], order_[static_cast<int>(rng.uniform() * (i + 1))]);
    for (int start = 0; start < n; start += b) {
      std::copy_n(order_.begin() + start, b, columns.begin());
      update(rollout, columns, stats);
    }
  }
  const double minibatches = static_cast<double>(config_.n_epochs) * (n / b);
  stats.clip_fraction /= minibatches;
  stats.approx_kl /= minibatches;
  stats.entropy = gaussian_entropy(log_std_);
  return stats;
}

void PpoLearner::update(const RolloutBuffer& rollout, const std::vector<int>& columns,
                        PpoStats& stats) {
  const auto b = static_cast<Eigen::Index>(columns.size());
  obs_.resize(rollout.obs.rows(), b);
  action_.resize(rollout.action.rows(), b);
  adv_.resize(b);
  old_log_prob_.resize(b);
  returns_.resize(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    const int c = columns[j];
    obs_.col(j) = rollout.obs.col(c);
    action_.col(j) = rollout.action.col(c);
    adv_[j] = rollout.advantage[c];
    old_log_prob_[j] = rollout.log_prob[c];
    returns_[j] = rollout.returns[c];
  }
  if (config_.normalize_advantage && b > 1) {
    const float mean = adv_.mean();
    const float std = std::sqrt((adv_.array() - mean).square().sum() / static_cast<float>(b - 1));
    adv_ = (adv_.array() - mean) / (std + 1e-8f);
  }
  const ConstMatrixMap obs(obs_.data(), obs_.rows(), b);
  const Matrix mean = actor_.forward(obs);
  const Eigen::RowVectorXf log_prob = gaussian_log_prob(mean, log_std_, action_);
  // The clipped surrogate L^CLIP (Schulman et al. 2017, eq. 7) as a loss,
  // −mean(min(A·r, A·clip(r, 1 − ε, 1 + ε))), differentiated with respect to
  // log π as PyTorch does: through the smaller term, half through each on a tie, and not through
  // the clip where it holds r.
  const float eps = config_.clip_range;
  weight_.resize(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    const float r = std::exp(log_prob[j] - old_log_prob_[j]);
    const float a = adv_[j], unclipped = a * r, clipped = a * std::clamp(r, 1 - eps, 1 + eps);
    const float inside = r >= 1 - eps && r <= 1 + eps ? 1.0f : 0.0f;
    const float share = unclipped < clipped   ? 1.0f
                        : unclipped > clipped ? inside
                                              : 0.5f + 0.5f * inside;
    weight_[j] = -a * r * share / static_cast<float>(b);
    stats.clip_fraction += std::abs(r - 1) > eps ? 1.0 / static_cast<double>(b) : 0.0;
    stats.approx_kl += ((r - 1) - (log_prob[j] - old_log_prob_[j])) / static_cast<double>(b);
  }
  Eigen::VectorXf grad_log_std;
  gaussian_log_prob_backward(mean, log_std_, action_, weight_, grad_mean_, grad_log_std);
  // The entropy bonus −ent_coef·mean(H), H = Σ_i log σ_i + const.
  grad_log_std.array() -= config_.ent_coef;
  // The value loss vf_coef·mean((V(s) − R)²).
  const Eigen::RowVectorXf value = critic_.forward(obs);
  grad_value_ = (2.0f * config_.vf_coef / static_cast<float>(b)) * (value - returns_);
  const std::size_t na = actor_.parameter_count(), nc = critic_.parameter_count(),
                    ns = static_cast<std::size_t>(log_std_.size());
  const std::span<float> all(grads_.data(), na + nc + ns),
      actor_grads = all.first(na), critic_grads = all.subspan(na, nc), log_std_grads = all.last(ns);
  actor_.backward(ConstMatrixMap(grad_mean_.data(), grad_mean_.rows(), b), actor_grads);
  critic_.backward(ConstMatrixMap(grad_value_.data(), 1, b), critic_grads);
  std::copy_n(grad_log_std.data(), ns, log_std_grads.begin());
  clip_grad_norm(all, config_.max_grad_norm);
  actor_opt_.step(actor_.parameters(), actor_grads);
  critic_opt_.step(critic_.parameters(), critic_grads);
  log_std_opt_.step({log_std_.data(), ns}, log_std_grads);
  ++updates_;
  if (!finite(actor_.parameters()) || !finite(critic_.parameters()) ||
      !finite({log_std_.data(), ns})) {
    throw LearnerDiverged("PPO's parameters are no longer finite after update " +
                          std::to_string(updates_) + "; lower learning_rate");
  }
}

void PpoLearner::save(StateWriter& out) const {
  out.section("ppo_learner");
  out.put(actor_.parameters());
  out.put(critic_.parameters());
  out.put(std::span<const float>(log_std_.data(), static_cast<std::size_t>(log_std_.size())));
  actor_opt_.save(out);
  critic_opt_.save(out);
  log_std_opt_.save(out);
  out.put(updates_);
}

void PpoLearner::load(StateReader& in) {
  in.section("ppo_learner");
  in.get(actor_.parameters());
  in.get(critic_.parameters());
  in.get(std::span<float>(log_std_.data(), static_cast<std::size_t>(log_std_.size())));
  actor_opt_.load(in);
  critic_opt_.load(in);
  log_std_opt_.load(in);
  in.get(updates_);
}

}  // namespace aerl
