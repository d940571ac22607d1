#include "envs/bullet/swimmer.h"

#include <limits>

#include "core/rng.h"

namespace aerl {
namespace {

WorldSettings swimmer_world() {
  WorldSettings s;
  s.gravity = 9.81;  // acts across the plane of motion: no effect
  s.control_dt = 0.04;
  s.substeps = 4;
  s.damping = 0.0;
  s.ground = false;
  return s;
}

}  // namespace

Swimmer::Swimmer() : RobotEnv(make_spec(), "swimmer.xml", swimmer_world()) {
  const mjcf::Model& model = world().model();
  if (world().joints().size() != 5 || model.motors.size() != 2) {
    throw mjcf::ModelError(model.source +
                           ": the swimmer needs 3 root joints, 2 hinges and 2 motors");
  }
  for (const mjcf::Motor& m : model.motors) add_motor(m);
  drag_ = std::make_unique<FluidDrag>(world(), kMedium);
  world().set_substep_hook(
      [drag = drag_.get()](btMultiBody& body, int substep) { drag->apply(body, substep); });
}

Swimmer::~Swimmer() = default;

std::shared_ptr<const EnvSpec> Swimmer::make_spec() {
  constexpr float inf = std::numeric_limits<float>::infinity();
  static const auto spec = std::make_shared<const EnvSpec>(EnvSpec{
      .id = "SwimmerBulletEnv-v0",
      .engine = "bullet",
      .observation_space = Box::uniform(8, -inf, inf),
      .action_space = Box::uniform(2, -1.0f, 1.0f),
      .max_episode_steps = 1000,
      .reward_threshold = 360.0,
      .out_of_box_actions =
          "clipped to [-1, 1] for the torques; the 1e-4·Σa² cost uses the unclipped action",
  });
  return spec;
}

void Swimmer::observe(std::span<float> observation) const {
  const MultibodyWorld& w = world();
  const int n = static_cast<int>(w.joints().size());
  for (int j = 2; j < n; ++j) observation[j - 2] = static_cast<float>(w.joint_position(j));
  for (int j = 0; j < n; ++j) observation[n - 2 + j] = static_cast<float>(w.joint_velocity(j));
}

void Swimmer::do_reset(std::uint64_t seed, std::span<float> observation) {
  Rng rng(seed);
  MultibodyWorld& w = world();
  w.reset();
  // As Gymnasium: every position, then every velocity, plus U(-0.1, 0.1).
  const int n = static_cast<int>(w.joints().size());
  std::vector<double> q(n);
  for (double& x : q) x = record_draw(rng.uniform(-0.1, 0.1));
  for (int j = 0; j < n; ++j) w.set_joint_state(j, q[j], record_draw(rng.uniform(-0.1, 0.1)));
  observe(observation);
}

Env::TaskStep Swimmer::do_step(std::span<const float> action, std::span<float> observation) {
  double squares = 0.0;
  for (int k = 0; k < actuated_joints(); ++k) squares += static_cast<double>(action[k]) * action[k];
  const double before = x();
  drive(action);
  observe(observation);
  const double velocity = (x() - before) / world().settings().control_dt;
  return {velocity - 1e-4 * squares, false};
}

}  // namespace aerl
