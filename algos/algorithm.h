#pragma once
/// @file What the TrainingLoop drives: any learning algorithm, one unit of work at a time.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/adaptive_mutation.h"
#include "core/mlp.h"
#include "core/observation_normalizer.h"
#include "core/replay_buffer.h"
#include "core/state_io.h"

namespace aerl {

/// Where an algorithm's environment steps went (Section 4.2: every individual's steps count).
struct StepAccount {
  long rl_steps = 0;         ///< Steps of the RL actor (every step for TD3 and DDPG).
  long pop_steps = 0;        ///< Steps of the population's evaluations.
  long evals_stopped = 0;    ///< Evaluations stopped early.
  long steps_discarded = 0;  ///< Steps of stopped evaluations, whose experience was dropped.
  /// Population steps early termination saved: for each stopped individual, the steps left to
  /// the time limit (exact for tasks that never terminate, an upper bound otherwise).
  long pop_steps_saved = 0;
  long generations = 0;  ///< EA generations run (AERL, ERL).

  /// The progress.csv columns of these fields, in this order.
  static std::vector<std::string> columns();
  /// The fields' values, in the order of columns().
  [[nodiscard]] std::vector<double> values() const;
  /// Writes the counts.
  void save(StateWriter& out) const;
  /// Reads what save() wrote.
  void load(StateReader& in);
  /// Adds `other`'s counts to these (a sum over runs).
  StepAccount& operator+=(const StepAccount& other);
  /// The share of what the population's evaluations would have taken that early termination
  /// saved: pop_steps_saved / (pop_steps + pop_steps_saved), 0 when the population took none.
  [[nodiscard]] double saved_fraction() const;
};

/// One EA generation as sigma.csv records it: the σ, u and l it mutated with and the
/// `increase` that adapted them (none for the first generation, which uses the initial σ).
struct GenerationRecord {
  long generation = 0;  ///< Index of the generation, from 0.
  long steps = 0;       ///< Environment steps taken when it ended, every individual's counted.
  MutationStrength strength;     ///< σ, u and l of its mutation.
  std::optional<bool> increase;  ///< Algorithm 1's input that produced `strength`.

  /// The sigma.csv columns.
  static std::vector<std::string> columns();
  /// The values in the order of columns() (NaN for no `increase`).
  [[nodiscard]] std::vector<double> values() const;
};

/// A training algorithm. The TrainingLoop calls iterate() with the steps left in the budget until
/// it is spent, so that a run ends at exactly its budget; it evaluates evaluation_actor() every E
/// steps, logs the extra columns and the generations the algorithm reports.
class Algorithm {
 public:
  /// No step limit.
  static constexpr long kUnlimited = std::numeric_limits<long>::max();

  virtual ~Algorithm() = default;
  /// One unit of work (an env step for DDPG and TD3, one iteration of Algorithm 3 for AERL, one
  /// generation for ERL) of at most `max_steps` (≥ 1) environment steps: an episode still
  /// running when they are spent is cut there, and the work left undone. Returns the steps taken,
  /// every individual's counted.
  long iterate(long max_steps = kUnlimited);
  /// The network to evaluate and checkpoint (the RL actor, or the population's best).
  [[nodiscard]] virtual const Mlp& evaluation_actor() const = 0;
  /// The transform evaluation_actor() expects its observations through (PPO with normalised
  /// observations), or null.
  [[nodiscard]] virtual const ObservationNormalizer* observation_normalizer() const {
    return nullptr;
  }
  /// Training episodes finished.
  [[nodiscard]] virtual long episodes() const = 0;
  /// Names of the algorithm's own progress.csv columns.
  [[nodiscard]] virtual std::vector<std::string> log_columns() const { return {}; }
  /// Their current values, in the same order.
  [[nodiscard]] virtual std::vector<double> log_values() const { return {}; }
  /// Where the steps went so far.
  [[nodiscard]] virtual StepAccount step_account() const = 0;
  /// The generations recorded since the last call, oldest first (AERL's σ path; none otherwise).
  [[nodiscard]] virtual std::vector<GenerationRecord> take_generations() { return {}; }

  /// Whether the algorithm's state may be saved now: every environment it steps is between
  /// episodes (an episode depends on its seed alone, so no environment's state needs saving).
  [[nodiscard]] virtual bool between_episodes() const { return true; }
  /// Writes everything the algorithm goes on from but its replay buffer (see replay_buffer()):
  /// learner, generators, population, counters. Requires between_episodes().
  virtual void save(StateWriter& out) const = 0;
  /// Reads what save() wrote, into an algorithm built from the same configuration.
  virtual void load(StateReader& in) = 0;
  /// The replay buffer, which snapshots write apart and incrementally.
  [[nodiscard]] virtual ReplayBuffer& replay_buffer() = 0;

 protected:
  /// iterate()'s work, within `max_steps` (≥ 1).
  virtual long run_iteration(long max_steps) = 0;
};

}  // namespace aerl
