#include "envs/classic/mountain_car_continuous.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace aerl {
namespace {

using Car = MountainCarContinuous;

// Gymnasium's step under NumPy 2 on a state of type Real: float after the first step (the
// stored float32 state), double for the first one (the float64 reset draw). An operation of a
// Real with a Python constant is of type Real (the constant rounded first); math.cos runs in
// double; the unclipped force is the float32 action, so its acceleration is float32, while a
// clipped one is Python's ±1.0 and its acceleration double. Updates position and velocity.
template <typename Real>
Car::Outcome gymnasium_step(Real& position, Real& velocity, double a) {
  const double cos_term = 0.0025 * std::cos(static_cast<double>(Real{3} * position));
  Real acceleration{};
  if (a < -1.0 || a > 1.0) {
    acceleration = static_cast<Real>(std::clamp(a, -1.0, 1.0) * Car::kPower - cos_term);
  } else {
    const float power = static_cast<float>(Car::kPower);
    acceleration = static_cast<float>(a) * power - static_cast<float>(cos_term);
  }
  const Real max_speed = static_cast<Real>(Car::kMaxSpeed);
  const Real min_position = static_cast<Real>(Car::kMinPosition);
  velocity = std::clamp(velocity + acceleration, -max_speed, max_speed);
  position = std::clamp(position + velocity, min_position, static_cast<Real>(Car::kMaxPosition));
  if (position == min_position && velocity < Real{0}) velocity = Real{0};

  Car::Outcome outcome;
  outcome.terminated = position >= static_cast<Real>(Car::kGoalPosition) &&
                       velocity >= static_cast<Real>(Car::kGoalVelocity);
  outcome.reward = (outcome.terminated ? 100.0 : 0.0) - (a * a) * 0.1;
  return outcome;
}

}  // namespace

MountainCarContinuous::MountainCarContinuous() : Env(make_spec()) {}

std::shared_ptr<const EnvSpec> MountainCarContinuous::make_spec() {
  static const auto spec = std::make_shared<const EnvSpec>(EnvSpec{
      .id = "MountainCarContinuous-v0",
      .engine = "classic",
      .observation_space = Box{{static_cast<float>(kMinPosition), static_cast<float>(-kMaxSpeed)},
                               {static_cast<float>(kMaxPosition), static_cast<float>(kMaxSpeed)}},
      .action_space = Box::uniform(1, -1.0f, 1.0f),
      .max_episode_steps = 999,
      .reward_threshold = 90.0,
      .out_of_box_actions = "force clipped to [-1, 1]; the 0.1*a^2 cost uses the unclipped action",
  });
  return spec;
}

MountainCarContinuous::Outcome MountainCarContinuous::advance(State& state, double a) {
  return gymnasium_step(state.position, state.velocity, a);
}

void MountainCarContinuous::observe(std::span<float> observation) const {
  observation[0] = state_.position;
  observation[1] = state_.velocity;
}

void MountainCarContinuous::do_reset(std::uint64_t seed, std::span<float> observation) {
  Rng rng(seed);
  reset_position_ = record_draw(rng.uniform(-0.6, -0.4));
  first_step_ = true;
  state_.position = static_cast<float>(reset_position_);
  state_.velocity = 0.0f;
  observe(observation);
}

Env::TaskStep MountainCarContinuous::do_step(std::span<const float> action,
                                             std::span<float> observation) {
  Outcome outcome;
  if (first_step_) {
    // Gymnasium's first step runs on its float64 reset state.
    double position = reset_position_, velocity = 0.0;
    outcome = gymnasium_step(position, velocity, action[0]);
    state_ = {static_cast<float>(position), static_cast<float>(velocity)};
    first_step_ = false;
  } else {
    outcome = advance(state_, action[0]);
  }
  observe(observation);
  return {outcome.reward, outcome.terminated};
}

}  // namespace aerl
