#pragma once
/// @file A loader for the subset of MuJoCo's MJCF format that the Bullet locomotion robots use,
/// with PyBullet's import rules (masses from geometry, centres of mass, frictions).
///
/// Supported: `<mujoco>` with `<compiler angle coordinate="local" inertiafromgeom>`, `<default>`
/// with nested classes (`class`, `childclass`), `<worldbody>` with nested `<body pos quat|euler|
/// axisangle childclass>`, geoms `sphere`, `capsule` and `cylinder` (by `fromto` or by `size` +
/// frame), `box`, `plane` (world body only), joints `hinge`, `slide`, `free` (root body only),
/// bodies without joints, `<inertial pos mass [diaginertia]>` and `<actuator><motor joint gear
/// ctrllimited ctrlrange>`.
///
/// Rules taken from PyBullet's MJCF importer:
/// - a body without `mass` in `<inertial>` weighs 1000 kg/m³ × the volume of its geoms (capsule:
///   sphere + cylinder of the segment's length; plane: 0); geom `density` is ignored;
/// - its centre of mass is the midpoint of its last geom when that geom is a `fromto` capsule or
///   cylinder and the body origin otherwise (an `<inertial pos>` sets it explicitly);
/// - its inertia is the one Bullet computes for its collision shape (multibody_world.h);
/// - a body's friction, contype and conaffinity are those of its last geom; friction is the first
///   `friction` value (the torsional and rolling ones need condim > 3, which is refused);
/// - defaults: friction 0.5, contype 1, conaffinity 1, angles in degrees;
/// - numbers are read in PyBullet's precision: the components of vectors and lists (positions,
///   orientations, axes, fromto, capsule, cylinder and box sizes, joint ranges, frictions) in
///   single precision, a sphere's radius and a mass in double; a hinge range in degrees is
///   converted to radians in single precision;
/// - a joint axis is kept as written, not normalised;
/// - a joint is limited only where `limited="true"` (its own or its default class's). PyBullet
///   reads nothing else as limited, while MuJoCo (2.3.3 and later, autolimits) also limits a joint
///   with a `range`: a `range` without `limited` is refused, and so is `limited="auto"`, so that
///   both read every accepted file alike.
///
/// Motors (PyBullet ignores actuators; the locomotion tasks take their gears from PyBullet's
/// power × power_coef): controls are clipped to `ctrlrange` ([-1, 1] without one), which needs an
/// explicit `ctrllimited="true"`, as MuJoCo without autolimits requires.
///
/// Knowingly ignored attributes (accepted, no effect, as in PyBullet): see kIgnoredAttributes in
/// mjcf_loader.cc: joint damping, stiffness, armature, ref, frictionloss and solver parameters;
/// geom density, rgba, material, margin and solver parameters; compiler settotalmass; and the
/// elements `<option>` and `<size>` (the world sets its own time step and gravity), `<site>`,
/// `<light>` and `<camera>`. Anything else is an error naming the file, the line and the problem.

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aerl::mjcf {

/// A model file that cannot be loaded; what() reads "FILE:LINE: problem".
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Shape of a geom.
enum class GeomType { sphere, capsule, cylinder, box, plane };

/// One collision geom, in the frame of its body.
struct Geom {
  std::string name;                  ///< Name, may be empty.
  GeomType type = GeomType::sphere;  ///< Shape.
  btTransform frame =
      btTransform::getIdentity();   ///< Geom frame in the body frame (not for fromto).
  bool from_to = false;             ///< Capsule or cylinder given by its segment's end points.
  btVector3 from{0, 0, 0};          ///< Segment start in the body frame (from_to only).
  btVector3 to{0, 0, 0};            ///< Segment end in the body frame (from_to only).
  double radius = 0.0;              ///< Sphere, capsule and cylinder radius (m).
  double half_length = 0.0;         ///< Half length of a capsule's or cylinder's segment (m).
  btVector3 half_extents{0, 0, 0};  ///< Box half sizes (m).
  double friction = 0.5;            ///< Lateral friction coefficient.
  int contype = 1;                  ///< Collision group bits.
  int conaffinity = 1;              ///< Collision mask bits.
  int line = 0;                     ///< Line in the model file.

  /// Volume in m³ (plane: 0).
  [[nodiscard]] double volume() const;
};

/// Kind of a joint.
enum class JointType { hinge, slide };

/// A hinge or slide joint between a body and its parent, in the body frame.
struct Joint {
  std::string name;                   ///< Name (unique in the model).
  JointType type = JointType::hinge;  ///< Hinge (rad) or slide (m).
  btVector3 pos{0, 0, 0};             ///< Pivot in the body frame.
  /// Axis in the body frame, as written: not normalised (PyBullet's rule; a hinge whose axis has
  /// length L has L² times the generalised inertia and L times the joint-space speed of one with
  /// the unit axis, and a slide moves L·q).
  btVector3 axis{0, 0, 1};
  bool limited = false;  ///< Whether [lower, upper] is enforced.
  double lower = 0.0;    ///< Lower limit (rad or m).
  double upper = 0.0;    ///< Upper limit (rad or m).
  int line = 0;          ///< Line in the model file.
};

/// A body: its frame relative to its parent, its joints, geoms and mass.
struct Body {
  std::string name;  ///< Name (unique in the model).
  int parent = -1;   ///< Index of the parent body, -1 for a child of the world.
  btTransform frame = btTransform::getIdentity();  ///< Body frame in the parent's frame.
  std::vector<Joint> joints;   ///< Joints to the parent, in file order (none: welded).
  bool free = false;           ///< Root body with a free joint (floating base).
  std::vector<Geom> geoms;     ///< Collision geoms.
  double mass = 0.0;           ///< Mass (kg).
  btVector3 com{0, 0, 0};      ///< Centre of mass in the body frame.
  bool has_inertia = false;    ///< True when `diaginertia` gives `inertia`.
  btVector3 inertia{0, 0, 0};  ///< Principal inertia at the COM (only with has_inertia).
  int line = 0;                ///< Line in the model file.
};

/// A torque (or force) motor on one joint.
struct Motor {
  std::string joint;       ///< Name of the driven joint.
  int body = -1;           ///< Index of the joint's body.
  int joint_index = -1;    ///< Index of the joint within that body.
  double gear = 1.0;       ///< Torque per unit of control (N·m or N).
  double ctrl_low = -1.0;  ///< Lower control bound.
  double ctrl_high = 1.0;  ///< Upper control bound.
};

/// A loaded model: bodies in file order (every parent before its children).
struct Model {
  std::string name;               ///< The `model` attribute.
  std::string source;             ///< File name (or label) used in messages.
  std::vector<Body> bodies;       ///< Bodies, depth first in file order.
  std::vector<Geom> world_geoms;  ///< Geoms of the world body (static).
  std::vector<Motor> motors;      ///< Actuators, in file order.

  /// Index of the body named `name`; throws std::out_of_range when there is none.
  [[nodiscard]] int body_index(std::string_view name) const;
  /// Sum of the body masses (kg).
  [[nodiscard]] double total_mass() const;
};

/// Parses `xml`; `source` names it in messages. Throws ModelError.
Model parse(std::string_view xml, const std::string& source);

/// Reads and parses the file at `path`. Throws ModelError (also when it cannot be read).
Model load_file(const std::string& path);

}  // namespace aerl::mjcf
