// The Gaussian policy head against closed forms and finite differences.

#include "core/gaussian_head.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace aerl {
namespace {

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, double lo, double hi, Rng& rng) {
  Matrix m(rows, cols);
  for (float& v : m.reshaped()) v = static_cast<float>(rng.uniform(lo, hi));
  return m;
}

TEST(GaussianHeadTest, LogProbAndEntropyAreTheClosedForms) {
  // One dimension: log N(x; μ, σ²) = −(x − μ)²/(2σ²) − log σ − ½·log 2π.
  Matrix mean(2, 1), x(2, 1);
  mean << 0.5f, -1.0f;
  x << 1.5f, -1.0f;
  Eigen::VectorXf log_std(2);
  log_std << std::log(2.0f), 0.0f;
  const double expected = -1.0 / 8.0 - std::log(2.0) - 0.5 * std::log(2 * std::numbers::pi) + 0.0 -
                          0.0 - 0.5 * std::log(2 * std::numbers::pi);
  EXPECT_NEAR(gaussian_log_prob(mean, log_std, x)[0], expected, 1e-6);
  // ½·log(2πe·σ²) per dimension.
  const double entropy = 0.5 * std::log(2 * std::numbers::pi * std::numbers::e * 4.0) +
                         0.5 * std::log(2 * std::numbers::pi * std::numbers::e);
  EXPECT_NEAR(gaussian_entropy(log_std), entropy, 1e-6);
}

TEST(GaussianHeadTest, LogProbGradientsMatchFiniteDifferences) {
  Rng rng(3);
  const Matrix mean = random_matrix(3, 5, -1, 1, rng), x = random_matrix(3, 5, -2, 2, rng);
  Eigen::VectorXf log_std = random_matrix(3, 1, -1, 0.5, rng);
  Eigen::RowVectorXf w = random_matrix(1, 5, -1, 1, rng);
  Matrix grad_mean;
  Eigen::VectorXf grad_log_std;
  gaussian_log_prob_backward(mean, log_std, x, w, grad_mean, grad_log_std);
  const auto loss = [&](const Matrix& m, const Eigen::VectorXf& s) {
    return static_cast<double>(gaussian_log_prob(m, s, x).dot(w));
  };
  const float h = 1e-2f;
  for (Eigen::Index i = 0; i < mean.size(); ++i) {
    Matrix up = mean, down = mean;
    up.reshaped()[i] += h;
    down.reshaped()[i] -= h;
    EXPECT_NEAR(grad_mean.reshaped()[i], (loss(up, log_std) - loss(down, log_std)) / (2 * h), 2e-3);
  }
  for (Eigen::Index i = 0; i < log_std.size(); ++i) {
    Eigen::VectorXf up = log_std, down = log_std;
    up[i] += h;
    down[i] -= h;
    EXPECT_NEAR(grad_log_std[i], (loss(mean, up) - loss(mean, down)) / (2 * h), 2e-2);
  }
}

TEST(GaussianHeadTest, SquashedLogProbIsTheChangeOfVariables) {
  // a = tanh(u), u ~ N(μ, σ²): log π(a) = log N(u) − log(1 − a²) (up to the 1e-6 guard).
  Matrix out(2, 1), eps(1, 1);
  out << 0.3f, std::log(0.5f);
  eps << 0.8f;
  SquashedGaussian head;
  head.sample(ConstMatrixMap(out.data(), 2, 1), eps);
  const double u = 0.3 + 0.5 * 0.8, a = std::tanh(u);
  EXPECT_NEAR(head.action()(0, 0), a, 1e-7);
  const double log_n = -0.5 * 0.8 * 0.8 - std::log(0.5) - 0.5 * std::log(2 * std::numbers::pi);
  EXPECT_NEAR(head.log_prob()[0], log_n - std::log(1 - a * a), 1e-5);
  // log σ is clamped to [−20, 2]: beyond it, σ is the bound's.
  out(1, 0) = 5.0f;
  head.sample(ConstMatrixMap(out.data(), 2, 1), eps);
  EXPECT_NEAR(head.action()(0, 0), std::tanh(0.3 + std::exp(2.0) * 0.8), 1e-6);
  std::vector<float> mean_action(1);
  SquashedGaussian::mean_action(std::vector<float>{0.3f, 5.0f}, mean_action);
  EXPECT_FLOAT_EQ(mean_action[0], std::tanh(0.3f));
}

TEST(GaussianHeadTest, SquashedBackwardMatchesFiniteDifferences) {
  Rng rng(5);
  const Eigen::Index a = 2, n = 4;
  Matrix out = random_matrix(2 * a, n, -1, 1, rng);
  out(2, 0) = 3.0f;  // clamped: no gradient to this log σ
  const Matrix eps = random_matrix(a, n, -1, 1, rng);
  const Matrix ga = random_matrix(a, n, -1, 1, rng);
  const Eigen::RowVectorXf gl = random_matrix(1, n, -1, 1, rng);
  SquashedGaussian head;
  const auto loss = [&](const Matrix& o) {
    head.sample(ConstMatrixMap(o.data(), o.rows(), n), eps);
    return static_cast<double>((head.action().array() * ga.array()).sum() +
                               head.log_prob().dot(gl));
  };
  loss(out);
  Matrix grad;
  head.backward(ga, gl, grad);
  EXPECT_EQ(grad(2, 0), 0.0f);
  const float h = 1e-2f;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    Matrix up = out, down = out;
    up.reshaped()[i] += h;
    down.reshaped()[i] -= h;
    EXPECT_NEAR(grad.reshaped()[i], (loss(up) - loss(down)) / (2 * h), 5e-3) << "entry " << i;
  }
}

}  // namespace
}  // namespace aerl
