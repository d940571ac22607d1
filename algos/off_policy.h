#pragma once
/// @file Training one DDPG, TD3 or SAC learner step by step in an environment.

#include <memory>
#include <optional>
#include <vector>

#include "algos/actor_critic.h"
#include "algos/algorithm.h"
#include "core/env.h"
#include "core/replay_buffer.h"

namespace aerl {

/// The RL baseline loop: each iteration takes one env step (uniformly random actions for the
/// first `random_steps`, then the learner's exploration), stores it, and makes one gradient
/// update once `learning_starts` steps were taken — one update per step, as TD3's reference does.
/// A transition whose next state is bad (bad_state(): not finite, or unstable) is not stored.
class OffPolicyAlgorithm final : public Algorithm {
 public:
  /// Trains `learner` in `env` (which it steps; it must outlive this), seeds from `rng`.
  OffPolicyAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, Rng rng);

  [[nodiscard]] const Mlp& evaluation_actor() const override { return learner_->policy(); }
  [[nodiscard]] long episodes() const override { return episodes_; }
  [[nodiscard]] std::vector<std::string> log_columns() const override;
  [[nodiscard]] std::vector<double> log_values() const override;
  [[nodiscard]] StepAccount step_account() const override { return {.rl_steps = steps_}; }
  [[nodiscard]] bool between_episodes() const override { return !running_; }
  void save(StateWriter& out) const override;
  void load(StateReader& in) override;
  [[nodiscard]] ReplayBuffer& replay_buffer() override { return buffer_; }

  /// The learner.
  [[nodiscard]] ActorCritic& learner() { return *learner_; }
  /// The replay buffer.
  [[nodiscard]] const ReplayBuffer& buffer() const { return buffer_; }
  /// Puts the uniformly random actions under a caller's clock: while set, every step acts at
  /// random if `random` holds and by the learner's exploration if not; unset (the default), the
  /// first `random_steps` steps of this loop act at random. Not saved: its caller sets it from its
  /// own saved state before each use (ESAC, from its generation clock).
  void set_random_actions(std::optional<bool> random) { random_actions_ = random; }

 private:
  long run_iteration(long max_steps) override;

  std::unique_ptr<ActorCritic> learner_;
  Env& env_;
  Rng rng_;
  ReplayBuffer buffer_;
  std::vector<float> obs_, next_obs_, action_, env_action_;
  std::optional<bool> random_actions_;
  bool running_ = false;
  long steps_ = 0, episodes_ = 0, unstable_ = 0;
  double episode_return_ = 0.0, last_return_ = 0.0;
};

}  // namespace aerl
