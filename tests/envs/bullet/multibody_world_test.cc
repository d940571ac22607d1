// The multibody world: link layout, masses and inertias as PyBullet builds them, gravity, ground
// contact, joint limits, collision filtering and reproducible resets.

#include "envs/bullet/multibody_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "core/data_dir.h"

namespace aerl {
namespace {

// `x` as the loader reads a vector or list component: in single precision, as PyBullet.
constexpr double f(double x) { return static_cast<float>(x); }

std::shared_ptr<const mjcf::Model> model(const std::string& body) {
  return std::make_shared<const mjcf::Model>(mjcf::parse(
      "<mujoco model=\"t\"><worldbody>" + body + "</worldbody></mujoco>", "inline.xml"));
}

// The suite's model `file` under data/models.
std::shared_ptr<const mjcf::Model> suite_model(const std::string& file) {
  return std::make_shared<const mjcf::Model>(mjcf::load_file(data_path("models/" + file).string()));
}

const std::string kBall =
    R"(<body name="ball" pos="0 0 %Z%"><joint type="free"/><geom size="0.1" %G%/></body>)";

std::string ball(double z, const std::string& geom_attributes = "") {
  std::string s = kBall;
  s.replace(s.find("%Z%"), 3, std::to_string(z));
  s.replace(s.find("%G%"), 3, geom_attributes);
  return s;
}

TEST(MultibodyWorldTest, FreeFallMatchesHalfGTSquared) {
  WorldSettings settings;
  settings.ground = false;
  settings.damping = 0.0;
  MultibodyWorld world(model(ball(10.0)), settings);
  const int steps = 30;
  const std::vector<double> none;
  for (int i = 0; i < steps; ++i) world.step(none);
  const double t = steps * settings.control_dt;
  const double h = settings.control_dt / settings.substeps;
  const double z = world.com_transform(0).getOrigin().z();
  // Semi-implicit Euler falls g·h·t/2 further than the exact parabola.
  EXPECT_NEAR(z, 10.0 - 0.5 * settings.gravity * t * t - 0.5 * settings.gravity * h * t, 1e-9);
  EXPECT_NEAR(z, 10.0 - 0.5 * settings.gravity * t * t, 0.011);
  EXPECT_NEAR(world.com_velocity(0).z(), -settings.gravity * t, 1e-9);

  // Bullet's default damping (PyBullet keeps it) slows the fall measurably.
  settings.damping = 0.04;
  MultibodyWorld damped(model(ball(10.0)), settings);
  for (int i = 0; i < steps; ++i) damped.step(none);
  EXPECT_GT(damped.com_transform(0).getOrigin().z() - z, 0.005);
}

TEST(MultibodyWorldTest, ReportedLinkPosesAreThoseCachedWhenTheLastSubstepBegan) {
  // A ball on a vertical slide (a link) and a free ball (the base), falling from rest:
  // semi-implicit Euler puts them at -g·h²·k(k+1)/2 after k substeps. PyBullet reports a link's
  // pose from the start of the last substep (k = 3 of 4), the base's as it is.
  WorldSettings settings;
  settings.ground = false;
  settings.damping = 0.0;
  const double h = settings.control_dt / settings.substeps;
  const double g = settings.gravity;
  MultibodyWorld slide(
      model(
          R"(<body name="b" pos="0 0 1"><joint type="slide" axis="0 0 1"/><geom size="0.1"/></body>)"),
      settings);
  MultibodyWorld free(model(ball(1.0)), settings);
  slide.step(std::vector<double>{0.0});
  free.step(std::vector<double>{});
  EXPECT_NEAR(slide.com_transform(0).getOrigin().z(), 1.0 - 10 * g * h * h, 1e-12);
  EXPECT_NEAR(slide.reported_com_transform(0).getOrigin().z(), 1.0 - 6 * g * h * h, 1e-12);
  EXPECT_NEAR(slide.reported_joint_pivot(0).z(), 1.0 - 6 * g * h * h, 1e-12);
  EXPECT_NEAR(slide.reported_com_velocity(0).z(), -4 * g * h, 1e-12);  // the current velocity
  EXPECT_NEAR(free.reported_com_transform(0).getOrigin().z(), 1.0 - 10 * g * h * h, 1e-12);
  // Setting a state refreshes the cache.
  slide.set_joint_state(0, 0.5, 0.0);
  EXPECT_NEAR(slide.reported_com_transform(0).getOrigin().z(), 1.5, 1e-12);
}

TEST(MultibodyWorldTest, DroppedBallComesToRestOnTheGroundWithoutSinking) {
  MultibodyWorld world(model(ball(0.5)));
  double lowest = 1.0;
  for (int i = 0; i < 200; ++i) {
    world.step({});
    lowest = std::min(lowest, world.com_transform(0).getOrigin().z());
  }
  EXPECT_NEAR(world.com_transform(0).getOrigin().z(), 0.1, 0.005);
  EXPECT_GT(lowest, 0.09);
  EXPECT_LT(world.com_velocity(0).length(), 0.01);
  EXPECT_TRUE(world.touches_ground(0));
}

TEST(MultibodyWorldTest, WorldGeomsAreStaticObstacles) {
  // No built-in ground: a plane half a metre down and a box (a table) from the model instead.
  WorldSettings settings;
  settings.ground = false;
  MultibodyWorld on_plane(
      model(R"(<geom type="plane" pos="0 0 -0.5" friction="0.8"/>)" + ball(0.5)), settings);
  MultibodyWorld on_table(model(R"(<geom type="box" pos="0 0 0.2" size="1 1 0.2"/>)" + ball(0.8)),
                          settings);
  // A block on a lying cylinder (Bullet lets a sphere dropped exactly onto a cylinder's side
  // through; a box lands).
  MultibodyWorld on_cylinder(model(R"(<geom type="cylinder" fromto="-1 0 0 1 0 0" size="0.3"/>
      <body name="block" pos="0 0 1"><joint type="free"/><geom type="box" size="0.1 0.1 0.1"/></body>)"),
                             settings);
  for (int i = 0; i < 200; ++i) {
    on_plane.step({});
    on_table.step({});
    on_cylinder.step({});
  }
  EXPECT_NEAR(on_cylinder.com_transform(0).getOrigin().z(), 0.4, 0.005);
  EXPECT_NEAR(on_plane.com_transform(0).getOrigin().z(), -0.4, 0.005);
  EXPECT_NEAR(on_table.com_transform(0).getOrigin().z(), 0.5, 0.005);
  EXPECT_TRUE(on_table.touches_ground(0));
}

TEST(MultibodyWorldTest, ContypeAndConaffinityPassWhenEitherWayMatches) {
  // contype 1, conaffinity 0: the ground's mask accepts group 1, so the ball still lands.
  MultibodyWorld lands(model(ball(0.5, "contype=\"1\" conaffinity=\"0\"")));
  // contype 0, conaffinity 0: nothing collides with it.
  MultibodyWorld falls(model(ball(0.5, "contype=\"0\" conaffinity=\"0\"")));
  for (int i = 0; i < 60; ++i) {
    lands.step({});
    falls.step({});
  }
  EXPECT_NEAR(lands.com_transform(0).getOrigin().z(), 0.1, 0.01);
  EXPECT_LT(falls.com_transform(0).getOrigin().z(), -1.0);
  EXPECT_FALSE(falls.touches_ground(0));
}

const std::string kArm = R"(
  <body name="base"><geom type="box" size="0.1 0.1 0.1"/>
    <body name="arm" pos="0 0 1">
      <joint name="swing" axis="0 0 1" limited="true" range="-30 30"/>
      <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.05"/>
    </body>
  </body>)";

TEST(MultibodyWorldTest, ConstantTorqueDrivesAJointToItsLimitAndHoldsIt) {
  const double limit = 30.0 * std::numbers::pi / 180.0;
  for (const double torque : {5.0, -5.0}) {
    MultibodyWorld world(model(kArm));
    const std::vector<double> torques{torque};
    double farthest = 0.0;
    for (int i = 0; i < 300; ++i) {
      world.step(torques);
      if (i >= 200) {
        EXPECT_NEAR(world.joint_position(0), std::copysign(limit, torque), 0.02) << "step " << i;
      }
      farthest = std::max(farthest, std::abs(world.joint_position(0)));
    }
    EXPECT_LT(farthest, limit + 0.05);
    EXPECT_LT(std::abs(world.joint_velocity(0)), 0.05);
  }
}

TEST(MultibodyWorldTest, HopperLinksMassesAndInertiasArePyBullets) {
  const auto m = suite_model("hopper.xml");
  MultibodyWorld world(m);
  btMultiBody* mb = world.multibody();
  // Fixed massless base at the origin, two massless slide links, then torso, thigh, leg, foot.
  EXPECT_TRUE(mb->hasFixedBase());
  EXPECT_EQ(mb->getBaseMass(), 0.0);
  ASSERT_EQ(mb->getNumLinks(), 6);
  EXPECT_EQ(mb->getLinkMass(0), 0.0);
  EXPECT_EQ(mb->getLinkMass(1), 0.0);
  // The three limited hinges' limits, then PyBullet's idle motor on each of the six joints.
  EXPECT_EQ(world.dynamics_world()->getNumMultiBodyConstraints(), 3 + 6);
  ASSERT_EQ(world.joints().size(), 6u);
  for (std::size_t b = 0; b < world.bodies().size(); ++b) {
    EXPECT_EQ(mb->getLinkMass(world.bodies()[b].link), m->bodies[b].mass);
  }
  // Capsule inertia: the box around the capsule plus Bullet's 0.04 shape margin on every side.
  const BodyInfo& torso = world.bodies()[0];
  const double r = f(0.05), length = f(1.45) - f(1.05), margin = 0.04;
  const double side = 2 * r + 2 * margin, height = length + 2 * r + 2 * margin;
  EXPECT_NEAR(torso.inertia.x(), torso.mass / 12 * (side * side + height * height), 1e-12);
  EXPECT_NEAR(torso.inertia.z(), torso.mass / 12 * (2 * side * side), 1e-12);
  // The torso's COM is its capsule's middle, the root joints pivot at the world origin.
  EXPECT_NEAR(
      (world.com_transform(0).getOrigin() - btVector3(0, 0, 0.5 * (f(1.45) + f(1.05)))).length(),
      0.0, 1e-12);
  EXPECT_NEAR(world.joint_pivot(world.joint_index("rooty")).length(), 0.0, 1e-12);
  EXPECT_NEAR(
      (world.joint_pivot(world.joint_index("thigh_joint")) - btVector3(0, 0, f(1.05))).length(),
      0.0, 1e-12);
  world.set_joint_state(world.joint_index("rootx"), 0.3, 0.0);
  EXPECT_NEAR(world.joint_pivot(world.joint_index("thigh_joint")).x(), 0.3, 1e-12);
  EXPECT_NEAR(world.com_transform(3).getOrigin().x(), 0.3 + 0.5 * (f(-0.13) + f(0.26)),
              1e-12);  // the foot capsule's middle
}

TEST(MultibodyWorldTest, OneGeomAtTheComKeepsItsExactInertia) {
  MultibodyWorld sphere(model(ball(1.0)));
  const BodyInfo& b = sphere.bodies()[0];
  EXPECT_NEAR(b.inertia.x(), 0.4 * b.mass * 0.01, 1e-12);
  MultibodyWorld box(
      model(R"(<body name="b"><joint type="free"/><geom type="box" size="0.1 0.2 0.3"/></body>)"));
  const BodyInfo& c = box.bodies()[0];
  const double x = 2 * f(0.1), y = 2 * f(0.2), z = 2 * f(0.3);
  EXPECT_NEAR(c.mass, 1000 * x * y * z, 1e-9);
  EXPECT_NEAR(c.inertia.x(), c.mass / 12 * (y * y + z * z), 1e-12);
  EXPECT_NEAR(c.inertia.z(), c.mass / 12 * (x * x + y * y), 1e-12);
}

TEST(MultibodyWorldTest, ResetReplaysTheSameTrajectoryBitForBit) {
  const auto m = suite_model("walker2d.xml");
  MultibodyWorld world(m);
  auto run = [&world](double phase) {
    world.reset();
    std::vector<double> torques(world.joints().size(), 0.0), trace;
    for (int t = 0; t < 150; ++t) {
      for (std::size_t j = 3; j < torques.size(); ++j)
        torques[j] = 30.0 * std::sin(0.1 * t + phase + j);
      world.step(torques);
      for (std::size_t j = 0; j < torques.size(); ++j)
        trace.push_back(world.joint_position(static_cast<int>(j)));
    }
    return trace;
  };
  const auto first = run(0.0);
  const auto other = run(1.0);
  const auto again = run(0.0);
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
}

TEST(MultibodyWorldTest, ComVelocitiesAreTheRatesOfTheComPositions) {
  WorldSettings settings;
  settings.control_dt = 0.0005;
  settings.substeps = 1;
  settings.ground = false;  // no contact or limit impulses: positions integrate the velocities
  const auto m = suite_model("walker2d.xml");
  MultibodyWorld world(m, settings);
  std::vector<double> torques(world.joints().size(), 0.0);
  for (std::size_t j = 3; j < torques.size(); ++j) torques[j] = j % 2 ? 2.0 : -1.5;
  world.set_joint_state(world.joint_index("rooty"), 0.3, 1.0);
  world.set_joint_state(world.joint_index("rootx"), 0.0, 0.5);
  for (const char* joint : {"thigh_joint", "leg_joint", "thigh_left_joint", "leg_left_joint"}) {
    world.set_joint_state(world.joint_index(joint), -0.8, 1.5);
  }
  for (int t = 0; t < 200; ++t) {
    std::vector<btVector3> before;
    for (std::size_t b = 0; b < world.bodies().size(); ++b)
      before.push_back(world.com_transform(static_cast<int>(b)).getOrigin());
    world.step(torques);
    for (std::size_t b = 0; b < world.bodies().size(); ++b) {
      const btVector3 rate =
          (world.com_transform(static_cast<int>(b)).getOrigin() - before[b]) / settings.control_dt;
      ASSERT_LT((rate - world.com_velocity(static_cast<int>(b))).length(),
                2e-3 * (1.0 + rate.length()))
          << world.bodies()[b].name << " step " << t;
    }
  }
}

// PyBullet's importer layout: each joint drives a massless link that carries the body on a fixed
// joint. The same arm written that way must move as the compact layout does.
TEST(MultibodyWorldTest, PyBulletsMasslessJointLinksMoveTheSameAsTheCompactLayout) {
  const std::string compact = R"(
    <body name="upper" pos="0 0 2"><joint name="shoulder" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.05"/>
      <body name="lower" pos="0.5 0 0"><joint name="elbow" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.4 0 0.1" size="0.04"/></body></body>)";
  const std::string split = R"(
    <body name="upper_joint" pos="0 0 2"><joint name="shoulder" axis="0 1 0"/><inertial mass="0"/>
      <body name="upper"><geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.05"/>
        <body name="lower_joint" pos="0.5 0 0"><joint name="elbow" axis="0 1 0"/><inertial mass="0"/>
          <body name="lower"><geom type="capsule" fromto="0 0 0 0.4 0 0.1" size="0.04"/></body>
        </body></body></body>)";
  WorldSettings settings;
  settings.ground = false;
  MultibodyWorld a(model(compact), settings), b(model(split), settings);
  EXPECT_EQ(a.multibody()->getNumLinks(), 2);
  EXPECT_EQ(b.multibody()->getNumLinks(), 4);
  for (int t = 0; t < 100; ++t) {
    const std::vector<double> torques{5.0 * std::sin(0.2 * t), -3.0};
    a.step(torques);
    b.step(torques);
    for (const char* joint : {"shoulder", "elbow"}) {
      ASSERT_NEAR(a.joint_position(a.joint_index(joint)), b.joint_position(b.joint_index(joint)),
                  1e-9)
          << joint << " step " << t;
    }
  }
}

