#include "core/gaussian_head.h"

#include <cassert>
#include <cmath>

namespace aerl {

Eigen::RowVectorXf gaussian_log_prob(const Matrix& mean, const Eigen::VectorXf& log_std,
                                     const Matrix& x) {
  assert(mean.rows() == log_std.size() && x.rows() == mean.rows() && x.cols() == mean.cols());
  const Eigen::ArrayXf inv_var = (-2.0f * log_std.array()).exp();
  const Eigen::ArrayXXf z2 = (x - mean).array().square().colwise() * inv_var;
  const float constant = log_std.sum() + static_cast<float>(mean.rows()) * kHalfLog2Pi;
  return (-0.5f * z2.colwise().sum() - constant).matrix();
}

float gaussian_entropy(const Eigen::VectorXf& log_std) {
  return static_cast<float>(log_std.size()) * (0.5f + kHalfLog2Pi) + log_std.sum();
}

void gaussian_log_prob_backward(const Matrix& mean, const Eigen::VectorXf& log_std, const Matrix& x,
                                const Eigen::RowVectorXf& w, Matrix& grad_mean,
                                Eigen::VectorXf& grad_log_std) {
  const Eigen::ArrayXf inv_var = (-2.0f * log_std.array()).exp();
  const Eigen::ArrayXXf diff = (x - mean).array();
  grad_mean = (diff.colwise() * inv_var).rowwise() * w.array();
  grad_log_std =
      (((diff.square().colwise() * inv_var) - 1.0f).rowwise() * w.array()).rowwise().sum().matrix();
}

void SquashedGaussian::sample(const ConstMatrixMap& out, const Matrix& eps) {
  const Eigen::Index a = eps.rows();
  assert(out.rows() == 2 * a && out.cols() == eps.cols());
  const auto raw = out.bottomRows(a).array();
  clamped_ = raw < kLogStdMin || raw > kLogStdMax;
  const Eigen::ArrayXXf log_std = raw.max(kLogStdMin).min(kLogStdMax);
  eps_ = eps;
  std_ = log_std.exp().matrix();
  const Eigen::ArrayXXf u = out.topRows(a).array() + std_.array() * eps.array();
  action_ = u.tanh().matrix();
  // log N(u; μ, σ²) with (u − μ)/σ = ε, then the tanh correction.
  log_prob_ = (-0.5f * eps.array().square() - log_std - kHalfLog2Pi).colwise().sum().matrix() -
              (1.0f - action_.array().square() + kSquashEpsilon).log().colwise().sum().matrix();
}

void SquashedGaussian::backward(const Matrix& grad_action, const Eigen::RowVectorXf& grad_log_prob,
                                Matrix& grad_out) const {
  const Eigen::Index a = action_.rows();
  const Eigen::ArrayXXf a2 = action_.array().square();
  // ∂L/∂u: through tanh, and through −log(1 − tanh²(u) + ε), whose derivative is 2a(1 − a²)/(1 − a²
  // + ε).
  const Eigen::ArrayXXf du =
      grad_action.array() * (1.0f - a2) +
      (2.0f * action_.array() * (1.0f - a2) / (1.0f - a2 + kSquashEpsilon)).rowwise() *
          grad_log_prob.array();
  grad_out.resize(2 * a, action_.cols());
  grad_out.topRows(a) = du.matrix();
  // ∂u/∂log σ = σ·ε; the Gaussian term's −log σ adds −∂L/∂log π.
  grad_out.bottomRows(a) =
      (clamped_)
          .select(0.0f,
                  du * std_.array() * eps_.array() -
                      Eigen::ArrayXXf::Ones(a, action_.cols()).rowwise() * grad_log_prob.array())
          .matrix();
}

void SquashedGaussian::mean_action(std::span<const float> out, std::span<float> action) {
  assert(out.size() == 2 * action.size());
  for (std::size_t i = 0; i < action.size(); ++i) action[i] = std::tanh(out[i]);
}

}  // namespace aerl
