#include "algos/presets.h"

#include <stdexcept>

namespace aerl {
namespace {

void apply_section(const YAML::Node& section, const std::string& where, ConfigFields& fields) {
  if (!section) return;
  if (!section.IsMap()) throw std::invalid_argument(where + " must be a map of key: value");
  for (const auto& item : section) {
    const std::string key = item.first.as<std::string>();
    set_config_field(fields, key, item.second, where + " (line " + std::to_string(item.first.Mark().line + 1) + ")");
  }
}

}  // namespace

void apply_preset(const std::filesystem::path& file, const std::string& env_id, ConfigFields& fields) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw std::invalid_argument("preset file '" + name + "' not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(name);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("preset file '" + name + "' line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw std::invalid_argument("preset file '" + name + "' must be a map with defaults and envs");
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (key != "base" && key != "defaults" && key != "envs") {
      throw std::invalid_argument("preset file '" + name + "': unknown section '" + key + "'; expected base, defaults, envs");
    }
  }
  if (const YAML::Node base = root["base"]) {
    const auto base_file = file.parent_path() / (base.as<std::string>() + ".yml");
    if (std::filesystem::equivalent(base_file, file)) throw std::invalid_argument("preset file '" + name + "' names itself as base");
    apply_preset(base_file, env_id, fields);
  }
  apply_section(root["defaults"], name + ": defaults", fields);
  const YAML::Node envs = root["envs"];
  if (envs && !envs.IsMap()) throw std::invalid_argument("preset file '" + name + "': envs must be a map of env ids");
  if (envs && envs[env_id]) apply_section(envs[env_id], name + ": envs." + env_id, fields);
}

}  // namespace aerl
