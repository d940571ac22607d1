#include "algos/presets.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

namespace aerl {
namespace {

namespace fs = std::filesystem;

// Larger files are taken for a mistake, not a preset (and would only slow the YAML parser).
constexpr std::uintmax_t kMaxPresetBytes = 1 << 20;

std::string line_of(const YAML::Node& node) { return std::to_string(node.Mark().line + 1); }

// Throws naming both lines when the map `section` (`where` in messages) holds a key twice:
// yaml-cpp keeps both, and the later would silently win.
void refuse_duplicate_keys(const YAML::Node& section, const std::string& where) {
  std::vector<std::pair<std::string, YAML::Node>> seen;
  for (const auto& item : section) {
    const std::string key = item.first.Scalar();
    const auto same =
        std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == key; });
    if (same != seen.end()) {
      throw std::invalid_argument(where + ": key '" + key + "' appears twice (lines " +
                                  line_of(same->second) + " and " + line_of(item.first) + ")");
    }
    seen.emplace_back(key, item.first);
  }
}

void apply_section(const YAML::Node& section, const std::string& where, ConfigFields& fields) {
  if (!section) return;
  if (!section.IsMap()) throw std::invalid_argument(where + " must be a map of key: value");
  refuse_duplicate_keys(section, where);
  for (const auto& item : section) {
    if (!item.first.IsScalar())
      throw std::invalid_argument(where + " (line " + line_of(item.first) +
                                  "): a key must be a name");
    const std::string key = item.first.Scalar();
    set_config_field(fields, key, item.second, where + " (line " + line_of(item.first) + ")");
  }
}

// Whether `base` names a preset beside its file: a short name, no path.
bool is_preset_name(const YAML::Node& base) {
  if (!base.IsScalar()) return false;
  const std::string& text = base.Scalar();
  const auto allowed = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  };
  return !text.empty() && text.size() <= 64 && text[0] != '.' &&
         std::all_of(text.begin(), text.end(), allowed);
}

YAML::Node load(const fs::path& file) {
  const std::string name = file.string();
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    throw std::invalid_argument("preset file '" + name + "' not found");
  if (fs::file_size(file) > kMaxPresetBytes) {
    throw std::invalid_argument("preset file '" + name + "' is " +
                                std::to_string(fs::file_size(file)) + " bytes, more than the " +
                                std::to_string(kMaxPresetBytes) + " a preset may have");
  }
  try {
    return YAML::LoadFile(name);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("preset file '" + name + "' line " +
                                std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

// apply_preset() for a file reached through the `base` chain `chain` (the files that named it).
void apply_chain(const fs::path& file, const std::string& env_id,
                 const std::vector<std::string>& env_ids, ConfigFields& fields,
                 std::vector<fs::path>& chain) {
  const std::string name = file.string();
  const YAML::Node root = load(file);
  if (!root.IsMap())
    throw std::invalid_argument("preset file '" + name + "' must be a map with defaults and envs");
  refuse_duplicate_keys(root, "preset file '" + name + "'");
  for (const auto& item : root) {
    const std::string key = item.first.Scalar();
    if (key != "base" && key != "defaults" && key != "envs") {
      throw std::invalid_argument("preset file '" + name + "' line " + line_of(item.first) +
                                  ": unknown section '" + key + "'; expected base, defaults, envs");
    }
  }
  if (const YAML::Node base = root["base"]) {
    if (!is_preset_name(base))
      throw std::invalid_argument(
          "preset file '" + name + "' line " + line_of(base) +
          ": base must be a preset name (up to 64 letters, digits, '-', '_' or '.')");
    const fs::path base_file = file.parent_path() / (base.Scalar() + ".yml");
    chain.push_back(file);
    for (const fs::path& earlier : chain) {
      std::error_code error;
      if (fs::equivalent(base_file, earlier, error)) {
        throw std::invalid_argument("preset file '" + name + "' line " + line_of(base) +
                                    ": base '" + base.Scalar() + "' leads back to '" +
                                    earlier.string() + "'");
      }
    }
    apply_chain(base_file, env_id, env_ids, fields, chain);
  }
  apply_section(root["defaults"], name + ": defaults", fields);
  const YAML::Node envs = root["envs"];
  if (!envs) return;
  if (!envs.IsMap())
    throw std::invalid_argument("preset file '" + name + "': envs must be a map of env ids");
  refuse_duplicate_keys(envs, name + ": envs");
  for (const auto& item : envs) {
    const std::string id = item.first.Scalar();
    if (std::find(env_ids.begin(), env_ids.end(), id) == env_ids.end()) {
      std::string known;
      for (const std::string& k : env_ids) known += (known.empty() ? "" : ", ") + k;
      throw std::invalid_argument("preset file '" + name + "' line " + line_of(item.first) + ": '" +
                                  id + "' under envs is no env id; known ids: " + known);
    }
    if (id == env_id) apply_section(item.second, name + ": envs." + env_id, fields);
  }
}

}  // namespace

void apply_preset(const fs::path& file, const std::string& env_id,
                  const std::vector<std::string>& env_ids, ConfigFields& fields) {
  std::vector<fs::path> chain;
  apply_chain(file, env_id, env_ids, fields, chain);
}

}  // namespace aerl
