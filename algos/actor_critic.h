#pragma once
/// @file The deterministic actor-critic learner that DDPG and TD3 share.

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "algos/config_fields.h"
#include "core/adam.h"
#include "core/mlp.h"
#include "core/replay_buffer.h"
#include "core/rng.h"

namespace aerl {

/// Hyperparameters common to DDPG and TD3. Actions are in normalised units: the actor's tanh
/// output in [-1, 1] maps affinely onto the env's box (see MlpPolicy); the buffer stores them so.
struct ActorCriticConfig {
  std::vector<int> actor_hidden{256, 256};          ///< Actor hidden widths.
  std::vector<int> critic_hidden{256, 256};         ///< Critic hidden widths (input [s; a]).
  Activation actor_activation = Activation::relu;   ///< Actor hidden nonlinearity.
  Activation critic_activation = Activation::relu;  ///< Critic hidden nonlinearity.
  LayerNormChoice actor_layer_norm;                 ///< Layer norm in the actor's hidden layers.
  LayerNormChoice critic_layer_norm;                ///< Layer norm in the critic's hidden layers.
  float final_layer_scale = 1.0f;  ///< Scale of the output layers' initial weights (ERL: 0.1).
  float actor_lr = 3e-4f;          ///< Actor Adam step size.
  float critic_lr = 3e-4f;         ///< Critic Adam step size.
  float critic_max_grad_norm = 0;  ///< Critic gradient-norm clip; 0 = none (ERL: 10).
  float gamma = 0.99f;             ///< Discount.
  float tau = 0.005f;              ///< Polyak rate of the target networks.
  int batch_size = 256;            ///< Minibatch size.
  int buffer_size = 1'000'000;     ///< Replay capacity.
  int random_steps = 25'000;       ///< Uniform-random actions before the actor acts.
  int learning_starts = 25'000;    ///< Gradient updates begin once this many steps were taken.

  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields, for presets and config.json.
  ConfigFields fields();
};

/// Thrown by ActorCritic::update() when a gradient step left a network with a parameter that is
/// not finite (a learning rate too large, say): no later action or loss could be trusted.
class LearnerDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The actor's output layer: its rows and nonlinearity, and whether it has a target network.
struct ActorOutput {
  int rows = 0;                                          ///< Output rows (0: the action width).
  OutputActivation activation = OutputActivation::tanh;  ///< Output nonlinearity.
  bool target = true;  ///< Whether a target actor is kept (DDPG, TD3; not SAC).
};

/// Actor, critics, their targets and optimisers, and the update steps DDPG, TD3 and SAC share.
///
/// update() is written once here: it samples a minibatch, counts the update and hands it to the
/// learner's improve(), then checks that the networks stayed finite.
class ActorCritic {
 public:
  virtual ~ActorCritic() = default;

  /// The deterministic action π(s) in normalised units (policy()'s output).
  virtual void act(std::span<const float> obs, std::span<float> action);
  /// The network that acts deterministically, outputs in normalised units: what is evaluated
  /// and checkpointed (the actor itself for DDPG and TD3).
  [[nodiscard]] virtual const Mlp& policy() const { return actor_; }
  /// π(s) plus the learner's exploration noise (TD3 clips it to [-1, 1]; DDPG as configured).
  virtual void explore(std::span<const float> obs, std::span<float> action) = 0;
  /// Called at the start of every training episode (resets temporally correlated noise).
  virtual void start_episode() {}
  /// One gradient step on a minibatch sampled from `buffer`.
  void update(const ReplayBuffer& buffer);
  /// One gradient step on the given minibatch (what update(buffer) does after sampling): the
  /// same step on the same batch as a reference implementation's, for comparison. Throws
  /// LearnerDiverged, naming the network and the update, when it leaves a parameter not finite.
  void update(const TransitionBatch& batch);

  /// The actor network.
  [[nodiscard]] Mlp& actor() { return actor_; }
  /// The actor network, read-only.
  [[nodiscard]] const Mlp& actor() const { return actor_; }
  /// Critic `i` (0 or, for TD3, 1).
  [[nodiscard]] const Mlp& critic(int i) const { return critics_[i]; }
  /// The number of critics (1 for DDPG, 2 for TD3).
  [[nodiscard]] int critic_count() const { return static_cast<int>(critics_.size()); }
  /// Target critic `i`.
  [[nodiscard]] const Mlp& target_critic(int i) const { return target_critics_[i]; }
  /// The target actor (requires has_target_actor()).
  [[nodiscard]] const Mlp& target_actor() const { return target_actor_; }
  /// Whether the learner keeps a target actor.
  [[nodiscard]] bool has_target_actor() const { return has_target_actor_; }
  /// Gradient updates made.
  [[nodiscard]] long updates() const { return updates_; }
  /// Names of the learner's own progress.csv columns (SAC: its temperature).
  [[nodiscard]] virtual std::vector<std::string> log_columns() const { return {}; }
  /// Their current values, in the same order.
  [[nodiscard]] virtual std::vector<double> log_values() const { return {}; }
  /// The shared configuration (held by the learner's own config).
  [[nodiscard]] virtual const ActorCriticConfig& base_config() const = 0;
  /// Writes everything the learner goes on from: networks, targets, optimisers, its generator,
  /// the update count and its own noise state.
  void save(StateWriter& out) const;
  /// Reads what save() wrote for a learner of the same configuration.
  void load(StateReader& in);

