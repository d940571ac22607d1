// The MJCF-subset loader on small inline models: masses, centres of mass, frames, joints,
// default classes, and every error path with its line.

#include "envs/bullet/mjcf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace aerl::mjcf {
namespace {

constexpr double kPi = std::numbers::pi;

// `x` as the loader reads a vector or list component: in single precision, as PyBullet.
constexpr double f(double x) { return static_cast<float>(x); }

Model load(const std::string& body, const std::string& extra = "",
           const std::string& compiler = "") {
  return parse(
      "<mujoco model=\"t\">" + compiler + extra + "<worldbody>" + body + "</worldbody></mujoco>",
      "inline.xml");
}

// The message of the ModelError that parsing `xml` throws.
std::string error_of(const std::string& xml) {
  try {
    parse(xml, "bad.xml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MjcfLoaderTest, MassIsThousandTimesTheGeomVolume) {
  const Model m = load(R"(
    <body name="a">
      <joint type="hinge"/>
      <geom type="sphere" size="0.1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.4" size="0.05"/>
      <geom type="capsule" pos="1 0 0" size="0.05 0.2"/>
      <geom type="cylinder" fromto="0 0 0 0.3 0 0" size="0.02"/>
      <geom type="box" size="0.1 0.2 0.3"/>
    </body>)");
  ASSERT_EQ(m.bodies.size(), 1u);
  // A sphere's radius is read in double, the other sizes and fromto in single precision.
  const double sphere = 4.0 / 3.0 * kPi * 0.001;
  const double r = f(0.05);
  const double capsule = 4.0 / 3.0 * kPi * r * r * r + kPi * r * r * f(0.4);
  const double cylinder = kPi * f(0.02) * f(0.02) * f(0.3);
  const double box = 8 * f(0.1) * f(0.2) * f(0.3);
  EXPECT_NEAR(m.bodies[0].mass, 1000.0 * (sphere + 2 * capsule + cylinder + box), 1e-9);
  EXPECT_NEAR(m.total_mass(), m.bodies[0].mass, 1e-12);
}

TEST(MjcfLoaderTest, InertialMassOverridesGeometryAndGeomDensityIsIgnored) {
  const Model m = load(R"(
    <body name="a"><joint/><geom type="sphere" size="0.1" density="5"/><inertial mass="10"/></body>
    <!-- second body: density is ignored as in PyBullet -->)");
  EXPECT_DOUBLE_EQ(m.bodies[0].mass, 10.0);
  const Model d =
      load(R"(<body name="a"><joint/><geom type="sphere" size="0.1" density="5"/></body>)");
  EXPECT_NEAR(d.bodies[0].mass, 1000.0 * 4.0 / 3.0 * kPi * 0.001, 1e-9);
}

TEST(MjcfLoaderTest, CentreOfMassFollowsPyBulletsLastGeomRule) {
  // Last geom a fromto capsule: its midpoint; last geom placed by pos: the body origin.
  const Model m = load(R"(
    <body name="a"><joint/><geom type="sphere" pos="1 0 0" size="0.1"/><geom type="capsule" fromto="0 0 1 0 0 2" size="0.1"/></body>
    <!-- -->)");
  EXPECT_NEAR(m.bodies[0].com.z(), 1.5, 1e-12);
  const Model n = load(
      R"(<body name="a"><joint/><geom type="capsule" fromto="0 0 1 0 0 2" size="0.1"/><geom type="sphere" pos="1 0 0" size="0.1"/></body>)");
  EXPECT_EQ(n.bodies[0].com, btVector3(0, 0, 0));
  const Model p = load(
      R"(<body name="a"><joint/><geom type="sphere" size="0.1"/><inertial pos="0.1 0.2 0.3" mass="1"/></body>)");
  EXPECT_EQ(p.bodies[0].com, btVector3(f(0.1), f(0.2), f(0.3)));
}

TEST(MjcfLoaderTest, OrientationsAgreeWhateverTheirForm) {
  const Model m = load(R"(
    <body name="q" quat="0.7071067811865476 0 0 0.7071067811865476"><joint/><geom size="0.1"/></body>)");
  const Model e = load(R"(<body name="e" euler="0 0 90"><joint/><geom size="0.1"/></body>)");
  const Model a = load(R"(<body name="a" axisangle="0 0 2 90"><joint/><geom size="0.1"/></body>)");
  const Model r =
      load(R"(<body name="r" euler="0 0 1.5707963267948966"><joint/><geom size="0.1"/></body>)", "",
           R"(<compiler angle="radian"/>)");
  const btVector3 x = quatRotate(m.bodies[0].frame.getRotation(), btVector3(1, 0, 0));
  EXPECT_NEAR(x.y(), 1.0, 1e-12);
  for (const Model* other : {&e, &a, &r}) {
    const btVector3 y = quatRotate(other->bodies[0].frame.getRotation(), btVector3(1, 0, 0));
    EXPECT_NEAR((x - y).length(), 0.0, 1e-7);  // π/2 in single precision for `r`
  }
  // Euler angles turn about the moving x, then y, then z axes.
  const Model xy = load(R"(<body name="b" euler="90 90 0"><joint/><geom size="0.1"/></body>)");
  const btVector3 z = quatRotate(xy.bodies[0].frame.getRotation(), btVector3(0, 0, 1));
  EXPECT_NEAR((z - btVector3(1, 0, 0)).length(), 0.0, 1e-12);
}

TEST(MjcfLoaderTest, BodiesJointsAndLimitsInFileOrder) {
  const Model m = load(R"(
    <body name="root" pos="0 0 1">
      <joint name="x" type="slide" axis="2 0 0"/>
      <joint name="pitch" axis="0 1 0"/>
      <geom size="0.1"/>
      <body name="arm" pos="0.5 0 0">
        <joint name="elbow" pos="0.1 0 0" axis="0 -1 0" limited="true" range="-90 45"/>
        <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.05"/>
        <body name="hand"><geom type="box" size="0.1 0.1 0.1"/></body>
      </body>
      <body name="rail"><joint name="s" type="slide" limited="true" range="-0.5 0.25"/><geom size="0.1"/></body>
    </body>)");
  ASSERT_EQ(m.bodies.size(), 4u);
  EXPECT_EQ(m.bodies[1].name, "arm");
  EXPECT_EQ(m.bodies[1].parent, 0);
  EXPECT_EQ(m.bodies[2].parent, 1);
  EXPECT_EQ(m.bodies[3].parent, 0);
  EXPECT_TRUE(m.bodies[2].joints.empty());
  ASSERT_EQ(m.bodies[0].joints.size(), 2u);
  EXPECT_EQ(m.bodies[0].joints[0].type, JointType::slide);
  EXPECT_EQ(m.bodies[0].joints[0].axis, btVector3(2, 0, 0));  // as written, as PyBullet
  EXPECT_FALSE(m.bodies[0].joints[1].limited);
  const Joint& elbow = m.bodies[1].joints[0];
  EXPECT_TRUE(elbow.limited);
  // Degrees by default, converted in single precision as PyBullet does.
  EXPECT_EQ(elbow.lower, -90.0f * static_cast<float>(kPi) / 180.0f);
  EXPECT_EQ(elbow.upper, 45.0f * static_cast<float>(kPi) / 180.0f);
  EXPECT_NEAR(elbow.lower, -kPi / 2, 1e-7);
  EXPECT_EQ(elbow.pos, btVector3(f(0.1), 0, 0));
  const Joint& s = m.bodies[3].joints[0];
  EXPECT_DOUBLE_EQ(s.lower, -0.5);  // slide ranges are lengths, never converted
  EXPECT_DOUBLE_EQ(s.upper, 0.25);
  EXPECT_EQ(m.bodies[1].frame.getOrigin(), btVector3(0.5, 0, 0));
  EXPECT_EQ(m.bodies[0].frame.getOrigin(), btVector3(0, 0, 1));
}

TEST(MjcfLoaderTest, DefaultClassesApplyAndInherit) {
  const Model m = load(R"(
    <body name="a" childclass="soft">
      <joint name="j1"/>
      <geom name="g1" size="0.1"/>
      <geom name="g2" class="hard" size="0.1"/>
      <body name="b"><joint name="j2"/><geom name="g3" size="0.1" friction="0.3"/></body>
    </body>
    <!-- -->)",
                       R"(<default>
      <geom friction="0.9" contype="2"/>
      <joint limited="true" range="-10 10"/>
      <default class="soft"><geom friction="0.4" conaffinity="0"/><default class="hard"><geom friction="1.5"/></default></default>
    </default>)");
  const Body& a = m.bodies[0];
  EXPECT_EQ(a.geoms[0].friction, f(0.4));
  EXPECT_EQ(a.geoms[0].contype, 2);      // from the main default
  EXPECT_EQ(a.geoms[0].conaffinity, 0);  // from "soft"
  EXPECT_EQ(a.geoms[1].friction, 1.5);   // "hard" inherits from "soft"
  EXPECT_EQ(a.geoms[1].conaffinity, 0);
  EXPECT_EQ(m.bodies[1].geoms[0].friction, f(0.3));  // the element's own value wins
  EXPECT_EQ(m.bodies[1].geoms[0].conaffinity, 0);    // childclass reaches nested bodies
  EXPECT_TRUE(m.bodies[1].joints[0].limited);
  EXPECT_NEAR(m.bodies[1].joints[0].upper, 10 * kPi / 180, 1e-7);
}

TEST(MjcfLoaderTest, AJointIsLimitedExactlyWhereItSaysSo) {
  const Model m = load(R"(
    <body name="a"><joint name="j1" range="-10 10"/><joint name="j2" limited="false" range="-10 10"/>
      <geom size="0.1"/></body>)",
                       R"(<default><joint limited="true"/></default>)");
  EXPECT_TRUE(m.bodies[0].joints[0].limited);
  EXPECT_FALSE(m.bodies[0].joints[1].limited);  // its own limited="false" wins over its range
}

TEST(MjcfLoaderTest, NumbersAreReadInPyBulletsPrecision) {
  const Model m = load(R"(
    <body name="a" pos="0.1 0.2 0.3"><joint axis="0 0.7 0.7" limited="true" range="-33 33"/>
      <geom type="sphere" size="0.1"/><geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.046"/>
      <inertial mass="0.1"/></body>)");
  const Body& b = m.bodies[0];
  EXPECT_EQ(b.frame.getOrigin(), btVector3(f(0.1), f(0.2), f(0.3)));
  EXPECT_EQ(b.joints[0].axis, btVector3(0, f(0.7), f(0.7)));
  EXPECT_EQ(b.joints[0].upper, 33.0f * static_cast<float>(kPi) / 180.0f);
  EXPECT_EQ(b.geoms[0].radius, 0.1);  // a sphere's radius: double
  EXPECT_EQ(b.geoms[1].radius, f(0.046));
  EXPECT_EQ(b.geoms[1].to, btVector3(f(0.3), 0, 0));
  EXPECT_EQ(b.mass, 0.1);  // a mass: double
}

TEST(MjcfLoaderTest, DefaultsWithoutClassesArePyBullets) {
  const Model m = load(R"(<body name="a"><joint/><geom size="0.1"/></body>)");
  const Geom& g = m.bodies[0].geoms[0];
  EXPECT_EQ(g.type, GeomType::sphere);
  EXPECT_DOUBLE_EQ(g.friction, 0.5);
  EXPECT_EQ(g.contype, 1);
  EXPECT_EQ(g.conaffinity, 1);
  EXPECT_EQ(m.bodies[0].joints[0].type, JointType::hinge);
  EXPECT_EQ(m.bodies[0].joints[0].axis, btVector3(0, 0, 1));
}

TEST(MjcfLoaderTest, MotorsNameTheirJoints) {
  const Model m = load(
      R"(<body name="a"><joint name="j"/><geom size="0.1"/>
      <body name="b"><joint name="k"/><geom size="0.1"/></body></body>)",
      R"(<actuator><motor joint="k" gear="30" ctrllimited="true" ctrlrange="-2 2"/><motor joint="j"/></actuator>)");
  ASSERT_EQ(m.motors.size(), 2u);
  EXPECT_EQ(m.motors[0].joint, "k");
  EXPECT_EQ(m.motors[0].body, 1);
  EXPECT_EQ(m.motors[0].joint_index, 0);
  EXPECT_DOUBLE_EQ(m.motors[0].gear, 30.0);
  EXPECT_DOUBLE_EQ(m.motors[0].ctrl_low, -2.0);
  EXPECT_DOUBLE_EQ(m.motors[1].gear, 1.0);
  EXPECT_DOUBLE_EQ(m.motors[1].ctrl_high, 1.0);
}

