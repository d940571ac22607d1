#pragma once
/// @file An environment spec as JSON, as `aerl envs --json` and `aerl describe --json` print it.

#include <nlohmann/json.hpp>

#include "core/env.h"

namespace aerl::cli {

/// id, engine, observation and action sizes, action bounds, time limit, reward threshold (null
/// when none) and the out-of-box action rule.
nlohmann::ordered_json spec_json(const EnvSpec& spec);

}  // namespace aerl::cli
