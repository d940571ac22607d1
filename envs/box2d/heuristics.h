#pragma once
/// @file The reference controllers Gymnasium ships with its Box2D tasks, ported from their
/// definitions (lunar_lander.py's heuristic, bipedal_walker.py's BipedalWalkerHeuristics).

#include "core/policy.h"

namespace aerl {

/// Gymnasium's LunarLander heuristic in its continuous form: a PD controller that points the
/// lander towards the pad and keeps a hover height proportional to the horizontal offset;
/// once a leg touches, it only brakes the descent. Stateless.
class LunarLanderHeuristic final : public Policy {
 public:
  void act(std::span<const float> observation, std::span<float> action) override;
};

/// Gymnasium's BipedalWalker heuristic: a three-phase gait (stand on one leg, put the other
/// down, push off), PD targets per joint, plus hull-angle and vertical-speed damping.
/// Its phase and leg roles restart at every reset (Gymnasium's persist across episodes).
class BipedalWalkerHeuristic final : public Policy {
 public:
  void reset(std::uint64_t episode_seed) override;
  void act(std::span<const float> observation, std::span<float> action) override;

 private:
  enum class Phase { stay_on_one_leg, put_other_down, push_off };
  static constexpr double kSpeed = 0.29;  // faster and it falls forward
  static constexpr double kSupportKneeAngle = 0.1;

  Phase phase_ = Phase::stay_on_one_leg;
  int moving_leg_ = 0;
  int supporting_leg_ = 1;
  double supporting_knee_angle_ = kSupportKneeAngle;
};

}  // namespace aerl
