#pragma once
/// @file PPO's learner (Schulman et al. 2017, the clipped objective, as Stable-Baselines3
/// implements it for continuous actions): a Gaussian policy with a state-independent log σ, a
/// value network, and the epochs of minibatch updates on one rollout.

#include <vector>

#include "algos/config_fields.h"
#include "algos/rollout_buffer.h"
#include "core/adam.h"
#include "core/aligned_vector.h"
#include "core/mlp.h"
#include "core/rng.h"
#include "core/state_io.h"

namespace aerl {

/// PPO's hyperparameters; the defaults are Stable-Baselines3's (those of the paper's MuJoCo
/// experiments: 2048 steps a rollout, 10 epochs, minibatch 64, γ 0.99, λ 0.95, clip 0.2, Adam
/// 3e-4, 64-64 tanh networks), with its orthogonal initialisation and Adam ε 1e-5.
struct PpoConfig {
  std::vector<int> actor_hidden{64, 64};     ///< Policy network hidden widths.
  std::vector<int> critic_hidden{64, 64};    ///< Value network hidden widths.
  Activation activation = Activation::tanh;  ///< Hidden nonlinearity of both.
  bool ortho_init = true;           ///< Orthogonal initialisation (else PyTorch's default).
  float log_std_init = 0.0f;        ///< Initial log σ of every action dimension.
  float learning_rate = 3e-4f;      ///< Adam step size.
  float adam_epsilon = 1e-5f;       ///< Adam's ε.
  int n_envs = 1;                   ///< Environments stepped side by side.
  int n_steps = 2048;               ///< Steps of each env a rollout.
  int batch_size = 64;              ///< Minibatch size.
  int n_epochs = 10;                ///< Passes over each rollout.
  float gamma = 0.99f;              ///< Discount.
  float gae_lambda = 0.95f;         ///< GAE's λ.
  float clip_range = 0.2f;          ///< ε of the clipped ratio.
  float ent_coef = 0.0f;            ///< Weight of the entropy bonus.
  float vf_coef = 0.5f;             ///< Weight of the value loss.
  float max_grad_norm = 0.5f;       ///< Clip of the global gradient norm.
  bool normalize_advantage = true;  ///< Advantages standardised per minibatch.
  /// Observations normalised by their running mean and variance, clipped to ±clip_observations,
  /// as VecNormalize; the statistics are saved with the policy.
  bool normalize_observations = false;
  /// Rewards divided by the running std of the discounted return, clipped to ±clip_rewards.
  bool normalize_rewards = false;
  float clip_observations = 10.0f;  ///< VecNormalize's clip_obs.
  float clip_rewards = 10.0f;       ///< VecNormalize's clip_reward.
  /// Throws std::invalid_argument naming the field and value when one is out of range, or when
  /// the minibatch size does not divide n_steps × n_envs.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
};

/// What one train() call measured, averaged over its minibatches.
struct PpoStats {
  double clip_fraction = 0.0;  ///< Share of samples whose ratio left [1 − ε, 1 + ε].
  double approx_kl = 0.0;      ///< mean((r − 1) − log r), Schulman's estimator.
  double entropy = 0.0;        ///< The policy's entropy.
};

/// The networks, log σ, their optimiser and the PPO update.
class PpoLearner {
 public:
  /// A learner for `obs_dim` → `act_dim`, initialised from `rng`. Its Gaussian is over actions in
  /// the env's own units, as Stable-Baselines3's (the env is sent the draw clipped to its box).
  PpoLearner(int obs_dim, int act_dim, const PpoConfig& config, Rng& rng);

  /// The means μ(s) of a batch of observations (obs_dim × n), act_dim × n.
  ConstMatrixMap mean(const ConstMatrixMap& obs) { return actor_.forward(obs); }
  /// The values V(s), 1 × n.
  ConstMatrixMap value(const ConstMatrixMap& obs) { return critic_.forward(obs); }
  /// log σ.
  [[nodiscard]] const Eigen::VectorXf& log_std() const { return log_std_; }
  /// The epochs of minibatch updates on `rollout`, minibatch order from `rng` (a permutation an
  /// epoch). Throws LearnerDiverged when a parameter is no longer finite.
  PpoStats train(const RolloutBuffer& rollout, Rng& rng);
  /// The permutation of the last epoch, as train() drew it.
  [[nodiscard]] const std::vector<int>& last_order() const { return order_; }

  /// The policy network (mean in the action box's units).
  [[nodiscard]] const Mlp& actor() const { return actor_; }
  /// The value network.
  [[nodiscard]] const Mlp& critic() const { return critic_; }
  /// Minibatch updates made.
  [[nodiscard]] long updates() const { return updates_; }
  /// Writes networks, log σ, optimiser moments and the update count.
  void save(StateWriter& out) const;
  /// Reads what save() wrote for a learner of the same configuration.
  void load(StateReader& in);

 private:
  void update(const RolloutBuffer& rollout, const std::vector<int>& columns, PpoStats& stats);

  PpoConfig config_;
  Mlp actor_, critic_;
  Eigen::VectorXf log_std_;
  Adam actor_opt_, critic_opt_, log_std_opt_;
  long updates_ = 0;
  std::vector<int> order_;
  // One minibatch: its columns gathered, and the gradients of all parameters in one buffer
  // (actor, critic, log σ), so that their global norm is clipped at once.
  Matrix obs_, action_, grad_mean_;
  Eigen::RowVectorXf adv_, old_log_prob_, returns_, weight_, grad_value_;
  AlignedVector<float> grads_;
};

}  // namespace aerl
