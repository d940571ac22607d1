#pragma once
/// @file A console reporter that also prints the ratio of two benchmarks' rates of the same run.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace aerl::bench {

/// Prints Google Benchmark's usual console table, then one line per declared ratio: the cost
/// of one item of `numerator` in items of `denominator`, i.e. rate(denominator) /
/// rate(numerator), both measured in this run (items_per_second).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  /// Declares the ratio of the benchmark `numerator` to its baseline `denominator`.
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
