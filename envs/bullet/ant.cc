#include "envs/bullet/ant.h"

namespace aerl {

Ant::Ant()
    : LocomotionEnv(make_spec(), WalkerConfig{
                                     .model_file = "ant.xml",
                                     .torso = "torso",
                                     .power = 2.5,
                                     .joints = {{"hip_1", 100.0},
                                                {"ankle_1", 100.0},
                                                {"hip_2", 100.0},
                                                {"ankle_2", 100.0},
                                                {"hip_3", 100.0},
                                                {"ankle_3", 100.0},
                                                {"hip_4", 100.0},
                                                {"ankle_4", 100.0}},
                                     .feet = {"front_left_foot", "front_right_foot",
                                              "left_back_foot", "right_back_foot"},
                                 }) {}

std::shared_ptr<const EnvSpec> Ant::make_spec() {
  static const auto spec = LocomotionEnv::make_spec("AntBulletEnv-v0", 8, 4, 2500.0);
  return spec;
}

double Ant::alive_bonus(double z, double /*pitch*/) const { return z > 0.26 ? 1.0 : -1.0; }

}  // namespace aerl
