#include "envs/bullet/half_cheetah.h"

#include <cmath>

namespace aerl {

HalfCheetah::HalfCheetah()
    : LocomotionEnv(make_spec(),
                    WalkerConfig{
                        .model_file = "half_cheetah.xml",
                        .torso = "torso",
                        .power = 0.90,
                        .joints = {{"bthigh", 120.0},
                                   {"bshin", 90.0},
                                   {"bfoot", 60.0},
                                   {"fthigh", 140.0},
                                   {"fshin", 60.0},
                                   {"ffoot", 30.0}},
                        .feet = {"ffoot", "fshin", "fthigh", "bfoot", "bshin", "bthigh"},
                    }) {}

std::shared_ptr<const EnvSpec> HalfCheetah::make_spec() {
  static const auto spec = LocomotionEnv::make_spec("HalfCheetahBulletEnv-v0", 6, 6, 3000.0);
  return spec;
}

double HalfCheetah::alive_bonus(double /*z*/, double pitch) const {
  // Thighs and shins (flags 1, 2, 4, 5) on the ground count as a fall: no running on the knees.
  const auto& contact = feet_contact();
  const bool knees =
      contact[1] > 0.0f || contact[2] > 0.0f || contact[4] > 0.0f || contact[5] > 0.0f;
  return std::abs(pitch) < 1.0 && !knees ? 1.0 : -1.0;
}

}  // namespace aerl
