// The inertia-box fluid model: the box of an inertia, drag along against across the long axis,
// drag against motion, a coasting body that only slows, and forces recomputed every substep.

#include "envs/bullet/fluid_drag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/rng.h"

namespace aerl {
namespace {

btVector3 box_inertia(double mass, const btVector3& sides) {
  const btVector3 s2 = sides * sides;
  return mass / 12.0 * btVector3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

TEST(FluidDragTest, InertiaBoxRecoversTheSidesOfABox) {
  const btVector3 sides(1.2, 0.3, 0.1);
  const btVector3 box = inertia_box(box_inertia(7.0, sides), 7.0);
  EXPECT_NEAR((box - sides).length(), 0.0, 1e-12);
  EXPECT_TRUE(inertia_box(btVector3(1, 1, 1), 0.0).isZero());
}

TEST(FluidDragTest, QuadraticDragAlongTheLongAxisIsSmallerByTheBoxRatio) {
  const btVector3 box(1.2, 0.2, 0.2);
  const FluidMedium water{.density = 4000.0, .viscosity = 0.0};
  const btVector3 zero(0, 0, 0);
  const double along = inertia_box_drag(box, btVector3(0.5, 0, 0), zero, water).force.length();
  const double across = inertia_box_drag(box, btVector3(0, 0.5, 0), zero, water).force.length();
  EXPECT_NEAR(across / along, 1.2 / 0.2, 1e-12);
  EXPECT_NEAR(along, 0.5 * 4000.0 * 0.2 * 0.2 * 0.25, 1e-9);  // ½ρ·b_y·b_z·v²
  // Viscous drag alone does not care about the direction.
  const FluidMedium syrup{.density = 0.0, .viscosity = 0.1};
  const double d = (1.2 + 0.2 + 0.2) / 3.0;
  EXPECT_NEAR(inertia_box_drag(box, btVector3(0.5, 0, 0), zero, syrup).force.x(),
              -3 * std::numbers::pi * 0.1 * d * 0.5, 1e-12);
  EXPECT_NEAR(inertia_box_drag(box, btVector3(0, 0.5, 0), zero, syrup).force.y(),
              -3 * std::numbers::pi * 0.1 * d * 0.5, 1e-12);
  EXPECT_NEAR(inertia_box_drag(box, zero, btVector3(0, 0, 2), syrup).torque.z(),
              -std::numbers::pi * 0.1 * d * d * d * 2, 1e-12);
}

TEST(FluidDragTest, DragOpposesMotion) {
  const FluidMedium medium{.density = 4000.0, .viscosity = 0.1};
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const btVector3 box(rng.uniform(0.05, 2.0), rng.uniform(0.05, 2.0), rng.uniform(0.05, 2.0));
    const btVector3 v(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const btVector3 w(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Wrench f = inertia_box_drag(box, v, w, medium);
    ASSERT_LT(f.force.dot(v), 0.0);
    ASSERT_LT(f.torque.dot(w), 0.0);
  }
}

// A free capsule-like body in the plane (root joints at its COM), no gravity or ground.
constexpr double kMass = 10.0;
const btVector3 kSides(1.0, 0.2, 0.2);

std::unique_ptr<MultibodyWorld> floating_body(const FluidMedium& medium,
                                              std::unique_ptr<FluidDrag>& drag) {
  const btVector3 i = box_inertia(kMass, kSides);
  const std::string inertia =
      std::to_string(i.x()) + " " + std::to_string(i.y()) + " " + std::to_string(i.z());
  auto model = std::make_shared<const mjcf::Model>(mjcf::parse(
      R"(<mujoco><compiler inertiafromgeom="false"/><worldbody><body name="b">
           <joint name="x" type="slide" axis="1 0 0"/><joint name="y" type="slide" axis="0 1 0"/>
           <joint name="yaw" axis="0 0 1"/>
           <geom type="capsule" fromto="-0.4 0 0 0.4 0 0" size="0.1" contype="0" conaffinity="0"/>
           <inertial mass="10" diaginertia=")" +
          inertia + R"("/></body></worldbody></mujoco>)",
      "floating.xml"));
  WorldSettings settings;
  settings.gravity = 0.0;
  settings.ground = false;
  settings.damping = 0.0;
  auto world = std::make_unique<MultibodyWorld>(model, settings);
  drag = std::make_unique<FluidDrag>(*world, medium);
  world->set_substep_hook(
      [d = drag.get()](btMultiBody& body, int substep) { d->apply(body, substep); });
  return world;
}

TEST(FluidDragTest, ForcesAreRecomputedEverySubstepNotAccumulated) {
  // Viscous drag only: each substep of semi-implicit Euler multiplies the speed by (1 - k·h).
  const FluidMedium syrup{.density = 0.0, .viscosity = 0.5};
  std::unique_ptr<FluidDrag> drag;
  auto world = floating_body(syrup, drag);
  EXPECT_NEAR((drag->boxes()[0] - kSides).length(), 0.0, 1e-6);
  world->set_joint_state(0, 0.0, 2.0);
  const double d = (kSides.x() + kSides.y() + kSides.z()) / 3.0;
  const double k = 3.0 * std::numbers::pi * 0.5 * d / kMass;
  const double h = world->settings().control_dt / world->settings().substeps;
  double expected = 2.0;
  for (int step = 0; step < 5; ++step) {
    world->step(std::vector<double>(3, 0.0));
    expected *= std::pow(1.0 - k * h, world->settings().substeps);
    EXPECT_NEAR(world->joint_velocity(0), expected, 1e-6 * expected) << "step " << step;
  }
}

TEST(FluidDragTest, ACoastingBodyOnlySlows) {
  std::unique_ptr<FluidDrag> drag;
  auto world = floating_body(FluidMedium{.density = 4000.0, .viscosity = 0.1}, drag);
  world->set_joint_state(0, 0.0, 1.5);
  world->set_joint_state(1, 0.0, -0.7);
  world->set_joint_state(2, 0.0, 2.0);
  const btVector3 inertia = box_inertia(kMass, kSides);
  auto energy = [&] {
    const double vx = world->joint_velocity(0), vy = world->joint_velocity(1),
                 w = world->joint_velocity(2);
    return 0.5 * kMass * (vx * vx + vy * vy) + 0.5 * inertia.z() * w * w;
  };
  double last = energy();
  const double first = last;
  for (int step = 0; step < 300; ++step) {
    world->step(std::vector<double>(3, 0.0));
    const double now = energy();
    ASSERT_LE(now, last) << "step " << step;
    last = now;
  }
  EXPECT_LT(last, 0.2 * first);
}

}  // namespace
}  // namespace aerl
