#include "envs/bullet/multibody_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btMultiSphereShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cstdio>
#include <stdexcept>

namespace aerl {
namespace {

/// A pair collides when either object's group matches the other's mask: MuJoCo's contype/
/// conaffinity rule, which PyBullet's default filter mode applies to group/mask.
struct EitherWayFilter final : btOverlapFilterCallback {
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
    return (a->m_collisionFilterGroup & b->m_collisionFilterMask) != 0 ||
           (b->m_collisionFilterGroup & a->m_collisionFilterMask) != 0;
  }
};

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string point(const btVector3& v) {
  return "(" + number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + ")";
}

std::string describe_geom(const mjcf::Geom& g) {
  switch (g.type) {
    case mjcf::GeomType::sphere:
      return "sphere r=" + number(g.radius);
    case mjcf::GeomType::box:
      return "box " + number(2 * g.half_extents.x()) + " x " + number(2 * g.half_extents.y()) +
             " x " + number(2 * g.half_extents.z());
    case mjcf::GeomType::plane:
      return "plane";
    case mjcf::GeomType::capsule:
    case mjcf::GeomType::cylinder: {
      std::string s =
          (g.type == mjcf::GeomType::capsule ? "capsule r=" : "cylinder r=") + number(g.radius);
      if (g.from_to) return s + " from " + point(g.from) + " to " + point(g.to);
      return s + " length=" + number(2 * g.half_length) + " at " + point(g.frame.getOrigin());
    }
  }
  return "";
}

// The Bullet shape of a geom in its own frame, z along a capsule's or cylinder's axis.
std::unique_ptr<btCollisionShape> primitive_shape(const mjcf::Geom& g) {
  switch (g.type) {
    case mjcf::GeomType::plane:
      return std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    case mjcf::GeomType::sphere:
      return std::make_unique<btSphereShape>(g.radius);
    case mjcf::GeomType::box:
      return std::make_unique<btBoxShape>(g.half_extents);
    case mjcf::GeomType::capsule:
      return std::make_unique<btCapsuleShapeZ>(g.radius, 2 * g.half_length);
    case mjcf::GeomType::cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, g.half_length));
  }
  return nullptr;
}

/// The Bullet shape of body geom `g` in its body's compound (null for a plane: the loader keeps
/// planes in the world body); a shape it holds inside goes to `owned`.
std::unique_ptr<btCollisionShape> body_geom_shape(
    const mjcf::Geom& g, std::vector<std::unique_ptr<btCollisionShape>>& owned) {
  if (g.from_to && g.type == mjcf::GeomType::capsule) {
    // PyBullet's segment capsule: two spheres at the ends and their hull.
    const btVector3 ends[2] = {g.from, g.to};
    const btScalar radii[2] = {g.radius, g.radius};
    return std::make_unique<btMultiSphereShape>(ends, radii, 2);
  }
  if (g.from_to && g.type == mjcf::GeomType::cylinder) {
    // A segment's cylinder: its z axis turned onto the segment, inside its own compound.
    auto cylinder = primitive_shape(g);
    auto inner = std::make_unique<btCompoundShape>();
    inner->addChildShape(
        btTransform(shortestArcQuat(btVector3(0, 0, 1), (g.to - g.from).normalized()),
                    0.5 * (g.from + g.to)),
        cylinder.get());
    owned.push_back(std::move(cylinder));
    return inner;
  }
  if (g.type == mjcf::GeomType::plane) return nullptr;
  return primitive_shape(g);
}

/// Throws unless `model` holds exactly one robot (one child of the world body).
void check_one_robot(const mjcf::Model& model) {
  int roots = 0;
  for (const auto& b : model.bodies) {
    if (b.parent != -1) continue;
    // One robot per world: a second child of the world is refused where it starts.
    if (++roots == 2) {
      throw mjcf::ModelError(model.source + ":" + std::to_string(b.line) +
                             ": the world holds one robot: a second body in <worldbody>");
    }
  }
  if (roots == 0) throw mjcf::ModelError(model.source + ":1: no body in <worldbody>");
}

/// Every body frame and COM frame of a model in the world, in the reference pose.
struct ReferencePose {
  std::vector<btTransform> body;  ///< Per body: its frame.
  std::vector<btTransform> com;   ///< Per body: its COM frame (oriented as its body frame).
};

