#pragma once
/// @file DDPG (Lillicrap et al. 2016) as ERL (Khadka & Tumer 2018) runs it.

#include "algos/actor_critic.h"

namespace aerl {

/// DDPG's hyperparameters; the defaults are ERL's: actor 128-128 tanh with layer norm
/// (lr 5e-5), critic 400-300 ELU with layer norm on the second layer (lr 5e-4, gradient-norm
/// clip 10), γ 0.99, τ 0.001, batch 128, output layers initialised ×0.1, Ornstein-Uhlenbeck
/// exploration that runs on across episodes and is neither clipped nor reset.
///
/// ERL's critic sends s and a through separate 200-unit ELU layers and concatenates them; ours
/// feeds [s; a] to one dense 400-unit ELU layer, a superset of that block structure. Like ERL's,
/// it layer-norms its second hidden layer only.
struct DdpgConfig {
  ActorCriticConfig base{
      .actor_hidden = {128, 128},
      .critic_hidden = {400, 300},
      .actor_activation = Activation::tanh,
      .critic_activation = Activation::elu,
      .actor_layer_norm = {true},
      .critic_layer_norm = {std::vector<bool>{false, true}},
      .final_layer_scale = 0.1f,
      .actor_lr = 5e-5f,
      .critic_lr = 5e-4f,
      .critic_max_grad_norm = 10.0f,
      .gamma = 0.99f,
      .tau = 0.001f,
      .batch_size = 128,
      .buffer_size = 1'000'000,
      .random_steps = 0,
      .learning_starts = 640};  ///< Shared settings (learning starts after 5·batch).
  float ou_theta = 0.15f;       ///< OU mean reversion.
  float ou_sigma = 0.2f;        ///< OU diffusion.
  float ou_scale = 0.3f;        ///< Scale of the OU state added to the action.
  /// Whether the OU state restarts at 0 every episode (published ERL never resets it).
  bool ou_reset = false;
  /// Whether π(s) + noise is clipped to [-1, 1] before it is stored and sent (published ERL sends
  /// and stores it unclipped; the env then treats an out-of-box action by its own rule).
  bool clip_exploration = false;
  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields (the shared ones included).
  ConfigFields fields();
};

/// The DDPG learner with Ornstein-Uhlenbeck exploration noise.
class Ddpg final : public ActorCritic {
 public:
  /// A learner for `obs_dim` → `act_dim`, its networks and noise drawn from `rng`.
  Ddpg(int obs_dim, int act_dim, const DdpgConfig& config, Rng rng);
  void explore(std::span<const float> obs, std::span<float> action) override;
  void start_episode() override;
  [[nodiscard]] const ActorCriticConfig& base_config() const override { return config_.base; }

 private:
  void improve(const TransitionBatch& batch) override;
  void save_own(StateWriter& out) const override;
  void load_own(StateReader& in) override;

  DdpgConfig config_;
  std::vector<float> ou_state_;
};

}  // namespace aerl
