#include "envs/bullet/hopper.h"

namespace aerl {

Hopper::Hopper()
    : LocomotionEnv(
          make_spec(),
          WalkerConfig{
              .model_file = "hopper.xml",
              .torso = "torso",
              .power = 0.75,
              .joints = {{"thigh_joint", 100.0}, {"leg_joint", 100.0}, {"foot_joint", 100.0}},
              .feet = {"foot"},
          }) {}

std::shared_ptr<const EnvSpec> Hopper::make_spec() {
  static const auto spec = LocomotionEnv::make_spec("HopperBulletEnv-v0", 3, 1, 2500.0);
  return spec;
}

double Hopper::alive_bonus(double z, double pitch) const { return upright_alive_bonus(z, pitch); }

}  // namespace aerl