TEST(MjcfLoaderTest, KnowinglyIgnoredAttributesAndElementsAreAccepted) {
  EXPECT_NO_THROW(parse(R"(<mujoco model="t">
    <compiler angle="radian" settotalmass="14"/>
    <option timestep="0.01" gravity="0 0 -9.81"/>
    <size nstack="300"/>
    <default><joint armature="1" damping="1" stiffness="8" solimplimit="0 .8 .03"/>
      <geom margin="0.001" rgba="1 0 0 1" solimp=".8 .8 .01" solref=".02 1" material="m"/></default>
    <worldbody><light pos="0 0 3"/>
      <body name="a"><joint ref="1.25" frictionloss="0.1"/><geom size="0.1" density="3"/><site name="tip"/><camera name="c"/></body>
    </worldbody></mujoco>)",
                        "ok.xml"));
}

TEST(MjcfLoaderTest, ErrorsNameTheFileTheLineAndTheProblem) {
  const std::string head = "<mujoco>\n<worldbody>\n";
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint/>\n<geom "
                            "size=\"0.1\"/>\n<tendon/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:6: unsupported element <tendon> in <body>");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint/>\n<geom size=\"0.1\" "
                            "mesh=\"m\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:5: unsupported attribute 'mesh' of <geom>");
  EXPECT_EQ(
      error_of(
          head +
          "<body name=\"a\">\n<joint/>\n<geom size=\"0.1\">\n</body>\n</worldbody>\n</mujoco>"),
      "bad.xml:5: malformed XML (XML_ERROR_MISMATCHED_ELEMENT)");  // <geom> is never closed
  EXPECT_EQ(
      error_of(head + "<body name=\"a\">\n<joint pos=\"0 0 0/>\n</body>\n</worldbody>\n</mujoco>"),
      "bad.xml:4: malformed XML (XML_ERROR_PARSING_ATTRIBUTE)");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint type=\"ball\"/>\n<geom "
                            "size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:4: unsupported joint type 'ball'");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint/>\n<geom type=\"mesh\" "
                            "size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:5: unsupported geom type 'mesh'");
  EXPECT_EQ(
      error_of(
          head +
          "<body name=\"a\">\n<joint/>\n<geom size=\"0.1 x\"/>\n</body>\n</worldbody>\n</mujoco>"),
      "bad.xml:5: attribute 'size' = '0.1 x' is not a list of numbers");
  EXPECT_EQ(error_of(head + "<body name=\"a\" pos=\"1 2\">\n<joint/>\n<geom "
                            "size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:3: attribute 'pos' = '1 2' needs 3 number(s), got 2");
  EXPECT_EQ(error_of("<mujoco>\n<compiler coordinate=\"global\"/>\n<worldbody/>\n</mujoco>"),
            "bad.xml:2: unsupported coordinate='global' (only 'local')");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint/>\n<geom class=\"nope\" "
                            "size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:5: unknown default class 'nope'");
  EXPECT_EQ(
      error_of(head +
               "<body name=\"a\">\n<geom size=\"0.1\"/>\n<body name=\"b\">\n<joint "
               "type=\"free\"/>\n<geom size=\"0.1\"/>\n</body>\n</body>\n</worldbody>\n</mujoco>"),
      "bad.xml:6: a free joint is only allowed on a child of the world");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint/>\n<geom size=\"0.1\" "
                            "condim=\"6\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:5: unsupported condim 6 (1 or 3: no torsional or rolling friction)");
  EXPECT_EQ(
      error_of(
          head +
          "<body name=\"a\">\n<joint/>\n<geom type=\"box\"/>\n</body>\n</worldbody>\n</mujoco>"),
      "bad.xml:5: geom needs a 'size'");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:3: body 'a' moves but neither it nor its children have mass");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint name=\"j\"/>\n<geom "
                            "size=\"0.1\"/>\n</body>\n</worldbody>\n<actuator>\n<motor "
                            "joint=\"k\"/>\n</actuator>\n</mujoco>"),
            "bad.xml:9: motor drives unknown joint 'k'");
  EXPECT_EQ(error_of(head + "<body name=\"a\">\n<joint limited=\"true\" range=\"1 0\"/>\n<geom "
                            "size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>"),
            "bad.xml:4: joint range needs lower < upper");
  EXPECT_EQ(error_of("<robot/>"), "bad.xml:1: root element is <robot>, expected <mujoco>");
  EXPECT_EQ(error_of("<mujoco>\n</mujoco>"), "bad.xml:1: no <worldbody>");
}

