#pragma once
/// @file The seed of an episode that follows another where the caller names none.

#include <cstdint>

namespace aerl {

/// The seed of the episode that follows one seeded `seed` where the caller names none (the Python
/// env's reset() without a seed, its vector env's autoreset): the first draw of an Rng seeded
/// `seed` on a stream of its own, so that the episodes after nearby seeds are unrelated. Under a
/// +1 rule the episodes after seed s + 1 would be those after s, one behind: runs or sub-envs
/// seeded s, s + 1, … would replay each other's.
std::uint64_t next_episode_seed(std::uint64_t seed);

}  // namespace aerl
