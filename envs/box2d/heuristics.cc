#include "envs/box2d/heuristics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace aerl {

void LunarLanderHeuristic::act(std::span<const float> s, std::span<float> action) {
  // The angle should point towards the centre, at most 0.4 rad (22 degrees).
  const double angle_targ = std::clamp(s[0] * 0.5 + s[2] * 1.0, -0.4, 0.4);
  const double hover_targ = 0.55 * std::abs(s[0]);
  double angle_todo = (angle_targ - s[4]) * 0.5 - s[5] * 1.0;
  double hover_todo = (hover_targ - s[1]) * 0.5 - s[3] * 0.5;
  // After touchdown only the fall speed matters.
  if (s[6] != 0.0f || s[7] != 0.0f) {
    angle_todo = 0.0;
    hover_todo = -s[3] * 0.5;
  }
  action[0] = static_cast<float>(std::clamp(hover_todo * 20.0 - 1.0, -1.0, 1.0));
  action[1] = static_cast<float>(std::clamp(-angle_todo * 20.0, -1.0, 1.0));
}

void BipedalWalkerHeuristic::reset(std::uint64_t /*episode_seed*/) {
  phase_ = Phase::stay_on_one_leg;
  moving_leg_ = 0;
  supporting_leg_ = 1;
  supporting_knee_angle_ = kSupportKneeAngle;
}

void BipedalWalkerHeuristic::act(std::span<const float> s, std::span<float> action) {
  const int moving_base = 4 + 5 * moving_leg_;
  const int supporting_base = 4 + 5 * supporting_leg_;
  // Targets per leg; hip in [-0.8, 1.1], knee in [-0.6, 0.9].
  std::array<std::optional<double>, 2> hip_targ, knee_targ;

  if (phase_ == Phase::stay_on_one_leg) {
    hip_targ[moving_leg_] = 1.1;
    knee_targ[moving_leg_] = -0.6;
    supporting_knee_angle_ += 0.03;
    if (s[2] > kSpeed) supporting_knee_angle_ += 0.03;
    supporting_knee_angle_ = std::min(supporting_knee_angle_, kSupportKneeAngle);
    knee_targ[supporting_leg_] = supporting_knee_angle_;
    if (s[supporting_base + 0] < 0.10) phase_ = Phase::put_other_down;  // support leg is behind
  }
  if (phase_ == Phase::put_other_down) {
    hip_targ[moving_leg_] = 0.1;
    knee_targ[moving_leg_] = kSupportKneeAngle;
    knee_targ[supporting_leg_] = supporting_knee_angle_;
    if (s[moving_base + 4] != 0.0f) {
      phase_ = Phase::push_off;
      supporting_knee_angle_ = std::min(static_cast<double>(s[moving_base + 2]), kSupportKneeAngle);
    }
  }
  if (phase_ == Phase::push_off) {
    knee_targ[moving_leg_] = supporting_knee_angle_;
    knee_targ[supporting_leg_] = 1.0;
    if (s[supporting_base + 2] > 0.88 || s[2] > 1.2 * kSpeed) {
      phase_ = Phase::stay_on_one_leg;
      moving_leg_ = 1 - moving_leg_;
      supporting_leg_ = 1 - moving_leg_;
    }
  }

  // Python's `if target:` skips a target of exactly 0 as well as a missing one.
  const auto set = [](const std::optional<double>& t) { return t.has_value() && *t != 0.0; };
  std::array<double, 2> hip_todo{}, knee_todo{};
  if (set(hip_targ[0])) hip_todo[0] = 0.9 * (*hip_targ[0] - s[4]) - 0.25 * s[5];
  if (set(hip_targ[1])) hip_todo[1] = 0.9 * (*hip_targ[1] - s[9]) - 0.25 * s[10];
  if (set(knee_targ[0])) knee_todo[0] = 4.0 * (*knee_targ[0] - s[6]) - 0.25 * s[7];
  if (set(knee_targ[1])) knee_todo[1] = 4.0 * (*knee_targ[1] - s[11]) - 0.25 * s[12];

  // PD on the hull angle to keep the head straight; vertical speed damps oscillations.
  for (int leg = 0; leg < 2; ++leg) {
    hip_todo[leg] -= 0.9 * (0.0 - s[0]) - 1.5 * s[1];
    knee_todo[leg] -= 15.0 * s[3];
  }
  const std::array<double, 4> a = {hip_todo[0], knee_todo[0], hip_todo[1], knee_todo[1]};
  for (int i = 0; i < 4; ++i) action[i] = static_cast<float>(std::clamp(0.5 * a[i], -1.0, 1.0));
}

}  // namespace aerl
