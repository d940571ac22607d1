#pragma once
/// @file Observation and reward normalisation as Stable-Baselines3's VecNormalize: running
/// statistics of a stream (RunningMeanStd) and the frozen observation transform a trained policy
/// is saved with.

#include <Eigen/Core>
#include <span>

#include "core/mlp.h"
#include "core/state_io.h"

namespace aerl {

/// The running mean and variance of a stream of vectors, in float64, merged batch by batch with
/// Chan et al.'s parallel formula; the count starts at 1e-4, the mean at 0 and the variance at 1,
/// as Stable-Baselines3's RunningMeanStd.
class RunningMeanStd {
 public:
  /// Statistics of vectors of `size` components.
  explicit RunningMeanStd(int size);
  /// Merges a batch (size × n, one vector a column; its variance the population one).
  void update(const Eigen::MatrixXd& batch);
  /// The mean.
  [[nodiscard]] const Eigen::VectorXd& mean() const { return mean_; }
  /// The variance.
  [[nodiscard]] const Eigen::VectorXd& var() const { return var_; }
  /// Writes mean, variance and count.
  void save(StateWriter& out) const;
  /// Reads what save() wrote for statistics of the same size.
  void load(StateReader& in);

 private:
  Eigen::VectorXd mean_, var_;
  double count_ = 1e-4;
};

/// The observation transform of a policy trained on normalised observations:
/// clip((x − μ)/√(σ² + ε), −clip, clip), computed in float64 and rounded to float32 as
/// VecNormalize does, with the statistics frozen at what training had reached.
struct ObservationNormalizer {
  Eigen::VectorXd mean;   ///< μ per component.
  Eigen::VectorXd var;    ///< σ² per component.
  float clip = 10.0f;     ///< Bound of the normalised values (VecNormalize's clip_obs).
  double epsilon = 1e-8;  ///< Added to σ² (VecNormalize's epsilon).

  /// Normalises one observation.
  void apply(std::span<const float> in, std::span<float> out) const;
  /// Normalises a batch (one observation a column).
  void apply(const Matrix& in, Matrix& out) const;
  /// Whether two normalisers transform alike.
  bool operator==(const ObservationNormalizer&) const = default;
};

}  // namespace aerl
