#include "envs/bullet/walker2d.h"

namespace aerl {

Walker2D::Walker2D()
    : LocomotionEnv(make_spec(), WalkerConfig{
                                     .model_file = "walker2d.xml",
                                     .torso = "torso",
                                     .power = 0.40,
                                     .joints = {{"thigh_joint", 100.0},
                                                {"leg_joint", 100.0},
                                                {"foot_joint", 30.0},
                                                {"thigh_left_joint", 100.0},
                                                {"leg_left_joint", 100.0},
                                                {"foot_left_joint", 30.0}},
                                     .feet = {"foot", "foot_left"},
                                 }) {}

std::shared_ptr<const EnvSpec> Walker2D::make_spec() {
  static const auto spec = LocomotionEnv::make_spec("Walker2DBulletEnv-v0", 6, 2, 2500.0);
  return spec;
}

double Walker2D::alive_bonus(double z, double pitch) const { return upright_alive_bonus(z, pitch); }

}  // namespace aerl
