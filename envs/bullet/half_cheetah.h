#pragma once
/// @file HalfCheetahBulletEnv-v0: PyBullet's planar cheetah.

#include <memory>

#include "envs/bullet/locomotion_task.h"

namespace aerl {

/// HalfCheetahBulletEnv-v0: torso with head, back and front legs of thigh, shin and foot
/// (data/models/half_cheetah.xml) in the x-z plane; 6 actions (bthigh, bshin, bfoot, fthigh,
/// fshin, ffoot; power 0.90 × coefficients 120, 90, 60, 140, 60, 30), 26 observations (8 + 2·6
/// joints + contacts of ffoot, fshin, fthigh, bfoot, bshin, bthigh). Alive (+1) while |pitch| < 1
/// and neither thigh nor shin touched the ground at the previous step, else -1; never terminates
/// early. 1000 steps, threshold 3000.
class HalfCheetah final : public LocomotionEnv {
 public:
  HalfCheetah();
  /// The spec of HalfCheetahBulletEnv-v0.
  static std::shared_ptr<const EnvSpec> make_spec();

 protected:
  [[nodiscard]] double alive_bonus(double z, double pitch) const override;
  [[nodiscard]] bool terminates_early() const override { return false; }
};

}  // namespace aerl