TEST(MjcfLoaderTest, EveryOtherRefusalNamesItsLine) {
  // Each model is "<mujoco>" on line 1, its worldbody content from line 2 and `extra` after it.
  const auto bad = [](const std::string& body, const std::string& extra = "") {
    return error_of("<mujoco>\n<worldbody>" + body + "</worldbody>" + extra + "</mujoco>");
  };
  const std::string ok = "<body name=\"a\"><joint name=\"j\"/><geom size=\"0.1\"/></body>\n";
  EXPECT_EQ(bad(ok + "<body name=\"a\"><geom size=\"0.1\"/></body>"),
            "bad.xml:3: second body named 'a'");
  EXPECT_EQ(
      bad("<body name=\"a\" quat=\"1 0 0 0\" euler=\"0 0 0\"><joint/><geom size=\"0.1\"/></body>"),
      "bad.xml:2: more than one of quat, euler and axisangle");
  EXPECT_EQ(bad("<body name=\"a\"><joint/><geom type=\"capsule\" fromto=\"0 0 0 1 0 0\" pos=\"1 0 "
                "0\" size=\"0.1\"/></body>"),
            "bad.xml:2: 'fromto' replaces pos and orientation; give one or the other");
  EXPECT_EQ(bad("<body name=\"a\"><joint/><geom type=\"plane\"/></body>"),
            "bad.xml:2: a plane geom must belong to the world body");
  EXPECT_EQ(bad("<body name=\"a\"><joint/><geom size=\"0.1\"/><inertial mass=\"1\" diaginertia=\"1 "
                "1 1\"/></body>"),
            "bad.xml:2: 'diaginertia' needs <compiler inertiafromgeom=\"false\">");
  EXPECT_EQ(bad("<body name=\"a\"><joint limited=\"true\"/><geom size=\"0.1\"/></body>"),
            "bad.xml:2: limited joint without 'range'");
  EXPECT_EQ(bad("<body name=\"a\"><joint type=\"free\"/><joint/><geom size=\"0.1\"/></body>"),
            "bad.xml:2: a free joint must be the body's only joint");
  EXPECT_EQ(bad(ok, "\n<actuator><motor joint=\"j\"/>\n<motor joint=\"j\"/></actuator>"),
            "bad.xml:5: second motor on joint 'j'");
  EXPECT_EQ(
      bad(ok, "\n<actuator><motor joint=\"j\" ctrllimited=\"false\"/></actuator>"),
      "bad.xml:4: unsupported ctrllimited='false' (controls are always clipped to ctrlrange)");
  EXPECT_EQ(bad(ok, "\n<worldbody/>"), "bad.xml:4: second <worldbody>");
  // PyBullet limits a joint only when it reads limited="true"; MuJoCo's autolimits also when a
  // range is given. Either way round, a file must say which.
  EXPECT_EQ(bad("<body name=\"a\"><joint range=\"-1 1\"/><geom size=\"0.1\"/></body>"),
            "bad.xml:2: joint has 'range' but not 'limited' (say limited=\"true\" or \"false\")");
  EXPECT_EQ(
      bad("<body name=\"a\"><joint limited=\"auto\" range=\"-1 1\"/><geom size=\"0.1\"/></body>"),
      "bad.xml:2: limited must be true or false");
  EXPECT_EQ(bad(ok, "\n<actuator><motor joint=\"j\" ctrlrange=\"-1 1\"/></actuator>"),
            "bad.xml:4: motor has 'ctrlrange' but not ctrllimited=\"true\"");
  EXPECT_EQ(error_of("<mujoco>\n<default>\n<default><geom "
                     "size=\"1\"/></default>\n</default>\n<worldbody/></mujoco>"),
            "bad.xml:3: nested <default> without 'class'");
  EXPECT_EQ(error_of("<mujoco>\n<default>\n<light/>\n</default>\n<worldbody/></mujoco>"),
            "bad.xml:3: unsupported element <light> in <default>");
  EXPECT_EQ(error_of("<mujoco>\n<compiler inertiafromgeom=\"false\"/>\n<worldbody><body "
                     "name=\"a\"><joint/><geom size=\"0.1\"/></body></worldbody></mujoco>"),
            "bad.xml:3: with inertiafromgeom=\"false\" every body needs <inertial>");
}

TEST(MjcfLoaderTest, MissingFileIsAModelError) {
  try {
    load_file("/nonexistent/robot.xml");
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.xml: cannot open the model file");
  }
}

}  // namespace
}  // namespace aerl::mjcf