/// The reference pose of `model` (every joint at 0).
ReferencePose reference_pose(const mjcf::Model& model) {
  const int n = static_cast<int>(model.bodies.size());
  ReferencePose pose{std::vector<btTransform>(n), std::vector<btTransform>(n)};
  for (int b = 0; b < n; ++b) {
    const auto& body = model.bodies[b];
    pose.body[b] =
        (body.parent >= 0 ? pose.body[body.parent] : btTransform::getIdentity()) * body.frame;
    pose.com[b] = pose.body[b] * btTransform(btQuaternion::getIdentity(), body.com);
  }
  return pose;
}

}  // namespace

/// How one btMultiBody link (or the base) is set up, in the reference pose.
struct MultibodyWorld::LinkPlan {
  enum class Kind { fixed_base, floating_base, fixed, revolute, prismatic };
  Kind kind = Kind::fixed;
  int parent = -1;  // btMultiBody index of the parent (-1: base)
  int body = -1;    // model body carried (collider, mass), -1 for a massless joint link
  double mass = 0.0;
  btVector3 inertia{0, 0, 0};
  btTransform com_world = btTransform::getIdentity();  // COM frame in the reference pose
  btQuaternion rot_parent_to_this = btQuaternion::getIdentity();
  btVector3 axis{0, 0, 1};                 // in this link's COM frame
  btVector3 parent_com_to_pivot{0, 0, 0};  // in the parent's COM frame
  btVector3 pivot_to_com{0, 0, 0};         // in this link's COM frame
};

/// Every Bullet object of one episode, torn down in the right order.
struct MultibodyWorld::Dynamics {
  Dynamics(btCollisionDispatcher* dispatcher, btCollisionConfiguration* config)
      : broadphase(&pairs), world(dispatcher, &broadphase, &solver, config) {
    pairs.setOverlapFilterCallback(&filter);
  }
  ~Dynamics() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    if (body) world.removeMultiBody(body.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& s : statics) world.removeCollisionObject(s.get());
  }

  /// Adds a static collision object of `shape` (owned from now on) at `at`.
  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& at, double friction,
                  double restitution, int group, int mask) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(at);
    object->setFriction(friction);
    object->setRestitution(restitution);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    world.addCollisionObject(object.get(), group, mask);
    static_shapes.push_back(std::move(shape));
    statics.push_back(std::move(object));
  }

  EitherWayFilter filter;
  btHashedOverlappingPairCache pairs;
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;  // limits, then idle motors
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
};

/// Collision configuration and dispatcher: kept across episodes (their memory pools are large);
/// they hold no state once every object has left the world.
struct MultibodyWorld::CollisionEngine {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
};

MultibodyWorld::MultibodyWorld(std::shared_ptr<const mjcf::Model> model, WorldSettings settings)
    : model_(std::move(model)), settings_(settings), engine_(std::make_unique<CollisionEngine>()) {
  plan(*model_);
  reset();
}

MultibodyWorld::~MultibodyWorld() = default;

void MultibodyWorld::plan(const mjcf::Model& model) {
  check_one_robot(model);
  const ReferencePose pose = reference_pose(model);
  plan_shapes(model);
  plan_links(model, pose.body, pose.com);
  ground_contact_.assign(model.bodies.size(), 0);
}

void MultibodyWorld::plan_shapes(const mjcf::Model& model) {
  const int n = static_cast<int>(model.bodies.size());
  body_shape_.assign(n, nullptr);
  bodies_.resize(n);
  for (int b = 0; b < n; ++b) {
    const auto& body = model.bodies[b];
    BodyInfo& info = bodies_[b];
    info.name = body.name;
    info.mass = body.mass;
    if (!body.geoms.empty()) body_shape_[b] = plan_body_shape(body, info.shape);
    if (body.has_inertia) {
      info.inertia = body.inertia;
    } else if (body_shape_[b] != nullptr && body.mass > 0.0) {
      body_shape_[b]->calculateLocalInertia(body.mass, info.inertia);
    }
  }
}

