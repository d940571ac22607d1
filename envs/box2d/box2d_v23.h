#pragma once
/// @file What Gymnasium's Box2D 2.3 (pybox2d 2.3.10) does that Debian's Box2D 2.4.1 does
/// differently, and how the Box2D tasks make 2.4.1 behave like 2.3.
///
/// Checked against both libraries' sources:
/// - Restitution threshold: 2.3 has one global b2_velocityThreshold of 1 m/s; 2.4.1 has a
///   per-fixture restitutionThreshold. Every fixture here sets kRestitutionThreshold (1 m/s).
///   (Every restitution in these tasks is 0, so the threshold never acts; it is set anyway.)
/// - Sleep tolerances and time, polygon radius, slops, correction limits, maximum translation and
///   rotation per step, Baumgarte factors: same values in both; the static_asserts below lock that.
/// - Iteration semantics: World::Step(dt, 180, 60) means the same in both (velocity iterations,
///   then position iterations that stop early once the joints and contacts are solved).
/// - b2_maxPolygonVertices is 16 in pybox2d and 8 in 2.4.1; the largest polygon here has 6.
/// - Waking an awake body: 2.3's SetAwake(true) only wakes a sleeping body; 2.4.1's also resets
///   the sleep timer of an awake one. 2.4.1 calls it when a contact starts or stops touching and
///   at TOI events, so a body whose contacts flicker while at rest takes longer to fall asleep
///   than in 2.3. Not reproducible through the public API; it only delays LunarLander's
///   rest detection while a leg contact flickers.
/// - Revolute motor setters: 2.3's SetMotorSpeed/SetMaxMotorTorque always wake both bodies;
///   2.4.1's wake (and reset the sleep timers) only when the value changes. BipedalWalker sets its
///   motors every step, so wake_like_v23() wakes a sleeping body first, as 2.3 did: a walker
///   held by a constant command no longer sleeps for ever. What remains: a changed command also
///   restarts the sleep timers (velocities below 0.01 m/s that 2.3 would zero when it sleeps).
/// - Revolute joint limit: 2.3 decides at the start of each step whether a limit is active (the
///   joint at or beyond it) and only then solves it, together with the point constraint (3x3
///   block), keeping its impulse for warm starting while the joint stays at that limit; 2.4.1
///   solves both limits of every limited joint every step as one-sided speculative constraints
///   (a joint moving fast towards a limit is stopped there within the step) and warm-starts them
///   always. limit_like_v23() reproduces 2.3's choice by enabling a joint's limit only for the
///   steps 2.3 would solve it (which also drops its impulses whenever 2.3 would). What remains:
///   the sequential instead of the block solve of an active limit, the speculative other limit
///   (it acts only at an angular speed of range/dt, > 20 rad/s here) and the sleep timers that
///   EnableLimit restarts when it toggles a limit.
/// - Contact order: 2.3's broad phase sorts the pairs it finds by proxy id before creating their
///   contacts; 2.4.1 creates them in the order its tree queries find them. The order of creation
///   is the order in which the solver visits contacts, which decides how redundant contacts share
///   a load: a BipedalWalker foot on a terrain vertex touches two edges, and with 2.4.1's order
///   the walker's observation differs from 2.3's by 0.04 to 0.3 after one step. ContactOrderV23 re-creates the contacts
///   of each step in 2.3's order once the step is done (their manifolds and touching states
///   kept), so the next steps solve them in 2.3's order. What remains: the step that creates them
///   (its time-of-impact pass) still sees 2.4.1's order, and the pairs of one step form one batch
///   (2.3 sorts the pairs found by each time-of-impact event apart).
/// - Edge-polygon collision: 2.4.1 rewrote b2CollideEdgeAndPolygon (2.3's b2EPCollider is gone).
///   Gymnasium's edges have no ghost vertices, i.e. 2.4.1's two-sided edges (SetTwoSided), but
///   the contact manifolds of the two algorithms can differ, most at edge ends. Not reproducible.
/// - Damping: 2.3 scales velocities by 1 - h·c, 2.4.1 by 1 / (1 + h·c); every damping here is 0.
/// - Rounding-level differences: gravity enters the velocity as invMass·(mass·g) in 2.4.1 and as
///   g in 2.3; polygon centroids use the first vertex as reference in 2.4.1 and the origin in
///   2.3; the broad phase fattens moving AABBs by 4x the displacement in 2.4.1, 2x in 2.3
///   (b2_aabbMultiplier), which can change the order of contacts in the solver.

