#pragma once
/// @file Walker2DBulletEnv-v0: PyBullet's two-legged planar walker.

#include <memory>

#include "envs/bullet/locomotion_task.h"

namespace aerl {

/// Walker2DBulletEnv-v0: torso and two legs of thigh, leg and foot (data/models/walker2d.xml) in
/// the x-z plane; 6 actions (right thigh, leg, foot, then left; power 0.40 × coefficient 100, feet
/// 30: 40 and 12 N·m), 22 observations (8 + 2·6 joints + 2 foot contacts). Alive (+1) while the
/// torso is above 0.8 m and |pitch| < 1, else -1 and the episode terminates. 1000 steps,
/// threshold 2500.
class Walker2D final : public LocomotionEnv {
 public:
  Walker2D();
  /// The spec of Walker2DBulletEnv-v0.
  static std::shared_ptr<const EnvSpec> make_spec();

 protected:
  [[nodiscard]] double alive_bonus(double z, double pitch) const override;
};

}  // namespace aerl
