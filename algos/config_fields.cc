#include "algos/config_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/nearest_name.h"

namespace aerl {

std::vector<bool> LayerNormChoice::flags(std::size_t hidden_layers) const {
  if (const bool* all = std::get_if<bool>(&value)) return std::vector<bool>(hidden_layers, *all);
  const std::vector<bool>& list = std::get<std::vector<bool>>(value);
  std::vector<bool> out(hidden_layers);
  for (std::size_t l = 0; l < hidden_layers; ++l) out[l] = list[std::min(l, list.size() - 1)];
  return out;
}

ConfigField config_field(std::string name, LayerNormChoice& ref) {
  return ConfigField{
      name,
      [name, &ref](const YAML::Node& node) {
        try {
          if (node.IsSequence() && node.size() > 0)
            ref.value = node.as<std::vector<bool>>();
          else
            ref.value = node.as<bool>();
        } catch (const YAML::Exception&) {
          throw std::invalid_argument("bad value '" + YAML::Dump(node) + "' for '" + name +
                                      "': expected true, false or a list of them "
                                      "(from the first hidden layer on)");
        }
      },
      [&ref] {
        return std::visit([](const auto& v) { return nlohmann::ordered_json(v); }, ref.value);
      }};
}

ConfigFields concat(ConfigFields first, ConfigFields second) {
  for (ConfigField& f : second) first.push_back(std::move(f));
  return first;
}

void set_config_field(ConfigFields& fields, const std::string& key, const YAML::Node& value,
                      const std::string& where) {
  for (ConfigField& field : fields) {
    if (field.name == key) {
      try {
        field.set(value);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(where + ": " + e.what());
      }
      return;
    }
  }
  std::string known;
  std::vector<std::string> names;
  for (const ConfigField& field : fields) {
    known += (known.empty() ? "" : ", ") + field.name;
    names.push_back(field.name);
  }
  std::string hint = did_you_mean(key, names);
  // Other libraries' one learning rate: the learners here have one per network.
  if (hint.empty() && key == "learning_rate") {
    std::string rates;
    for (const std::string& name : names) {
      if (name.ends_with("_lr")) rates += (rates.empty() ? "" : ", ") + name;
    }
    if (!rates.empty()) hint = " (this algorithm has a learning rate per network: " + rates + ")";
  }
  throw std::invalid_argument(where + ": unknown key '" + key + "'" + hint +
                              "; known keys: " + known);
}

void apply_override(ConfigFields& fields, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--set expects key=value, got '" + assignment + "'");
  }
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("--set " + key + ": cannot read value '" + text + "'");
  }
  set_config_field(fields, key, value, "--set " + key);
}

double shortest_double(float value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::strtod(std::string(text, end).c_str(), nullptr);
}

void require_field(bool ok, const char* field, double value, const char* expected) {
  if (ok && std::isfinite(value)) return;
  std::ostringstream message;
  message << field << " is " << value << ", expected "
          << (std::isfinite(value) ? "" : "a finite value ") << expected;
  throw std::invalid_argument(message.str());
}

nlohmann::ordered_json to_json(const ConfigFields& fields) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const ConfigField& field : fields) j[field.name] = field.get();
  return j;
}

}  // namespace aerl
