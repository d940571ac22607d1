#pragma once
/// @file The nearest of a set of names to one that is not among them, for "did you mean" in the
/// messages that refuse an unknown env id, algorithm, command or key.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aerl {

/// The candidate closest to `name` by edit distance (insertions, deletions, substitutions and
/// adjacent transpositions, case-insensitive), if it is close enough to be what was meant: at most
/// a third of the longer name's length edits away (at least 1, at most 3). Ties go to the earlier
/// candidate.
std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for the nearest_name() X, or "" when none is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace aerl
