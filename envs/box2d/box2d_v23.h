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
/// - Revolute joint limit: 2.3 solves point and limit together (3x3 block, limit states);
///   2.4.1 solves lower and upper limits as separate one-sided, speculative constraints. Both
///   hold the limit; the impulses near a limit differ. Not reproducible without replacing the
///   joint (2.4.1 has no way to add one).
/// - Edge-polygon collision: 2.4.1 rewrote b2CollideEdgeAndPolygon (2.3's b2EPCollider is gone).
///   Gymnasium's edges have no ghost vertices, i.e. 2.4.1's two-sided edges (SetTwoSided), but
///   the contact manifolds of the two algorithms can differ, most at edge ends. Not reproducible.
/// - Damping: 2.3 scales velocities by 1 - h·c, 2.4.1 by 1 / (1 + h·c); every damping here is 0.
/// - Rounding-level differences: gravity enters the velocity as invMass·(mass·g) in 2.4.1 and as
///   g in 2.3; polygon centroids use the first vertex as reference in 2.4.1 and the origin in
///   2.3; the broad phase fattens moving AABBs by 4x the displacement in 2.4.1, 2x in 2.3
///   (b2_aabbMultiplier), which can change the order of contacts in the solver.

#include <box2d/box2d.h>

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

/// A fixture definition with 2.3's restitution threshold.
inline b2FixtureDef fixture_def_v23() {
  b2FixtureDef def;
  def.restitutionThreshold = kRestitutionThreshold;
  return def;
}

}  // namespace aerl::box2d
