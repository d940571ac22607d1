#pragma once
/// @file PDERL (Bodnar, Day & Liò 2020, "Proximal Distilled Evolutionary Reinforcement
/// Learning"): ERL's loop with a genetic memory per individual, Q-filtered distillation
/// crossover and proximal (safe) mutation.
///
/// The operators follow the authors' code (crisbodnar/pderl: core/mod_neuro_evo.py, core/ddpg.py,
/// core/agent.py, parameters.py); they are free functions in `aerl::pderl` so that tests can drive
/// them on hand-built populations.

#include <span>
#include <vector>

#include "algos/erl.h"
#include "algos/evolution.h"
#include "core/genetic_memory.h"

namespace aerl {

/// PDERL's settings, the authors' defaults (parameters.py and run_pderl.py's flags).
struct PderlConfig {
  PopulationConfig population;  ///< 10 actors, elite fraction 0.1 (Hopper, Walker2d, Ant 0.2).
  int tournament_size = 3;      ///< Tournament size of the selection.
  /// Distillation of a tournament winner with another winner, in place (0 in the released
  /// settings).
  double crossover_prob = 0.0;
  double mutation_prob = 0.9;  ///< Mutation of each slot that does not hold an elite's copy.
  /// Q-filtered distillation crossover for the unselected slots (false: ERL's crossover).
  bool distillation = true;
  /// Proximal mutation (false: ERL's mutation with its published constants).
  bool proximal_mutation = true;
  double mutation_magnitude = 0.05;  ///< σ of the proximal mutation's noise before scaling.
  int mutation_batch = 256;          ///< States of the sensitivity (from the own memory).
  int memory_size = 8000;            ///< Genetic memory: an individual's latest states.
  int distillation_epochs = 12;      ///< Rounds of size/batch minibatches, each drawn anew.
  int distillation_batch = 128;      ///< Minibatch of the behaviour cloning.
  float distillation_lr = 1e-3f;     ///< Adam step size of the child.
  /// The RL actor (and its memory) replaces the slot that ranked worst before the generation's
  /// evolution every sync_period generations (Hopper, Walker2d, Ant 1).
  int sync_period = 10;
  int episodes_per_individual = 1;  ///< Episodes averaged into a fitness (Hopper 3, Walker2d 5).

  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
};

/// PDERL's operators, on their own for tests.
namespace pderl {

/// The sensitivity of `actor`'s outputs to each weight over the columns of `states`: for every
/// entry w of a weight matrix, √(Σ_k (Σ_b ∂y_k(s_b)/∂w)²), one backward pass per output k (the
/// authors' code, after Lehman et al.'s SM-G-SUM); 0 for biases and layer-norm parameters, which
/// proximal mutation leaves alone. Laid out as actor.parameters().
std::vector<float> sensitivity(Mlp& actor, const Matrix& states);

/// Proximal mutation in place: every weight-matrix entry w += N(0, magnitude²)/s, s its
/// sensitivity over `states` with s = 0 taken as 1 and s < 0.01 as 0.01. Returns the mean |Δw|.
double proximal_mutate(Mlp& actor, const Matrix& states, double magnitude, Rng& rng);

/// The distillation target at each column of `states`: the action of `first` where the critic
/// values it higher than `second`'s, Q(s, π₁(s)) > Q(s, π₂(s)), else `second`'s. Writes
/// act_dim × batch into `targets`; returns how many columns took `first`'s action.
long distillation_targets(Mlp& first, Mlp& second, Mlp& critic, const Matrix& states,
                          Matrix& targets);

/// The child's genetic memory: the latest memory_size/2 states of each parent's (first's,
/// then second's), shuffled.
void child_memory(const GeneticMemory& first, const GeneticMemory& second, Rng& rng,
                  GeneticMemory& child);

/// Q-filtered distillation: `child` (a copy of `second` on entry) is trained by Adam on the
/// states of `memory` towards distillation_targets(), distillation_epochs passes of
/// size/batch minibatches drawn without replacement, on Σ (π(s) − target)² + mean π(s)² (the
/// authors' loss, its second term a small output penalty). Returns the last minibatch's mean
/// squared error.
double distill(Mlp& child, Mlp& first, Mlp& second, Mlp& critic, const GeneticMemory& memory,
               const PderlConfig& config, Rng& rng);

/// Parent pairs of the distillation: every pair of `genomes` (each earlier entry with each
/// later), the fitter first (the earlier one on a tie), ordered by the sum of their `fitness`
/// (indexed by slot), highest first, ties keeping their order.
std::vector<std::pair<int, int>> fitness_pairs(std::span<const int> genomes,
                                               std::span<const double> fitness);

/// One child of the crossover.
struct Child {
  int slot;    ///< The unselected slot it was written into.
  int first;   ///< The fitter parent's slot (ERL's crossover: the elite copy's).
  int second;  ///< The other parent's slot, the child's start (ERL's crossover: the winner's).
};

/// What one generation of PDERL's evolution did, slot by slot.
struct Generation {
  std::vector<int> ranked;        ///< Slots best first, by ssne::rank().
  std::vector<int> elites;        ///< The elites' own slots.
  std::vector<int> winners;       ///< Tournament winners, less any taken for elite copies.
  std::vector<int> elite_copies;  ///< Slots given an elite's copy, one per elite in rank order.
  std::vector<Child> children;    ///< Children of the unselected slots, in the order made.
  std::vector<int> mutated;       ///< Slots mutated, ascending.
  double mean_change = 0.0;  ///< Mean |Δw| of the proximal mutations (0 when there were none).
};

/// One generation of PDERL's evolution over `population` (all evaluated) and its slots'
/// `memories`; `critic` filters the distillation. Elites, tournament winners and the shuffled
/// unselected slots as ERL's SSNE; each elite, in rank order, copied (network and memory) into
/// the next unselected slot (else the first winner's). With distillation, the i-th remaining
/// unselected slot receives the child of the (i mod P)-th of fitness_pairs(elite copies then
/// winners, the fitnesses before this generation — the authors' code reads the slots' old
/// fitness, so an elite's copy ranks by the fitness its slot had); else ERL's pairs crossed.
/// Winners are then distilled with another winner with crossover_prob, and every slot but the
/// elite copies is mutated with mutation_prob, proximally from its own memory or as ERL.
Generation epoch(std::vector<Individual>& population, std::vector<GeneticMemory>& memories,
                 Mlp& critic, const PderlConfig& config, Rng& rng);

}  // namespace pderl

/// PDERL's generation loop (the authors' Agent.train): evaluate every individual
/// (episodes_per_individual episodes, every experience stored in R and in its own memory),
/// evolve (pderl::epoch, filtered by the learner's critic); one RL episode with exploration
/// noise (stored in R and in the RL actor's memory); one gradient update per frame of the
/// generation once learning has started; then, every sync_period generations, the RL actor and
/// its memory over the slot of least fitness before the evolution (the next slot if that one
/// holds the best elite's copy).
class PderlAlgorithm final : public EvolutionaryAlgorithm {
 public:
  /// PDERL around `learner`, stepping `env`, all draws from `rng`. The population is
  /// initialised as the authors' code does, without the learner's output-layer scale. With
  /// `make_env`, the population is evaluated on threads() threads (with the same results).
  PderlAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, const PderlConfig& config, Rng rng,
                 EnvFactory make_env = {});

  /// What the last generation's evolution did (empty before the first).
  [[nodiscard]] const pderl::Generation& last_generation() const { return last_; }
  /// Slot i's genetic memory.
  [[nodiscard]] const GeneticMemory& memory(int i) const { return memories_[i]; }
  /// The RL actor's genetic memory.
  [[nodiscard]] const GeneticMemory& rl_memory() const { return rl_memory_; }
  /// One generation's evolution alone (pderl::epoch on the current population), as
  /// run_iteration() runs it; benchmarks time the operators so.
  void evolve();

 private:
  [[nodiscard]] const PopulationConfig& population_config() const override {
    return config_.population;
  }
  long run_iteration(long max_steps) override;
  void kept(int individual, const ReplayBuffer& episode) override;
  void save_own(StateWriter& out) const override;
  void load_own(StateReader& in) override;

  PderlConfig config_;
  std::vector<GeneticMemory> memories_;
  GeneticMemory rl_memory_;
  Mlp critic_;  // the learner's first critic, copied for each evolution
  pderl::Generation last_;
};

}  // namespace aerl
