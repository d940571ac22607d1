#pragma once
/// @file A Bullet world holding one MJCF robot as a Featherstone multibody (btMultiBody) on a
/// ground plane, set up as PyBullet's locomotion scene: the engine-facing half of every Bullet
/// task; the task logic sits on top of it (locomotion_task.h).

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "envs/bullet/mjcf_loader.h"

class btCollisionShape;
class btCollisionObject;

namespace aerl {

/// Physics settings; the defaults are PyBullet's locomotion scene (pybullet_envs).
struct WorldSettings {
  double gravity = 9.8;          ///< Downward acceleration (m/s²).
  double control_dt = 0.0165;    ///< Duration of one control step (s).
  int substeps = 4;              ///< Fixed substeps of control_dt / substeps per control step.
  int solver_iterations = 5;     ///< Sequential-impulse iterations per substep.
  double contact_erp = 0.9;      ///< Error reduction of contacts (PyBullet's default contact ERP).
  double damping = 0.04;         ///< btMultiBody linear and angular damping (Bullet's default).
  bool ground = true;            ///< Whether there is a ground plane at z = 0.
  double ground_friction = 0.8;  ///< Lateral friction of the ground (combined by product).
  double ground_restitution = 0.5;  ///< Restitution of the ground (combined by product).
};

/// What the world made of one model body.
struct BodyInfo {
  std::string name;            ///< The body's name.
  int link = -1;               ///< Its btMultiBody link, -1 for the base.
  double mass = 0.0;           ///< Mass (kg).
  btVector3 inertia{0, 0, 0};  ///< Principal inertia at the COM, in the body frame (kg·m²).
  std::string shape;           ///< Its geoms in words, e.g. "capsule r=0.05 length=0.4".
};

/// What the world made of one model joint.
struct JointInfo {
  std::string name;                               ///< The joint's name.
  mjcf::JointType type = mjcf::JointType::hinge;  ///< Hinge or slide.
  int body = -1;                                  ///< Index of the body it moves.
  int link = -1;         ///< Its btMultiBody link (whose parent joint it is).
  bool limited = false;  ///< Whether a limit constraint holds it in [lower, upper].
  double lower = 0.0;    ///< Lower limit (rad or m).
  double upper = 0.0;    ///< Upper limit (rad or m).
};

/// One robot (an mjcf::Model) in a btMultiBodyDynamicsWorld, with PyBullet's import and scene
/// rules:
/// - each joint of a body becomes one btMultiBody link; a body with k joints gets k - 1 massless
///   links before its own; a body without joints is a fixed link; a root body with joints hangs
///   from a fixed massless base at the world origin, a root body with a free joint is a floating
///   base, a root body without joints a fixed one;
/// - inertia: Bullet's calculateLocalInertia of the body's collision shape (the shape itself
///   when it is one geom at the COM, else the compound of its geoms: a box approximation);
/// - joint axes as the model gives them, not normalised (PyBullet's importer passes them on);
/// - limited joints get a btMultiBodyJointLimitConstraint, then every joint an idle
///   btMultiBodyJointMotor (force 0, as PyBullet's after its torque-control setup): they apply
///   nothing, but the world sorts its constraints with an unstable quicksort, so they fix the
///   order in which the solver's 5 iterations visit the limits, which moves the result;
/// - collisions: group = contype, mask = conaffinity of the body's last geom, a pair collides when
///   either group/mask test passes (MuJoCo's and PyBullet's rule); self-collision on, except
///   between a link and any of its ancestors; the ground collides with everything; every link has
///   a collider, an empty one when it has no geoms (PyBullet's massless links: it never touches
///   anything but puts its joint's constraints in the robot's simulation island);
/// - gravity, PyBullet's solver settings (WorldSettings), deterministic pair order, and Bullet's
///   process-wide broadphase margin gDbvtMargin set to 0 as PyBullet's physics server sets it.
/// reset() rebuilds every Bullet object (not the shapes) so that no contact cache, warm start or
/// broadphase history survives from an earlier episode: the same actions give the same episode.
class MultibodyWorld {
 public:
  /// Builds the robot of `model` (throws mjcf::ModelError for what the world cannot build).
  explicit MultibodyWorld(std::shared_ptr<const mjcf::Model> model, WorldSettings settings = {});
  ~MultibodyWorld();
  MultibodyWorld(const MultibodyWorld&) = delete;
  MultibodyWorld& operator=(const MultibodyWorld&) = delete;

  /// The model.
  [[nodiscard]] const mjcf::Model& model() const { return *model_; }
  /// The settings.
  [[nodiscard]] const WorldSettings& settings() const { return settings_; }
  /// Per model body: link, mass, inertia and shape.
  [[nodiscard]] const std::vector<BodyInfo>& bodies() const { return bodies_; }
  /// Per model joint (bodies in order, joints of a body in order).
  [[nodiscard]] const std::vector<JointInfo>& joints() const { return joints_; }
  /// Index in joints() of the joint named `name`; throws std::out_of_range when there is none.
  [[nodiscard]] int joint_index(const std::string& name) const;

