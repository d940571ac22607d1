#pragma once
/// @file A population of actors with their last fitness, and how they rank.

#include <limits>
#include <span>
#include <vector>

#include "core/mlp.h"

namespace aerl {

/// One member of an evolutionary population.
struct Individual {
  Mlp actor;                 ///< Its policy network (normalised action units).
  double fitness = -std::numeric_limits<double>::infinity();  ///< Last evaluation's return.
  bool evaluated = false;    ///< Evaluated since it last changed.
  bool stopped = false;      ///< Its last evaluation was stopped early (fitness is partial).
};

/// True when `a` ranks above `b`: an evaluated individual above an unevaluated one; with
/// `stopped_last`, a finished evaluation above a stopped one whatever the returns (a stopped
/// return is partial, not a fitness), else finished and stopped ones by their returns alike;
/// within a class, the higher fitness wins.
bool ranks_above(const Individual& a, const Individual& b, bool stopped_last = true);

/// Indices of `population`, best first by ranks_above (ties keep index order).
std::vector<int> rank_population(std::span<const Individual> population, bool stopped_last = true);

}  // namespace aerl