// PyBullet's importer hands a joint axis to btMultiBody as written: an axis of length L gives the
// hinge L² times the generalised inertia (and L times the angular speed per unit of q̇).
TEST(MultibodyWorldTest, AnUnnormalisedHingeAxisActsAsPyBulletsDoes) {
  const auto arm = [](const std::string& axis) {
    return model(R"(<body name="arm" pos="0 0 2"><joint name="h" axis=")" + axis +
                 R"("/><geom type="capsule" fromto="0 0 0 0.3 0.3 0" size="0.05"/></body>)");
  };
  WorldSettings settings;
  settings.ground = false;
  settings.gravity = 0.0;
  settings.damping = 0.0;
  MultibodyWorld unit(arm("-0.7071067811865476 0.7071067811865476 0"), settings);
  MultibodyWorld as_written(arm("-1 1 0"), settings);  // the Ant's ankle_1 axis, length √2
  const int link = as_written.joints()[0].link;
  EXPECT_NEAR(as_written.multibody()->getLink(link).getAxisTop(0).length(), std::sqrt(2.0), 1e-6);
  const std::vector<double> torque{3.0};
  unit.step(torque);
  as_written.step(torque);
  EXPECT_NEAR(as_written.joint_velocity(0), 0.5 * unit.joint_velocity(0),
              1e-6 * std::abs(unit.joint_velocity(0)));
}

