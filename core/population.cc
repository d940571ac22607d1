#include "core/population.h"

#include <algorithm>
#include <numeric>

namespace aerl {
namespace {
int rank_class(const Individual& x, bool stopped_last) { return !x.evaluated ? 0 : (x.stopped && stopped_last ? 1 : 2); }
}  // namespace

bool ranks_above(const Individual& a, const Individual& b, bool stopped_last) {
  const int ca = rank_class(a, stopped_last), cb = rank_class(b, stopped_last);
  if (ca != cb) return ca > cb;
  return a.fitness > b.fitness;
}

std::vector<int> rank_population(std::span<const Individual> population, bool stopped_last) {
  std::vector<int> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return ranks_above(population[a], population[b], stopped_last); });
  return order;
}

}  // namespace aerl
