#pragma once
/// @file Policies that act in an environment: the interface and the two that need no learning.

#include <cstdint>
#include <span>

#include "core/rng.h"
#include "core/spaces.h"

namespace aerl {

/// Maps an observation to an action. Not thread-safe; one instance per environment.
class Policy {
 public:
  virtual ~Policy() = default;
  /// Called at the start of every episode with that episode's seed.
  virtual void reset(std::uint64_t /*episode_seed*/) {}
  /// Writes the action for `observation` into `action`.
  virtual void act(std::span<const float> observation, std::span<float> action) = 0;
};

/// Always acts with the zero vector.
class ZeroPolicy final : public Policy {
 public:
  void act(std::span<const float> observation, std::span<float> action) override;
};

/// Acts uniformly at random inside an action box (bounded boxes only).
class RandomPolicy final : public Policy {
 public:
  /// Samples inside `action_space`; throws std::invalid_argument if it has an infinite bound.
  explicit RandomPolicy(Box action_space);
  /// Reseeds from the episode seed, so that each episode's actions are reproducible.
  void reset(std::uint64_t episode_seed) override;
  void act(std::span<const float> observation, std::span<float> action) override;

 private:
  Box space_;
  Rng rng_;
};

}  // namespace aerl
