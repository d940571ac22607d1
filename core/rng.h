#pragma once
/// @file Seeded random streams: every env, individual and learner owns one.

#include <cstdint>

#include "core/state_io.h"

namespace aerl {

/// xoshiro256** generator seeded through SplitMix64 from a (seed, stream) pair.
///
/// The distributions are written here rather than taken from <random>, whose
/// distributions differ between standard libraries: the same seed gives the same
/// numbers with every compiler and on every machine.
class Rng {
 public:
  /// A generator for stream `stream` of run seed `seed`; distinct streams are independent.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  /// The next 64 random bits.
  std::uint64_t next_u64();
  /// Uniform on [0, 1) with 53 random bits.
  double uniform();
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal N(0, 1) (Marsaglia's polar method; the second value of each pair is kept).
  double normal();

  /// Writes the generator's whole state.
  void save(StateWriter& out) const;
  /// Reads a state save() wrote: the generator then goes on as the saved one would.
  void load(StateReader& in);

 private:
  std::uint64_t s_[4];
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace aerl
