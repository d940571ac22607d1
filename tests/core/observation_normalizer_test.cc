// Running statistics and the observation transform, against two-pass formulas and by hand.

#include "core/observation_normalizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace aerl {
namespace {

TEST(ObservationNormalizerTest, RunningStatisticsEqualTheTwoPassOnes) {
  // Batches merged one by one give the mean and population variance of all of them, with the
  // prior (mean 0, variance 1, count 1e-4) as one more, tiny, sample's worth.
  Rng rng(2);
  RunningMeanStd rms(3);
  Eigen::MatrixXd all(3, 0);
  for (int batch : {4, 1, 7}) {
    Matrix x(3, batch);
    for (float& v : x.reshaped()) v = static_cast<float>(rng.uniform(-5, 5));
    rms.update(x.cast<double>());
    Eigen::MatrixXd grown(3, all.cols() + batch);
    grown << all, x.cast<double>();
    all = grown;
  }
  const double n = static_cast<double>(all.cols()), prior = 1e-4;
  const Eigen::VectorXd mean = all.rowwise().sum() / (n + prior);
  for (int i = 0; i < 3; ++i) {
    const double m2 =
        (all.row(i).array() - mean[i]).square().sum() + prior * (1.0 + mean[i] * mean[i]);
    EXPECT_NEAR(rms.mean()[i], mean[i], 1e-12);
    EXPECT_NEAR(rms.var()[i], m2 / (n + prior), 1e-9);
  }
}

TEST(ObservationNormalizerTest, AppliesTheTransformAndItsClip) {
  ObservationNormalizer n{
      .mean = Eigen::Vector2d(1.0, -2.0), .var = Eigen::Vector2d(4.0, 0.01), .clip = 10.0f};
  std::vector<float> out(2);
  n.apply(std::vector<float>{3.0f, 0.0f}, out);
  EXPECT_FLOAT_EQ(out[0], static_cast<float>(2.0 / std::sqrt(4.0 + 1e-8)));
  EXPECT_FLOAT_EQ(out[1], 10.0f);  // 2/0.1 = 20, clipped
}

}  // namespace
}  // namespace aerl
