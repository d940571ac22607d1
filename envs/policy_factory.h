#pragma once
/// @file Policies named on the command line.

#include <memory>
#include <string_view>

#include "core/policy.h"
#include "envs/registry.h"

namespace aerl {

/// The policy `name` for `entry`: "zero", "random", "heuristic" (the env's reference
/// controller) or the path of an Mlp checkpoint. Throws std::invalid_argument naming the
/// accepted values for anything else, a checkpoint file that does not exist, or one recorded for
/// another environment (unless `force`; `force_flag` is how the caller's user sets it, named in
/// that message); std::runtime_error for a bad checkpoint file.
std::unique_ptr<Policy> make_policy(std::string_view name, const EnvEntry& entry,
                                    bool force = false, std::string_view force_flag = "--force");

}  // namespace aerl
