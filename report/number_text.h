#pragma once
/// @file Numbers as the tables and summaries print them: fixed decimals without a negative zero,
/// a mean with its spread only when there is one, counts with their noun's number, and cells
/// aligned by display width.

#include <cstddef>
#include <string>
#include <string_view>

namespace aerl {

/// `value` with `digits` decimals; a value that rounds to zero prints as "0.0", never "-0.0".
std::string fixed(double value, int digits = 1);

/// "mean ± std" with `digits` decimals, or the mean alone when there are fewer than 2 samples
/// (one seed has no spread to show).
std::string mean_spread(double mean, double std, std::size_t samples, int digits = 1);

/// `n` and its noun: "1 snapshot", "2 snapshots" (`plural` for an irregular one).
std::string count_of(long n, std::string_view singular, std::string_view plural = {});

/// `text` padded with spaces on the left to `width` characters as a terminal shows them (UTF-8
/// code points, so that "±" and "≥" count as one).
std::string right_aligned(std::string_view text, std::size_t width);

}  // namespace aerl
