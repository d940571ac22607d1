#pragma once
/// @file Vectors aligned as Eigen's packets are.

#include <Eigen/Core>
#include <vector>

namespace aerl {

/// A std::vector whose data starts on Eigen's largest packet alignment (64 bytes with AVX-512).
/// Eigen splits an array it maps into an unaligned head and aligned packets, so with malloc's
/// 16-byte alignment an -march=native build would sum in an order that depends on where the heap
/// put the buffer, and the same seed could give another run.
template <class T>
using AlignedVector = std::vector<T, Eigen::aligned_allocator<T>>;

}  // namespace aerl
