#pragma once
/// @file A policy that acts with an Mlp (an actor, a population member or a loaded checkpoint).

#include <memory>
#include <optional>
#include <vector>

#include "core/mlp.h"
#include "core/observation_normalizer.h"
#include "core/policy.h"
#include "core/spaces.h"

namespace aerl {

/// Acts with a network whose outputs are in normalised units: y ∈ [-1, 1] maps affinely onto
/// the action box [low, high] (TD3's max_action·tanh for symmetric boxes), behind the observation
/// transform it was trained with, if any. Allocates nothing.
class MlpPolicy final : public Policy {
 public:
  /// Acts with `net` in `action_space`, observations first through `normalizer` when given;
  /// throws std::invalid_argument when the network's input or output width differs from
  /// `observation_size` or the box, the normaliser's from the input, or the box is unbounded.
  MlpPolicy(std::shared_ptr<Mlp> net, std::size_t observation_size, Box action_space,
            std::optional<ObservationNormalizer> normalizer = std::nullopt);
  void act(std::span<const float> observation, std::span<float> action) override;

 private:
  std::shared_ptr<Mlp> net_;
  Box space_;
  std::optional<ObservationNormalizer> normalizer_;
  std::vector<float> normalized_;
};

}  // namespace aerl