btCollisionShape* MultibodyWorld::plan_body_shape(const mjcf::Body& body,
                                                  std::string& description) {
  // As PyBullet's importer: the geoms in a compound placed at the COM, unwrapped when it is one
  // geom sitting at the COM.
  auto compound = std::make_unique<btCompoundShape>();
  const btTransform to_com = btTransform(btQuaternion::getIdentity(), body.com).inverse();
  for (const auto& g : body.geoms) {
    std::unique_ptr<btCollisionShape> shape = body_geom_shape(g, shapes_);
    const btTransform local = g.from_to ? btTransform::getIdentity() : g.frame;
    compound->addChildShape(to_com * local, shape.get());
    shapes_.push_back(std::move(shape));
    description += (description.empty() ? "" : " + ") + describe_geom(g);
  }
  btCollisionShape* link_shape = compound.get();
  if (compound->getNumChildShapes() == 1 &&
      compound->getChildTransform(0) == btTransform::getIdentity()) {
    link_shape = compound->getChildShape(0);
  }
  shapes_.push_back(std::move(compound));
  return link_shape;
}

void MultibodyWorld::plan_links(const mjcf::Model& model,
                                const std::vector<btTransform>& body_world,
                                const std::vector<btTransform>& com_world) {
  const int n = static_cast<int>(model.bodies.size());
  links_.clear();
  joints_.clear();
  joint_pivot_local_.clear();
  std::vector<int> body_link(n, -2);
  const int root = 0;  // bodies are depth first: the only root comes first
  {
    LinkPlan base;
    const auto& body = model.bodies[root];
    if (body.joints.empty()) {
      base.kind = body.free ? LinkPlan::Kind::floating_base : LinkPlan::Kind::fixed_base;
      base.body = root;
      base.mass = body.mass;
      base.inertia = bodies_[root].inertia;
      base.com_world = com_world[root];
      body_link[root] = -1;
    } else {
      base.kind = LinkPlan::Kind::fixed_base;  // massless, at the world origin
    }
    links_.push_back(base);
  }
  for (int b = 0; b < n; ++b) {
    const auto& body = model.bodies[b];
    if (body_link[b] == -1) continue;
    const int parent = body.parent >= 0 ? body_link[body.parent] : -1;
    body_link[b] = plan_body_links(body, b, parent, body_world[b], com_world[b]);
  }
  for (int b = 0; b < n; ++b) bodies_[b].link = body_link[b];
}

int MultibodyWorld::plan_body_links(const mjcf::Body& body, int b, int parent,
                                    const btTransform& body_world, const btTransform& com_world) {
  if (body.joints.empty()) {
    LinkPlan link;
    link.kind = LinkPlan::Kind::fixed;
    link.body = b;
    link.mass = body.mass;
    link.inertia = bodies_[b].inertia;
    link.com_world = com_world;
    parent = add_link(link, parent, body_world.getOrigin());
  }
  for (std::size_t j = 0; j < body.joints.size(); ++j) {
    const auto& joint = body.joints[j];
    const bool last = j + 1 == body.joints.size();
    const btVector3 pivot = body_world * joint.pos;
    LinkPlan link;
    link.kind =
        joint.type == mjcf::JointType::hinge ? LinkPlan::Kind::revolute : LinkPlan::Kind::prismatic;
    if (last) {
      link.body = b;
      link.mass = body.mass;
      link.inertia = bodies_[b].inertia;
      link.com_world = com_world;
    } else {
      link.com_world = btTransform(body_world.getRotation(), pivot);
    }
    link.axis = quatRotate(link.com_world.getRotation().inverse(),
                           quatRotate(body_world.getRotation(), joint.axis));
    parent = add_link(link, parent, pivot);
    joints_.push_back({joint.name, joint.type, b, parent, joint.limited, joint.lower, joint.upper});
    joint_pivot_local_.push_back(-links_.back().pivot_to_com);
  }
  return parent;
}

int MultibodyWorld::add_link(LinkPlan link, int parent, const btVector3& pivot_world) {
  const LinkPlan& up = links_[parent + 1];
  const btQuaternion q_parent = up.com_world.getRotation();
  const btQuaternion q_this = link.com_world.getRotation();
  link.parent = parent;
  link.rot_parent_to_this = q_this.inverse() * q_parent;
  link.parent_com_to_pivot = quatRotate(q_parent.inverse(), pivot_world - up.com_world.getOrigin());
  link.pivot_to_com = quatRotate(q_this.inverse(), link.com_world.getOrigin() - pivot_world);
  links_.push_back(link);
  return static_cast<int>(links_.size()) - 2;
}