// As PyBullet: every link has a collider (an empty one where it has no geoms) and every joint an
// idle motor after the limits, so the world sorts the same constraints, all of the robot's island,
// into the same solver order.
TEST(MultibodyWorldTest, MasslessLinksHaveEmptyCollidersAndEveryJointAnIdleMotor) {
  const auto m = suite_model("walker2d.xml");
  MultibodyWorld world(m);
  btMultiBody* mb = world.multibody();
  ASSERT_NE(mb->getBaseCollider(), nullptr);
  for (int l = 0; l < mb->getNumLinks(); ++l) ASSERT_NE(mb->getLink(l).m_collider, nullptr) << l;
  EXPECT_EQ(mb->getLink(0).m_collider->getCollisionShape()->getShapeType(),
            COMPOUND_SHAPE_PROXYTYPE);  // rootx's massless link
  std::vector<double> torques(world.joints().size(), 0.0);
  torques[world.joint_index("thigh_joint")] = 30.0;
  for (int t = 0; t < 30; ++t) world.step(torques);
  btMultiBodyDynamicsWorld* w = world.dynamics_world();
  ASSERT_EQ(w->getNumMultiBodyConstraints(), 6 + 9);  // limits of the six hinges, nine motors
  const int island = mb->getLink(world.joints()[3].link).m_collider->getIslandTag();
  EXPECT_GE(island, 0);
  for (int c = 0; c < w->getNumMultiBodyConstraints(); ++c) {
    btMultiBodyConstraint* k = w->getMultiBodyConstraint(c);
    EXPECT_EQ(k->getIslandIdA(), island) << "constraint " << c;
    if (c >= 6) {
      EXPECT_EQ(k->getAppliedImpulse(0), 0.0) << "motor " << c - 6;
    }
  }
  EXPECT_EQ(gDbvtMargin, 0.0);  // PyBullet's broadphase margin
}

TEST(MultibodyWorldTest, OneRobotPerModel) {
  try {
    MultibodyWorld world(model(
        ball(1.0) + "\n<body name=\"other\"><joint type=\"free\"/><geom size=\"0.1\"/></body>"));
    FAIL() << "no exception";
  } catch (const mjcf::ModelError& e) {
    EXPECT_EQ(std::string(e.what()),
              "inline.xml:2: the world holds one robot: a second body in <worldbody>");
  }
}

TEST(MultibodyWorldTest, StepChecksTheTorqueCount) {
  MultibodyWorld world(model(kArm));
  EXPECT_THROW(world.step(std::vector<double>{1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace aerl
