#pragma once
/// @file BipedalWalker-v3 and BipedalWalkerHardcore-v3 (Gymnasium) on Box2D.

#include <memory>
#include <optional>

#include "core/env.h"
#include "core/rng.h"
#include "envs/box2d/bipedal_walker_sim.h"

namespace aerl {

/// BipedalWalker-v3 (and BipedalWalkerHardcore-v3): walk a two-legged robot to the end of the
/// terrain; the hardcore terrain adds stumps, stairs and pits.
///
/// Action: four motor commands (hip 0, knee 0, hip 1, knee 1) in [-1, 1]; each drives its joint
/// at full speed in the direction of its sign with a torque limit of 80·clip(|a|, 0, 1), and the
/// torque cost uses the same clipped magnitude. Observation (24, float32): hull angle and
/// velocities, per leg hip and knee angles and speeds and ground contact, then 10 lidar
/// fractions. Reward 130·Δx/SCALE - 5·Δ|hull angle| minus the torque cost; the hull touching
/// the ground or walking off the left edge ends the episode with -100, reaching the far end
/// ends it. 1600 steps (hardcore 2000), solved at 300.
class BipedalWalker final : public Env {
 public:
  /// The normal task, or the hardcore one when `hardcore`.
  explicit BipedalWalker(bool hardcore = false);

  /// The spec of BipedalWalker-v3.
  static std::shared_ptr<const EnvSpec> make_spec();
  /// The spec of BipedalWalkerHardcore-v3.
  static std::shared_ptr<const EnvSpec> make_hardcore_spec();

  /// The physics underneath (read-only).
  [[nodiscard]] const box2d::BipedalWalkerSim& sim() const { return sim_; }

 protected:
  void do_reset(std::uint64_t seed, std::span<float> observation) override;
  TaskStep do_step(std::span<const float> action, std::span<float> observation) override;

 private:
  bool hardcore_;
  box2d::BipedalWalkerSim sim_;
  Rng rng_{0};
  std::optional<double> prev_shaping_;
};

}  // namespace aerl
