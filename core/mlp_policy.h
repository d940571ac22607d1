#pragma once
/// @file A policy that acts with an Mlp (an actor, a population member or a loaded checkpoint).

#include <memory>

#include "core/mlp.h"
#include "core/policy.h"
#include "core/spaces.h"

namespace aerl {

/// Acts with a network whose outputs are in normalised units: y ∈ [-1, 1] maps affinely onto
/// the action box [low, high] (TD3's max_action·tanh for symmetric boxes). Allocates nothing.
class MlpPolicy final : public Policy {
 public:
  /// Acts with `net` in `action_space`; throws std::invalid_argument when the network's input
  /// or output width differs from `observation_size` or the box, or the box is unbounded.
  MlpPolicy(std::shared_ptr<Mlp> net, std::size_t observation_size, Box action_space);
  void act(std::span<const float> observation, std::span<float> action) override;

 private:
  std::shared_ptr<Mlp> net_;
  Box space_;
};

}  // namespace aerl
