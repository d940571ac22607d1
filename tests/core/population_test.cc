#include "core/population.h"

#include <gtest/gtest.h>

#include <vector>

namespace aerl {
namespace {

TEST(PopulationTest, FinishedAboveStoppedAboveUnevaluated) {
  const MlpSpec spec{{1, 1}};
  std::vector<Individual> pop;
  auto add = [&](double f, bool evaluated, bool stopped) { pop.push_back({Mlp(spec), f, evaluated, stopped}); };
  add(-50, true, false);   // 0: finished, poor
  add(10, true, true);     // 1: stopped with a high partial return
  add(0, false, false);    // 2: unevaluated
  add(-10, true, false);   // 3: finished, best
  add(-5, true, true);     // 4: stopped
  EXPECT_EQ(rank_population(pop), (std::vector<int>{3, 0, 1, 4, 2}));
  EXPECT_TRUE(ranks_above(pop[0], pop[1]));
  // stopped_last = false: stopped and finished evaluations rank by their returns alike.
  EXPECT_EQ(rank_population(pop, false), (std::vector<int>{1, 4, 3, 0, 2}));
  EXPECT_FALSE(ranks_above(pop[0], pop[1], false));
}

}  // namespace
}  // namespace aerl
