#include "envs/bullet/locomotion_task.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rng.h"

namespace aerl {
namespace {

constexpr double kTargetX = 1000.0;  // PyBullet's walk target, a kilometre ahead
constexpr double kTargetY = 0.0;
constexpr double kMaxDistance = 1e4;  // beyond this (m) the simulation has exploded
constexpr double kMaxSpeed = 1e3;     // beyond this (m/s, rad/s) too
constexpr float kObservationBound = 5.0f;

// Roll, pitch and yaw (Z-Y-X Euler angles), as pybullet.getEulerFromQuaternion.
btVector3 roll_pitch_yaw(const btMatrix3x3& r) {
  const double sp = std::clamp(-r[2][0], -1.0, 1.0);
  return {std::atan2(r[2][1], r[2][2]), std::asin(sp), std::atan2(r[1][0], r[0][0])};
}

}  // namespace

std::shared_ptr<const EnvSpec> LocomotionEnv::make_spec(std::string id, std::size_t joints,
                                                        std::size_t feet, double reward_threshold) {
  const std::size_t n = 8 + 2 * joints + feet;
  return std::make_shared<const EnvSpec>(EnvSpec{
      .id = std::move(id),
      .engine = "bullet",
      .observation_space = Box::uniform(n, -kObservationBound, kObservationBound),
      .action_space = Box::uniform(joints, -1.0f, 1.0f),
      .max_episode_steps = 1000,
      .reward_threshold = reward_threshold,
      .out_of_box_actions =
          "clipped to [-1, 1] for the torques; the electricity cost uses the unclipped action",
  });
}

LocomotionEnv::LocomotionEnv(std::shared_ptr<const EnvSpec> spec, WalkerConfig config)
    : RobotEnv(std::move(spec), config.model_file, config.world), config_(std::move(config)) {
  const mjcf::Model& model = world().model();
  const std::string& source = model.source;
  torso_ = model.body_index(config_.torso);

  // The model's motors must be the robot's joints, in order, with gear = power · power_coef.
  if (model.motors.size() != config_.joints.size()) {
    throw mjcf::ModelError(source + ": " + std::to_string(model.motors.size()) +
                           " motors, expected " + std::to_string(config_.joints.size()));
  }
  for (std::size_t k = 0; k < config_.joints.size(); ++k) {
    const auto& [name, coef] = config_.joints[k];
    const mjcf::Motor& motor = model.motors[k];
    const double gear = config_.power * coef;
    if (motor.joint != name || std::abs(motor.gear - gear) > 1e-9 * gear) {
      throw mjcf::ModelError(source + ": motor " + std::to_string(k) + " drives '" + motor.joint +
                             "' with gear " + std::to_string(motor.gear) + ", expected '" + name +
                             "' with gear " + std::to_string(gear) + " (power × power_coef)");
    }
    const int j = add_motor(motor);
    if (!world().joints()[j].limited)
      throw mjcf::ModelError(source + ": actuated joint '" + name + "' needs a range");
  }
  for (const std::string& foot : config_.feet) feet_.push_back(model.body_index(foot));
  feet_contact_.assign(feet_.size(), 0.0f);
  joint_speeds_.assign(config_.joints.size(), 0.0f);
}

bool LocomotionEnv::observe(std::span<float> observation) {
  const MultibodyWorld& w = world();
  bool sane = true;
  auto check = [&sane](double x, double bound) {
    sane = sane && std::isfinite(x) && std::abs(x) <= bound;
  };

  // Joints: position scaled to [-1, 1] between the limits, 0.1 × speed (float32, as PyBullet).
  const int n = actuated_joints();
  joints_at_limit_ = 0;
  for (int k = 0; k < n; ++k) {
    const int j = actuated_joint(k);
    const JointInfo& joint = w.joints()[j];
    const double q = w.joint_position(j);
    const double qdot = w.joint_velocity(j);
    check(q, kMaxDistance);
    check(qdot, kMaxSpeed);
    const double mid = 0.5 * (joint.lower + joint.upper);
    const auto position = static_cast<float>(2.0 * (q - mid) / (joint.upper - joint.lower));
    joint_speeds_[k] = static_cast<float>(0.1 * qdot);
    joints_at_limit_ += std::abs(position) > 0.99f;
    observation[8 + 2 * k] = position;
    observation[8 + 2 * k + 1] = joint_speeds_[k];
  }

  // Torso pose and the parts' mean position (the floor's origin counts as one part), as PyBullet
  // reports them: link poses as cached when the last substep began.
  const btTransform torso = w.reported_com_transform(torso_);
  const btVector3 velocity = w.reported_com_velocity(torso_);
  double sum_x = 0.0, sum_y = 0.0;
  for (std::size_t b = 0; b < w.bodies().size(); ++b) {
    const btVector3 p = w.reported_com_transform(static_cast<int>(b)).getOrigin();
    sum_x += p.x();
    sum_y += p.y();
  }
  for (std::size_t j = 0; j < w.joints().size(); ++j) {
    const btVector3 p = w.reported_joint_pivot(static_cast<int>(j));
    sum_x += p.x();
    sum_y += p.y();
  }
  const double parts =
      static_cast<double>(w.bodies().size() + w.joints().size() + (w.settings().ground ? 1 : 0));
  const double x = sum_x / parts, y = sum_y / parts;
  z_ = torso.getOrigin().z();
  for (int i = 0; i < 3; ++i) {
    check(torso.getOrigin()[i], kMaxDistance);
    check(velocity[i], kMaxSpeed);
  }
  const btVector3 rpy = roll_pitch_yaw(torso.getBasis());
  pitch_ = rpy.y();
  const double yaw = rpy.z();
  const double target_theta = std::atan2(kTargetY - y, kTargetX - x);
  distance_ = std::hypot(kTargetY - y, kTargetX - x);
  const double angle_to_target = target_theta - yaw;
  const double c = std::cos(-yaw), s = std::sin(-yaw);
  const double more[8] = {z_ - initial_z_,
                          std::sin(angle_to_target),
                          std::cos(angle_to_target),
                          0.3 * (c * velocity.x() - s * velocity.y()),
                          0.3 * (s * velocity.x() + c * velocity.y()),
                          0.3 * velocity.z(),
                          rpy.x(),
                          rpy.y()};
  for (int i = 0; i < 8; ++i) observation[i] = static_cast<float>(more[i]);
  for (std::size_t f = 0; f < feet_.size(); ++f) observation[8 + 2 * n + f] = feet_contact_[f];
  for (float& v : observation) v = std::clamp(v, -kObservationBound, kObservationBound);
  if (!sane) {
    ++bad_states_;
    std::fill(observation.begin(), observation.end(), std::numeric_limits<float>::quiet_NaN());
  }
  return sane;
}

void LocomotionEnv::do_reset(std::uint64_t seed, std::span<float> observation) {
  Rng rng(seed);
  MultibodyWorld& w = world();
  w.reset();
  // As PyBullet: one U(-0.1, 0.1) position per actuated joint, in action order, at rest.
  for (int k = 0; k < actuated_joints(); ++k)
    w.set_joint_state(actuated_joint(k), record_draw(rng.uniform(-0.1, 0.1)), 0.0);
  std::fill(feet_contact_.begin(), feet_contact_.end(), 0.0f);
  initial_z_ = w.reported_com_transform(torso_).getOrigin().z();
  observe(observation);
  potential_ = -distance_ / w.settings().control_dt;
  terms_ = {};
}

Env::TaskStep LocomotionEnv::do_step(std::span<const float> action, std::span<float> observation) {
  drive(action);
  if (!observe(observation)) return {0.0, false};

  // As PyBullet: alive from the clipped observation's height and the pitch, before the contacts
  // update.
  const double alive = alive_bonus(observation[0] + initial_z_, pitch_);
  const double potential_old = potential_;
  potential_ = -distance_ / world().settings().control_dt;
  const double progress = potential_ - potential_old;
  for (std::size_t f = 0; f < feet_.size(); ++f)
    feet_contact_[f] = world().touches_ground(feet_[f]) ? 1.0f : 0.0f;

  const int n = actuated_joints();
  double power = 0.0, squares = 0.0;
  for (int k = 0; k < n; ++k) {
    power += std::abs(static_cast<double>(action[k]) * joint_speeds_[k]);
    squares += static_cast<double>(action[k]) * action[k];
  }
  const double electricity =
      -2.0 * power / static_cast<double>(n) - 0.1 * squares / static_cast<double>(n);
  const double joints_at_limit = -0.1 * joints_at_limit_;
  terms_ = {alive, progress, electricity, joints_at_limit};
  return {alive + progress + electricity + joints_at_limit, terminates_early() && alive < 0.0};
}

}  // namespace aerl
