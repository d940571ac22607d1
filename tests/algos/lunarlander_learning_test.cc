// AERL(TD3) with early termination as shipped, on LunarLanderContinuous-v3 (ctest labels
// `learning` and `slow`; from the sweep's run times, about 45 minutes on the AMD EPYC machine
// and 2.5 hours on the Intel one): the readings data/sweeps/readings.yml decided, three seeds at
// that sweep's budget and evaluations. Its final evaluation swings by ±100 between
// evaluations (a lander that touches down gets +100, one that hovers to the time limit does
// not), so the mean over seeds of each run's best evaluation is asserted.

#include <gtest/gtest.h>

#include <cstdint>

#include "tests/algos/learning_run.h"

namespace aerl {
namespace {

// These are the sweep's same_step_poor runs (README, "The readings, decided"): best evaluations
// -7.8, 217.5 and 116.8, mean 108.8 (seeds 0 and 1 made with OpenBLAS's SkylakeX kernels, seed 2
// with its Zen ones; another machine draws other runs). The floor is 108.8 below that mean, about
// two standard deviations of a three-seed mean at the seeds' spread (std 92); the sweep's
// evaluations before any update (10k and 20k steps) scored -123 to -285, and the readings
// shipped before reached 16.5 (45.6, -27.1, 31.1).
TEST(LunarLanderLearningTest, AerlTd3WithEarlyTerminationLands) {
  double best = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    best += learning::run("aerl-td3", "LunarLanderContinuous-v3", 200'000, {"eval_every=10000"}, seed).best_eval_mean;
  }
  EXPECT_GE(best / 3, 0.0);
}

}  // namespace
}  // namespace aerl
