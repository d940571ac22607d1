#include "core/episode_seed.h"

#include "core/rng.h"

namespace aerl {

namespace {
// A stream no other use of Rng takes.
constexpr std::uint64_t kEpisodeSeedStream = 0x6570697365656473ULL;  // "episeeds"
}  // namespace

std::uint64_t next_episode_seed(std::uint64_t seed) {
  return Rng(seed, kEpisodeSeedStream).next_u64();
}

}  // namespace aerl
