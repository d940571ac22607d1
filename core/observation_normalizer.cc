#include "core/observation_normalizer.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace aerl {

RunningMeanStd::RunningMeanStd(int size)
    : mean_(Eigen::VectorXd::Zero(size)), var_(Eigen::VectorXd::Ones(size)) {}

void RunningMeanStd::update(const Eigen::MatrixXd& x) {
  assert(x.rows() == mean_.size());
  const auto n = static_cast<double>(x.cols());
  const Eigen::VectorXd batch_mean = x.rowwise().mean();
  const Eigen::VectorXd batch_var = (x.colwise() - batch_mean).array().square().rowwise().sum() / n;
  const Eigen::VectorXd delta = batch_mean - mean_;
  const double total = count_ + n;
  mean_ += delta * (n / total);
  const Eigen::ArrayXd m2 =
      var_.array() * count_ + batch_var.array() * n + delta.array().square() * count_ * n / total;
  var_ = (m2 / total).matrix();
  count_ = total;
}

void RunningMeanStd::save(StateWriter& out) const {
  out.section("running_mean_std");
  out.put(std::span<const double>(mean_.data(), static_cast<std::size_t>(mean_.size())));
  out.put(std::span<const double>(var_.data(), static_cast<std::size_t>(var_.size())));
  out.put(count_);
}

void RunningMeanStd::load(StateReader& in) {
  in.section("running_mean_std");
  in.get(std::span<double>(mean_.data(), static_cast<std::size_t>(mean_.size())));
  in.get(std::span<double>(var_.data(), static_cast<std::size_t>(var_.size())));
  in.get(count_);
}

void ObservationNormalizer::apply(std::span<const float> in, std::span<float> out) const {
  assert(in.size() == static_cast<std::size_t>(mean.size()) && out.size() == in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double z = (static_cast<double>(in[i]) - mean[i]) / std::sqrt(var[i] + epsilon);
    out[i] =
        static_cast<float>(std::clamp(z, -static_cast<double>(clip), static_cast<double>(clip)));
  }
}

void ObservationNormalizer::apply(const Matrix& in, Matrix& out) const {
  out.resize(in.rows(), in.cols());
  for (Eigen::Index c = 0; c < in.cols(); ++c) {
    apply({in.col(c).data(), static_cast<std::size_t>(in.rows())},
          {out.col(c).data(), static_cast<std::size_t>(out.rows())});
  }
}

}  // namespace aerl