 protected:
  /// Builds the actor (its output layer as `output` says) and `critic_count` critics with their
  /// targets, initialised from `rng`.
  ActorCritic(int obs_dim, int act_dim, const ActorCriticConfig& config, int critic_count, Rng rng,
              ActorOutput output = {});

  /// The learner's own part of update(): `batch` was just sampled and counted (updates() is
  /// already this update's number).
  virtual void improve(const TransitionBatch& batch) = 0;
  /// The target actor's next actions π'(s'), which the learner may change in place.
  Matrix& next_actions(const TransitionBatch& batch);
  /// Target values y = r + γ·not_done·(min_i Q'_i(s', a') + b) for the next actions
  /// `next_action`, with b the per-sample `bonus` when given (SAC's −α·log π(a'|s')), else 0.
  const Eigen::RowVectorXf& targets(const TransitionBatch& batch, const Matrix& next_action,
                                    const Eigen::RowVectorXf* bonus = nullptr);
  /// Every critic's Q_i(s, a) on the batch, kept for critic_regressions(); on up to threads()
  /// threads, one critic each.
  void critic_forwards(const TransitionBatch& batch);
  /// One Adam step of every critic on `scale` times the MSE between the Q_i(s, a) of
  /// critic_forwards() and `y` (SAC's loss is ½·Σ_i MSE_i); on up to threads() threads, each on
  /// its own network and buffers, with the results they have one after another.
  void critic_regressions(const Eigen::RowVectorXf& y, float scale = 1.0f);
  /// critic_forwards() then critic_regressions(y, scale).
  void critic_steps(const TransitionBatch& batch, const Eigen::RowVectorXf& y, float scale = 1.0f);
  /// Whether a product of a batch of `batch` through a critic is worth a thread of its own.
  [[nodiscard]] bool worth_a_thread(long batch) const;
  /// Whether the critics of a batch of `batch` step on threads: only when each has enough work.
  [[nodiscard]] bool parallel_critics(long batch) const;
  /// Critic `i`, to differentiate through.
  [[nodiscard]] Mlp& critic_net(int i) { return critics_[i]; }
  /// The actor's optimiser.
  [[nodiscard]] Adam& actor_optimizer() { return actor_opt_; }
  /// Stacks [s; a] into `into`.
  const Matrix& critic_input(const Matrix& obs, const Matrix& action, Matrix& into) const;
  /// One Adam step of the actor on −mean Q_0(s, π(s)).
  void actor_step(const TransitionBatch& batch);
  /// Polyak-averages every target network towards its network.
  void soft_update_targets();
  /// The learner's own state beyond the shared one (DDPG: its noise process), for save().
  virtual void save_own(StateWriter& /*out*/) const {}
  /// Reads what save_own() wrote.
  virtual void load_own(StateReader& /*in*/) {}
  /// The learner's generator (minibatches, exploration and smoothing noise).
  [[nodiscard]] Rng& rng() { return rng_; }

 private:
  int obs_dim_, act_dim_;
  bool has_target_actor_;
  Rng rng_;
  Mlp actor_, target_actor_;
  std::vector<Mlp> critics_, target_critics_;
  Adam actor_opt_;
  std::vector<Adam> critic_opts_;
  long updates_ = 0;
  TransitionBatch batch_;
  Matrix next_action_;
  // The critics' inputs [s; a] and the target critics' [s'; a'] apart, so that the two can be
  // built side by side.
  Matrix critic_input_, target_input_, critic_grad_input_, action_grad_;
  Eigen::RowVectorXf y_, dq_;
  AlignedVector<float> grads_;                                       // the actor's
  std::vector<Eigen::RowVectorXf> target_q_, critic_q_, critic_dq_;  // per critic
  std::vector<AlignedVector<float>> critic_grads_;                   // per critic
};

}  // namespace aerl
