#include "envs/classic/pendulum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace aerl {
namespace {

/// Wraps an angle into [-π, π) with Python's floored modulo: ((x + π) mod 2π) - π.
double normalize_angle(double x) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double r = std::fmod(x + std::numbers::pi, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r - std::numbers::pi;
}

}  // namespace

Pendulum::Pendulum(double gravity) : Env(make_spec()), gravity_(gravity) {}

std::shared_ptr<const EnvSpec> Pendulum::make_spec() {
  static const auto spec = std::make_shared<const EnvSpec>(EnvSpec{
      .id = "Pendulum-v1",
      .engine = "classic",
      .observation_space = Box{{-1.0f, -1.0f, -8.0f}, {1.0f, 1.0f, 8.0f}},
      .action_space = Box::uniform(1, -2.0f, 2.0f),
      .max_episode_steps = 200,
      .reward_threshold = std::nullopt,
      .out_of_box_actions = "clipped to [-2, 2] before dynamics and cost",
  });
  return spec;
}

double Pendulum::advance(State& state, double u, double gravity) {
  // The torque is float32, as Gymnasium's action; under NumPy 2 every product of it with a
  // Python constant is float32 too (3·u and 0.001·u²), the rest is double.
  const float torque = static_cast<float>(std::clamp(u, -kMaxTorque, kMaxTorque));
  const float torque_cost = 0.001f * (torque * torque);
  const float torque_accel = static_cast<float>(3.0 / (kMass * kLength * kLength)) * torque;
  const double th = state.theta;
  const double thdot = state.theta_dot;
  const double angle = normalize_angle(th);
  const double cost = angle * angle + 0.1 * (thdot * thdot) + torque_cost;

  double new_thdot = thdot + (3.0 * gravity / (2.0 * kLength) * std::sin(th) + torque_accel) * kDt;
  new_thdot = std::clamp(new_thdot, -kMaxSpeed, kMaxSpeed);
  state.theta = th + new_thdot * kDt;
  state.theta_dot = new_thdot;
  return -cost;
}

void Pendulum::observe(std::span<float> observation) const {
  observation[0] = static_cast<float>(std::cos(state_.theta));
  observation[1] = static_cast<float>(std::sin(state_.theta));
  observation[2] = static_cast<float>(state_.theta_dot);
}

void Pendulum::do_reset(std::uint64_t seed, std::span<float> observation) {
  Rng rng(seed);
  // Gymnasium draws both in one uniform(-high, high) call: θ first, then θ̇.
  state_.theta = record_draw(rng.uniform(-std::numbers::pi, std::numbers::pi));
  state_.theta_dot = record_draw(rng.uniform(-1.0, 1.0));
  observe(observation);
}

Env::TaskStep Pendulum::do_step(std::span<const float> action, std::span<float> observation) {
  const double reward = advance(state_, action[0], gravity_);
  observe(observation);
  return {reward, false};
}

}  // namespace aerl
