#include "bench/policy_factory.h"

#include <stdexcept>
#include <string>

namespace aerl::cli {

std::unique_ptr<Policy> make_policy(std::string_view name, const EnvEntry& entry) {
  if (name == "zero") return std::make_unique<ZeroPolicy>();
  if (name == "random") return std::make_unique<RandomPolicy>(entry.spec()->action_space);
  if (name == "heuristic") return make_heuristic(entry.id);
  throw std::invalid_argument("unknown policy '" + std::string(name) +
                              "'; expected zero, random or heuristic");
}

}  // namespace aerl::cli
