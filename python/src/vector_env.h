#pragma once
/// @file N instances of one environment stepped together in OpenMP threads, with Gymnasium's
/// NEXT_STEP autoreset.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/env.h"

namespace aerl::python {

/// N sub-environments of one id, stepped by an OpenMP parallel loop.
///
/// Each sub-env is only ever touched by the thread that steps it in a call, and nothing is shared
/// between sub-envs, so results do not depend on the number of threads. Autoreset follows
/// Gymnasium's NEXT_STEP mode: the step after a sub-env's episode ended ignores its action,
/// resets it from next_episode_seed() of its previous seed and reports the reset observation,
/// reward 0 and no end.
class VectorEnv {
 public:
  /// `num_envs` fresh instances of `id`, stepped by up to `num_threads` threads. Throws
  /// std::invalid_argument for an unknown id or a count below 1.
  VectorEnv(std::string_view id, int num_envs, int num_threads);

  /// Number of sub-environments.
  [[nodiscard]] int num_envs() const { return static_cast<int>(envs_.size()); }
  /// Threads a step uses at most.
  [[nodiscard]] int num_threads() const { return num_threads_; }
  /// The seed of each sub-env's running episode (or of the one that just ended); empty before the
  /// first reset.
  [[nodiscard]] std::vector<std::uint64_t> seeds() const {
    return started_ ? seeds_ : std::vector<std::uint64_t>{};
  }
  /// The spec every sub-environment shares.
  [[nodiscard]] const EnvSpec& spec() const { return envs_.front()->spec(); }

  /// Starts an episode in every sub-env, sub-env i from `seeds[i]`, and writes the observations
  /// (num_envs rows of the observation size, row-major).
  void reset(std::span<const std::uint64_t> seeds, std::span<float> observations);

  /// Steps every sub-env with its row of `actions` (num_envs × action size, row-major) and writes
  /// the observations, rewards and end flags. Every action row is checked before any sub-env
  /// moves: a bad one throws std::invalid_argument naming the sub-env and leaves all of them as
  /// they were. Throws std::logic_error before the first reset.
  void step(std::span<const float> actions, std::span<float> observations,
            std::span<double> rewards, std::span<bool> terminated, std::span<bool> truncated);

 private:
  /// Steps sub-env i (or resets it, when its episode ended at the previous step).
  void step_one(std::size_t i, std::span<const float> action, std::span<float> observation,
                double& reward, bool& terminated, bool& truncated);

  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<std::uint64_t> seeds_;  ///< The seed of each sub-env's current episode.
  std::vector<char> ended_;           ///< Whether its episode ended at the last step.
  int num_threads_;
  bool started_ = false;
};

}  // namespace aerl::python
