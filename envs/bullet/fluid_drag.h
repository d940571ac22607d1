#pragma once
/// @file MuJoCo's inertia-box fluid model: viscous and quadratic drag on every body of a
/// multibody moving through a still medium, from each body's mass and principal inertias.

#include <LinearMath/btVector3.h>

#include <vector>

#include "envs/bullet/multibody_world.h"

namespace aerl {

/// A still fluid.
struct FluidMedium {
  double density = 0.0;    ///< ρ (kg/m³), scales the quadratic drag.
  double viscosity = 0.0;  ///< β (Pa·s), scales the viscous drag.
};

/// A force and a torque (in one frame).
struct Wrench {
  btVector3 force{0, 0, 0};   ///< Force (N).
  btVector3 torque{0, 0, 0};  ///< Torque (N·m).
};

/// Sides of the uniform box with the given principal inertias and mass:
/// b_i = √(6·(I_j + I_k - I_i)/M) (0 where that is not positive).
btVector3 inertia_box(const btVector3& principal_inertia, double mass);

/// The fluid's wrench on a body whose inertia box has sides `box`, moving with COM velocity `v`
/// and angular velocity `w`, all in the box's (principal) frame:
///   viscous   f = -3πβd·v,  τ = -πβd³·ω,  d = (b_x + b_y + b_z)/3;
///   quadratic f_i = -½ρ·b_j·b_k·|v_i|·v_i,  τ_i = -ρ·b_i·(b_j⁴ + b_k⁴)·|ω_i|·ω_i / 64.
Wrench inertia_box_drag(const btVector3& box, const btVector3& v, const btVector3& w,
                        const FluidMedium& medium);

/// Applies inertia_box_drag to every body of a MultibodyWorld with mass, at its COM, recomputed
/// before every substep (install it with MultibodyWorld::set_substep_hook). The COM frames of the
/// world's bodies are their principal frames (the loader's inertias are diagonal in them).
class FluidDrag {
 public:
  /// The drag of `medium` on the bodies of `world`.
  FluidDrag(const MultibodyWorld& world, FluidMedium medium);

  /// Adds this substep's drag to `body` (the forces of earlier substeps of the same control step
  /// are still applied: the difference is added).
  void apply(btMultiBody& body, int substep);

  /// The inertia box of each body of the world (zero for massless ones).
  [[nodiscard]] const std::vector<btVector3>& boxes() const { return boxes_; }

 private:
  FluidMedium medium_;
  std::vector<int> links_;              // per body: its btMultiBody link (-1: base)
  std::vector<btVector3> boxes_;        // per body
  std::vector<Wrench> applied_;         // per body, world frame, added since the control step began
  std::vector<btVector3> omega_, vel_;  // scratch: link velocities in their own frames
};

}  // namespace aerl