int MultibodyWorld::joint_index(const std::string& name) const {
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].name == name) return static_cast<int>(j);
  }
  throw std::out_of_range(model_->source + ": no joint named '" + name + "'");
}

void MultibodyWorld::reset() {
  dynamics_.reset();
  dynamics_ = std::make_unique<Dynamics>(&engine_->dispatcher, &engine_->config);
  configure_world();
  add_static_world();
  add_multibody();
  add_colliders();
  add_joint_constraints();
  Dynamics& d = *dynamics_;
  d.body->forwardKinematics(d.scratch_q, d.scratch_m);
  d.body->updateCollisionObjectWorldTransforms(d.scratch_q, d.scratch_m);
  ground_contact_.assign(bodies_.size(), 0);
}

void MultibodyWorld::configure_world() {
  Dynamics& d = *dynamics_;
  btMultiBodyDynamicsWorld& world = d.world;
  d.broadphase.setVelocityPrediction(0);
  world.setForceUpdateAllAabbs(false);
  world.setGravity(btVector3(0, 0, -settings_.gravity));
  btContactSolverInfo& solver = world.getSolverInfo();
  // PyBullet's physics server defaults, then the locomotion scene's iterations and contact ERP.
  solver.m_numIterations = settings_.solver_iterations;
  solver.m_erp2 = settings_.contact_erp;
  solver.m_frictionERP = 0.2;
  solver.m_linearSlop = 0.00001;
  solver.m_minimumSolverBatchSize = 0;
  solver.m_warmstartingFactor = 0.1;
  solver.m_leastSquaresResidualThreshold = 1e-7;
  world.getDispatchInfo().m_deterministicOverlappingPairs = true;
  // PyBullet's physics server sets Bullet's process-wide broadphase margin (AABBs grown by 0.05 m
  // by default) to 0; it decides when pairs, and so contact manifolds, come and go.
  gDbvtMargin = 0.0;
  world.setInternalTickCallback(&MultibodyWorld::before_substep, this, true);
}

void MultibodyWorld::add_static_world() {
  Dynamics& d = *dynamics_;
  const int static_group = btBroadphaseProxy::StaticFilter;
  const int static_mask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter;
  if (settings_.ground) {
    d.add_static(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0),
                 btTransform::getIdentity(), settings_.ground_friction,
                 settings_.ground_restitution, static_group, static_mask);
  }
  for (const auto& g : model_->world_geoms) {
    std::unique_ptr<btCollisionShape> shape = primitive_shape(g);
    btTransform at = g.frame;
    if (g.from_to)
      at.setRotation(shortestArcQuat(btVector3(0, 0, 1), (g.to - g.from).normalized()));
    d.add_static(std::move(shape), at, g.friction, 0.0, g.contype, g.conaffinity);
  }
}

void MultibodyWorld::add_multibody() {
  Dynamics& d = *dynamics_;
  const LinkPlan& base = links_[0];
  const int n_links = static_cast<int>(links_.size()) - 1;
  d.body = std::make_unique<btMultiBody>(n_links, base.mass, base.inertia,
                                         base.kind != LinkPlan::Kind::floating_base, false);
  btMultiBody& mb = *d.body;
  mb.setBaseWorldTransform(base.com_world);
  mb.setLinearDamping(settings_.damping);
  mb.setAngularDamping(settings_.damping);
  for (int i = 0; i < n_links; ++i) {
    const LinkPlan& l = links_[i + 1];
    switch (l.kind) {
      case LinkPlan::Kind::fixed:
        mb.setupFixed(i, l.mass, l.inertia, l.parent, l.rot_parent_to_this, l.parent_com_to_pivot,
                      l.pivot_to_com);
        break;
      case LinkPlan::Kind::revolute:
        mb.setupRevolute(i, l.mass, l.inertia, l.parent, l.rot_parent_to_this, l.axis,
                         l.parent_com_to_pivot, l.pivot_to_com, true);
        break;
      case LinkPlan::Kind::prismatic:
        mb.setupPrismatic(i, l.mass, l.inertia, l.parent, l.rot_parent_to_this, l.axis,
                          l.parent_com_to_pivot, l.pivot_to_com, true);
        break;
      default:
        break;
    }
    mb.getLink(i).m_flags |= BT_MULTIBODYLINKFLAGS_DISABLE_ALL_PARENT_COLLISION;
  }
  mb.finalizeMultiDof();
  mb.setHasSelfCollision(true);
  d.world.addMultiBody(&mb);
}

