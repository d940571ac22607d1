#pragma once
/// @file HopperBulletEnv-v0: PyBullet's one-legged planar hopper.

#include <memory>

#include "envs/bullet/locomotion_task.h"

namespace aerl {

/// HopperBulletEnv-v0: torso, thigh, leg and foot (data/models/hopper.xml) in the x-z plane;
/// 3 actions (thigh, leg, foot; power 0.75 × coefficient 100 = 75 N·m each), 15 observations
/// (8 + 2·3 joints + foot contact). Alive (+1) while the torso is above 0.8 m and |pitch| < 1,
/// else -1 and the episode terminates. 1000 steps, threshold 2500.
class Hopper final : public LocomotionEnv {
 public:
  Hopper();
  /// The spec of HopperBulletEnv-v0.
  static std::shared_ptr<const EnvSpec> make_spec();

 protected:
  [[nodiscard]] double alive_bonus(double z, double pitch) const override;
};

}  // namespace aerl
