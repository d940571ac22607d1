#pragma once
/// @file Continuous spaces (Gymnasium's Box) for observations and actions.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace aerl {

/// A box in R^n: element i lies in [low[i], high[i]]; infinite bounds are allowed.
struct Box {
  std::vector<float> low;   ///< Lower bound per element.
  std::vector<float> high;  ///< Upper bound per element.

  /// Number of elements.
  [[nodiscard]] std::size_t size() const { return low.size(); }
  /// True when every element of `x` lies inside the box (and `x` has the right size).
  [[nodiscard]] bool contains(std::span<const float> x) const;
  /// A box of `n` elements all bounded by [lo, hi].
  static Box uniform(std::size_t n, float lo, float hi);
  /// "[lo, hi]^n" when all bounds agree, else the per-element bounds; for messages and tables.
  [[nodiscard]] std::string describe() const;
};

/// Maps y ∈ [-1, 1] onto [low, high] element-wise, in place (a normalised action onto its box).
void scale_to_box(const Box& box, std::span<float> y);

}  // namespace aerl
