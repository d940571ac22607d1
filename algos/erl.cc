#include "algos/erl.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aerl {

void ErlConfig::validate() const {
  population.validate();
  auto probability = [](const char* field, double p) { require_field(p >= 0 && p <= 1, field, p, "in [0, 1]"); };
  require_field(tournament_size >= 1, "tournament_size", tournament_size, "≥ 1");
  probability("crossover_prob", crossover_prob);
  probability("mutation_prob", mutation_prob);
  probability("mutation_fraction", mutation_fraction);
  probability("super_mutation_prob", super_mutation_prob);
  probability("reset_prob", reset_prob);
  require_field(super_mutation_prob + reset_prob <= 1, "reset_prob", reset_prob, "≤ 1 − super_mutation_prob");
  require_field(mutation_strength >= 0, "mutation_strength", mutation_strength, "≥ 0");
  require_field(super_mutation_strength >= 0, "super_mutation_strength", super_mutation_strength, "≥ 0");
  require_field(weight_clamp > 0, "weight_clamp", weight_clamp, "> 0");
  require_field(sync_period >= 1, "sync_period", sync_period, "≥ 1");
  require_field(episodes_per_individual >= 1, "episodes_per_individual", episodes_per_individual, "≥ 1");
}

ConfigFields ErlConfig::fields() {
  return concat(population.fields(),
                {config_field("tournament_size", tournament_size),
                 config_field("crossover_prob", crossover_prob),
                 config_field("mutation_prob", mutation_prob),
                 config_field("mutation_fraction", mutation_fraction),
                 config_field("mutation_strength", mutation_strength),
                 config_field("super_mutation_prob", super_mutation_prob),
                 config_field("super_mutation_strength", super_mutation_strength),
                 config_field("reset_prob", reset_prob),
                 config_field("weight_clamp", weight_clamp),
                 config_field("sync_period", sync_period),
                 config_field("episodes_per_individual", episodes_per_individual)});
}

ErlAlgorithm::ErlAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, const ErlConfig& config, Rng rng)
    : EvolutionaryAlgorithm(std::move(learner), env, config.population, rng), config_(config) {
  config_.validate();
}

int ErlAlgorithm::tournament(const std::vector<int>& ranked) {
  // The best rank among tournament_size uniform draws (positions in `ranked`, best first).
  std::size_t winner = ranked.size();
  for (int k = 0; k < config_.tournament_size; ++k) {
    winner = std::min(winner, static_cast<std::size_t>(rng().uniform() * static_cast<double>(ranked.size())));
  }
  return ranked[winner];
}

void ErlAlgorithm::crossover(Mlp& a, Mlp& b) {
  // ERL's crossover: for each layer, a random number of rows swapped one way or the other.
  for (int l = 0; l < a.layer_count(); ++l) {
    auto wa = a.layer(l), wb = b.layer(l);
    const auto rows = wa.weight.rows();
    const auto swaps = static_cast<long>(rng().uniform() * static_cast<double>(2 * rows));
    for (long s = 0; s < swaps; ++s) {
      const auto r = static_cast<Eigen::Index>(rng().uniform() * static_cast<double>(rows));
      if (rng().uniform() < 0.5) {
        wa.weight.row(r) = wb.weight.row(r);
        wa.bias[r] = wb.bias[r];
      } else {
        wb.weight.row(r) = wa.weight.row(r);
        wb.bias[r] = wa.bias[r];
      }
    }
  }
}

void ErlAlgorithm::mutate(Mlp& net) {
  // ERL's mutation: weight matrices only, each with probability U(0, 2) (so often surely), a
  // uniform number of entries up to mutation_fraction of it: super, reset or normal perturbation.
  for (int l = 0; l < net.layer_count(); ++l) {
    const double probability = 2.0 * rng().uniform();
    if (rng().uniform() >= probability) continue;
    auto w = net.layer(l).weight.reshaped();
    const auto size = static_cast<double>(w.size());
    const auto count = static_cast<long>(rng().uniform() * std::ceil(config_.mutation_fraction * size));
    for (long k = 0; k < count; ++k) {
      float& x = w[static_cast<Eigen::Index>(rng().uniform() * size)];
      const double roll = rng().uniform();
      if (roll < config_.super_mutation_prob) {
        x += static_cast<float>(config_.super_mutation_strength * std::abs(x) * rng().normal());
      } else if (roll < config_.super_mutation_prob + config_.reset_prob) {
        x = static_cast<float>(rng().normal());
      } else {
        x += static_cast<float>(config_.mutation_strength * std::abs(x) * rng().normal());
      }
      x = std::clamp(x, static_cast<float>(-config_.weight_clamp), static_cast<float>(config_.weight_clamp));
    }
  }
}

void ErlAlgorithm::evolve() {
  std::vector<Individual>& population = individuals();
  const std::vector<int> ranked = rank_population(population);
  const int n_elites = config_.population.elites();
  // Parents chosen before any slot is overwritten; elites stay as they are.
  std::vector<Mlp> parents;
  for (std::size_t k = n_elites; k < ranked.size(); ++k) parents.push_back(population[tournament(ranked)].actor);
  for (std::size_t k = n_elites; k < ranked.size(); ++k) {
    Individual& child = population[ranked[k]];
    hard_copy(child.actor, parents[k - n_elites]);
    child.evaluated = false;
  }
  for (std::size_t k = n_elites; k + 1 < ranked.size(); k += 2) {
    if (rng().uniform() < config_.crossover_prob) crossover(population[ranked[k]].actor, population[ranked[k + 1]].actor);
  }
  for (std::size_t k = n_elites; k < ranked.size(); ++k) {
    if (rng().uniform() < config_.mutation_prob) mutate(population[ranked[k]].actor);
  }
}

long ErlAlgorithm::iterate() {
  // Evaluate the population (no early termination: every experience goes to R).
  const EarlyTerminationRule keep_all{false, 0};
  long steps = 0;
  std::vector<Individual>& population = individuals();
  for (std::size_t i = 0; i < population.size(); ++i) {
    double total = 0.0;
    for (int e = 0; e < config_.episodes_per_individual; ++e) {
      const Evaluation ev = evaluate_individual(static_cast<int>(i), keep_all);
      total += ev.fitness;
      steps += ev.steps;
    }
    population[i].fitness = total / config_.episodes_per_individual;
  }
  evolve();
  end_generation();
  // The RL actor's rollout with exploration noise, then one update per frame of the generation.
  steps += evaluate_rl(true, keep_all).steps;
  gradient_steps(steps);
  // Synchronisation: the RL actor over the worst individual.
  if (generations() % config_.sync_period == 0) copy_rl_into(rank_population(population).back(), std::nullopt);
  return steps;
}

}  // namespace aerl
