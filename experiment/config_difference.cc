#include "experiment/config_difference.h"

namespace aerl {
namespace {

// Equal, numbers by their float32 value: a float field is recorded as its shortest decimal
// (0.001) now and as its exact double (0.0010000000474974513) by older builds.
bool same(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number() && (a.is_number_float() || b.is_number_float()))
    return static_cast<float>(a.get<double>()) == static_cast<float>(b.get<double>());
  return a == b;
}

}  // namespace

std::string first_difference(const nlohmann::json& theirs, const nlohmann::json& ours) {
  if (!theirs.is_object() || !ours.is_object()) {
    return same(theirs, ours) ? "" : theirs.dump() + " there, " + ours.dump() + " here";
  }
  for (const auto& [key, value] : ours.items()) {
    if (!theirs.contains(key)) return key + ": missing there, " + value.dump() + " here";
    if (!same(theirs[key], value))
      return key + ": " + theirs[key].dump() + " there, " + value.dump() + " here";
  }
  for (const auto& [key, value] : theirs.items()) {
    if (!ours.contains(key)) return key + ": " + value.dump() + " there, unknown here";
  }
  return "";
}

}  // namespace aerl