void MultibodyWorld::add_colliders() {
  Dynamics& d = *dynamics_;
  btMultiBody& mb = *d.body;
  const bool fixed_base = links_[0].kind == LinkPlan::Kind::fixed_base;
  std::vector<int> link_body(links_.size(), -1);  // per link + 1: its body with geoms, or -1
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (body_shape_[b] != nullptr) link_body[bodies_[b].link + 1] = static_cast<int>(b);
  }
  // As PyBullet, in link order and one per link: a link without geoms (a massless joint link)
  // gets an empty collider too. It never touches anything, but it puts the link, and so the
  // constraints on its joint, in the robot's simulation island (a constraint whose links have no
  // collider is in none, and the world's sort then orders the solver's rows differently).
  for (int link = -1; link < mb.getNumLinks(); ++link) {
    const int b = link_body[link + 1];
    const bool is_static = link == -1 && fixed_base;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
    int group = is_static ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter;
    int mask = is_static ? btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter
                         : btBroadphaseProxy::AllFilter;
    if (b >= 0) {
      const mjcf::Geom& last = model_->bodies[b].geoms.back();
      collider->setCollisionShape(body_shape_[b]);
      collider->setFriction(last.friction);
      group = last.contype;
      mask = last.conaffinity;
    } else {
      collider->setCollisionShape(&empty_shape_);
    }
    collider->setRestitution(0.0);
    if (is_static)
      collider->setCollisionFlags(collider->getCollisionFlags() |
                                  btCollisionObject::CF_STATIC_OBJECT);
    d.world.addCollisionObject(collider.get(), group, mask);
    if (link == -1) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(link).m_collider = collider.get();
    }
    d.colliders.push_back(std::move(collider));
  }
}

void MultibodyWorld::add_joint_constraints() {
  Dynamics& d = *dynamics_;
  for (const JointInfo& j : joints_) {
    if (!j.limited) continue;
    auto limit =
        std::make_unique<btMultiBodyJointLimitConstraint>(d.body.get(), j.link, j.lower, j.upper);
    d.world.addMultiBodyConstraint(limit.get());
    d.constraints.push_back(std::move(limit));
  }
  // PyBullet's idle joint motors (force 0) after the limits: they apply nothing, but the world
  // sorts its constraints (an unstable quicksort), so they decide the order the solver visits the
  // limits in, and with 5 iterations the order moves the result.
  for (const JointInfo& j : joints_) {
    auto motor = std::make_unique<btMultiBodyJointMotor>(d.body.get(), j.link, 0, 0.0, 0.0);
    d.world.addMultiBodyConstraint(motor.get());
    d.constraints.push_back(std::move(motor));
  }
}

void MultibodyWorld::set_joint_state(int j, double q, double qdot) {
  btMultiBody& mb = *dynamics_->body;
  mb.setJointPos(joints_.at(j).link, q);
  mb.setJointVel(joints_[j].link, qdot);
  mb.forwardKinematics(dynamics_->scratch_q, dynamics_->scratch_m);
  mb.updateCollisionObjectWorldTransforms(dynamics_->scratch_q, dynamics_->scratch_m);
}

void MultibodyWorld::set_base_transform(const btTransform& com_frame) {
  btMultiBody& mb = *dynamics_->body;
  mb.setBaseWorldTransform(com_frame);
  mb.setBaseVel(btVector3(0, 0, 0));
  mb.setBaseOmega(btVector3(0, 0, 0));
  mb.forwardKinematics(dynamics_->scratch_q, dynamics_->scratch_m);
  mb.updateCollisionObjectWorldTransforms(dynamics_->scratch_q, dynamics_->scratch_m);
}

