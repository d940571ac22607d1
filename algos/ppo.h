#pragma once
/// @file PPO's loop: rollouts of n_steps in n_envs environments stepped side by side, then the
/// learner's epochs on them (Stable-Baselines3's OnPolicyAlgorithm with PPO's train()).

#include <functional>
#include <memory>
#include <vector>

#include "algos/algorithm.h"
#include "algos/ppo_learner.h"
#include "algos/rollout_buffer.h"
#include "core/env.h"

namespace aerl {

/// PPO. Each iteration collects one rollout — every env steps with a draw a ~ N(μ(s), σ²) clipped
/// to the action box, an episode that ends is restarted at once, and a truncated one's last reward
/// gets γ·V(s_T) (bootstrapping through the time limit) — then computes GAE(λ) and trains. With
/// normalize_observations and normalize_rewards it does what VecNormalize does around the envs:
/// after each step the running statistics take the new observations (a restarted env's first)
/// and the discounted returns, the policy sees normalised observations, and the rewards are
/// divided by the returns' std. An
/// iteration cut by the budget collects what is left and does not train. Snapshots are taken
/// between rollouts: each env's episode is saved as its seed and its actions so far, replayed on
/// load (an env's state is a function of them).
class PpoAlgorithm final : public Algorithm {
 public:
  /// PPO in `env` and n_envs − 1 more made by `make_env` (each must outlive this); the networks
  /// from `learner_rng`, the rollouts' noise, seeds and minibatches from `rng`.
  PpoAlgorithm(const PpoConfig& config, Env& env,
               const std::function<std::unique_ptr<Env>()>& make_env, Rng learner_rng, Rng rng);

  /// The mean action clip(μ(s)) in normalised units: the policy network with its output layer
  /// mapped from the box onto [-1, 1] and clipped there.
  [[nodiscard]] const Mlp& evaluation_actor() const override;
  /// The observations' running statistics frozen as they are now (normalize_observations), else
  /// null.
  [[nodiscard]] const ObservationNormalizer* observation_normalizer() const override;
  [[nodiscard]] long episodes() const override { return episodes_; }
  [[nodiscard]] std::vector<std::string> log_columns() const override;
  [[nodiscard]] std::vector<double> log_values() const override;
  [[nodiscard]] StepAccount step_account() const override { return {.rl_steps = steps_}; }
  [[nodiscard]] bool between_episodes() const override { return !cut_; }
  void save(StateWriter& out) const override;
  void load(StateReader& in) override;
  [[nodiscard]] ReplayBuffer& replay_buffer() override { return no_replay_; }

  /// The learner.
  [[nodiscard]] PpoLearner& learner() { return learner_; }

 private:
  // One env's episode: its seed, the actions sent since its reset, its return so far.
  struct Episode {
    std::uint64_t seed = 0;
    std::vector<float> actions;
    double return_so_far = 0.0;
  };
  long run_iteration(long max_steps) override;
  // Resets env `e` with a fresh seed into column e of `raw`.
  void start_episode(int e, Matrix& raw);
  // obs_ from raw_obs_: normalised by the running statistics, or a copy.
  void observe();
  // Merges the first `count` columns of raw_obs_ into the observation statistics, and freezes
  // them into normalizer_.
  void update_observation_statistics(Eigen::Index count);
  // Step `t` of the rollout: the first `count` envs (all but at a cut rollout's end) step once
  // with draws from the policy.
  void step_envs(int t, int count);

  PpoConfig config_;
  std::vector<std::unique_ptr<Env>> own_envs_;
  std::vector<Env*> envs_;
  Rng rng_;
  PpoLearner learner_;
  RolloutBuffer rollout_;
  ReplayBuffer no_replay_;
  Box box_;
  Matrix raw_obs_, next_raw_, obs_, terminal_, mean_, action_, sent_;
  Eigen::RowVectorXf value_, log_prob_;
  std::vector<float> reward_, episode_start_;
  RunningMeanStd obs_rms_, return_rms_;
  Eigen::RowVectorXd returns_;        // discounted return of each env's episode, for return_rms_
  ObservationNormalizer normalizer_;  // obs_rms_ as the policy sees it
  std::vector<StepResult> results_;
  std::vector<Episode> episodes_of_;
  PpoStats stats_;
  bool cut_ = false;
  bool threaded_steps_ = false;  // whether an env step is worth a thread (measured)
  long steps_ = 0, episodes_ = 0, unstable_ = 0;
  double last_return_ = 0.0;
  mutable Mlp policy_;
  mutable long policy_updates_ = -1;
};

}  // namespace aerl
