#include "bench/ratio_reporter.h"

#include <cstdio>

namespace aerl::bench {

void RatioReporter::add_ratio(std::string label, std::string numerator, std::string denominator) {
  ratios_.push_back({std::move(label), std::move(numerator), std::move(denominator)});
}

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs) {
    const auto rate = run.counters.find("items_per_second");
    if (rate == run.counters.end() || run.error_occurred) continue;
    // With repetitions the mean aggregate stands for the benchmark; without, its only run.
    const bool is_mean = run.run_type == Run::RT_Aggregate && run.aggregate_name == "mean";
    if (run.run_type == Run::RT_Iteration || is_mean) rates_[run.run_name.str()] = rate->second;
  }
}

void RatioReporter::Finalize() {
  ConsoleReporter::Finalize();
  if (ratios_.empty()) return;
  std::printf("\n%-44s %14s %14s %10s\n", "cost per item vs baseline (same run)", "items/s",
              "baseline/s", "cost");
  for (const Ratio& r : ratios_) {
    const auto num = rates_.find(r.numerator);
    const auto den = rates_.find(r.denominator);
    if (num == rates_.end() || den == rates_.end()) continue;  // filtered out of this run
    std::printf("%-44s %14.4g %14.4g %9.3fx\n", r.label.c_str(), num->second, den->second,
                den->second / num->second);
  }
}

}  // namespace aerl::bench
