#pragma once
/// @file SwimmerBulletEnv-v0: MuJoCo's (Gymnasium's) three-link swimmer, in Bullet, in a viscous
/// medium modelled by MuJoCo's inertia-box fluid model (fluid_drag.h).

#include <memory>
#include <optional>

#include "core/env.h"
#include "envs/bullet/fluid_drag.h"
#include "envs/bullet/robot_env.h"

namespace aerl {

/// SwimmerBulletEnv-v0: three capsules in the x-y plane (data/models/swimmer.xml), two hinge motors
/// of gear 150 (actions clipped to [-1, 1] for the torques), in a medium of density 4000 and
/// viscosity 0.1 acting on every link before every substep; no ground, no contacts. Control step
/// 0.04 s = 4 substeps of 0.01 s (MuJoCo's timestep and frame skip), no btMultiBody damping.
/// Observation (8): root angle, both joint angles, root x and y velocities, root angular velocity,
/// both joint velocities. Reward: the root slider's x velocity over the step minus
/// 1e-4·Σa² (on the unclipped action). Reset: every position and velocity + U(-0.1, 0.1), drawn
/// as Gymnasium's Swimmer-v5 draws them (all five positions, then all five velocities), the order
/// of reset_draws().
/// Never terminates; 1000 steps; threshold 360.
class Swimmer final : public RobotEnv {
 public:
  /// The medium the swimmer swims in.
  static constexpr FluidMedium kMedium{.density = 4000.0, .viscosity = 0.1};

  Swimmer();
  ~Swimmer() override;
  /// The spec of SwimmerBulletEnv-v0.
  static std::shared_ptr<const EnvSpec> make_spec();

  /// The medium it swims in: kMedium.
  [[nodiscard]] std::optional<FluidMedium> medium() const override { return kMedium; }
  /// Position of the root slider along x (m).
  [[nodiscard]] double x() const { return world().joint_position(0); }

 protected:
  void do_reset(std::uint64_t seed, std::span<float> observation) override;
  TaskStep do_step(std::span<const float> action, std::span<float> observation) override;

 private:
  void observe(std::span<float> observation) const;

  std::unique_ptr<FluidDrag> drag_;
};

}  // namespace aerl
