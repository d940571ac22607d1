#include "envs/bullet/robot_env.h"

#include <algorithm>
#include <filesystem>

#include "core/data_dir.h"

namespace aerl {
namespace {

/// The path of `model_file`: itself when absolute, else under data/models.
std::string model_path(const std::string& model_file) {
  if (std::filesystem::path(model_file).is_absolute()) return model_file;
  return data_path("models/" + model_file).string();
}

}  // namespace

RobotEnv::RobotEnv(std::shared_ptr<const EnvSpec> spec, const std::string& model_file,
                   const WorldSettings& settings)
    : Env(std::move(spec)),
      world_(std::make_unique<MultibodyWorld>(
          std::make_shared<const mjcf::Model>(mjcf::load_file(model_path(model_file))), settings)),
      torques_(world_->joints().size(), 0.0) {}

RobotEnv::~RobotEnv() = default;

int RobotEnv::add_motor(const mjcf::Motor& motor) {
  const int j = world_->joint_index(motor.joint);
  joints_.push_back(j);
  gears_.push_back(motor.gear);
  ctrl_low_.push_back(motor.ctrl_low);
  ctrl_high_.push_back(motor.ctrl_high);
  return j;
}

void RobotEnv::drive(std::span<const float> action) {
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    torques_[joints_[k]] =
        gears_[k] * std::clamp(static_cast<double>(action[k]), ctrl_low_[k], ctrl_high_[k]);
  }
  world_->step(torques_);
}

}  // namespace aerl
