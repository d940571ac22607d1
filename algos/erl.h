#pragma once
/// @file ERL (Khadka & Tumer 2018) with its published operators, the baseline of the paper.

#include "algos/evolution.h"

namespace aerl {

/// ERL's settings, the published code's defaults.
struct ErlConfig {
  PopulationConfig population;        ///< 10 actors, elite fraction 0.1 (per env in presets).
  int tournament_size = 3;            ///< Tournament selection of the non-elite slots.
  double crossover_prob = 0.0;        ///< Crossover of offspring pairs (0 in the released settings).
  double mutation_prob = 0.9;         ///< Mutation of each non-elite offspring.
  double mutation_fraction = 0.1;     ///< Up to this fraction of a weight matrix's entries change.
  double mutation_strength = 0.1;     ///< Normal perturbation N(0, strength·|w|).
  double super_mutation_prob = 0.05;  ///< Chance of N(0, super_strength·|w|) instead.
  double super_mutation_strength = 10.0;  ///< Its scale.
  double reset_prob = 0.05;           ///< Chance of a reset to N(0, 1) instead.
  double weight_clamp = 1e6;          ///< Mutated weights are clamped to ±this.
  int sync_period = 10;               ///< Generations between RL-actor injections (Hopper, Ant 1).
  int episodes_per_individual = 1;    ///< Episodes averaged into a fitness (Hopper 5, Walker2d 3).

  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
};

/// ERL's generation loop: evaluate every individual (every experience stored in R), keep the
/// elites, fill the other slots by tournament selection, cross offspring pairs, mutate; run one
/// RL episode with exploration noise; then one gradient update per frame of the generation; every
/// sync_period generations the RL actor replaces the worst individual.
class ErlAlgorithm final : public EvolutionaryAlgorithm {
 public:
  /// ERL around `learner`, stepping `env`, all draws from `rng`.
  ErlAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, const ErlConfig& config, Rng rng);
  long iterate() override;

 private:
  [[nodiscard]] const PopulationConfig& population_config() const override { return config_.population; }
  void evolve();
  int tournament(const std::vector<int>& ranked);
  void crossover(Mlp& a, Mlp& b);
  void mutate(Mlp& net);

  ErlConfig config_;
};

}  // namespace aerl
