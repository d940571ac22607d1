#pragma once
/// @file A console reporter that also prints the ratio of two benchmarks' rates of the same run.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace aerl::bench {

/// Prints Google Benchmark's usual console table, then one line per declared ratio:
/// rate(numerator) / rate(denominator), both measured in this run (items_per_second).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  /// Declares a ratio between the benchmarks named `numerator` and `denominator`.
  void add_ratio(std::string label, std::string numerator, std::string denominator);

  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

 private:
  struct Ratio {
    std::string label, numerator, denominator;
  };
  std::vector<Ratio> ratios_;
  std::map<std::string, double> rates_;
};

}  // namespace aerl::bench
