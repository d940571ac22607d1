#pragma once
/// @file PyBullet's WalkerBase task logic (pybullet_envs: robot_locomotors.py and
/// gym_locomotion_envs.py), written once for every Bullet locomotion robot.

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/env.h"
#include "envs/bullet/multibody_world.h"
#include "envs/bullet/robot_env.h"

namespace aerl {

/// The robot-specific numbers of a WalkerBase robot.
struct WalkerConfig {
  std::string model_file;  ///< A file name under data/models, or an absolute path.
  std::string torso;       ///< Body whose pose gives height, orientation and velocity.
  double power = 0.0;      ///< PyBullet's `power`: torque = power · power_coef · clip(a, -1, 1).
  /// Actuated joints in action order, with PyBullet's power_coef of each.
  std::vector<std::pair<std::string, double>> joints;
  /// Bodies whose ground contact is observed (PyBullet's foot_list), in observation order.
  std::vector<std::string> feet;
  /// The physics (PyBullet's locomotion scene by default).
  WorldSettings world;
};

/// A PyBullet locomotion task on a Bullet robot (RobotEnv), whose torque scales are
/// power · power_coef.
///
/// Observation (8 + 2·joints + feet, float32, clipped to ±5): torso height above its height at
/// reset; sin and cos of the heading error to the target (1000, 0); 0.3 × the torso's COM velocity
/// turned by -yaw; roll; pitch; per actuated joint 2(q - mid)/(upper - lower) and 0.1·q̇; then each
/// foot's ground contact of the *previous* step, as PyBullet computes it after the observation.
/// Poses are those PyBullet reports (MultibodyWorld::reported_com_transform): a link's as Bullet
/// cached it when the last substep began, so a torso that is a link (the planar robots) and every
/// part but a floating base are one substep old; joint states are current.
/// Reward: alive + progress + electricity + joints-at-limit, with progress the change of
/// -distance/dt, distance from the target to the mean (x, y) of the robot's parts (every body's
/// COM, every joint's pivot and, as PyBullet counts it, the ground plane's origin); electricity
/// -2·mean(|a·0.1q̇|) - 0.1·mean(a²) on the unclipped action; joints-at-limit -0.1 per joint with
/// |normalised q| > 0.99. Actions are clipped to [-1, 1] for the torques only. An episode
/// terminates when the robot's alive bonus is negative (unless the robot never terminates early).
/// Reset: each actuated joint, in action order (PyBullet's ordered_joints), at U(-0.1, 0.1) and at
/// rest; reset_draws() lists those values in that order.
/// A state that is not finite or beyond 1e4 m or 1e3 m/s (rad/s) gives a NaN observation, which
/// the framework truncates with Truncation::non_finite; such steps are counted (bad_states()).
/// (Bullet itself clamps every joint and base velocity coordinate to ±100.)
class LocomotionEnv : public RobotEnv {
 public:
  /// Steps whose state was not finite or exploded, since construction.
  [[nodiscard]] long bad_states() const { return bad_states_; }
  /// The current reward terms of the last step: alive, progress, electricity, joints_at_limit.
  [[nodiscard]] const std::array<double, 4>& reward_terms() const { return terms_; }

  /// The spec of a WalkerBase task with `joints` actions and `feet` contact flags.
  static std::shared_ptr<const EnvSpec> make_spec(std::string id, std::size_t joints,
                                                  std::size_t feet, double reward_threshold);

 protected:
  /// Loads `config.model_file` and checks that its motors match `config` (throws mjcf::ModelError).
  LocomotionEnv(std::shared_ptr<const EnvSpec> spec, WalkerConfig config);

  /// PyBullet's alive_bonus(z, pitch): +1 while alive, -1 otherwise.
  [[nodiscard]] virtual double alive_bonus(double z, double pitch) const = 0;
  /// The planar walkers' rule (PyBullet's Hopper and Walker2D): alive while z > 0.8 and
  /// |pitch| < 1.
  [[nodiscard]] static double upright_alive_bonus(double z, double pitch) {
    return z > 0.8 && std::abs(pitch) < 1.0 ? 1.0 : -1.0;
  }
  /// Whether a negative alive bonus ends the episode (HalfCheetah: never).
  [[nodiscard]] virtual bool terminates_early() const { return true; }
  /// Ground contact flags of the feet as the last observation showed them.
  [[nodiscard]] const std::vector<float>& feet_contact() const { return feet_contact_; }

  void do_reset(std::uint64_t seed, std::span<float> observation) override;
  TaskStep do_step(std::span<const float> action, std::span<float> observation) override;

 private:
  // Writes the observation; updates the pose terms the reward needs. False: a bad state.
  bool observe(std::span<float> observation);

  WalkerConfig config_;
  int torso_ = 0;
  std::vector<int> feet_;  // body indices
  std::vector<float> feet_contact_;
  std::vector<float> joint_speeds_;  // 0.1·q̇ of the last observation
  int joints_at_limit_ = 0;
  double initial_z_ = 0.0;
  double z_ = 0.0, pitch_ = 0.0;
  double distance_ = 0.0;  // to the target
  double potential_ = 0.0;
  long bad_states_ = 0;
  std::array<double, 4> terms_{};
};

}  // namespace aerl
