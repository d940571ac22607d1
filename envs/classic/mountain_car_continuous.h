#pragma once
/// @file MountainCarContinuous-v0 (Gymnasium classic control), without a physics engine.

#include <memory>

#include "core/env.h"

namespace aerl {

/// MountainCarContinuous-v0: drive an under-powered car up the right hill.
///
/// Observation [position, velocity], action a force in [-1, 1]. The force is clipped to the box,
/// while the action cost 0.1·a² uses the unclipped action, as Gymnasium does. The state is
/// stored in float32 after every step, and each step rounds as Gymnasium's code does under
/// NumPy 2: float32 arithmetic on the stored state and the action, cos in double; the first
/// step after a reset runs on the unrounded float64 draw, as Gymnasium's. 999 steps, solved at 90.
class MountainCarContinuous final : public Env {
 public:
  /// The car's state, stored in float32 as Gymnasium stores it.
  struct State {
    float position = 0.0f;  ///< Position (m), in [-1.2, 0.6].
    float velocity = 0.0f;  ///< Velocity (m/step), in [-0.07, 0.07].
  };

  static constexpr double kMinPosition = -1.2;   ///< Left wall.
  static constexpr double kMaxPosition = 0.6;    ///< Right end of the track.
  static constexpr double kMaxSpeed = 0.07;      ///< |velocity| is clipped to this.
  static constexpr double kGoalPosition = 0.45;  ///< The goal is reached at position ≥ this ...
  static constexpr double kGoalVelocity = 0.0;   ///< ... with velocity ≥ this.
  static constexpr double kPower = 0.0015;       ///< Force to velocity gain.

  MountainCarContinuous();

  /// The spec of MountainCarContinuous-v0.
  static std::shared_ptr<const EnvSpec> make_spec();

  /// The outcome of one step of the reference equations.
  struct Outcome {
    double reward = 0.0;      ///< +100 on reaching the goal, minus 0.1·a² (unclipped a).
    bool terminated = false;  ///< The goal was reached.
  };
  /// One step of the reference equations with action `a` (a float32 value) from a stored
  /// float32 state, rounded as Gymnasium under NumPy 2; advances `state`.
  static Outcome advance(State& state, double a);

  /// The current state.
  [[nodiscard]] const State& state() const { return state_; }

 protected:
  void do_reset(std::uint64_t seed, std::span<float> observation) override;
  TaskStep do_step(std::span<const float> action, std::span<float> observation) override;

 private:
  void observe(std::span<float> observation) const;

  State state_;
  double reset_position_ = 0.0;  // the reset draw, unrounded: Gymnasium's first step starts there
  bool first_step_ = false;      // the next step is the first of the episode
};

}  // namespace aerl