#include <box2d/box2d.h>

#include <vector>

namespace aerl::box2d {

/// 2.3's b2_velocityThreshold: relative speed below which a contact is inelastic (m/s).
inline constexpr float kRestitutionThreshold = 1.0f;

// The settings that 2.3 and 2.4.1 share, as in pybox2d's b2Settings.h.
static_assert(b2_linearSlop == 0.005f);
static_assert(b2_angularSlop == 2.0f / 180.0f * b2_pi);
static_assert(b2_polygonRadius == 2.0f * 0.005f);
static_assert(b2_timeToSleep == 0.5f);
static_assert(b2_linearSleepTolerance == 0.01f);
static_assert(b2_angularSleepTolerance == 2.0f / 180.0f * b2_pi);
static_assert(b2_maxLinearCorrection == 0.2f);
static_assert(b2_maxAngularCorrection == 8.0f / 180.0f * b2_pi);
static_assert(b2_maxTranslation == 2.0f);
static_assert(b2_maxRotation == 0.5f * b2_pi);
static_assert(b2_baumgarte == 0.2f && b2_toiBaumgarte == 0.75f);
static_assert(b2_maxSubSteps == 8 && b2_maxTOIContacts == 32);
static_assert(b2_maxPolygonVertices >= 6);

/// 2.3's SetAwake(true): wakes `body` if it sleeps, leaves an awake body's sleep timer alone.
inline void wake_like_v23(b2Body& body) {
  if (!body.IsAwake()) body.SetAwake(true);
}

/// 2.3's revolute limit: enables `joint`'s limit for the coming step only when 2.3 would solve
/// it, i.e. when the joint is at or beyond a limit (or the limits are equal); toggling also drops
/// the limit impulses, as 2.3 does when a limit becomes active or inactive. Left alone while
/// both bodies sleep (2.3 does not solve a sleeping island, and toggling would wake it).
void limit_like_v23(b2RevoluteJoint& joint);

/// 2.3's order of contact creation for one world. Installed as its contact filter (with Box2D's
/// default rule), it notes the contacts b2World::Step creates; step() then destroys and re-creates
/// them in 2.3's order (by proxy id), each with the manifold and touching state it had, without
/// contact callbacks. Not copyable; must outlive the world it is attached to.
class ContactOrderV23 final : public b2ContactFilter {
 public:
  /// Not attached yet: attach() installs it in a world.
  ContactOrderV23() = default;
  ContactOrderV23(const ContactOrderV23&) = delete;
  ContactOrderV23& operator=(const ContactOrderV23&) = delete;

  /// Takes over `world`'s contact filter, and creates in 2.3's order the contacts of the bodies
  /// already built (2.3 creates those at the start of the first step).
  void attach(b2World& world);
  /// b2World::Step(dt, velocity_iterations, position_iterations), then the contacts it created
  /// re-created in 2.3's order.
  void step(float dt, int velocity_iterations, int position_iterations);
  /// Box2D's default rule; notes each new pair it lets through (while re-creating, it lets only
  /// the pair being re-created through).
  bool ShouldCollide(b2Fixture* fixture_a, b2Fixture* fixture_b) override;

 private:
  struct Pair {
    int32 low, high;  // the two proxy ids, low < high: 2.3's sort key
    b2Fixture* a;
    b2Fixture* b;
  };
  void reorder_created();

  b2World* world_ = nullptr;
  std::vector<Pair> created_;       // new pairs, in 2.4.1's order of creation
  const Pair* recreating_ = nullptr;  // the pair being re-created, while reorder_created() runs
};

/// A fixture definition with 2.3's restitution threshold.
inline b2FixtureDef fixture_def_v23() {
  b2FixtureDef def;
  def.restitutionThreshold = kRestitutionThreshold;
  return def;
}

}  // namespace aerl::box2d
