#pragma once
/// @file Summary statistics of a sample, as every table of the suite reports them.

#include <span>

namespace aerl {

/// Mean and population standard deviation (ddof 0, as NumPy's default).
struct MeanStd {
  double mean = 0.0;  ///< Mean.
  double std = 0.0;   ///< Population standard deviation.
};

/// Mean and population standard deviation of `values` (zeros for none).
MeanStd mean_std(std::span<const double> values);

}  // namespace aerl
