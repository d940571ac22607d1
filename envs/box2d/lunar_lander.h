#pragma once
/// @file LunarLanderContinuous-v3 (Gymnasium's LunarLander with continuous=True) on Box2D.

#include <array>
#include <memory>
#include <optional>

#include "core/env.h"
#include "core/rng.h"
#include "envs/box2d/lunar_lander_sim.h"

namespace aerl {

/// LunarLanderContinuous-v3: land on the pad between the flags with a main and two side engines.
///
/// Action [main, lateral] in [-1, 1]², clipped to the box: the main engine is off for main ≤ 0
/// and runs at 50–100 % for main in (0, 1]; the side engines are off for |lateral| ≤ 0.5 and
/// run at 50–100 % towards sign(lateral) above. Observation (8, float32): position, velocity,
/// angle and angular velocity in Gymnasium's scaled units, then the two leg contacts.
/// Crashing (the body touches the ground) or leaving the screen (|x| ≥ 1) ends the episode
/// with -100; coming to rest (Box2D puts the lander to sleep) ends it with +100.
/// 1000 steps, solved at 200. reset_draws() holds, as Gymnasium draws them from one generator,
/// the reset's 12 heights and push, then two dispersion values per step (the reset's idle step
/// included).
class LunarLander final : public Env {
 public:
  /// A lander with Gymnasium's defaults (gravity -10, no wind).
  LunarLander();

  /// The spec of LunarLanderContinuous-v3.
  static std::shared_ptr<const EnvSpec> make_spec();

  /// The physics underneath (read-only).
  [[nodiscard]] const box2d::LunarLanderSim& sim() const { return sim_; }

 protected:
  void do_reset(std::uint64_t seed, std::span<float> observation) override;
  TaskStep do_step(std::span<const float> action, std::span<float> observation) override;

 private:
  box2d::LunarLanderSim sim_;
  Rng rng_{0};
  std::optional<double> prev_shaping_;
};

}  // namespace aerl
