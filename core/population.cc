#include "core/population.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace aerl {
namespace {
// Diverged (an evaluation with a non-finite fitness) < unevaluated < stopped (with stopped_last)
// < finished.
int rank_class(const Individual& x, bool stopped_last) {
  if (!x.evaluated) return 1;
  if (!std::isfinite(x.fitness)) return 0;
  return x.stopped && stopped_last ? 2 : 3;
}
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

bool some_child_not_poor(std::span<const Individual> population, std::span<const int> elites,
                         std::span<const int> children, const PoorRule& rule) {
  double best_elite = -std::numeric_limits<double>::infinity();
  for (int e : elites) best_elite = std::max(best_elite, population[e].fitness);
  const double poor_below = best_elite - rule.fraction * std::abs(best_elite);
  return std::ranges::any_of(children, [&](int c) {
    const Individual& child = population[c];
    return std::isfinite(child.fitness) && (!child.stopped || !rule.stopped_is_poor) && child.fitness >= poor_below;
  });
}

}  // namespace aerl
