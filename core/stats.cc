#include "core/stats.h"

#include <cmath>

namespace aerl {

MeanStd mean_std(std::span<const double> values) {
  MeanStd stats;
  if (values.empty()) return stats;
  for (double v : values) stats.mean += v;
  stats.mean /= static_cast<double>(values.size());
  double sq = 0.0;
  for (double v : values) sq += (v - stats.mean) * (v - stats.mean);
  stats.std = std::sqrt(sq / static_cast<double>(values.size()));
  return stats;
}

}  // namespace aerl
