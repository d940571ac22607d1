#pragma once
/// @file What the Trainer drives: any learning algorithm, one unit of work at a time.

#include <string>
#include <vector>

#include "core/mlp.h"

namespace aerl {

/// A training algorithm. The Trainer calls iterate() until the step budget is spent, evaluates
/// evaluation_actor() every E steps and logs the extra columns.
class Algorithm {
 public:
  virtual ~Algorithm() = default;
  /// One unit of work (an env step for DDPG and TD3, one iteration of Algorithm 3 for AERL);
  /// returns the environment steps it took, every individual's counted.
  virtual long iterate() = 0;
  /// The network to evaluate and checkpoint (the RL actor, or the population's best).
  [[nodiscard]] virtual const Mlp& evaluation_actor() const = 0;
  /// Training episodes finished.
  [[nodiscard]] virtual long episodes() const = 0;
  /// Names of the algorithm's own progress.csv columns.
  [[nodiscard]] virtual std::vector<std::string> log_columns() const { return {}; }
  /// Their current values, in the same order.
  [[nodiscard]] virtual std::vector<double> log_values() const { return {}; }
};

}  // namespace aerl
