#pragma once
/// @file The one table of environment ids and their factories.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/env.h"
#include "core/policy.h"

namespace aerl {

class RobotEnv;  // envs/bullet/robot_env.h

/// One registered environment.
struct EnvEntry {
  std::string id;                                    ///< Registry id.
  std::shared_ptr<const EnvSpec> (*spec)();          ///< Its spec, without building the env.
  std::unique_ptr<Env> (*make)();                    ///< Builds a fresh instance.
  std::unique_ptr<Policy> (*heuristic)() = nullptr;  ///< Its reference controller, if it has one.
  /// For a Bullet robot: builds a fresh instance as a RobotEnv (its world, joints and gears).
  std::unique_ptr<RobotEnv> (*make_robot)() = nullptr;
};

/// Every registered environment, in the order `aerl envs` lists them.
std::span<const EnvEntry> env_entries();

/// The entry of `id`; throws std::invalid_argument naming the known ids when there is none.
const EnvEntry& find_env(std::string_view id);

/// The spec of `id`, or null when no environment of that id is registered (a run made by an
/// older build may name one).
std::shared_ptr<const EnvSpec> registered_spec(std::string_view id);

/// A fresh instance of environment `id`; throws std::invalid_argument for an unknown id.
std::unique_ptr<Env> make_env(std::string_view id);

/// The reference controller of `id`; throws std::invalid_argument when the env has none.
std::unique_ptr<Policy> make_heuristic(std::string_view id);

}  // namespace aerl
