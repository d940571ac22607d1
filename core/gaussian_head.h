#pragma once
/// @file The Gaussian policy head SAC and PPO act with: a diagonal Gaussian over actions, its
/// sampling, log-density and entropy, the tanh squashing with its change-of-variables correction,
/// and the gradients of all of these with respect to the mean and log σ.

#include <Eigen/Core>
#include <span>

#include "core/mlp.h"

namespace aerl {

/// ½·log(2π), the constant of a Gaussian's log-density per dimension.
inline constexpr float kHalfLog2Pi = 0.918938533f;

/// log N(x; μ, σ²) summed over the rows of each column (one sample a column): the log-density of
/// a diagonal Gaussian whose log σ is one column `log_std` for every sample (PPO's
/// state-independent σ).
Eigen::RowVectorXf gaussian_log_prob(const Matrix& mean, const Eigen::VectorXf& log_std,
                                     const Matrix& x);

/// The entropy of that Gaussian, Σ_i (½ + ½·log 2π + log σ_i), the same for every sample.
float gaussian_entropy(const Eigen::VectorXf& log_std);

/// The gradients of Σ_j w_j·log N(x_j; μ_j, σ²) (the weights `w`, one a sample): with respect to
/// the means into `grad_mean` (same shape as `mean`) and to log σ into `grad_log_std`, summed over
/// the samples: ∂/∂μ = w·(x − μ)/σ², ∂/∂log σ = Σ_j w_j·((x − μ)²/σ² − 1).
void gaussian_log_prob_backward(const Matrix& mean, const Eigen::VectorXf& log_std, const Matrix& x,
                                const Eigen::RowVectorXf& w, Matrix& grad_mean,
                                Eigen::VectorXf& grad_log_std);

/// SAC's tanh-squashed Gaussian (Haarnoja et al. 2018, Appendix C) with a state-dependent σ:
/// a network's output [μ; log σ] (2·A rows), log σ clamped to [kLogStdMin, kLogStdMax], a
/// reparameterised draw u = μ + σ·ε, the action a = tanh(u) and its log-density
/// log π(a|s) = Σ_i log N(u_i; μ_i, σ_i²) − Σ_i log(1 − a_i² + kSquashEpsilon), as
/// Stable-Baselines3's SquashedDiagGaussianDistribution computes it.
class SquashedGaussian {
 public:
  /// Bounds of log σ (Stable-Baselines3's and the SAC reference's).
  static constexpr float kLogStdMin = -20.0f, kLogStdMax = 2.0f;
  /// Keeps log(1 − a²) finite where tanh saturates.
  static constexpr float kSquashEpsilon = 1e-6f;

  /// Draws the actions of the network output `out` (2·A × n) with standard normal noise `eps`
  /// (A × n); action() and log_prob() then hold them, and backward() differentiates them.
  void sample(const ConstMatrixMap& out, const Matrix& eps);
  /// The actions tanh(μ + σ·ε), A × n.
  [[nodiscard]] const Matrix& action() const { return action_; }
  /// log π(a|s), 1 × n.
  [[nodiscard]] const Eigen::RowVectorXf& log_prob() const { return log_prob_; }
  /// Given ∂L/∂a (A × n) and ∂L/∂log π (1 × n) of the last sample(), writes ∂L/∂out (2·A × n):
  /// through u = μ + σ·ε to μ and, where log σ was not clamped, to log σ.
  void backward(const Matrix& grad_action, const Eigen::RowVectorXf& grad_log_prob,
                Matrix& grad_out) const;

  /// The deterministic action tanh(μ) of one output [μ; log σ] (what SAC is evaluated with).
  static void mean_action(std::span<const float> out, std::span<float> action);

 private:
  Matrix eps_, std_, action_;
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> clamped_;
  Eigen::RowVectorXf log_prob_;
};

}  // namespace aerl
