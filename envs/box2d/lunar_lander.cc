#include "envs/box2d/lunar_lander.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aerl {
namespace {

using Sim = box2d::LunarLanderSim;

}  // namespace

LunarLander::LunarLander() : Env(make_spec()) {}

std::shared_ptr<const EnvSpec> LunarLander::make_spec() {
  constexpr float kTwoPi = static_cast<float>(2.0 * std::numbers::pi);
  static const auto spec = std::make_shared<const EnvSpec>(EnvSpec{
      .id = "LunarLanderContinuous-v3",
      .engine = "box2d",
      .observation_space = Box{{-2.5f, -2.5f, -10.0f, -10.0f, -kTwoPi, -10.0f, -0.0f, -0.0f},
                               {2.5f, 2.5f, 10.0f, 10.0f, kTwoPi, 10.0f, 1.0f, 1.0f}},
      .action_space = Box::uniform(2, -1.0f, 1.0f),
      .max_episode_steps = 1000,
      .reward_threshold = 200.0,
      .out_of_box_actions = "clipped to [-1, 1] before the engines and the fuel cost",
  });
  return spec;
}

void LunarLander::do_reset(std::uint64_t seed, std::span<float> observation) {
  rng_ = Rng(seed);
  sim_.reset(rng_);
  for (const double v : sim_.reset_draws()) record_draw(v);
  prev_shaping_.reset();
  // As Gymnasium, the first observation is that of one step with the engines off.
  const std::array<float, 2> idle{0.0f, 0.0f};
  do_step(idle, observation);
}

Env::TaskStep LunarLander::do_step(std::span<const float> action, std::span<float> observation) {
  const double main = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  const double lateral = std::clamp(static_cast<double>(action[1]), -1.0, 1.0);
  Sim::Engines engines;
  if (main > 0.0) engines.main = (std::clamp(main, 0.0, 1.0) + 1.0) * 0.5;
  if (std::abs(lateral) > 0.5) {
    engines.side_direction = lateral > 0.0 ? 1.0 : -1.0;
    engines.side = std::clamp(std::abs(lateral), 0.5, 1.0);
  }
  // Both dispersion draws happen every step, whichever engine fires; Gymnasium draws them from
  // the same generator as the reset, so they are recorded after the reset's draws.
  std::array<double, 2> dispersion{};
  for (double& d : dispersion) d = record_draw(rng_.uniform(-1.0, 1.0)) / Sim::kScale;
  sim_.fire(engines, dispersion);
  sim_.step();

  const b2Body& lander = sim_.lander();
  const b2Vec2 pos = lander.GetPosition();
  const b2Vec2 vel = lander.GetLinearVelocity();
  constexpr double kHalfW = Sim::kW / 2.0, kHalfH = Sim::kH / 2.0;
  const std::array<double, 8> s = {
      (pos.x - kHalfW) / kHalfW,
      (pos.y - (Sim::kHelipadY + Sim::kLegDown / Sim::kScale)) / kHalfH,
      vel.x * kHalfW / Sim::kFps,
      vel.y * kHalfH / Sim::kFps,
      lander.GetAngle(),
      20.0 * lander.GetAngularVelocity() / Sim::kFps,
      sim_.leg_contact(0) ? 1.0 : 0.0,
      sim_.leg_contact(1) ? 1.0 : 0.0,
  };
  for (std::size_t i = 0; i < s.size(); ++i) observation[i] = static_cast<float>(s[i]);

  const double shaping = -100.0 * std::sqrt(s[0] * s[0] + s[1] * s[1]) -
                         100.0 * std::sqrt(s[2] * s[2] + s[3] * s[3]) - 100.0 * std::abs(s[4]) +
                         10.0 * s[6] + 10.0 * s[7];
  double reward = prev_shaping_ ? shaping - *prev_shaping_ : 0.0;
  prev_shaping_ = shaping;
  reward -= engines.main * 0.30;
  reward -= engines.side * 0.03;

  bool terminated = false;
  if (sim_.game_over() || std::abs(s[0]) >= 1.0) {
    terminated = true;
    reward = -100.0;
  }
  // Checked second: a lander at rest scores +100 even after its body touched the ground.
  if (!lander.IsAwake()) {
    terminated = true;
    reward = 100.0;
  }
  return {reward, terminated};
}

}  // namespace aerl
