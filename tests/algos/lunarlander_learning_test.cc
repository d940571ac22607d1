// AERL(TD3) with early termination as shipped, on LunarLanderContinuous-v3 (ctest labels
// `learning` and `slow`; 41 minutes measured on the AMD EPYC machine, about 2.5 hours on the
// Intel one from the sweeps' run times): the readings data/sweeps/readings.yml decided and the σ
// schedule data/sweeps/sigma.yml decided, three seeds at those sweeps' budget and evaluations.
// Its final evaluation swings by ±100 between evaluations (a lander that touches down gets +100,
// one that hovers to the time limit does not), so the mean over seeds of each run's best
// evaluation is asserted.

#include <gtest/gtest.h>

#include <cstdint>

#include "tests/algos/learning_run.h"

namespace aerl {
namespace {

// These are the σ sweep's sigma0.01 runs (README, "The sigma schedule, decided"): best
// evaluations 35.4, 222.1 and 120.7, mean 126.1 (OpenBLAS's Zen kernels; another machine draws
// other runs). The floor is 126.1 below that mean, about three standard deviations of a
// three-seed mean at the seeds' spread (std 76); the evaluations before any update (10k and 20k
// steps) scored -138 to -235, and the schedule and readings shipped before reached 108.8 and 16.5.
TEST(LunarLanderLearningTest, AerlTd3WithEarlyTerminationLands) {
  double best = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    best += learning::run("aerl-td3", "LunarLanderContinuous-v3", 200'000, {"eval_every=10000"}, seed).best_eval_mean;
  }
  EXPECT_GE(best / 3, 0.0);
}

}  // namespace
}  // namespace aerl
