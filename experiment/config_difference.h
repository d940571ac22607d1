#pragma once
/// @file How two recorded configurations differ, in one phrase for a refusal.

#include <nlohmann/json.hpp>
#include <string>

namespace aerl {

/// The first field whose value differs between `theirs` (recorded) and `ours` (wanted), as
/// "key: A there, B here" (a missing key is "missing there" or "unknown here"); for values that
/// are not objects, "A there, B here". Empty when they are equal; numbers are compared by their
/// float32 value (the precision of every float field, however it was recorded).
std::string first_difference(const nlohmann::json& theirs, const nlohmann::json& ours);

}  // namespace aerl