  /// A fresh world: the robot in its reference pose (every joint at 0), at rest, no contacts.
  void reset();
  /// Sets joint `j`'s position and velocity (kinematics updated at once).
  void set_joint_state(int j, double q, double qdot);
  /// Moves a floating base: its COM frame to `com_frame`, at rest (kinematics updated at once).
  void set_base_transform(const btTransform& com_frame);
  /// Something that acts before every substep (e.g. a fluid's forces), given the substep's index
  /// in the control step; it stays across resets. Forces it adds last until the control step ends.
  using SubstepHook = std::function<void(btMultiBody& body, int substep)>;
  /// Installs `hook` (an empty one removes it).
  void set_substep_hook(SubstepHook hook) { hook_ = std::move(hook); }
  /// One control step: `joint_torques` (one per joint, N·m or N) held through every substep.
  void step(std::span<const double> joint_torques);

  /// Position of joint `j` (rad or m).
  [[nodiscard]] double joint_position(int j) const;
  /// Velocity of joint `j` (rad/s or m/s).
  [[nodiscard]] double joint_velocity(int j) const;
  /// World frame at the COM of body `b` (its body frame's orientation).
  [[nodiscard]] btTransform com_transform(int b) const;
  /// World velocity of the COM of body `b`.
  [[nodiscard]] btVector3 com_velocity(int b) const;
  /// World position of joint `j`'s pivot, carried by the moving side.
  [[nodiscard]] btVector3 joint_pivot(int j) const;
  /// Body `b`'s COM frame as PyBullet's getLinkState and getBasePositionAndOrientation report it:
  /// for a link, the pose btMultiBody::forwardKinematics cached when the last substep began (one
  /// substep old after a step, current after reset or set_joint_state); for the base, its pose.
  [[nodiscard]] btTransform reported_com_transform(int b) const;
  /// Body `b`'s COM velocity as PyBullet reports it (getLinkState with computeLinkVelocity): the
  /// current velocity in the link's frame turned by the cached orientation; for the base, its
  /// velocity.
  [[nodiscard]] btVector3 reported_com_velocity(int b) const;
  /// Joint `j`'s pivot on the cached pose of its link (where PyBullet reports the massless link
  /// that follows the joint).
  [[nodiscard]] btVector3 reported_joint_pivot(int j) const;
  /// Whether body `b` had a contact point with the ground (any static world geom) after the last
  /// step.
  [[nodiscard]] bool touches_ground(int b) const { return ground_contact_[b]; }

  /// The multibody (for tests and baselines).
  [[nodiscard]] btMultiBody* multibody() const;
  /// The dynamics world (for tests and baselines).
  [[nodiscard]] btMultiBodyDynamicsWorld* dynamics_world() const;

 private:
  struct LinkPlan;
  struct CollisionEngine;
  struct Dynamics;

  /// Plans the robot of `model` once: shapes, inertias and the link tree.
  void plan(const mjcf::Model& model);
  /// Builds every body's collision shape and inertia (bodies_, body_shape_, shapes_).
  void plan_shapes(const mjcf::Model& model);
  /// The collision shape of `body`'s geoms at its COM; appends them in words to `description`.
  btCollisionShape* plan_body_shape(const mjcf::Body& body, std::string& description);
  /// Plans the base and every link, joint and joint pivot from the bodies' reference frames.
  void plan_links(const mjcf::Model& model, const std::vector<btTransform>& body_world,
                  const std::vector<btTransform>& com_world);
  /// Plans body `b`'s links below link `parent` (one per joint, or one fixed); returns its link.
  int plan_body_links(const mjcf::Body& body, int b, int parent, const btTransform& body_world,
                      const btTransform& com_world);
  /// Appends `link`, jointed to link `parent` at `pivot_world`; returns its btMultiBody index.
  int add_link(LinkPlan link, int parent, const btVector3& pivot_world);

  /// Sets gravity, PyBullet's solver settings and the substep callback of a fresh dynamics world.
  void configure_world();
  /// Adds the ground plane and the model's world geoms as static objects.
  void add_static_world();
  /// Builds the btMultiBody from the link plan and adds it to the world.
  void add_multibody();
  /// Adds one collider per link: its body's shape (friction, group and mask of its last geom), or
  /// the empty shape for a link without geoms.
  void add_colliders();
  /// Adds a limit constraint per limited joint, then an idle motor per joint.
  void add_joint_constraints();

  /// Records which bodies touch a static world object after a step.
  void update_ground_contacts();
  /// Bullet's internal tick callback: runs the substep hook before each substep.
  static void before_substep(btDynamicsWorld* world, btScalar h);

  std::shared_ptr<const mjcf::Model> model_;
  WorldSettings settings_;
  std::vector<BodyInfo> bodies_;
  std::vector<JointInfo> joints_;
  std::vector<LinkPlan> links_;                            // links_[0] is the base
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;  // owned, shared by every rebuild
  std::vector<btCollisionShape*> body_shape_;              // per body, null when it has no geom
  btCompoundShape empty_shape_;                            // the collider of a link without geoms
  std::vector<btVector3> joint_pivot_local_;               // per joint, in its link's COM frame
  std::vector<char> ground_contact_;
  SubstepHook hook_;
  int substep_ = 0;
  std::unique_ptr<CollisionEngine> engine_;
  std::unique_ptr<Dynamics> dynamics_;
};

}  // namespace aerl
