#include "envs/bullet/fluid_drag.h"

#include <cmath>
#include <numbers>

namespace aerl {

btVector3 inertia_box(const btVector3& principal_inertia, double mass) {
  btVector3 box(0, 0, 0);
  if (!(mass > 0.0)) return box;
  for (int i = 0; i < 3; ++i) {
    const double s =
        principal_inertia[(i + 1) % 3] + principal_inertia[(i + 2) % 3] - principal_inertia[i];
    box[i] = s > 0.0 ? std::sqrt(6.0 * s / mass) : 0.0;
  }
  return box;
}

Wrench inertia_box_drag(const btVector3& box, const btVector3& v, const btVector3& w,
                        const FluidMedium& medium) {
  const double pi = std::numbers::pi;
  const double beta = medium.viscosity, rho = medium.density;
  const double d = (box.x() + box.y() + box.z()) / 3.0;
  Wrench out;
  out.force = -3.0 * pi * beta * d * v;
  out.torque = -pi * beta * d * d * d * w;
  for (int i = 0; i < 3; ++i) {
    const double bj = box[(i + 1) % 3], bk = box[(i + 2) % 3];
    out.force[i] -= 0.5 * rho * bj * bk * std::abs(v[i]) * v[i];
    out.torque[i] -=
        rho * box[i] * (std::pow(bj, 4) + std::pow(bk, 4)) * std::abs(w[i]) * w[i] / 64.0;
  }
  return out;
}

FluidDrag::FluidDrag(const MultibodyWorld& world, FluidMedium medium) : medium_(medium) {
  for (const BodyInfo& b : world.bodies()) {
    links_.push_back(b.link);
    boxes_.push_back(inertia_box(b.inertia, b.mass));
  }
  applied_.resize(links_.size());
}

void FluidDrag::apply(btMultiBody& body, int substep) {
  if (substep == 0) applied_.assign(applied_.size(), Wrench{});  // forces were cleared
  omega_.resize(body.getNumLinks() + 1);
  vel_.resize(body.getNumLinks() + 1);
  body.compTreeLinkVelocities(omega_.data(), vel_.data());
  for (std::size_t b = 0; b < links_.size(); ++b) {
    if (boxes_[b].isZero()) continue;
    const int link = links_[b];
    const Wrench local = inertia_box_drag(boxes_[b], vel_[link + 1], omega_[link + 1], medium_);
    // World frame, then only the change since the last substep (forces accumulate in Bullet).
    Wrench world;
    if (link == -1) {
      const btMatrix3x3 r = body.getBaseWorldTransform().getBasis();
      world = {r * local.force, r * local.torque};
      body.addBaseForce(world.force - applied_[b].force);
      body.addBaseTorque(world.torque - applied_[b].torque);
    } else {
      world = {body.localDirToWorld(link, local.force), body.localDirToWorld(link, local.torque)};
      body.addLinkForce(link, world.force - applied_[b].force);
      body.addLinkTorque(link, world.torque - applied_[b].torque);
    }
    applied_[b] = world;
  }
}

}  // namespace aerl
