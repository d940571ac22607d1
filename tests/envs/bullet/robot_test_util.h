#pragma once
// Helpers shared by the robot tests: capsule masses by hand, their tolerance, and zero-action
// episodes.

#include <cmath>
#include <numbers>
#include <vector>

#include "core/env.h"

namespace aerl::test {

/// 1000 kg/m³ × (sphere of radius r + cylinder of radius r and length `length`).
inline double capsule_mass(double r, double length) {
  return 1000.0 * std::numbers::pi * r * r * (4.0 / 3.0 * r + length);
}

/// Tolerance for `value` against a figure computed by hand in double from a model's numbers,
/// which the loader reads in single precision as PyBullet does: 1e-6 relative.
inline double single_precision(double value) { return 1e-6 * std::abs(value); }

/// Steps `env` from `seed` with the zero action until the episode ends; returns its length and
/// whether it terminated.
inline std::pair<int, StepResult> zero_action_episode(Env& env, std::uint64_t seed) {
  std::vector<float> obs(env.spec().observation_space.size()),
      action(env.spec().action_space.size(), 0.0f);
  env.reset(seed, obs);
  StepResult r;
  int t = 0;
  do {
    r = env.step(action, obs);
    ++t;
  } while (!r.terminated && !r.truncated);
  return {t, r};
}

}  // namespace aerl::test
