#pragma once
/// @file What AERL and ERL share: an RL learner beside a population of actors, one replay
/// buffer R, the step accounting of Section 4.2 and the progress columns.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "algos/actor_critic.h"
#include "algos/algorithm.h"
#include "core/adaptive_mutation.h"
#include "core/early_termination.h"
#include "core/env.h"
#include "core/population.h"
#include "core/replay_buffer.h"

namespace aerl {

/// Population settings common to AERL and ERL.
struct PopulationConfig {
  int population_size = 10;     ///< Actors in the population.
  double elite_fraction = 0.1;  ///< Fraction kept as elites (ERL: Hopper, Ant 0.3; Walker2d 0.2).
  /// How an evaluation stopped early ranks (selection, the evaluated best, the RL-actor copy):
  /// below every finished one (true: its partial return is not a fitness) or by its partial
  /// return like any other (false: Algorithm 2 returns the reward accumulated so far).
  bool stopped_last = true;
  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
  /// Number of elites: round(elite_fraction × population_size), at least 1.
  [[nodiscard]] int elites() const;
};

/// A row of sigma.csv: one per EA generation.
using GenerationLog = std::function<void(const std::vector<double>& row)>;

/// Base of AERL and ERL. Every environment step of the RL actor and of every individual
/// counts toward the budget; the learner makes one gradient update per environment step.
class EvolutionaryAlgorithm : public Algorithm {
 public:
  /// The population's best-ranked evaluated individual, or the RL actor before any evaluation.
  [[nodiscard]] const Mlp& evaluation_actor() const override;
  [[nodiscard]] long episodes() const override { return episodes_; }
  [[nodiscard]] std::vector<std::string> log_columns() const override;
  [[nodiscard]] std::vector<double> log_values() const override;

  /// The population.
  [[nodiscard]] const std::vector<Individual>& population() const { return population_; }
  /// The RL learner.
  [[nodiscard]] ActorCritic& learner() { return *learner_; }
  /// The shared replay buffer R.
  [[nodiscard]] const ReplayBuffer& replay() const { return replay_; }
  /// EA generations run.
  [[nodiscard]] long generations() const { return generations_; }
  /// Steps taken by the RL actor, and by the population (cumulative).
  [[nodiscard]] long rl_steps() const { return rl_steps_; }
  /// Steps taken by the population's evaluations (cumulative).
  [[nodiscard]] long pop_steps() const { return pop_steps_; }
  /// Evaluations stopped early, and the steps they took (whose experience was discarded).
  [[nodiscard]] long evals_stopped() const { return evals_stopped_; }
  /// Steps of stopped evaluations (discarded experience).
  [[nodiscard]] long steps_discarded() const { return steps_discarded_; }
  /// Population steps early termination saved: for each stopped individual, the steps left to
  /// the time limit (exact for tasks that never terminate, an upper bound otherwise).
  [[nodiscard]] long pop_steps_saved() const { return pop_steps_saved_; }
  /// Receives sigma.csv's rows (header generation_log_columns()).
  void set_generation_log(GenerationLog log) { generation_log_ = std::move(log); }
  /// The header of sigma.csv.
  static std::vector<std::string> generation_log_columns();

 protected:
  /// A population of `config.population_size` actors shaped like the learner's, each
  /// initialised from its own stream of `rng`; `env` is stepped by every evaluation.
  EvolutionaryAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, PopulationConfig config, Rng rng);

  /// One episode of the RL actor (with its exploration noise if `explore`), counted as RL steps.
  Evaluation evaluate_rl(bool explore, const EarlyTerminationRule& rule);
  /// One episode of individual `i` without noise; records its fitness and whether it stopped.
  Evaluation evaluate_individual(int i, const EarlyTerminationRule& rule);
  /// `n` gradient updates of the learner on R, once learning_starts steps were taken in all.
  void gradient_steps(long n);
  /// Overwrites individual `i` with the RL actor; `fitness` is its finished evaluation's return,
  /// or none when the copy is to be evaluated anew.
  void copy_rl_into(int i, std::optional<double> fitness);
  /// The current σ, u and l, for the log (none for ERL).
  [[nodiscard]] virtual std::optional<MutationStrength> strength() const { return std::nullopt; }
  /// Writes one sigma.csv row for the generation just run.
  void log_generation(const MutationStrength& s, std::optional<bool> increase);

  std::unique_ptr<ActorCritic> learner_;
  Env& env_;
  PopulationConfig population_config_;
  Rng rng_;
  std::vector<Individual> population_;
  ReplayBuffer replay_, staging_;
  StepAverage average_;
  long generations_ = 0;
  double last_rl_fitness_ = 0.0;

 private:
  long rl_steps_ = 0, pop_steps_ = 0, episodes_ = 0, evals_stopped_ = 0, steps_discarded_ = 0, pop_steps_saved_ = 0;
  GenerationLog generation_log_;
};

}  // namespace aerl
