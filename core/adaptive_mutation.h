#pragma once
/// @file AERL's adaptive mutation operator (Algorithm 1 of the paper).

#include <span>

#include "core/rng.h"

namespace aerl {

/// The mutation strength σ with its bounds: u, the value of σ at the last decrease, and l, the
/// value at the last increase (Algorithm 1's u and l).
struct MutationStrength {
  double sigma = 0.1;  ///< Current σ.
  double upper = 1.0;  ///< u.
  double lower = 0.0;  ///< l.
};

/// Algorithm 1, lines 1–12: raises σ when `increase`, lowers it otherwise.
///   increase: l = σ; σ = (σ + u)/2 if σ ≤ 0.99·u, else 2σ.
///   decrease: u = σ; σ = (σ + l)/2 if 0.99·σ > l, else σ/2.
void update_strength(MutationStrength& s, bool increase);

/// Algorithm 1, line 15: child ← elite + σ·x, x ~ N(0, I), over the whole flat parameter buffer.
/// `child` and `elite` have the same size and may not overlap.
void mutate_gaussian(std::span<const float> elite, std::span<float> child, double sigma, Rng& rng);

}  // namespace aerl