void MultibodyWorld::before_substep(btDynamicsWorld* world, btScalar /*h*/) {
  auto* self = static_cast<MultibodyWorld*>(world->getWorldUserInfo());
  if (self->hook_) self->hook_(*self->dynamics_->body, self->substep_);
  ++self->substep_;
}

void MultibodyWorld::step(std::span<const double> joint_torques) {
  if (joint_torques.size() != joints_.size()) {
    throw std::invalid_argument(model_->source + ": step needs " + std::to_string(joints_.size()) +
                                " joint torques, got " + std::to_string(joint_torques.size()));
  }
  btMultiBody& mb = *dynamics_->body;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joint_torques[j] != 0.0) mb.addJointTorque(joints_[j].link, joint_torques[j]);
  }
  // Forces are cleared only after the last substep, so the torques act through all of them.
  const double dt = settings_.control_dt;
  substep_ = 0;
  dynamics_->world.stepSimulation(dt, settings_.substeps, dt / settings_.substeps);
  update_ground_contacts();
}

void MultibodyWorld::update_ground_contacts() {
  std::fill(ground_contact_.begin(), ground_contact_.end(), 0);
  btDispatcher* dispatcher = dynamics_->world.getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) continue;
    const auto* a = btMultiBodyLinkCollider::upcast(m->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(m->getBody1());
    // A robot collider against a static world object (never a collider of the robot).
    const btMultiBodyLinkCollider* robot = a ? a : b;
    if (robot == nullptr || (a && b)) continue;
    for (std::size_t body = 0; body < bodies_.size(); ++body) {
      if (bodies_[body].link == robot->m_link && body_shape_[body] != nullptr)
        ground_contact_[body] = 1;
    }
  }
}

double MultibodyWorld::joint_position(int j) const {
  return dynamics_->body->getJointPos(joints_.at(j).link);
}

double MultibodyWorld::joint_velocity(int j) const {
  return dynamics_->body->getJointVel(joints_.at(j).link);
}

btTransform MultibodyWorld::com_transform(int b) const {
  const btMultiBody& mb = *dynamics_->body;
  const int link = bodies_.at(b).link;
  if (link == -1) return mb.getBaseWorldTransform();
  return btTransform(mb.localFrameToWorld(link, btMatrix3x3::getIdentity()),
                     mb.localPosToWorld(link, btVector3(0, 0, 0)));
}

btVector3 MultibodyWorld::com_velocity(int b) const {
  const btMultiBody& mb = *dynamics_->body;
  const int link = bodies_.at(b).link;
  if (link == -1) return mb.getBaseVel();
  std::vector<btVector3> omega(mb.getNumLinks() + 1), vel(mb.getNumLinks() + 1);
  mb.compTreeLinkVelocities(omega.data(), vel.data());
  return mb.localDirToWorld(link, vel[link + 1]);
}

btVector3 MultibodyWorld::joint_pivot(int j) const {
  return dynamics_->body->localPosToWorld(joints_.at(j).link, joint_pivot_local_[j]);
}

btTransform MultibodyWorld::reported_com_transform(int b) const {
  const btMultiBody& mb = *dynamics_->body;
  const int link = bodies_.at(b).link;
  if (link == -1) return mb.getBaseWorldTransform();
  return mb.getLink(link).m_cachedWorldTransform;
}

btVector3 MultibodyWorld::reported_com_velocity(int b) const {
  const btMultiBody& mb = *dynamics_->body;
  const int link = bodies_.at(b).link;
  if (link == -1) return mb.getBaseVel();
  std::vector<btVector3> omega(mb.getNumLinks() + 1), vel(mb.getNumLinks() + 1);
  mb.compTreeLinkVelocities(omega.data(), vel.data());
  return mb.getLink(link).m_cachedWorldTransform.getBasis() * vel[link + 1];
}

btVector3 MultibodyWorld::reported_joint_pivot(int j) const {
  const btMultiBody& mb = *dynamics_->body;
  return mb.getLink(joints_.at(j).link).m_cachedWorldTransform * joint_pivot_local_[j];
}

btMultiBody* MultibodyWorld::multibody() const { return dynamics_->body.get(); }

btMultiBodyDynamicsWorld* MultibodyWorld::dynamics_world() const { return &dynamics_->world; }

}  // namespace aerl
