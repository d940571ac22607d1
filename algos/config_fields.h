#pragma once
/// @file Named config fields: how presets and `--set key=value` reach the fields of plain
/// config structs, and how resolved configs are written to config.json.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/mlp.h"

namespace aerl {

/// One settable, readable field of a config struct.
struct ConfigField {
  std::string name;                            ///< Key in presets and `--set`.
  std::function<void(const YAML::Node&)> set;  ///< Parses and stores a value (throws on a bad one).
  std::function<nlohmann::ordered_json()> get;  ///< The current value.
};

/// The fields of one or more config structs, by name.
using ConfigFields = std::vector<ConfigField>;

/// The double of `value`'s shortest decimal form (1e-3f is 0.001, not 0.0010000000474974513):
/// what config.json records for a float field.
double shortest_double(float value);

namespace detail {
template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else if constexpr (std::is_same_v<T, std::vector<int>>)
    return "a list of integers, e.g. [256, 256]";
  else
    return "a string";
}
}  // namespace detail

/// A field bound to `ref`: plain numbers, booleans, strings and lists of integers.
template <class T>
ConfigField config_field(std::string name, T& ref) {
  return ConfigField{name,
                     [name, &ref](const YAML::Node& node) {
                       try {
                         ref = node.as<T>();
                       } catch (const YAML::Exception&) {
                         throw std::invalid_argument("bad value '" + YAML::Dump(node) + "' for '" +
                                                     name + "': expected " +
                                                     detail::type_name<T>());
                       }
                     },
                     [&ref] {
                       if constexpr (std::is_same_v<T, float>) {
                         return nlohmann::ordered_json(shortest_double(ref));
                       } else {
                         return nlohmann::ordered_json(ref);
                       }
                     }};
}

/// A hidden-layer activation field, given by name ("relu", "tanh", "elu", "leaky_relu").
inline ConfigField config_field(std::string name, Activation& ref) {
  return ConfigField{name,
                     [name, &ref](const YAML::Node& node) {
                       try {
                         ref = parse_activation(node.as<std::string>());
                       } catch (const std::exception& e) {
                         throw std::invalid_argument("bad value for '" + name + "': " + e.what());
                       }
                     },
                     [&ref] { return nlohmann::ordered_json(to_string(ref)); }};
}

/// Which hidden layers of a network have layer norm: all or none (a boolean), or a list of flags
/// from the first hidden layer on, its last flag standing for every deeper layer (ERL's critic,
/// [false, true]: every hidden layer but the first, whatever the depth). config.json records the
/// form given.
struct LayerNormChoice {
  std::variant<bool, std::vector<bool>> value = false;  ///< The boolean or the (non-empty) list.
  /// The flags of a network of `hidden_layers` hidden layers.
  [[nodiscard]] std::vector<bool> flags(std::size_t hidden_layers) const;
};

/// A layer-norm field: true, false, or a non-empty list of booleans (LayerNormChoice).
ConfigField config_field(std::string name, LayerNormChoice& ref);

/// `first` followed by `second`: the fields of a config made of others.
ConfigFields concat(ConfigFields first, ConfigFields second);

/// Sets field `key` of `fields` from `value`; throws std::invalid_argument naming an unknown key
/// (with the known ones) or a bad value. `where` says where the key came from, for the message.
void set_config_field(ConfigFields& fields, const std::string& key, const YAML::Node& value,
                      const std::string& where);

/// Applies one `key=value` override (the value is read as YAML: 3, 1e-3, true, [64, 64]).
void apply_override(ConfigFields& fields, const std::string& assignment);

/// Throws std::invalid_argument "FIELD is VALUE, expected EXPECTED" unless `ok` and `value` is
/// finite (an infinite or NaN value reads "expected a finite value EXPECTED"): the one form of
/// every config's validate() message.
void require_field(bool ok, const char* field, double value, const char* expected);

/// Every field's current value as one JSON object.
nlohmann::ordered_json to_json(const ConfigFields& fields);

}  // namespace aerl
