#pragma once
/// @file Hyperparameter presets: data/presets/<algo>.yml with defaults and per-env overrides.
///
/// A preset file has two top-level maps, as rl-baselines3-zoo's files do, and an optional base:
///   base: NAME                         NAME.yml beside it is applied first (e.g. the learner's)
///   defaults: {key: value, ...}       applied to every env
///   envs: {ENV_ID: {key: value, ...}}  applied after the defaults for that env
/// Keys are the config fields' names; an unknown key or a bad value is an error naming it.

#include <filesystem>
#include <string>

#include "algos/config_fields.h"

namespace aerl {

/// Applies the preset file's defaults, then its overrides for `env_id`, to `fields`.
/// Throws std::invalid_argument naming the file, the section and the key on any problem.
void apply_preset(const std::filesystem::path& file, const std::string& env_id, ConfigFields& fields);

}  // namespace aerl
