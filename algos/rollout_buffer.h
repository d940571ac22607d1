#pragma once
/// @file The on-policy rollout buffer: one rollout of n_steps × n_envs transitions and their
/// GAE(λ) advantages and returns (Schulman et al. 2016), as Stable-Baselines3's RolloutBuffer.

#include <span>

#include "core/mlp.h"
#include "core/state_io.h"

namespace aerl {

/// One rollout, column t·n_envs + e holding env e's transition at step t.
class RolloutBuffer {
 public:
  /// A buffer for `n_steps` steps of `n_envs` envs.
  RolloutBuffer(int n_steps, int n_envs, int obs_dim, int act_dim);

  /// Stores step `t` of every env: observations (obs_dim × n_envs), the actions drawn (unclipped),
  /// rewards (a truncated episode's already bootstrapped), whether each observation starts an
  /// episode, the values V(s) and the actions' log-densities.
  void add(int t, const Matrix& obs, const Matrix& action, std::span<const float> reward,
           std::span<const float> episode_start, const Eigen::RowVectorXf& value,
           const Eigen::RowVectorXf& log_prob);
  /// GAE(λ) from the values of the observations after the last step and whether those start an
  /// episode: δ_t = r_t + γ·V(s_{t+1})·(1 − start_{t+1}) − V(s_t),
  /// A_t = δ_t + γλ·(1 − start_{t+1})·A_{t+1}, returns A_t + V(s_t).
  void compute_advantages(const Eigen::RowVectorXf& last_value,
                          std::span<const float> last_episode_start, float gamma, float lambda);

  /// Transitions held (n_steps × n_envs).
  [[nodiscard]] int size() const { return static_cast<int>(reward_.size()); }
  Matrix obs;                    ///< obs_dim × size.
  Matrix action;                 ///< act_dim × size.
  Eigen::RowVectorXf value;      ///< V(s) when acting.
  Eigen::RowVectorXf log_prob;   ///< log π(a|s) when acting.
  Eigen::RowVectorXf advantage;  ///< GAE(λ), after compute_advantages().
  Eigen::RowVectorXf returns;    ///< advantage + value.

 private:
  int n_envs_;
  Eigen::RowVectorXf reward_, episode_start_;
};

}  // namespace aerl
