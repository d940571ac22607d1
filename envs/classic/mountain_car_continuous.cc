#include "envs/classic/mountain_car_continuous.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace aerl {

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
  double position = state.position;
  double velocity = state.velocity;
  const double force = std::clamp(a, -1.0, 1.0);

  velocity += force * kPower - 0.0025 * std::cos(3.0 * position);
  velocity = std::clamp(velocity, -kMaxSpeed, kMaxSpeed);
  position += velocity;
  position = std::clamp(position, kMinPosition, kMaxPosition);
  if (position == kMinPosition && velocity < 0.0) velocity = 0.0;

  Outcome outcome;
  outcome.terminated = position >= kGoalPosition && velocity >= kGoalVelocity;
  outcome.reward = (outcome.terminated ? 100.0 : 0.0) - 0.1 * a * a;
  state.position = static_cast<float>(position);
  state.velocity = static_cast<float>(velocity);
  return outcome;
}

void MountainCarContinuous::observe(std::span<float> observation) const {
  observation[0] = state_.position;
  observation[1] = state_.velocity;
}

void MountainCarContinuous::do_reset(std::uint64_t seed, std::span<float> observation) {
  Rng rng(seed);
  state_.position = static_cast<float>(rng.uniform(-0.6, -0.4));
  state_.velocity = 0.0f;
  observe(observation);
}

Env::TaskStep MountainCarContinuous::do_step(std::span<const float> action,
                                             std::span<float> observation) {
  const Outcome outcome = advance(state_, action[0]);
  observe(observation);
  return {outcome.reward, outcome.terminated};
}

}  // namespace aerl
