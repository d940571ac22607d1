#pragma once
/// @file The face every Bullet robot shows besides Env: its world, how its actions drive the
/// world's joints, and the medium it moves in.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/env.h"
#include "envs/bullet/fluid_drag.h"
#include "envs/bullet/multibody_world.h"

namespace aerl {

/// A Bullet robot: one MJCF model in a MultibodyWorld whose motors the actions drive, action k
/// being torque torque_scale(k) · clip(a_k, the motor's ctrlrange) on joint actuated_joint(k).
class RobotEnv : public Env {
 public:
  ~RobotEnv() override;

  /// The world (model, links, joints).
  [[nodiscard]] const MultibodyWorld& world() const { return *world_; }
  /// The world, to set a state directly (tests, tools); the next step starts from it.
  [[nodiscard]] MultibodyWorld& world() { return *world_; }
  /// Torque per unit of action of actuated joint `k` (its motor's gear).
  [[nodiscard]] double torque_scale(int k) const { return gears_[k]; }
  /// Index in world().joints() of actuated joint `k`.
  [[nodiscard]] int actuated_joint(int k) const { return joints_[k]; }
  /// The fluid the robot moves in; none (the default) for a robot in air.
  [[nodiscard]] virtual std::optional<FluidMedium> medium() const { return std::nullopt; }

 protected:
  /// Loads `model_file` (a file name under data/models, or an absolute path) into a world of
  /// `settings`, without actuated joints yet (throws mjcf::ModelError).
  RobotEnv(std::shared_ptr<const EnvSpec> spec, const std::string& model_file,
           const WorldSettings& settings);

  /// Makes `motor`'s joint the next actuated joint; returns its index in world().joints().
  int add_motor(const mjcf::Motor& motor);
  /// How many joints the actions drive.
  [[nodiscard]] int actuated_joints() const { return static_cast<int>(joints_.size()); }
  /// One control step of the world with `action` turned into the actuated joints' torques.
  void drive(std::span<const float> action);

 private:
  std::unique_ptr<MultibodyWorld> world_;
  std::vector<int> joints_;  // actuated joint indices in world().joints()
  std::vector<double> gears_;
  std::vector<double> ctrl_low_, ctrl_high_;
  std::vector<double> torques_;  // per world joint
};

}  // namespace aerl
