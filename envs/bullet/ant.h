#pragma once
/// @file AntBulletEnv-v0: PyBullet's four-legged ant.

#include <memory>

#include "envs/bullet/locomotion_task.h"

namespace aerl {

/// AntBulletEnv-v0: a floating torso sphere with four legs of three capsules (data/models/ant.xml);
/// 8 actions (hip and ankle of each leg; power 2.5 × coefficient 100 = 250 N·m), 28 observations
/// (8 + 2·8 joints + 4 foot contacts), with roll, pitch and the heading relative to yaw. Alive (+1)
/// while the torso is above 0.26 m (its sphere has radius 0.25), else -1 and the episode
/// terminates. 1000 steps, threshold 2500.
class Ant final : public LocomotionEnv {
 public:
  Ant();
  /// The spec of AntBulletEnv-v0.
  static std::shared_ptr<const EnvSpec> make_spec();

 protected:
  [[nodiscard]] double alive_bonus(double z, double pitch) const override;
};

}  // namespace aerl
