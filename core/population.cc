#include "core/population.h"

#include <algorithm>
#include <numeric>

namespace aerl {
namespace {
int rank_class(const Individual& x) { return !x.evaluated ? 0 : (x.stopped ? 1 : 2); }
}  // namespace

bool ranks_above(const Individual& a, const Individual& b) {
  const int ca = rank_class(a), cb = rank_class(b);
  if (ca != cb) return ca > cb;
  return a.fitness > b.fitness;
}

std::vector<int> rank_population(std::span<const Individual> population) {
  std::vector<int> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return ranks_above(population[a], population[b]); });
  return order;
}

}  // namespace aerl
