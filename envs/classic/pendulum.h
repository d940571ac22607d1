#pragma once
/// @file Pendulum-v1 (Gymnasium classic control), without a physics engine.

#include <memory>

#include "core/env.h"

namespace aerl {

/// Pendulum-v1: swing a frictionless pendulum up and hold it upright.
///
/// Observation [cos θ, sin θ, θ̇] (float32), action a torque in [-2, 2]. An action outside the
/// box is clipped to it before it drives the dynamics and the cost, as Gymnasium does. The state
/// is kept in double, θ is not wrapped; the torque's terms 3u and 0.001u² are float32, as NumPy 2
/// computes a float32 action times a Python number. 200 steps, never terminates, no reward
/// threshold.
class Pendulum final : public Env {
 public:
  /// The pendulum's state: angle from upright (rad) and angular velocity (rad/s).
  struct State {
    double theta = 0.0;      ///< Angle, 0 = upright; not wrapped.
    double theta_dot = 0.0;  ///< Angular velocity.
  };

  static constexpr double kMaxSpeed = 8.0;   ///< |θ̇| is clipped to this.
  static constexpr double kMaxTorque = 2.0;  ///< |u| is clipped to this.
  static constexpr double kDt = 0.05;        ///< Time step (s).
  static constexpr double kMass = 1.0;       ///< Mass (kg).
  static constexpr double kLength = 1.0;     ///< Length (m).

  /// A pendulum under gravity `gravity` (Gymnasium's `g`, 10 by default).
  explicit Pendulum(double gravity = 10.0);

  /// The spec of Pendulum-v1.
  static std::shared_ptr<const EnvSpec> make_spec();

  /// One step of the reference equations with torque `u` (clipped to ±kMaxTorque); advances
  /// `state` and returns the reward, which is computed on the state before the step.
  static double advance(State& state, double u, double gravity);

  /// The current state.
  [[nodiscard]] const State& state() const { return state_; }

 protected:
  void do_reset(std::uint64_t seed, std::span<float> observation) override;
  TaskStep do_step(std::span<const float> action, std::span<float> observation) override;

 private:
  void observe(std::span<float> observation) const;

  double gravity_;
  State state_;
};

}  // namespace aerl
