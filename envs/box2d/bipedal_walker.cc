#include "envs/box2d/bipedal_walker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace aerl {
namespace {

using Sim = box2d::BipedalWalkerSim;

// Gymnasium's observation bounds: angles ±π, speeds ±5, contacts [0, 5], lidar [-1, 1].
Box observation_box() {
  constexpr float kPi = std::numbers::pi_v<float>;
  Box box{{-kPi, -5, -5, -5, -kPi, -5, -kPi, -5, -0.0f, -kPi, -5, -kPi, -5, -0.0f},
          {kPi, 5, 5, 5, kPi, 5, kPi, 5, 5, kPi, 5, kPi, 5, 5}};
  box.low.resize(24, -1.0f);
  box.high.resize(24, 1.0f);
  return box;
}

std::shared_ptr<const EnvSpec> walker_spec(const char* id, int max_episode_steps) {
  return std::make_shared<const EnvSpec>(EnvSpec{
      .id = id,
      .engine = "box2d",
      .observation_space = observation_box(),
      .action_space = Box::uniform(4, -1.0f, 1.0f),
      .max_episode_steps = max_episode_steps,
      .reward_threshold = 300.0,
      .out_of_box_actions = "motor speed uses sign(a), torque and its cost clip(|a|, 0, 1)",
  });
}

}  // namespace

BipedalWalker::BipedalWalker(bool hardcore)
    : Env(hardcore ? make_hardcore_spec() : make_spec()), hardcore_(hardcore) {}

std::shared_ptr<const EnvSpec> BipedalWalker::make_spec() {
  static const auto spec = walker_spec("BipedalWalker-v3", 1600);
  return spec;
}

std::shared_ptr<const EnvSpec> BipedalWalker::make_hardcore_spec() {
  static const auto spec = walker_spec("BipedalWalkerHardcore-v3", 2000);
  return spec;
}

void BipedalWalker::do_reset(std::uint64_t seed, std::span<float> observation) {
  rng_ = Rng(seed);
  sim_.reset(rng_, hardcore_);
  for (const double v : sim_.reset_draws()) record_draw(v);
  prev_shaping_.reset();
  // As Gymnasium, the first observation is that of one step with the motors off.
  const std::array<float, 4> idle{};
  do_step(idle, observation);
}

Env::TaskStep BipedalWalker::do_step(std::span<const float> action, std::span<float> observation) {
  sim_.set_motors(action);
  sim_.step();

  const b2Body& hull = sim_.hull();
  const b2Vec2 pos = hull.GetPosition();
  const b2Vec2 vel = hull.GetLinearVelocity();
  observation[0] = hull.GetAngle();
  observation[1] = static_cast<float>(2.0 * hull.GetAngularVelocity() / Sim::kFps);
  observation[2] = static_cast<float>(0.3 * vel.x * (Sim::kViewportW / Sim::kScale) / Sim::kFps);
  observation[3] = static_cast<float>(0.3 * vel.y * (Sim::kViewportH / Sim::kScale) / Sim::kFps);
  for (int leg = 0; leg < 2; ++leg) {
    const b2RevoluteJoint& hip = sim_.joint(2 * leg);
    const b2RevoluteJoint& knee = sim_.joint(2 * leg + 1);
    std::span<float> o = observation.subspan(4 + 5 * leg, 5);
    o[0] = hip.GetJointAngle();
    o[1] = static_cast<float>(hip.GetJointSpeed() / Sim::kSpeedHip);
    o[2] = static_cast<float>(knee.GetJointAngle() + 1.0);
    o[3] = static_cast<float>(knee.GetJointSpeed() / Sim::kSpeedKnee);
    o[4] = sim_.ground_contact(leg) ? 1.0f : 0.0f;
  }
  sim_.lidar(observation.subspan(14, Sim::kLidarRays));

  // Moving forward earns 130 per SCALE metres; a tilted hull costs 5 per radian.
  const double shaping = 130.0 * pos.x / Sim::kScale - 5.0 * std::abs(hull.GetAngle());
  double reward = prev_shaping_ ? shaping - *prev_shaping_ : 0.0;
  prev_shaping_ = shaping;
  for (std::size_t i = 0; i < 4; ++i) {
    reward -= 0.00035 * Sim::kMotorsTorque * std::clamp(std::abs(double{action[i]}), 0.0, 1.0);
  }

  bool terminated = false;
  if (sim_.game_over() || pos.x < 0.0f) {
    reward = -100.0;
    terminated = true;
  }
  if (pos.x > (Sim::kTerrainLength - Sim::kTerrainGrass) * Sim::kTerrainStep) terminated = true;
  return {reward, terminated};
}

}  // namespace aerl
